# ctest code_hash_flavour: the code hash (cmake/code_hash.cmake) changes with the build's flavour and with nothing
# else here, so a native build's study store (other bits: FMA) is not resumed by an SSE2 build and vice versa.
# Run as: cmake -DSRC=<source dir> -DWORK=<scratch dir> -P code_hash_flavour.cmake
function(hash_of flavour out)
  file(REMOVE ${WORK}/h.hpp)
  execute_process(COMMAND ${CMAKE_COMMAND} -DSRC=${SRC} -DOUT=${WORK}/h.hpp "-DFLAVOUR=${flavour}"
                          -P ${SRC}/cmake/code_hash.cmake RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "code_hash.cmake failed (${rc})")
  endif()
  file(STRINGS ${WORK}/h.hpp line REGEX "GAITTUNE_CODE_HASH")
  set(${out} "${line}" PARENT_SCOPE)
endfunction()

string(RANDOM LENGTH 12 tag)  # a folder of its own: two test runs never share one
set(WORK ${WORK}/${tag})
file(MAKE_DIRECTORY ${WORK})
hash_of("GNU 12.2.0 Release sanitize=OFF" sse2)
hash_of("GNU 12.2.0 Release -march=x86-64-v3 sanitize=OFF" native)
hash_of("GNU 12.2.0 Release sanitize=OFF" again)
if(sse2 STREQUAL native)
  message(FATAL_ERROR "the native and the SSE2 build have the same code hash: ${sse2}")
endif()
if(NOT sse2 STREQUAL again)
  message(FATAL_ERROR "the same build hashed twice differs: ${sse2} / ${again}")
endif()
file(REMOVE_RECURSE ${WORK})
message(STATUS "code hash: SSE2 ${sse2}, native ${native}")
