# example09_base() sets `base` to example 09's case file (${BASE}) up to its calibration section,
# its includes made absolute so the copy runs from another folder. With SOFT, LCID's spheres are
# 10 MPa instead of 100 MPa: a ten times longer time step, so a small calibration's rig runs take
# seconds.
function(example09_base)
  cmake_parse_arguments(ARG "SOFT" "" "" ${ARGN})
  file(READ ${BASE} text)
  get_filename_component(example_dir ${BASE} DIRECTORY)
  string(REPLACE "{include: ../" "{include: ${example_dir}/../" text "${text}")
  string(FIND "${text}" "\ncalibration:" at)
  string(SUBSTRING "${text}" 0 ${at} text)
  if(ARG_SOFT)
    string(REPLACE "{name: LCID, youngs_modulus: 100 MPa" "{name: LCID, youngs_modulus: 10 MPa"
                   text "${text}")
  endif()
  set(base "${text}" PARENT_SCOPE)
endfunction()

# Runs `chute calibrate CASE -o RUN_DIR` afresh (RUN_DIR emptied first) and fails unless it exits 0
# (every target met) or 3 (a report with targets not met); sets rc, out and err.
function(calibrate_afresh case run_dir)
  file(REMOVE_RECURSE ${run_dir})
  execute_process(COMMAND ${CHUTE} calibrate ${case} -o ${run_dir} RESULT_VARIABLE code
                  OUTPUT_VARIABLE stdout ERROR_VARIABLE stderr)
  if(NOT (code EQUAL 0 OR code EQUAL 3))
    message(FATAL_ERROR "chute calibrate ${case}: exit code ${code}\n${stdout}\n${stderr}")
  endif()
  set(rc ${code} PARENT_SCOPE)
  set(out "${stdout}" PARENT_SCOPE)
  set(err "${stderr}" PARENT_SCOPE)
endfunction()
