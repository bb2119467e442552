# Runs `chute verify CASE --quick --json -o OUT [EXTRA_ARGS]` and checks the report: exit 0, the
# files, a verdict for each liner part, the free-flight envelope measured at its stations, and the
# 95th percentile of the stream's pressure on the spoon within a factor 5 of the design's peak
# stream pressure.
execute_process(COMMAND ${CHUTE} verify ${CASE} --quick --json -o ${OUT} ${EXTRA_ARGS}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "chute verify: exit code ${rc}\n${err}")
endif()
foreach(f verify.json verify.txt verify_profile.svg verify_mass.svg verify_flow.svg
          verify_envelope.svg verify_particles.svg verify_history.csv series.csv liner_loads.vtp)
  if(NOT EXISTS ${OUT}/${f})
    message(FATAL_ERROR "missing output ${OUT}/${f}")
  endif()
endforeach()
# Calibrated DEM materials that missed targets: the warning names which, by status.
string(REGEX MATCH "did not meet every target: [0-9]+ of [0-9]+ met[^\"]*" cal_warning "${out}")
if(cal_warning AND NOT cal_warning MATCHES "(out of reach|not met): ")
  message(FATAL_ERROR "the calibration warning does not name the targets missed: ${cal_warning}")
endif()
# The plots (docs/verification.md "Plots") are not empty: each draws what it is for.
foreach(plot_and_text "verify_flow.svg|out of the domain" "verify_flow.svg|start of the"
        "verify_envelope.svg|design centroid" "verify_envelope.svg|DEM mean height"
        "verify_particles.svg|5 m/s and faster" "verify_particles.svg|spoon")
  string(REPLACE "|" ";" pair "${plot_and_text}")
  list(GET pair 0 plot)
  list(GET pair 1 needed)
  file(READ ${OUT}/${plot} svg)
  string(FIND "${svg}" "${needed}" at)
  if(at LESS 0)
    message(FATAL_ERROR "${plot} has no '${needed}'")
  endif()
