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
magpend_test(reports magpend_reports)
target_compile_definitions(test_cli PRIVATE MAGPEND_BINARY="$<TARGET_FILE:magpend>")
add_dependencies(test_cli magpend)
# The bad-input corpus: one test per line of tests/corpus/cases.txt, listed when ctest runs after
# the build (an edited cases.txt rebuilds test_corpus, and gtest_discover_tests lists a test
# binary's cases anew only when the binary is newer than its list).
add_executable(test_corpus corpus/corpus_test.cpp)
set_source_files_properties(corpus/corpus_test.cpp PROPERTIES OBJECT_DEPENDS
                            ${CMAKE_CURRENT_SOURCE_DIR}/corpus/cases.txt)
target_link_libraries(test_corpus PRIVATE GTest::gtest_main)
target_include_directories(test_corpus PRIVATE ${CMAKE_SOURCE_DIR})
target_compile_definitions(test_corpus PRIVATE MAGPEND_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                           MAGPEND_BINARY="$<TARGET_FILE:magpend>")
add_dependencies(test_corpus magpend)
gtest_discover_tests(test_corpus DISCOVERY_MODE PRE_TEST PROPERTIES TIMEOUT 120)

# MPI (where magpend is built with it): a period map and a basin map under mpirun, byte for byte
# the serial run's; a rank that stalls or leaves ends the run with an error.
if(MAGPEND_HAVE_MPI AND MPIEXEC_EXECUTABLE)
  foreach(t identical_bytes rank_fault)
    add_test(NAME Mpi.${t}
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mpi/${t}.sh $<TARGET_FILE:magpend>
                     ${MPIEXEC_EXECUTABLE} ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/mpi-${t})
    set_tests_properties(Mpi.${t} PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77)
  endforeach()
endif()

# The orchestration stays thin: no function of pipeline/, reports/ or renderers/figures/ is over
# 80 lines (the analysis it would hold belongs in core/analysis, with tests of its own).
add_test(NAME Style.NoFunctionOfTheOrchestrationIsOver80Lines
         COMMAND ${CMAKE_SOURCE_DIR}/scripts/long-functions 80 ${CMAKE_SOURCE_DIR}/pipeline
                 ${CMAKE_SOURCE_DIR}/reports ${CMAKE_SOURCE_DIR}/renderers/figures)

# The manual page from --help (help2man; skipped without it).
add_test(NAME Cli.ManPageHoldsEverySubcommand
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/man_page.sh $<TARGET_FILE:magpend> ${CMAKE_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/man-page)
set_tests_properties(Cli.ManPageHoldsEverySubcommand PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)

# The bash completion, generated from the command line, offers every subcommand and option.
add_test(NAME Cli.CompletionOffersEverySubcommandAndOption
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/completion.sh $<TARGET_FILE:magpend>
                 ${CMAKE_CURRENT_BINARY_DIR}/completion)
set_tests_properties(Cli.CompletionOffersEverySubcommandAndOption PROPERTIES TIMEOUT 120)

# A staged install (DESTDIR) is complete and its binary runs outside the checkout.
add_test(NAME Cli.StagedInstallRunsOutsideTheCheckout
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/install.sh ${CMAKE_BINARY_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/install-test)
set_tests_properties(Cli.StagedInstallRunsOutsideTheCheckout PROPERTIES TIMEOUT 300)

# The JSON Schemas (schemas/, `magpend schema`) against python3-jsonschema: no drift, every shipped
# spec valid, refused specs and unknown keys refused.
add_test(NAME Schema.IndependentValidator
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/spec/schema_test.py $<TARGET_FILE:magpend>
                 ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/schema-test)
set_tests_properties(Schema.IndependentValidator PROPERTIES TIMEOUT 300)

# The experiment column of Fig 2 from a log named as a user's log is the rig experiment's, and a
# log without the swept coil's current is refused (tests/experiment/ramp_from_logs.sh).
add_test(NAME Experiment.RampFromLogsEqualsTheRigsRamp
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/experiment/ramp_from_logs.sh $<TARGET_FILE:magpend>
                 ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/ramp-from-logs)
set_tests_properties(Experiment.RampFromLogsEqualsTheRigsRamp PROPERTIES TIMEOUT 120)

# Figs 8 and 13's experiment from a stepped-sine log written by independent code, from the rig's
# log read back as a user's, and a short log refused (tests/experiment/stepped_sine_from_logs.sh).
add_test(NAME Experiment.SteppedSineFromIndependentAndRigLogs
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/experiment/stepped_sine_from_logs.sh
                 $<TARGET_FILE:magpend> ${CMAKE_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/stepped-sine-from-logs)
set_tests_properties(Experiment.SteppedSineFromIndependentAndRigLogs PROPERTIES TIMEOUT 120)

# Logs written by an independent generator (Python + SciPy, not magpend's code: rounded counts, a
# zero many revolutions away, CSV and a Polish LabVIEW's LVM), fitted by `magpend fit`; skipped
# (exit 77) with a message when SciPy is missing.
add_test(NAME Independent.LogsOfOtherSoftwareAreFittedWithinTheirIntervals
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/independent/run.sh independent_fit_test.py
                 $<TARGET_FILE:magpend> ${CMAKE_CURRENT_BINARY_DIR}/independent)
set_tests_properties(Independent.LogsOfOtherSoftwareAreFittedWithinTheirIntervals
                     PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)

# Free decays of pendulums that are not ours, written by independent code in other programs'
# conventions and with friction laws written otherwise than ours, identified by `magpend
# identify`: the generating law chosen, ω₀² within 0.5 % of the truth and of an independent SciPy
# fit, the residual within 1.5 × the file's noise, no value at a bound.
add_test(NAME Independent.IdentifyForeignPendulums
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/independent/run.sh identify_test.py
                 $<TARGET_FILE:magpend> ${CMAKE_CURRENT_BINARY_DIR}/identify)
set_tests_properties(Independent.IdentifyForeignPendulums
                     PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)

# The foreign logs that tests/io reads (an Arduino's capture, a DAQ export, a spreadsheet's, LVM
# appends) are what tests/independent/foreign_logs.py writes from its own pendulum.
add_test(NAME Independent.ForeignLogsAreTheGeneratorsOutput
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/independent/foreign_logs.sh
                 ${CMAKE_CURRENT_BINARY_DIR}/foreign-logs)
set_tests_properties(Independent.ForeignLogsAreTheGeneratorsOutput
                     PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 60)
