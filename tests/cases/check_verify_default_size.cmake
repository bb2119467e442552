# chute verify without verify.sizes (docs/verification.md "Resolution"): example 05 with its sizes
# removed and verify.<CAP_KEY> = 1000 (max_particles, or quick_max_particles, the cap of a --quick
# run when it is the smaller), so the rule's size (a tenth of the design's lip
# thickness, millions of particles) is capped and a quick run stays a few seconds. Checks that the
# report says the size came from the rule and was capped, that the run used one size class at the
# cap's diameter (the estimate then is the cap's 1000 particles), and that the agreement headline
# and the particles across are in the text and JSON.
file(READ ${CASE} text)
get_filename_component(case_dir ${CASE} DIRECTORY)
string(REPLACE "../library/" "${case_dir}/../library/" text "${text}")
string(REGEX REPLACE "\n  sizes: [^\n]*" "\n  ${CAP_KEY}: 1000" text "${text}")
if(NOT text MATCHES "${CAP_KEY}: 1000")
  message(FATAL_ERROR "could not remove verify.sizes from ${CASE}")
endif()
file(MAKE_DIRECTORY ${OUT})
file(WRITE ${OUT}/case.yaml "${text}")
execute_process(COMMAND ${CHUTE} verify ${OUT}/case.yaml --quick --json -o ${OUT}/run
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "chute verify: exit code ${rc}\n${err}")
endif()
file(READ ${OUT}/run/verify.json json)
string(JSON from_rule GET "${json}" resolution sizes_from_rule)
string(JSON capped GET "${json}" resolution capped)
string(JSON estimated GET "${json}" resolution estimated_particles)
string(JSON across GET "${json}" resolution particles_across_lip)
string(JSON headline GET "${json}" agreement headline)
string(JSON cap_key GET "${json}" resolution max_particles_key)
if(NOT cap_key STREQUAL "verify.${CAP_KEY}")
  message(FATAL_ERROR "the cap that applied is ${cap_key} (expected verify.${CAP_KEY})")
endif()
if(NOT from_rule OR NOT capped)
  message(FATAL_ERROR "sizes_from_rule '${from_rule}', capped '${capped}'")
endif()
# The capped size puts the cap's 1000 particles in the estimated hold-up (999.99... or 1000.0...).
if(NOT estimated MATCHES "^(999\\.9|1000(\\.0|$))")
  message(FATAL_ERROR "estimated particles at the capped size: ${estimated} (expected 1000)")
endif()
if(NOT across MATCHES "^0\\.[0-9]" OR NOT headline MATCHES "^the analytic design ")
  message(FATAL_ERROR "particles across the lip '${across}', headline '${headline}'")
endif()
file(READ ${OUT}/run/verify.txt report)
if(NOT report MATCHES "particle size from the resolution rule CAPPED[^\n]*verify.${CAP_KEY} = 1000"
   OR NOT report MATCHES "the analytic design (agrees|does NOT agree|is NOT JUDGED)")
  message(FATAL_ERROR "verify.txt does not name the capped rule and the agreement headline")
endif()
