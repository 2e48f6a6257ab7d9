# Runs the fuzzer for SECONDS from a fresh corpus seeded with the samples; fails on any finding.
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK}/corpus)
file(GLOB samples ${SAMPLES}/*.json)
set(i 0)
foreach(s ${samples})
  file(READ ${s} text)
  # the first byte picks the reader (fuzz_json_inputs.cpp): s spec, w screw, c cylindroid
  foreach(selector s w c)
    file(WRITE ${WORK}/corpus/seed-${i}-${selector} "${selector}${text}")
  endforeach()
  math(EXPR i "${i} + 1")
endforeach()
execute_process(COMMAND ${FUZZER} -max_total_time=${SECONDS} -timeout=5 -rss_limit_mb=2048
                        -artifact_prefix=${WORK}/ ${WORK}/corpus
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(REGEX MATCH "Done [0-9]+ runs[^\n]*" done "${err}")
message(STATUS "fuzzer: ${done}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "fuzzer found a failure (exit ${rc}):\n${err}")
endif()
