# lx's manual page and bash completion script, printed by the lx just built
# (lx man, lx completion bash), so that they list exactly the commands and
# options it has. Included from the top-level CMakeLists.txt after apps/lx;
# the build runs this same file in script mode (cmake -P) to write each one.

if(CMAKE_SCRIPT_MODE_FILE)
  # -DLX=path/to/lx -DWHAT=man|completion -DOUT=file [-DGZIP=path/to/gzip]
  # execute_process pipes lx into gzip and reports both exit codes, which a
  # shell pipeline (without pipefail) would not: a failed lx leaves no file.
  if(WHAT STREQUAL "man")
    execute_process(COMMAND ${LX} man COMMAND ${GZIP} -9n OUTPUT_FILE ${OUT}.tmp RESULTS_VARIABLE codes)
  else()
    execute_process(COMMAND ${LX} completion bash OUTPUT_FILE ${OUT}.tmp RESULTS_VARIABLE codes)
  endif()
  foreach(code ${codes})
    if(NOT code EQUAL 0)
      file(REMOVE ${OUT}.tmp)
      message(FATAL_ERROR "lx ${WHAT} for ${OUT}: exit status ${codes}")
    endif()
  endforeach()
  file(RENAME ${OUT}.tmp ${OUT})
  return()
endif()

if(NOT TARGET lx)
  return()  # a fuzzing build has no lx
endif()
if(CMAKE_CROSSCOMPILING)
  message(STATUS "Cross-compiling: no lx man page or bash completion (the lx built cannot run here)")
  return()
endif()
include(GNUInstallDirs)

set(lx_docs_script ${CMAKE_CURRENT_LIST_FILE})
set(lx_man_page ${CMAKE_BINARY_DIR}/share/man/man1/lx.1.gz)
set(lx_completion ${CMAKE_BINARY_DIR}/share/bash-completion/completions/lx)
set(lx_docs_outputs ${lx_completion})

find_program(LX_GZIP gzip)
if(LX_GZIP)
  add_custom_command(OUTPUT ${lx_man_page}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/share/man/man1
    COMMAND ${CMAKE_COMMAND} "-DLX=$<TARGET_FILE:lx>" -DWHAT=man "-DOUT=${lx_man_page}" "-DGZIP=${LX_GZIP}"
            -P ${lx_docs_script}
    DEPENDS lx ${lx_docs_script}
    COMMENT "lx man: share/man/man1/lx.1.gz"
    VERBATIM)
  list(APPEND lx_docs_outputs ${lx_man_page})
  install(FILES ${lx_man_page} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
else()
  message(WARNING "gzip not found: no lx.1.gz (lx man prints the page)")
endif()

add_custom_command(OUTPUT ${lx_completion}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/share/bash-completion/completions
  COMMAND ${CMAKE_COMMAND} "-DLX=$<TARGET_FILE:lx>" -DWHAT=completion "-DOUT=${lx_completion}" -P ${lx_docs_script}
  DEPENDS lx ${lx_docs_script}
  COMMENT "lx completion bash: share/bash-completion/completions/lx"
  VERBATIM)
install(FILES ${lx_completion} DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions)

add_custom_target(lx_docs ALL DEPENDS ${lx_docs_outputs})
