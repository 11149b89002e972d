# libmagpend_core: the physics library at the bottom of the tree (model, solve, ensemble, analysis,
# rig, io). It includes nothing of fits/, renderers/, reports/ or pipeline/.
# Every source of its folders is part of it (CMake finds them: a new file needs no list).
file(GLOB MAGPEND_CORE_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/model/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/solve/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/ensemble/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/analysis/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/rig/*.cpp)
add_library(magpend_core STATIC ${MAGPEND_CORE_SOURCES})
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