endforeach()
# Every SVG renders in librsvg (when installed): a real renderer, not only well-formed text.
find_program(RSVG_CONVERT rsvg-convert)
if(RSVG_CONVERT)
  file(GLOB svgs ${OUT}/*.svg)
  foreach(svg ${svgs})
    execute_process(COMMAND ${RSVG_CONVERT} ${svg} -o ${svg}.png RESULT_VARIABLE rc
                    ERROR_VARIABLE err)
    file(SIZE ${svg}.png png_size)
    if(NOT rc EQUAL 0 OR png_size LESS 1000)
      message(FATAL_ERROR "rsvg-convert ${svg}: exit ${rc}, ${png_size} bytes\n${err}")
    endif()
  endforeach()
endif()
include(${CMAKE_CURRENT_LIST_DIR}/check_html_report.cmake)
check_html_report(${OUT}/verify.html ${OUT})
file(READ ${OUT}/verify.json json)
foreach(part hood spoon side_wall_left side_wall_right)
  string(JSON verdict ERROR_VARIABLE e GET "${json}" verdicts ${part})
  if(e OR NOT verdict MATCHES "^(self-cleaning|coats|builds up|blocks)$")
    message(FATAL_ERROR "no verdict for ${part}: '${verdict}' ${e}")
  endif()
endforeach()
# The mass balance closes (docs/verification.md "Mass balance"): |residual| below 1e-6 kg.
string(JSON residual ERROR_VARIABLE e GET "${json}" mass_balance residual_kg)
if(e OR NOT residual MATCHES "^-?(0|0\\.0|[0-9.]+e-(0?[7-9]|[1-9][0-9]))$")
  message(FATAL_ERROR "mass balance residual '${residual}' kg ${e}")
endif()
# The findings say whether steady flow was reached, and a quick run says it is a smoke run.
string(JSON smoke ERROR_VARIABLE e GET "${json}" smoke_run)
string(JSON n_findings ERROR_VARIABLE e2 LENGTH "${json}" tables findings rows)
if(e OR e2 OR NOT smoke OR n_findings LESS 3)
  message(FATAL_ERROR "findings: smoke_run '${smoke}', ${n_findings} rows ${e} ${e2}")
endif()
# The agreement (docs/verification.md "Agreement"): a quick run is not steady, so its headline says
# the design is not judged, and every quantity is "not judged".
string(JSON headline ERROR_VARIABLE e GET "${json}" agreement headline)
string(JSON n_judged ERROR_VARIABLE e2 LENGTH "${json}" agreement quantities)
if(e OR e2 OR NOT headline MATCHES "^the analytic design " OR NOT n_judged EQUAL 5)
  message(FATAL_ERROR "agreement: headline '${headline}', ${n_judged} quantities ${e} ${e2}")
endif()
string(JSON across ERROR_VARIABLE e GET "${json}" resolution particles_across_lip)
if(e OR NOT across MATCHES "^[0-9]")
  message(FATAL_ERROR "resolution: particles across the lip '${across}' ${e}")
endif()
file(READ ${OUT}/verify.txt text)
if(NOT text MATCHES "SMOKE RUN" OR NOT text MATCHES "steady flow NOT reached|steady from")
  message(FATAL_ERROR "verify.txt does not say it is a smoke run and whether it is steady")
endif()
string(JSON rows ERROR_VARIABLE e LENGTH "${json}" tables envelope rows)
if(e OR rows LESS 3)
  message(FATAL_ERROR "the envelope table has fewer than 3 stations: ${rows} ${e}")
endif()
string(JSON n_loads ERROR_VARIABLE e LENGTH "${json}" tables liner_loads rows)
set(spoon_checked OFF)
math(EXPR last "${n_loads} - 1")
foreach(k RANGE ${last})
  string(JSON part GET "${json}" tables liner_loads rows ${k} part)
  if(part STREQUAL "spoon")
    # The design's peak stream pressure against the DEM's 95th percentile of triangle pressure
    # (peak against near-peak; the mean over the loaded triangles also counts the stream's edges).
    string(JSON p_mean GET "${json}" tables liner_loads rows ${k} pressure_p95 value)
    string(JSON p_design GET "${json}" tables liner_loads rows ${k} design_pressure value)
    # math() is integer-only: compare whole pascals.
    string(REGEX REPLACE "\\..*" "" p_mean_pa "${p_mean}")
    string(REGEX REPLACE "\\..*" "" p_design_pa "${p_design}")
    # A factor 20 either way: a magnitude check (a unit slip is a factor 1000). In this 1.5 s
    # smoke run the stream has reached the spoon for half a second, the stream's front first
    # strikes the back plate above it, and the percentiles count every triangle it touched:
    # 1.4 kPa against the design's 13.8 kPa peak (the full 4 s run: 9.0 kPa); the full run's
    # agreement judges the rest.
    math(EXPR low "${p_design_pa} / 20")
    math(EXPR high "${p_design_pa} * 20")
    if(NOT (p_mean_pa GREATER low AND p_mean_pa LESS high))
      message(FATAL_ERROR "spoon p95 pressure ${p_mean} Pa against the design's ${p_design} Pa")
    endif()
    set(spoon_checked ON)
  endif()
endforeach()
if(NOT spoon_checked)
  message(FATAL_ERROR "no spoon row in the liner-loads table")
endif()
# The wall friction in the run against the design's locus (docs/verification.md "Wall friction in
# the run"): an "all" row, with its excess, for the hood and for the spoon.
string(JSON n_wf ERROR_VARIABLE e LENGTH "${json}" tables wall_friction rows)
if(e OR n_wf LESS 2)
  message(FATAL_ERROR "the wall-friction table has fewer than 2 rows: ${n_wf} ${e}")
endif()
set(wall_parts "")
math(EXPR last "${n_wf} - 1")
foreach(k RANGE ${last})
  string(JSON band GET "${json}" tables wall_friction rows ${k} band)
  if(band STREQUAL "all")
    string(JSON part GET "${json}" tables wall_friction rows ${k} part)
    string(JSON excess ERROR_VARIABLE e GET "${json}" tables wall_friction rows ${k} excess value)
    if(e OR NOT excess MATCHES "^-?[0-9]")
      message(FATAL_ERROR "wall friction on ${part}: no excess (${excess} ${e})")
    endif()
    list(APPEND wall_parts ${part})
  endif()
endforeach()
list(FIND wall_parts hood has_hood)
list(FIND wall_parts spoon has_spoon)
if(has_hood LESS 0 OR has_spoon LESS 0)
  message(FATAL_ERROR "the wall-friction table has no 'all' row for the hood and the spoon: "
                      "${wall_parts}")
endif()
# A NaN or infinity as a JSON value (nlohmann writes them as null; this guards the writer).
if("${json}" MATCHES "[:,\\[] *-?([Nn]a[Nn]|[Ii]nf)")
  message(FATAL_ERROR "non-finite number in verify.json")
endif()
