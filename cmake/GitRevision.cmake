# Writes generated/core/version.hpp with the checkout's revision (`git describe --always --dirty`),
# run at configure time and again by every build (target magpend_revision), so that results and
# reports name the revision that built the binary and not the one the build folder was configured
# at. configure_file leaves the header untouched when its text is the same, so an unchanged
# revision rebuilds nothing. Inputs: SOURCE_DIR, OUTPUT, PROJECT_VERSION, MAGPEND_DATA_DIR,
# GIT_EXECUTABLE (empty without git).
set(MAGPEND_GIT_REVISION "unknown")
if(GIT_EXECUTABLE AND EXISTS "${SOURCE_DIR}/.git")
  execute_process(COMMAND ${GIT_EXECUTABLE} describe --always --dirty --abbrev=12
                  WORKING_DIRECTORY ${SOURCE_DIR}
                  OUTPUT_VARIABLE revision OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET
                  RESULT_VARIABLE failed)
  if(NOT failed AND revision)
    set(MAGPEND_GIT_REVISION "${revision}")
  endif()
endif()
configure_file(${SOURCE_DIR}/core/version.hpp.in ${OUTPUT} @ONLY)
