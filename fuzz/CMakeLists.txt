# libFuzzer targets (clang only), each built with AddressSanitizer and UndefinedBehaviorSanitizer
# from the sources it exercises: configured by `make fuzz` as its own build (build-fuzz/, clang++,
# -DMAGPEND_FUZZ=ON), where nothing else is built. The spec reader's sources include each analysis
# kind's file, whose Run needs the physics, the fits and the renderers; rather than build those,
# the linker drops what the target never reaches (--gc-sections) and leaves the run paths' symbols
# unresolved. ParseSpec never calls them; if it ever did, the call would crash at address 0 and
# the fuzzer would report it as a finding. The spec side needs no Cairo, OSMesa, libwebp or Ceres
# (labels are checked by Pango's markup parser alone, renderers/plot/markup); it still links
# SUNDIALS, which the integrator's options and the shared option blocks reach.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "MAGPEND_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()

set(MAGPEND_FUZZ_COMPILE -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
    -fno-omit-frame-pointer -g -O1 -ffunction-sections -fdata-sections)
# -z start-stop-gc: the coverage tables' __start_/__stop_ references keep no function alive.
set(MAGPEND_FUZZ_LINK -fsanitize=fuzzer,address,undefined -fuse-ld=lld -Wl,--gc-sections
    -Wl,-z,start-stop-gc)

function(magpend_fuzzer name)
  add_executable(${name} ${ARGN})
  target_compile_options(${name} PRIVATE ${MAGPEND_FUZZ_COMPILE})
  target_link_options(${name} PRIVATE ${MAGPEND_FUZZ_LINK})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/generated)
  target_link_libraries(${name} PRIVATE Eigen3::Eigen nlohmann_json::nlohmann_json)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
endfunction()

set(S ${PROJECT_SOURCE_DIR})
file(GLOB MAGPEND_FUZZ_IO CONFIGURE_DEPENDS ${S}/core/io/*.cpp)

magpend_fuzzer(expression_fuzzer expression_fuzzer.cpp ${S}/core/model/expression.cpp
  ${S}/core/io/number.cpp)
magpend_fuzzer(csv_log_fuzzer csv_log_fuzzer.cpp ${MAGPEND_FUZZ_IO})
magpend_fuzzer(lvm_log_fuzzer lvm_log_fuzzer.cpp ${MAGPEND_FUZZ_IO})
magpend_fuzzer(table_log_fuzzer table_log_fuzzer.cpp ${MAGPEND_FUZZ_IO})

file(GLOB MAGPEND_FUZZ_KINDS CONFIGURE_DEPENDS ${S}/pipeline/kinds/*.cpp)
magpend_fuzzer(spec_fuzzer spec_fuzzer.cpp
  ${S}/pipeline/spec/yaml_reader.cpp ${S}/pipeline/spec/spec.cpp ${S}/pipeline/spec/profile.cpp
  ${S}/pipeline/spec/read_options.cpp ${S}/pipeline/spec/limits.cpp ${MAGPEND_FUZZ_KINDS}
  ${MAGPEND_FUZZ_IO}
  ${S}/core/model/expression.cpp ${S}/core/model/parameters.cpp ${S}/core/model/fit_parameters.cpp
  ${S}/core/model/drive.cpp ${S}/core/model/pendulum.cpp ${S}/core/model/torque.cpp
  ${S}/core/solve/integrator.cpp
  ${S}/core/analysis/tables.cpp ${S}/core/analysis/strobe.cpp ${S}/core/analysis/equilibria.cpp
  ${S}/core/analysis/potential.cpp ${S}/core/analysis/bifurcation.cpp
  ${S}/core/analysis/harmonic_balance.cpp ${S}/core/analysis/period_map.cpp
  ${S}/core/analysis/bifurcation_ensemble.cpp ${S}/core/analysis/periodic_orbit.cpp
  ${S}/core/analysis/bifurcation_curve.cpp
  ${S}/core/analysis/basins.cpp ${S}/core/analysis/spectrum.cpp ${S}/core/analysis/lyapunov.cpp
  ${S}/core/analysis/stepped_sine.cpp
  ${S}/core/ensemble/strobe_cells.cpp ${S}/renderers/plot/markup.cpp)
target_link_options(spec_fuzzer PRIVATE -Wl,--unresolved-symbols=ignore-all)
target_link_libraries(spec_fuzzer PRIVATE yaml-cpp SUNDIALS::cvode_shared SUNDIALS::arkode_shared
                      SUNDIALS::nvecserial_shared PkgConfig::PANGO)
