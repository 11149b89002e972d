# libmagpend_core: the physics library at the bottom of the tree (model, solve, ensemble, analysis,
# rig, io). It includes nothing of fits/, renderers/, reports/ or pipeline/.
add_library(magpend_core STATIC
  io/atomic_file.cpp
  io/csv.cpp
  io/progress.cpp
  io/encoder_log.cpp
  io/lvm.cpp
  io/text_encoding.cpp
  io/table_schema.cpp
  io/format.cpp
  model/expression.cpp
  model/parameters.cpp
  model/fit_parameters.cpp
  model/torque.cpp
  model/drive.cpp
  model/pendulum.cpp
  solve/integrator.cpp
  solve/versions.cpp
  ensemble/kernel.cpp
  ensemble/strobe_cells.cpp
  ensemble/tangent.cpp
  ensemble/thread_pool.cpp
  ensemble/tiles.cpp
  ensemble/distributed.cpp
  analysis/equilibria.cpp
  analysis/potential.cpp
  analysis/claims.cpp
  analysis/strobe.cpp
  analysis/lyapunov.cpp
  analysis/lyapunov_data.cpp
  analysis/harmonic_balance.cpp
  analysis/spectrum.cpp
  analysis/bifurcation.cpp
  analysis/periodic_orbit.cpp
  analysis/bifurcation_curve.cpp
  analysis/bifurcation_ensemble.cpp
  analysis/period_map.cpp
  analysis/basins.cpp
  analysis/differentiate.cpp
  analysis/agreement.cpp
  analysis/responses.cpp
  analysis/tables.cpp
  analysis/quasi_static.cpp
  analysis/stepped_sine.cpp
  rig/virtual_rig.cpp
)
# One include root for the whole project: the repository (and the generated core/version.hpp).
target_include_directories(magpend_core PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/generated)
target_link_libraries(magpend_core
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE PkgConfig::FFTW3 Threads::Threads hwy::hwy
  PRIVATE SUNDIALS::cvode_shared SUNDIALS::arkode_shared SUNDIALS::nvecserial_shared
          SUNDIALS::sunmatrixdense_shared SUNDIALS::sunlinsoldense_shared
          SUNDIALS::sunnonlinsolfixedpoint_shared)
if(MAGPEND_HAVE_MPI)
  target_link_libraries(magpend_core PRIVATE MPI::MPI_CXX)
  target_compile_definitions(magpend_core PRIVATE MAGPEND_HAVE_MPI)
endif()
