cmake_minimum_required(VERSION 3.20)
project(magpend VERSION 0.1.0 LANGUAGES CXX)

# Release by default; `Asan` adds AddressSanitizer + UndefinedBehaviorSanitizer.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_ASAN "-O1 -g -fno-omit-frame-pointer -fsanitize=address,undefined -fno-sanitize-recover=all"
    CACHE STRING "Flags for the Asan build type")
set(CMAKE_EXE_LINKER_FLAGS_ASAN "-fsanitize=address,undefined" CACHE STRING "")
set(CMAKE_SHARED_LINKER_FLAGS_ASAN "-fsanitize=address,undefined" CACHE STRING "")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
add_compile_options(-Wall -Wextra -Wpedantic)

# Every dependency is a Debian package; a missing one stops configuration with the package to install.
# scripts/install-deps installs all of them.
include(cmake/Dependencies.cmake)

find_package(Git QUIET)
include(GNUInstallDirs)
set(MAGPEND_DATA_DIR "${CMAKE_INSTALL_FULL_DATADIR}/magpend")
# generated/core/version.hpp: the version, the data folder and the checkout's revision, written
# now and again by every build (cmake/GitRevision.cmake), so the revision is never the configure
# time's.
set(MAGPEND_VERSION_ARGS -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
    -DOUTPUT=${CMAKE_BINARY_DIR}/generated/core/version.hpp -DPROJECT_VERSION=${PROJECT_VERSION}
    -DMAGPEND_DATA_DIR=${MAGPEND_DATA_DIR} -DGIT_EXECUTABLE=${GIT_EXECUTABLE})
execute_process(COMMAND ${CMAKE_COMMAND} ${MAGPEND_VERSION_ARGS} -P
                ${CMAKE_SOURCE_DIR}/cmake/GitRevision.cmake)

# libFuzzer targets (fuzz/): a build of its own, with clang, that `make fuzz` configures; it
# builds nothing else.
option(MAGPEND_FUZZ "Build only the libFuzzer targets under fuzz/ (clang)" OFF)
if(MAGPEND_FUZZ)
  add_subdirectory(fuzz)
  return()
endif()

add_custom_target(magpend_revision ALL
                  COMMAND ${CMAKE_COMMAND} ${MAGPEND_VERSION_ARGS} -P
                          ${CMAKE_SOURCE_DIR}/cmake/GitRevision.cmake
                  BYPRODUCTS ${CMAKE_BINARY_DIR}/generated/core/version.hpp
                  COMMENT "The checkout's revision into version.hpp")

add_subdirectory(core)
add_subdirectory(fits)
add_subdirectory(renderers)
add_subdirectory(reports)
add_subdirectory(pipeline)

# `cmake --install build [--prefix P]` (DESTDIR honoured): the binary, the bash completion, the
# example specs, the model's documentation, the README with the docs tree, the changelog, the
# licence and the citation.
install(TARGETS magpend RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY experiments/ DESTINATION ${CMAKE_INSTALL_DATADIR}/magpend/experiments
        FILES_MATCHING PATTERN "*.yaml")
install(FILES docs/model.md DESTINATION ${CMAKE_INSTALL_DATADIR}/magpend/docs)
install(DIRECTORY schemas/ DESTINATION ${CMAKE_INSTALL_DATADIR}/magpend/schemas
        FILES_MATCHING PATTERN "*.json")
install(FILES README.md LICENSE CITATION.cff CHANGELOG.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
# The docs tree beside the README, so that its links resolve in the installed copy too.
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/docs FILES_MATCHING PATTERN "*.md"
        PATTERN "*.png")
# The manual page magpend(1), from the binary's own --help (scripts/make-man, help2man); without
# help2man the build goes on without it.
find_program(HELP2MAN help2man)
if(HELP2MAN)
  add_custom_command(
    OUTPUT ${CMAKE_BINARY_DIR}/magpend.1
    COMMAND ${CMAKE_SOURCE_DIR}/scripts/make-man $<TARGET_FILE:magpend> ${CMAKE_BINARY_DIR}/magpend.1
    DEPENDS magpend ${CMAKE_SOURCE_DIR}/scripts/make-man
    COMMENT "Writing the manual page magpend.1")
  add_custom_target(man ALL DEPENDS ${CMAKE_BINARY_DIR}/magpend.1)
  install(FILES ${CMAKE_BINARY_DIR}/magpend.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
else()
  message(STATUS "help2man not found: no manual page (apt-get install help2man)")
endif()
# The bash completion, written by the binary from its own command line (pipeline/cli/completion).
add_custom_command(
  OUTPUT ${CMAKE_BINARY_DIR}/magpend-completion.bash
  COMMAND magpend completion > ${CMAKE_BINARY_DIR}/magpend-completion.bash.tmp
  COMMAND ${CMAKE_COMMAND} -E rename ${CMAKE_BINARY_DIR}/magpend-completion.bash.tmp
          ${CMAKE_BINARY_DIR}/magpend-completion.bash
  DEPENDS magpend
  COMMENT "Writing the bash completion magpend-completion.bash")
add_custom_target(completion ALL DEPENDS ${CMAKE_BINARY_DIR}/magpend-completion.bash)
install(FILES ${CMAKE_BINARY_DIR}/magpend-completion.bash
        DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions RENAME magpend)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
option(MAGPEND_BENCH "Build benchmarks under bench/" ON)
if(MAGPEND_BENCH)
  add_subdirectory(bench)
endif()
