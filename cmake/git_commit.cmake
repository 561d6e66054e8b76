# Run at every build (cmake -P): writes OUT with the commit the sources are at, so that
# `quatray --version` names it. configure_file rewrites OUT only when the text changes,
# so an unchanged commit rebuilds nothing. Outside a git checkout (a release tarball):
# "unknown".
execute_process(COMMAND git -C "${SOURCE_DIR}" rev-parse --short=12 HEAD
                OUTPUT_VARIABLE commit OUTPUT_STRIP_TRAILING_WHITESPACE
                RESULT_VARIABLE failed ERROR_QUIET)
if(failed OR commit STREQUAL "")
  set(commit "unknown")
else()
  execute_process(COMMAND git -C "${SOURCE_DIR}" status --porcelain --untracked-files=no
                  OUTPUT_VARIABLE changes OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(NOT changes STREQUAL "")
    string(APPEND commit " (with uncommitted changes)")
  endif()
endif()
file(WRITE "${OUT}.new" "#pragma once\n#define QUATRAY_GIT_COMMIT \"${commit}\"\n")
configure_file("${OUT}.new" "${OUT}" COPYONLY)
