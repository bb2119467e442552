# check_reports.py finds what it is for: on defects.html (one of each defect) it exits 1 and names
# each one. Without this a checker that measures nothing would pass every report.
execute_process(COMMAND ${PYTHON} ${SOURCE_DIR}/tests/browser/check_reports.py --out ${OUT}
                        ${SOURCE_DIR}/tests/browser/defects.html
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(NOT rc EQUAL 1)
  message(FATAL_ERROR "check_reports.py on defects.html: exit ${rc}, expected 1")
endif()
foreach(needed "text \"leaves the right edge\" leaves the SVG"
               "text \"first label\" overlaps \"second label\""
               "text \"cut by the frame\" is cut by its clip path"
               "an empty plot"
               "HTML text cut off: <p> \"a_caption_cut_off_by_its_box\""
               "print: table \"a_table_cell"
               "console: an error logged by the page" "no title or no <h1> heading"
               "screenshot ${OUT}/defects.png")
  string(FIND "${out}" "${needed}" at)
  if(at LESS 0)
    message(FATAL_ERROR "check_reports.py did not report '${needed}'")
  endif()
endforeach()
if(NOT EXISTS ${OUT}/defects.png)
  message(FATAL_ERROR "no screenshot ${OUT}/defects.png")
endif()
