# cmake -DLOG=... -DDB=... -DEXPECTED_RUNS=n -DEXPECTED_PLANNERS=a;b -P CheckBenchmarkLog.cmake
# Reads an OMPL Benchmark log with OMPL's ompl_benchmark_statistics into SQLite, as a user would
# before looking at it in Planner Arena, and checks the planners and runs that went in.
find_program(STATISTICS ompl_benchmark_statistics)
find_program(SQLITE sqlite3)
if(NOT STATISTICS OR NOT SQLITE)
  message("SKIP: ompl_benchmark_statistics (Debian's ompl-demos) or sqlite3 is not installed")
  return()
endif()

file(REMOVE "${DB}")
execute_process(COMMAND "${STATISTICS}" "${LOG}" -d "${DB}" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "ompl_benchmark_statistics failed (${rc}):\n${out}\n${err}")
endif()

function(query sql var)
  execute_process(COMMAND "${SQLITE}" "${DB}" "${sql}" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err
    OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "sqlite3 '${sql}' failed: ${err}")
  endif()
  set(${var} "${out}" PARENT_SCOPE)
endfunction()

query("SELECT COUNT(*) || ' ' || SUM(solved) FROM runs" counts)
if(NOT counts STREQUAL "${EXPECTED_RUNS} ${EXPECTED_RUNS}")
  message(FATAL_ERROR "expected ${EXPECTED_RUNS} runs, all solved; runs and solved: ${counts}")
endif()
query("SELECT name FROM plannerConfigs ORDER BY id" names)
string(REPLACE "\n" ";" names "${names}")
set(expected "")
foreach(p IN LISTS EXPECTED_PLANNERS)
  list(APPEND expected "geometric_${p}")  # OMPL Benchmark prefixes the planner's namespace
endforeach()
if(NOT names STREQUAL expected)
  message(FATAL_ERROR "planners in the database: '${names}', expected '${expected}'")
endif()
query("SELECT p.name || ': ' || COUNT(*) || ' runs, mean time ' || printf('%.4f', AVG(r.time)) || ' s, mean arrival ' || printf('%.3f', AVG(r.best_cost)) || ' s' FROM runs r JOIN plannerConfigs p ON p.id = r.plannerid GROUP BY p.id ORDER BY p.id" summary)
message("${summary}")
