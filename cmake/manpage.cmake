# The man page snakesim(1): help2man from `snakesim --help` and `--version`, with a COMMANDS section holding
# every subcommand's own --help, gzipped (Debian policy). Run by the package's install step (cmake/package.cmake).
#   cmake -DEXE=... -DHELP2MAN=... -DOUT=.../snakesim.1 -P cmake/manpage.cmake
get_filename_component(dir ${OUT} DIRECTORY)
file(MAKE_DIRECTORY ${dir})
execute_process(COMMAND ${EXE} --help OUTPUT_VARIABLE top RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${EXE} --help failed (${rc})")
endif()
# The subcommands: the lines of the "Subcommands:" block of --help.
string(REGEX REPLACE ".*Subcommands:\n" "" block "${top}")
string(REGEX MATCHALL "\n  [a-z]+ " names "\n${block}")
set(include "[COMMANDS]\n")
foreach(n ${names})
  string(STRIP "${n}" n)
  execute_process(COMMAND ${EXE} ${n} --help OUTPUT_VARIABLE h RESULT_VARIABLE rc)
  if(rc EQUAL 0)
    string(REPLACE "\\" "\\\\" h "${h}")
    string(REGEX REPLACE "\n\\." "\n\\\\&." h "${h}")
    string(APPEND include ".SS snakesim ${n}\n.nf\n${h}\n.fi\n")
  endif()
endforeach()
string(APPEND include "[ENVIRONMENT]\n.TP\n.B SNAKESIM_ASSETS\nThe directory holding scenarios/, report/ and fonts/ (default: PREFIX/share/snakesim/assets).\n"
       "[SEE ALSO]\nThe documentation: /usr/share/doc/snakesim and the project's docs/ site.\n")
file(WRITE ${dir}/snakesim.h2m "${include}")
execute_process(COMMAND ${HELP2MAN} --no-info --no-discard-stderr --section 1
                        --name "planar snake robot simulator (head-trajectory tracking under joint failures)"
                        --include ${dir}/snakesim.h2m --output ${OUT} ${EXE} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "help2man failed (${rc})")
endif()
file(REMOVE ${OUT}.gz)
execute_process(COMMAND gzip -9n ${OUT} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "gzip failed (${rc})")
endif()
