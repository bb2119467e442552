# example_copy(FROM TO): writes ${OUT}/case.yaml, the case file ${EXAMPLE} with its one text FROM
# replaced by TO and its includes of the shared library made absolute (the copy lives elsewhere),
# then runs `chute design` on it and fails unless it exits 0 (designed) or 3 (no feasible
# design); sets rc, out and err. Fails if ${EXAMPLE} has no FROM, so the copy cannot drift from
# the shipped example unnoticed.
function(example_copy from to)
  file(READ ${EXAMPLE} text)
  get_filename_component(example_dir ${EXAMPLE} DIRECTORY)
  string(REPLACE "{include: ../" "{include: ${example_dir}/../" text "${text}")
  string(REPLACE "${from}" "${to}" changed "${text}")
  if(changed STREQUAL text)
    message(FATAL_ERROR "${EXAMPLE} has no '${from}' to change")
  endif()
  file(MAKE_DIRECTORY ${OUT})
  file(WRITE ${OUT}/case.yaml "${changed}")
  execute_process(COMMAND ${CHUTE} design ${OUT}/case.yaml RESULT_VARIABLE code
                  OUTPUT_VARIABLE stdout ERROR_VARIABLE stderr)
  if(NOT (code EQUAL 0 OR code EQUAL 3))
    message(FATAL_ERROR "chute design: exit code ${code} (expected 0 or 3)\n${stdout}\n${stderr}")
  endif()
  set(rc ${code} PARENT_SCOPE)
  set(out "${stdout}" PARENT_SCOPE)
  set(err "${stderr}" PARENT_SCOPE)
endfunction()
