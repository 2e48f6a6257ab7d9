# Runs the mesh readers' fuzzer for SECONDS from a fresh corpus seeded with SEEDS; fails on any finding.
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK}/corpus)
file(GLOB seeds ${SEEDS}/*)
file(COPY ${seeds} DESTINATION ${WORK}/corpus)
execute_process(COMMAND ${FUZZER} -max_total_time=${SECONDS} -timeout=5 -rss_limit_mb=2048 -max_len=4096
                        -artifact_prefix=${WORK}/ ${WORK}/corpus
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(REGEX MATCH "Done [0-9]+ runs[^\n]*" done "${err}")
string(REGEX MATCH "#[0-9]+[ \t]+DONE[^\n]*" stats "${err}")
message(STATUS "fuzzer: ${done}; ${stats}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "fuzzer found a failure (exit ${rc}):\n${err}")
endif()
