# Builds TARGET in BINARY_DIR and passes only if the build fails because HEADER cannot be
# found: the layer that includes it does not see it.
cmake_minimum_required(VERSION 3.25)
execute_process(COMMAND ${CMAKE_COMMAND} --build "${BINARY_DIR}" --target "${TARGET}"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(rc EQUAL 0)
  message(FATAL_ERROR "${TARGET} compiled, but its layer may not include ${HEADER}")
endif()
# gcc and clang word it differently.
string(FIND "${out}" "${HEADER}: No such file or directory" at_gcc)
string(FIND "${out}" "'${HEADER}' file not found" at_clang)
if(at_gcc EQUAL -1 AND at_clang EQUAL -1)
  message(FATAL_ERROR "${TARGET} failed for another reason than a hidden ${HEADER}:\n${out}")
endif()
message(STATUS "${TARGET}: ${HEADER} is out of reach, as it must be")
