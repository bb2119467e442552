# The ParaView script beside the VTK output (docs/dem/output-and-export.md §7) on two real runs:
# chute verify --quick of example 05 (walls with liner loads, particles) and chute simulate of
# example 06 (one mesh wall, particles). MODE=mock: check_paraview_script.py against the mock
# paraview.simple; MODE=pvbatch: in Debian's ParaView under xvfb-run, a picture of each run in
# OUT (skipped when ParaView or xvfb-run is not installed).
# -DCHUTE, -DPYTHON, -DSOURCE_DIR, -DOUT, -DMODE.
if(MODE STREQUAL "pvbatch")
  find_program(PVBATCH pvbatch)
  find_program(XVFB_RUN xvfb-run)
  if(NOT PVBATCH OR NOT XVFB_RUN)
    # Marked skipped by the test's SKIP_REGULAR_EXPRESSION.
    message("SKIP: pvbatch or xvfb-run not installed (apt-get install --no-install-recommends "
            "paraview python3-paraview xvfb xauth); the script is checked against the mock "
            "ParaView by dem.io:paraview_script")
    return()
  endif()
endif()
file(REMOVE_RECURSE ${OUT})
foreach(command_example verify|05_head_chute_design simulate|06_dem_sticky_liner)
  string(REPLACE "|" ";" pair ${command_example})
  list(GET pair 0 command)
  list(GET pair 1 example)
  set(extra)
  if(command STREQUAL "verify")
    set(extra --quick)
  endif()
  set(dir ${OUT}/${command}_${example})
  execute_process(COMMAND ${CHUTE} ${command} ${SOURCE_DIR}/examples/${example}/case.yaml ${extra}
                          -o ${dir}
                  RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "chute ${command} ${example}: exit code ${rc}\n${err}")
  endif()
  # The script written is the source file, byte for byte (built in by dem/io/CMakeLists.txt).
  file(READ ${dir}/open_in_paraview.py written)
  file(READ ${SOURCE_DIR}/dem/io/open_in_paraview.py source)
  if(NOT written STREQUAL source)
    message(FATAL_ERROR "${dir}/open_in_paraview.py differs from dem/io/open_in_paraview.py")
  endif()
  if(MODE STREQUAL "pvbatch")
    set(args --pvbatch ${OUT}/${command}_${example}.png)
  else()
    set(args)
  endif()
  execute_process(COMMAND ${PYTHON} ${SOURCE_DIR}/tests/dem/io/paraview/check_paraview_script.py
                          ${dir} ${args}
                  RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "the ParaView script on ${command} ${example} failed (see above)")
  endif()
endforeach()
