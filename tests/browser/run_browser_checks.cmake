# The browser test (tests/browser/check_reports.py): every HTML report the example tests and
# cli:calibrate_small wrote (fixture html_reports), and chute verify --quick of examples 05 and 07
# run here (a second each), opened in headless chromium. Screenshots go to OUT/screenshots.
# -DCHUTE, -DPYTHON, -DSOURCE_DIR (the repository), -DREPORTS (folders searched for *.html),
# -DOUT.
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})
foreach(example 05_head_chute_design 07_impact_plate_head_chute)
  execute_process(COMMAND ${CHUTE} verify ${SOURCE_DIR}/examples/${example}/case.yaml --quick
                          -o ${OUT}/verify_${example}
                  RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "chute verify --quick ${example}: exit code ${rc}\n${err}")
  endif()
endforeach()
set(reports)
foreach(dir ${REPORTS} ${OUT})
  file(GLOB_RECURSE found ${dir}/*.html)
  list(APPEND reports ${found})
endforeach()
list(SORT reports)
# Each command that writes a page at least once: a missing fixture output is a failure here.
foreach(page material liner_angle design trajectory verify calibrate)
  set(these ${reports})
  list(FILTER these INCLUDE REGEX "/${page}\\.html$")
  if(NOT these)
    message(FATAL_ERROR "no ${page}.html under ${REPORTS} ${OUT}: did the example tests and "
                        "cli:calibrate_small run (fixture html_reports)?")
  endif()
endforeach()

execute_process(COMMAND ${PYTHON} ${SOURCE_DIR}/tests/browser/check_reports.py
                        --out ${OUT}/screenshots ${reports}
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the browser checks failed (exit ${rc}): see the FAIL lines above; "
                      "screenshots in ${OUT}/screenshots")
endif()
message(STATUS "screenshots of every report: ${OUT}/screenshots")
