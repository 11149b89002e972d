# One GoogleTest executable per folder of the tree it mirrors; ctest sees every TEST individually.
include(GoogleTest)
function(magpend_test name)
  file(GLOB_RECURSE srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  add_executable(test_${name} ${srcs})
  target_link_libraries(test_${name} PRIVATE ${ARGN} GTest::gtest_main)
  target_compile_definitions(test_${name} PRIVATE MAGPEND_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  gtest_discover_tests(test_${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()
magpend_test(solve magpend_core)
magpend_test(model magpend_core magpend_fits)
magpend_test(analysis magpend_core magpend_fits)
magpend_test(spec magpend_app)
magpend_test(ensemble magpend_core magpend_fits)
magpend_test(io magpend_core)
magpend_test(rig magpend_core magpend_fits)
magpend_test(fits magpend_core magpend_fits)
magpend_test(plot magpend_plot magpend_core)
magpend_test(scene magpend_scene)
magpend_test(figures magpend_app)
magpend_test(cli magpend_app)
target_compile_definitions(test_cli PRIVATE MAGPEND_BINARY="$<TARGET_FILE:magpend>")
add_dependencies(test_cli magpend)
# Logs written by an independent generator (Python + SciPy, not magpend's code: rounded counts, a
# zero many revolutions away, CSV and a Polish LabVIEW's LVM), fitted by `magpend fit`; skipped
# (exit 77) with a message when SciPy is missing.
add_test(NAME Independent.LogsOfOtherSoftwareAreFittedWithinTheirIntervals
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/independent/run.sh $<TARGET_FILE:magpend>
                 ${CMAKE_CURRENT_BINARY_DIR}/independent)
set_tests_properties(Independent.LogsOfOtherSoftwareAreFittedWithinTheirIntervals
                     PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
