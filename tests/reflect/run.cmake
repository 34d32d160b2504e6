# Runs cmake/ReflectShaderSet.cmake on reflection JSON beside this file:
#   cmake -DSCRIPT=... -DDIR=... -DINPUTS=a,b -DOUT=... -DEXPECT=ok|REGEX -P run.cmake
# EXPECT=ok: the merge must succeed and write a header with the expected slots; otherwise it
# must fail with a message matching EXPECT.
string(REPLACE "," ";" names "${INPUTS}")
set(inputs "")
foreach(i ${names})
  list(APPEND inputs ${DIR}/${i}.comp.spv.json)
endforeach()
file(REMOVE ${OUT})
execute_process(COMMAND ${CMAKE_COMMAND} -DNAME=test_set -DNAMESPACE=vantage::test -DOUT=${OUT}
                        "-DINPUTS=${inputs}" -P ${SCRIPT}
                RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_VARIABLE out)
if(EXPECT STREQUAL "ok")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "the merge failed: ${err}")
  endif()
  file(READ ${OUT} header)
  foreach(line "gpu::StorageSlot Counters{3};" "gpu::TexelSlot instanceTexels{1};"
               "kLayout{\"test_set\", kBindings, VK_SHADER_STAGE_COMPUTE_BIT};")
    string(FIND "${header}" "${line}" at)
    if(at EQUAL -1)
      message(FATAL_ERROR "the header lacks '${line}':\n${header}")
    endif()
  endforeach()
else()
  if(rc EQUAL 0)
    message(FATAL_ERROR "the merge succeeded; expected it to fail with '${EXPECT}'")
  endif()
  string(REGEX REPLACE "[ \n]+" " " err "${err}")  # message() wraps long lines
  if(NOT err MATCHES "${EXPECT}")
    message(FATAL_ERROR "the merge failed, but not with '${EXPECT}': ${err}")
  endif()
endif()
