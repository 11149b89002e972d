# The orchestration, on top of everything: spec reading, the analysis kinds' descriptors, the
# runner, make rules, profiles and the subcommands (libmagpend_app, testable without a process),
# and `magpend`, the CLI itself.
# Every analysis kind is its own file under kinds/ (README: "Adding an analysis kind").
file(GLOB MAGPEND_KINDS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/kinds/*.cpp)
add_library(magpend_app STATIC ${MAGPEND_KINDS}
  spec/yaml_reader.cpp
  spec/spec.cpp
  spec/profile.cpp
  spec/read_options.cpp
  spec/limits.cpp
  spec/schema.cpp
  cli/runner.cpp
  cli/composite.cpp
  cli/probe.cpp
  cli/fit_command.cpp
  cli/make_rules.cpp)
target_link_libraries(magpend_app PUBLIC magpend_core magpend_fits magpend_reports magpend_figures
                      PRIVATE yaml-cpp)

add_executable(magpend cli/main.cpp
  cli/commands.cpp
  cli/probe_subcommand.cpp
  cli/fit_subcommand.cpp
  cli/compare_subcommand.cpp)
target_link_libraries(magpend PRIVATE magpend_app CLI11::CLI11)
set_target_properties(magpend PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
