# libmagpend_core: models, the SUNDIALS reference integrator, analyses, specs and output helpers.
add_library(magpend_core STATIC
  io/atomic_file.cpp
  io/sha256.cpp
  io/csv.cpp
  io/progress.cpp
  io/encoder_log.cpp
  model/expression.cpp
  model/parameters.cpp
  model/fit_parameters.cpp
  model/torque.cpp
  model/drive.cpp
  model/pendulum.cpp
  solve/integrator.cpp
  solve/versions.cpp
  analysis/equilibria.cpp
  analysis/potential.cpp
  analysis/claims.cpp
  analysis/strobe.cpp
  analysis/lyapunov.cpp
  analysis/harmonic_balance.cpp
  analysis/spectrum.cpp
  analysis/bifurcation.cpp
  ensemble/kernel.cpp
  ensemble/strobe_cells.cpp
  ensemble/tiles.cpp
  analysis/period_map.cpp
  analysis/basins.cpp
  analysis/differentiate.cpp
  analysis/agreement.cpp
  rig/virtual_rig.cpp
  spec/yaml_reader.cpp
  spec/spec.cpp
  spec/profile.cpp
)
target_include_directories(magpend_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated/magpend)
target_link_libraries(magpend_core
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE PkgConfig::FFTW3 Threads::Threads hwy::hwy
  PRIVATE yaml-cpp SUNDIALS::cvode_shared SUNDIALS::arkode_shared SUNDIALS::nvecserial_shared
          SUNDIALS::sunmatrixdense_shared SUNDIALS::sunlinsoldense_shared
          SUNDIALS::sunnonlinsolfixedpoint_shared)
