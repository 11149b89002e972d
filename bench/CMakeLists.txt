# Benchmarks: plain programs that time with std::chrono and print ratios against a baseline
# measured in the same run.
add_executable(bench_equilibria bench_equilibria.cpp)
target_link_libraries(bench_equilibria PRIVATE magpend_app)
add_executable(bench_integrators bench_integrators.cpp)
target_link_libraries(bench_integrators PRIVATE magpend_app)
add_executable(bench_plot bench_plot.cpp)
target_link_libraries(bench_plot PRIVATE magpend_app)
add_executable(bench_sweeps bench_sweeps.cpp)
target_link_libraries(bench_sweeps PRIVATE magpend_app)
target_compile_definitions(bench_sweeps PRIVATE MAGPEND_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_executable(bench_fits bench_fits.cpp)
target_link_libraries(bench_fits PRIVATE magpend_app)
add_executable(bench_coverage bench_coverage.cpp)
target_link_libraries(bench_coverage PRIVATE magpend_app)
# The small version of the coverage study: its first three logs (the full one: `make
# bench-coverage`, docs/benchmarks.md).
add_test(NAME Coverage.ASmallStudysProfileIntervalsContainTheTruth
         COMMAND bench_coverage --logs 3 --min-coverage 0.8)
set_tests_properties(Coverage.ASmallStudysProfileIntervalsContainTheTruth PROPERTIES TIMEOUT 300)
