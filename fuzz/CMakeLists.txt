# libFuzzer targets (clang only), each built with AddressSanitizer and UndefinedBehaviorSanitizer
# from the sources it exercises: configured by `make fuzz` as its own build (build-fuzz/, clang++,
# -DMAGPEND_FUZZ=ON), where nothing else is built. The spec fuzzer builds the spec side alone:
# each kind's *_spec.cpp (Read, Quick, Tables, Estimate), the registry, the option blocks' checks
# (core/*/*_options.cpp) and the model's parameter tables. It links yaml-cpp and Pango (labels are
# checked by Pango's markup parser, renderers/plot/markup) and no solver, Ceres, Cairo or OSMesa;
# a spec-side call into a run would fail the link.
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
# The JSON reader (results, manifests, fit JSON) and every kind's summary check on its document.
magpend_fuzzer(json_fuzzer json_fuzzer.cpp ${MAGPEND_FUZZ_IO})

# The spec side of every kind: its *_spec.cpp (Read, Quick, Tables, Estimate), the registry and
# the log checks; the kinds' runs are in other files.
file(GLOB MAGPEND_FUZZ_KINDS CONFIGURE_DEPENDS ${S}/pipeline/kinds/*_spec.cpp)
# Each option block's defaults and checks, apart from the computation they configure.
file(GLOB MAGPEND_FUZZ_OPTIONS CONFIGURE_DEPENDS ${S}/core/*/*_options.cpp
     ${S}/core/analysis/stepped_sine_protocol.cpp)
magpend_fuzzer(spec_fuzzer spec_fuzzer.cpp
  ${S}/pipeline/spec/yaml_reader.cpp ${S}/pipeline/spec/spec.cpp ${S}/pipeline/spec/profile.cpp
  ${S}/pipeline/spec/read_options.cpp ${S}/pipeline/spec/limits.cpp ${MAGPEND_FUZZ_KINDS}
  ${S}/pipeline/kinds/registry.cpp ${S}/pipeline/kinds/log_source.cpp
  ${MAGPEND_FUZZ_IO}
  ${S}/core/model/expression.cpp ${S}/core/model/parameters.cpp ${S}/core/model/fit_parameters.cpp
  ${S}/core/model/drive.cpp ${S}/core/model/model_kind.cpp ${MAGPEND_FUZZ_OPTIONS}
  ${S}/core/analysis/tables.cpp ${S}/renderers/plot/markup.cpp)
target_link_libraries(spec_fuzzer PRIVATE yaml-cpp PkgConfig::PANGO)
