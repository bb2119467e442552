# Reports in a real headless browser (Debian's chromium, scripts/setup): check_reports.py opens
# each HTML report, measures its text and plots in chromium's layout engine and writes a
# screenshot of each. Label browser: ctest -L browser. Release only (cli:calibrate_small, whose
# report is checked, is too slow for the sanitizer build). No chromium is a failure, not a skip.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME browser:checker_finds_defects
         COMMAND ${CMAKE_COMMAND} -DPYTHON=${Python3_EXECUTABLE} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/defects -P
                 ${CMAKE_CURRENT_SOURCE_DIR}/check_defects.cmake)
add_test(NAME browser:every_report
         COMMAND ${CMAKE_COMMAND} -DCHUTE=$<TARGET_FILE:chute> -DPYTHON=${Python3_EXECUTABLE}
                 -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 "-DREPORTS=${CMAKE_BINARY_DIR}/tests/examples;${CMAKE_BINARY_DIR}/tests/calibrate_small"
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/reports -P
                 ${CMAKE_CURRENT_SOURCE_DIR}/run_browser_checks.cmake)
set_tests_properties(browser:every_report PROPERTIES FIXTURES_REQUIRED html_reports)
set_tests_properties(browser:checker_finds_defects browser:every_report
                     PROPERTIES LABELS browser TIMEOUT 180)
