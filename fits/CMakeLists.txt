# libmagpend_fits: every Ceres problem of the project (only this folder includes Ceres).
add_library(magpend_fits STATIC sigma_fit.cpp trajectory_fit.cpp shooting.cpp profile.cpp)
target_link_libraries(magpend_fits PUBLIC magpend_core PRIVATE Ceres::ceres)
