# Finds every library magpend uses. Each failure names the Debian 12 package that provides it.
macro(magpend_require found what package)
  if(NOT ${found})
    message(FATAL_ERROR "magpend: ${what} not found. Install the Debian package '${package}' "
                        "(or run scripts/install-deps, which installs everything magpend needs).")
  endif()
endmacro()

find_package(Eigen3 3.3 QUIET NO_MODULE)
magpend_require(Eigen3_FOUND "Eigen 3" libeigen3-dev)

find_package(SUNDIALS 6 QUIET)
magpend_require(SUNDIALS_FOUND "SUNDIALS >= 6" libsundials-dev)

find_package(Ceres 2 QUIET)
magpend_require(Ceres_FOUND "Ceres Solver 2" libceres-dev)

find_package(yaml-cpp QUIET)
magpend_require(yaml-cpp_FOUND "yaml-cpp" libyaml-cpp-dev)

find_package(nlohmann_json 3 QUIET)
magpend_require(nlohmann_json_FOUND "nlohmann-json" nlohmann-json3-dev)

find_package(CLI11 2 QUIET)
magpend_require(CLI11_FOUND "CLI11" libcli11-dev)

find_package(hwy 1 QUIET)
magpend_require(hwy_FOUND "Highway (SIMD with runtime dispatch)" libhwy-dev)

find_package(Threads REQUIRED)
find_package(PkgConfig QUIET)
magpend_require(PKG_CONFIG_FOUND "pkg-config" pkg-config)
pkg_check_modules(CAIRO QUIET IMPORTED_TARGET cairo)
magpend_require(CAIRO_FOUND "Cairo" libcairo2-dev)
pkg_check_modules(PANGOCAIRO QUIET IMPORTED_TARGET pangocairo)
pkg_check_modules(PANGO QUIET IMPORTED_TARGET pango)  # its markup parser alone: the spec fuzzer
magpend_require(PANGOCAIRO_FOUND "Pango (pangocairo)" libpango1.0-dev)
pkg_check_modules(GLIB QUIET IMPORTED_TARGET glib-2.0)  # with Pango; SHA-256 of the manifest
magpend_require(GLIB_FOUND "GLib" libglib2.0-dev)
pkg_check_modules(OSMESA QUIET IMPORTED_TARGET osmesa)
magpend_require(OSMESA_FOUND "OSMesa" libosmesa6-dev)
pkg_check_modules(WEBPMUX QUIET IMPORTED_TARGET libwebpmux)
magpend_require(WEBPMUX_FOUND "libwebp (animated WebP encoder)" libwebp-dev)
pkg_check_modules(FFTW3 QUIET IMPORTED_TARGET fftw3)
magpend_require(FFTW3_FOUND "FFTW 3" libfftw3-dev)

# MPI (Open MPI on Debian: libopenmpi-dev, openmpi-bin) spreads the tiles of sweeps over the ranks
# of an mpirun / srun job. AUTO: used when CMake finds it; ON: required; OFF: not used. The same
# binary runs without mpirun either way.
set(MAGPEND_MPI AUTO CACHE STRING "Build with MPI: AUTO, ON or OFF")
set_property(CACHE MAGPEND_MPI PROPERTY STRINGS AUTO ON OFF)
set(MAGPEND_HAVE_MPI OFF)
if(NOT MAGPEND_MPI STREQUAL "OFF")
  # The C API, called from C++ (the deprecated C++ bindings are not needed).
  set(MPI_CXX_SKIP_MPICXX ON)
  find_package(MPI QUIET COMPONENTS CXX)
  if(MPI_CXX_FOUND)
    set(MAGPEND_HAVE_MPI ON)
  elseif(MAGPEND_MPI STREQUAL "ON")
    magpend_require(MPI_CXX_FOUND "MPI (MAGPEND_MPI=ON)" "libopenmpi-dev openmpi-bin")
  endif()
endif()
message(STATUS "magpend: MPI ${MAGPEND_HAVE_MPI} (MAGPEND_MPI=${MAGPEND_MPI})")

if(BUILD_TESTING OR NOT DEFINED BUILD_TESTING)
  find_package(GTest QUIET)
  magpend_require(GTest_FOUND "GoogleTest" libgtest-dev)
endif()
