# cmake -DSRC=source_dir -DOUT=header -P git_version.cmake
# Writes `#define LX_GIT_DESCRIBE "..."`: `git describe --always --dirty` of
# the source tree, or "" when it is not a git checkout (a release tarball).
# Run at every build (lx --version stays true after a commit); the header is
# rewritten only when it changes, so nothing rebuilds otherwise.
execute_process(COMMAND git describe --tags --always --dirty WORKING_DIRECTORY "${SRC}"
                OUTPUT_VARIABLE describe OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  set(describe "")
endif()
file(WRITE "${OUT}.new" "#pragma once\n#define LX_GIT_DESCRIBE \"${describe}\"\n")
file(COPY_FILE "${OUT}.new" "${OUT}" ONLY_IF_DIFFERENT)
file(REMOVE "${OUT}.new")
