include(doctest)

add_library(chute_test_main OBJECT main.cpp)
target_link_libraries(chute_test_main PUBLIC doctest::doctest)

# The sanitizer build skips the cases marked release_only (tests/support/release_only.h); doctest
# does not list a skipped case, so that build's ctest does not register them.
if(CHUTE_SANITIZE)
  add_compile_definitions(CHUTE_SANITIZED_BUILD=1)
endif()

# One executable per module; cases registered with ctest by doctest_discover_tests.
function(chute_add_test_executable name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE chute_test_main ${CHUTE_TEST_LIBS})
  chute_target_defaults(${name})
  doctest_discover_tests(${name} TEST_PREFIX "${name}:" PROPERTIES LABELS unit)
endfunction()

set(CHUTE_TEST_LIBS chute_core)
chute_add_test_executable(test_core core/test_units.cpp core/test_partial_files.cpp)

set(CHUTE_TEST_LIBS chute_design)
chute_add_test_executable(test_design
  design/test_yield_locus.cpp
  design/test_mohr.cpp
  design/test_characterisation.cpp
  design/test_adhesion.cpp
  design/test_belt_cleaning.cpp
  design/test_liner_angle_study.cpp
  design/uncertainty/test_distribution.cpp
  design/uncertainty/test_sampling.cpp
  design/uncertainty/test_statistics.cpp
  design/uncertainty/test_liner_angle_uncertainty.cpp)

set(CHUTE_TEST_LIBS chute_app)
chute_add_test_executable(test_app app/test_case_file.cpp app/test_includes.cpp
                          app/test_report.cpp
                          app/test_html_report.cpp
                          app/test_drawing.cpp)
target_compile_definitions(test_app PRIVATE CHUTE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The drawing's DXF read back by an independent reader, ezdxf (python3-ezdxf, scripts/setup), for
# examples 05 and 07: audit, units, layers, DIMENSION kinds and their measurements against
# design.json. Debian's interpreter first: apt installs python3-ezdxf for it, not for a
# user-installed python3 earlier on PATH. Skipped (77) without ezdxf.
find_program(CHUTE_SYSTEM_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(CHUTE_SYSTEM_PYTHON3 python3)
if(CHUTE_SYSTEM_PYTHON3)
  add_test(NAME cli:drawing_dxf_ezdxf
           COMMAND ${CHUTE_SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/app/check_drawing_dxf.py
                   $<TARGET_FILE:chute> ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/drawing_dxf_ezdxf)
  set_tests_properties(cli:drawing_dxf_ezdxf PROPERTIES LABELS "unit;cli" TIMEOUT 120
                       SKIP_RETURN_CODE 77)
endif()

# The malformed-case corpus: each file must be rejected with exit code 2 and a message naming the
# key in its first line (# expect: ...).
file(GLOB malformed_cases CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cases/malformed/*.yaml)
foreach(case ${malformed_cases})
  get_filename_component(case_name ${case} NAME_WE)
  add_test(NAME malformed:${case_name}
           COMMAND ${CMAKE_COMMAND} -DCHUTE=$<TARGET_FILE:chute> -DCASE=${case}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/cases/expect_input_error.cmake)
  set_tests_properties(malformed:${case_name} PROPERTIES LABELS "unit;cli")
endforeach()

# Includes (docs/case-file.md "Including other files"): each case includes files of
# tests/cases/include/lib with one defect; the error names the included file and its line.
file(GLOB include_cases CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cases/include/*.yaml)
foreach(case ${include_cases})
  get_filename_component(case_name ${case} NAME_WE)
  add_test(NAME malformed_include:${case_name}
           COMMAND ${CMAKE_COMMAND} -DCHUTE=$<TARGET_FILE:chute> -DCASE=${case}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/cases/expect_input_error.cmake)
  set_tests_properties(malformed_include:${case_name} PROPERTIES LABELS "unit;cli")
endforeach()

file(GLOB malformed_liner_angle_cases CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/cases/malformed_liner_angle/*.yaml)
foreach(case ${malformed_liner_angle_cases})
  get_filename_component(case_name ${case} NAME_WE)
  add_test(NAME malformed_liner_angle:${case_name}
           COMMAND ${CMAKE_COMMAND} -DCHUTE=$<TARGET_FILE:chute> -DCASE=${case} -DCOMMAND=liner-angle
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/cases/expect_input_error.cmake)
  set_tests_properties(malformed_liner_angle:${case_name} PROPERTIES LABELS "unit;cli")
endforeach()
file(GLOB malformed_design_cases CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/cases/malformed_design/*.yaml)
foreach(case ${malformed_design_cases})
  get_filename_component(case_name ${case} NAME_WE)
  add_test(NAME malformed_design:${case_name}
           COMMAND ${CMAKE_COMMAND} -DCHUTE=$<TARGET_FILE:chute> -DCASE=${case} -DCOMMAND=design
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/cases/expect_input_error.cmake)
  set_tests_properties(malformed_design:${case_name} PROPERTIES LABELS "unit;cli")
endforeach()
# The uncertainty section (docs/models.md §7): each file replaces example 08's section; a malformed
# one must be refused naming its key (exit 2), a sticky ore without an envelope design exits 3
# with its report written.
file(GLOB malformed_uncertainty_cases CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/cases/malformed_uncertainty/*.yaml)
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/uncertainty_cases)
foreach(case ${malformed_uncertainty_cases})
  get_filename_component(case_name ${case} NAME_WE)
  set(expect_exit)
  if(case_name MATCHES "^no_envelope")
    set(expect_exit -DEXPECT_EXIT=3)
  endif()
  add_test(NAME malformed_uncertainty:${case_name}
           COMMAND ${CMAKE_COMMAND} -DCHUTE=$<TARGET_FILE:chute> -DSNIPPET=${case} -DCOMMAND=design
                   -DBASE=${PROJECT_SOURCE_DIR}/examples/08_design_under_uncertainty/case.yaml
                   -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/uncertainty_cases ${expect_exit}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/cases/with_uncertainty.cmake)
  set_tests_properties(malformed_uncertainty:${case_name} PROPERTIES LABELS "unit;cli")
endforeach()
# The malformed calibration corpus: example 09 with its calibration section replaced by each
# snippet; `chute calibrate` must refuse it (exit 2, the key named) before any rig runs.
file(GLOB malformed_calibration_cases CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/cases/malformed_calibration/*.yaml)
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/calibration_cases)
foreach(case ${malformed_calibration_cases})
  get_filename_component(case_name ${case} NAME_WE)
  add_test(NAME malformed_calibration:${case_name}
           COMMAND ${CMAKE_COMMAND} -DCHUTE=$<TARGET_FILE:chute> -DSNIPPET=${case}
                   -DCOMMAND=calibrate -DSECTION=calibration
                   -DBASE=${PROJECT_SOURCE_DIR}/examples/09_dem_calibration/case.yaml
                   -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/calibration_cases
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/cases/with_uncertainty.cmake)
  set_tests_properties(malformed_calibration:${case_name} PROPERTIES LABELS "unit;cli")
endforeach()
# chute calibrate end to end, small (docs/calibration.md §8): release only, its DEM coupons are
# too slow for the sanitizer build.
if(NOT CHUTE_SANITIZE)
  add_test(NAME cli:calibrate_small
           COMMAND ${CMAKE_COMMAND} -DCHUTE=$<TARGET_FILE:chute>
                   -DBASE=${PROJECT_SOURCE_DIR}/examples/09_dem_calibration/case.yaml
                   -DEXAMPLE05=${PROJECT_SOURCE_DIR}/examples/05_head_chute_design/case.yaml
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/calibrate_small
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/cases/calibration/check_calibrate.cmake)
  set_tests_properties(cli:calibrate_small PROPERTIES LABELS "cli" TIMEOUT 300
                                                      FIXTURES_SETUP html_reports)
  # The bulk (particle-particle) stage, a 150-sphere shear cell (8 runs), then one pair (3-4).
  add_test(NAME cli:calibrate_bulk
           COMMAND ${CMAKE_COMMAND} -DCHUTE=$<TARGET_FILE:chute>
                   -DBASE=${PROJECT_SOURCE_DIR}/examples/09_dem_calibration/case.yaml
                   -DEXAMPLE05=${PROJECT_SOURCE_DIR}/examples/05_head_chute_design/case.yaml
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/calibrate_bulk
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/cases/calibration/check_calibrate_bulk.cmake)
  set_tests_properties(cli:calibrate_bulk PROPERTIES LABELS "cli" TIMEOUT 300)
  # The bulk stage varying the sphere density against the bulk density (8 + 6 + 3-4 runs).
  add_test(NAME cli:calibrate_density
           COMMAND ${CMAKE_COMMAND} -DCHUTE=$<TARGET_FILE:chute>
                   -DBASE=${PROJECT_SOURCE_DIR}/examples/09_dem_calibration/case.yaml
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/calibrate_density
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/cases/calibration/check_calibrate_density.cmake)
  set_tests_properties(cli:calibrate_density PROPERTIES LABELS "cli" TIMEOUT 300)
  # The draw-down stage: the slot-discharge rig (1100 spheres, 4 runs), rolling friction alone.
  add_test(NAME cli:calibrate_draw_down
           COMMAND ${CMAKE_COMMAND} -DCHUTE=$<TARGET_FILE:chute>
                   -DBASE=${PROJECT_SOURCE_DIR}/examples/09_dem_calibration/case.yaml
                   -DEXAMPLE05=${PROJECT_SOURCE_DIR}/examples/05_head_chute_design/case.yaml
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/calibrate_draw_down
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/cases/calibration/check_calibrate_draw_down.cmake)
  set_tests_properties(cli:calibrate_draw_down PROPERTIES LABELS "cli" TIMEOUT 300)
  # A pair with a residual-mass test: the plate rig, its table and plot beside the design's
  # critical liner angle (the same as chute liner-angle's) and the test's one-layer angle.
  add_test(NAME cli:calibrate_residual_mass
           COMMAND ${CMAKE_COMMAND} -DCHUTE=$<TARGET_FILE:chute>
                   -DBASE=${PROJECT_SOURCE_DIR}/examples/09_dem_calibration/case.yaml
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/calibrate_residual_mass
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/cases/calibration/check_calibrate_residual_mass.cmake)
  set_tests_properties(cli:calibrate_residual_mass PROPERTIES LABELS "cli" TIMEOUT 300)
  add_subdirectory(browser) # its reports in headless chromium
endif()
# ---- chute simulate / export liggghts (the case file's dem section) ----
# The malformed dem corpus: each file is tests/cases/dem/malformed_dem_base.yaml with one defect;
# `chute simulate` must reject it with exit code 2 and the first line's "# expect:" text.
file(GLOB malformed_dem_cases CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/cases/malformed_dem/*.yaml)
foreach(case ${malformed_dem_cases})
  get_filename_component(case_name ${case} NAME_WE)
  add_test(NAME malformed_dem:${case_name}
           COMMAND ${CMAKE_COMMAND} -DCHUTE=$<TARGET_FILE:chute> -DCASE=${case} -DCOMMAND=simulate
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/cases/expect_input_error.cmake)
  set_tests_properties(malformed_dem:${case_name} PROPERTIES LABELS "unit;cli")
endforeach()
# The malformed-input corpus (tests/corpus/malformed_corpus.py, issue 17): seeded mutations of
# every shipped example run through their subcommand; no crash, hang, wrongly accepted case or
# partial output, and >= 99 % of refusals clear. 700 sampled cases, about 20 s in Release; the
# sanitizer build, where each run is several times slower, samples 120.
find_program(CHUTE_PYTHON3 python3)
if(CHUTE_PYTHON3)
  # Under the sanitizers a mesh of the designed chute and verify --quick take longer than the
  # corpus' 20 s per case: those targets run in the Release build only.
  if(CHUTE_SANITIZE)
    set(corpus_args --cases 120 --skip mesh,verify)
  else()
    set(corpus_args --cases 700)
  endif()
  add_test(NAME cli:malformed_corpus
           COMMAND ${CHUTE_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/malformed_corpus.py
                   $<TARGET_FILE:chute> ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/malformed_corpus ${corpus_args})
  set_tests_properties(cli:malformed_corpus PROPERTIES LABELS "unit;cli" TIMEOUT 300
                       SKIP_RETURN_CODE 77)
endif()
# Fuzz targets for the YAML reader, the STL/OFF readers and the checkpoint reader (tests/fuzz,
# libFuzzer): built by clang++ as a project of their own when one is found (not in the sanitizer
# build, whose compiler flags they would not share), each run for 20 s from its seed corpus.
find_program(CHUTE_CLANGXX NAMES clang++ clang++-14)
if(CHUTE_CLANGXX AND NOT CHUTE_SANITIZE)
  include(ExternalProject)
  set(fuzz_dir ${CMAKE_CURRENT_BINARY_DIR}/fuzz)
  ExternalProject_Add(chute_fuzz
    SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/fuzz
    BINARY_DIR ${fuzz_dir}
    CMAKE_ARGS -DCMAKE_CXX_COMPILER=${CHUTE_CLANGXX} -DCMAKE_BUILD_TYPE=RelWithDebInfo
               -DCMAKE_CXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
    INSTALL_COMMAND ""
    BUILD_ALWAYS ON)
  foreach(target yaml_reader mesh_reader checkpoint_reader)
    string(REPLACE "_reader" "" seeds ${target})
    set(max_len 4096)
    if(target STREQUAL "checkpoint_reader")
      set(max_len 16384) # a payload of the 8-sphere case is about 8 kB
    endif()
    add_test(NAME fuzz:${target}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/run_fuzzer.sh ${fuzz_dir}/fuzz_${target}
                     ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/${seeds} ${fuzz_dir}/run_${target} 20
                     ${max_len})
    set_tests_properties(fuzz:${target} PROPERTIES LABELS "unit;fuzz" TIMEOUT 120
                         SKIP_RETURN_CODE 77)
  endforeach()
endif()
# Valid dem cases run through the CLI (tests/cases/dem/check_outputs.cmake checks the outputs).
set(dem_cases ${CMAKE_CURRENT_SOURCE_DIR}/cases/dem)
set(dem_check -P ${dem_cases}/check_outputs.cmake)
add_test(NAME cli:dem_base_valid
         COMMAND ${CMAKE_COMMAND} -DCHUTE=$<TARGET_FILE:chute>
                 -DCASE=${dem_cases}/malformed_dem_base.yaml ${dem_check})
# 250 spheres of R = 5 mm, 2500 kg/m^3: 0.32725 kg, all kept by the box, at rest at the end.
add_test(NAME cli:dem_settle_box
         COMMAND ${CMAKE_COMMAND} -DCHUTE=$<TARGET_FILE:chute> -DCASE=${dem_cases}/settle_box.yaml
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/dem_settle_box
                 "-DFILES=series.csv;particles.pvd;particles/particles_00000.vtu;simulate.json"
                 ${dem_check})
add_test(NAME cli:dem_settle_box_json
         COMMAND ${CMAKE_COMMAND} -DCHUTE=$<TARGET_FILE:chute> -DCASE=${dem_cases}/settle_box.yaml
                 -DJSON=ON
                 "-DCHECKS=final.particles=250:250;final.mass_in_domain=0.3272492:0.3272493;final.mass_out=0:0;final.kinetic_energy=0:1e-3"
                 ${dem_check})
# The settle box periodic along x and z on a floor plane (docs/dem/periodic.md): all 250 spheres
# kept (none leaves through a periodic face), at rest.
add_test(NAME cli:dem_settle_periodic
         COMMAND ${CMAKE_COMMAND} -DCHUTE=$<TARGET_FILE:chute>
                 -DCASE=${dem_cases}/settle_periodic.yaml -DJSON=ON
                 "-DCHECKS=final.particles=250:250;final.mass_in_domain=0.3272492:0.3272493;final.mass_out=0:0;final.kinetic_energy=0:1e-3"
                 ${dem_check})
add_test(NAME cli:dem_export_liggghts
         COMMAND ${CMAKE_COMMAND} -DCHUTE=$<TARGET_FILE:chute> -DCOMMAND=export\;liggghts
                 -DCASE=${dem_cases}/settle_box.yaml
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/dem_export_liggghts -DFILES=in.chute
                 ${dem_check})
# 0.5 kg/s for 0.4 s: 0.2 kg inserted (to within one 8 mm sphere, 0.8 g); part of it has slid off
# the plate and left the domain.
add_test(NAME cli:dem_wet_stream_plate
         COMMAND ${CMAKE_COMMAND} -DCHUTE=$<TARGET_FILE:chute>
                 -DCASE=${dem_cases}/wet_stream_plate.yaml
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/dem_wet_stream_plate
                 "-DFILES=series.csv;particles.pvd;particles/particles_00000.vtu;simulate.json;walls.vtp"
                 -DJSON=ON
                 "-DCHECKS=final.mass_inserted=0.1991:0.2009;final.mass_out=1e-3:0.2;final.wall_contacts=1:1e9"
                 ${dem_check})
set_tests_properties(cli:dem_base_valid cli:dem_settle_box cli:dem_settle_box_json
                     cli:dem_settle_periodic cli:dem_export_liggghts cli:dem_wet_stream_plate PROPERTIES LABELS "unit;cli")
# Checkpoint and restart (docs/dem/checkpoint.md): a run killed after its first checkpoint and
# restarted ends as the uninterrupted run does; a file that is no checkpoint is refused.
if(NOT CHUTE_SANITIZE) # three runs of a few seconds each; the unit tests cover the sanitizers
  add_test(NAME cli:dem_restart_after_kill
           COMMAND bash ${dem_cases}/check_restart_after_kill.sh $<TARGET_FILE:chute>
                   ${dem_cases}/wet_stream_checkpointed.yaml
                   ${CMAKE_CURRENT_BINARY_DIR}/dem_restart_after_kill)
  set_tests_properties(cli:dem_restart_after_kill PROPERTIES LABELS "unit;cli" TIMEOUT 300)
endif()
# A run stopped by SIGTERM or by a failed series write: whole rows, a summary saying why (item 9).
add_test(NAME cli:dem_stopped_run
         COMMAND bash ${dem_cases}/check_stopped_run.sh $<TARGET_FILE:chute>
                 ${dem_cases}/malformed_dem_base.yaml ${CMAKE_CURRENT_BINARY_DIR}/dem_stopped_run)
set_tests_properties(cli:dem_stopped_run PROPERTIES LABELS "unit;cli" TIMEOUT 120)
add_test(NAME cli:dem_restart_not_a_checkpoint
         COMMAND ${CMAKE_COMMAND} -DCHUTE=$<TARGET_FILE:chute> -DCASE=${dem_cases}/settle_box.yaml
                 -DCOMMAND=simulate "-DEXTRA_ARGS=--restart;${dem_cases}/inclined_plate.stl"
                 "-DEXPECT=is not a chute DEM checkpoint" -DNO_FILE_CHECK=ON
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cases/expect_input_error.cmake)
set_tests_properties(cli:dem_restart_not_a_checkpoint PROPERTIES LABELS "unit;cli")
# `--restart ""` is refused (exit 2 naming --restart), not taken as "start afresh" (issue 17 item 7).
add_test(NAME cli:dem_restart_empty
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cases/cli/check_restart_empty.sh
                 $<TARGET_FILE:chute> ${dem_cases}/settle_box.yaml
                 ${CMAKE_CURRENT_BINARY_DIR}/dem_restart_empty)
set_tests_properties(cli:dem_restart_empty PROPERTIES LABELS "unit;cli" TIMEOUT 60)
# Forged checkpoints (valid frame and checksum, impossible contents) are refused with exit 2
# naming the file and the field (docs/dem/checkpoint.md "Validation of a restored state").
find_program(CHUTE_PYTHON3 python3)
if(CHUTE_PYTHON3)
  add_test(NAME cli:dem_restart_forged_checkpoints
           COMMAND bash ${dem_cases}/check_forged_checkpoints.sh $<TARGET_FILE:chute>
                   ${dem_cases}/malformed_dem_base.yaml
                   ${CMAKE_CURRENT_BINARY_DIR}/dem_restart_forged_checkpoints)
  set_tests_properties(cli:dem_restart_forged_checkpoints PROPERTIES LABELS "unit;cli" TIMEOUT 120)
endif()
# The step-count limit (docs/dem/insertion-and-time-step.md "Step count") in the LIGGGHTS export
# and in chute verify: no `run 0`, no endless run.
add_test(NAME cli:dem_export_liggghts_end_time_1e300
         COMMAND ${CMAKE_COMMAND} -DCHUTE=$<TARGET_FILE:chute>
                 -DCASE=${CMAKE_CURRENT_SOURCE_DIR}/cases/malformed_dem/45_end_time_1e300.yaml
                 "-DCOMMAND=export;liggghts"
                 "-DEXTRA_ARGS=-o;${CMAKE_CURRENT_BINARY_DIR}/dem_export_liggghts_end_time_1e300"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cases/expect_input_error.cmake)
# 1e300 s is beyond the section's range (read by every command); 1e6 s is within it but beyond
# the step limit of verify's run.
add_test(NAME cli:verify_quick_end_time_1e300
         COMMAND ${CMAKE_COMMAND} -DCHUTE=$<TARGET_FILE:chute>
                 -DCASE=${PROJECT_SOURCE_DIR}/examples/05_head_chute_design/case.yaml
                 "-DVALUE=1e300 s" "-DEXPECT=is out of range"
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/verify_quick_end_time_1e300
                 -P ${dem_cases}/check_verify_end_time.cmake)
add_test(NAME cli:verify_quick_end_time_1e6
         COMMAND ${CMAKE_COMMAND} -DCHUTE=$<TARGET_FILE:chute>
                 -DCASE=${PROJECT_SOURCE_DIR}/examples/05_head_chute_design/case.yaml
                 "-DVALUE=1e6 s" "-DEXPECT=would take"
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/verify_quick_end_time_1e6
                 -P ${dem_cases}/check_verify_end_time.cmake)
set_tests_properties(cli:dem_export_liggghts_end_time_1e300 cli:verify_quick_end_time_1e300
                     cli:verify_quick_end_time_1e6 PROPERTIES LABELS "unit;cli" TIMEOUT 120)
# ---- end of the dem CLI block ----

# The base those cases were cut from is valid.
add_test(NAME cli:liner_angle_base COMMAND chute liner-angle
         ${CMAKE_CURRENT_SOURCE_DIR}/cases/liner_angle_base.yaml --json)
set_tests_properties(cli:liner_angle_base PROPERTIES LABELS "unit;cli")

# chute mesh: the designed chute (coarse) and imported user meshes, good and broken.
add_test(NAME cli:mesh_head_chute COMMAND chute mesh
         ${CMAKE_CURRENT_SOURCE_DIR}/cases/mesh/head_chute_coarse.yaml -o
         ${CMAKE_CURRENT_BINARY_DIR}/mesh_head_chute)
# Meshing shows its progress: a line per part with its triangle count (issue 16 item 7).
add_test(NAME cli:mesh_progress COMMAND chute mesh
         ${CMAKE_CURRENT_SOURCE_DIR}/cases/mesh/head_chute_coarse.yaml -o
         ${CMAKE_CURRENT_BINARY_DIR}/mesh_progress)
set_tests_properties(cli:mesh_progress PROPERTIES LABELS "unit;cli"
                     PASS_REGULAR_EXPRESSION "mesh: hood \\([0-9]+ triangles\\), part 1, [0-9.]+ s.*mesh: head_pulley \\([0-9]+ triangles\\), part 10")
add_test(NAME cli:mesh_import_plate COMMAND chute mesh
         ${CMAKE_CURRENT_SOURCE_DIR}/cases/mesh/import_plate.yaml -o
         ${CMAKE_CURRENT_BINARY_DIR}/mesh_import_plate)
# Cost limit (docs/geometry.md "Cost limits"): a 5 mm mesh of the head chute is refused before
# remeshing, with its triangle estimate, instead of running for minutes.
add_test(NAME cli:mesh_edge_5mm_refused
         COMMAND ${CMAKE_COMMAND} -DCHUTE=$<TARGET_FILE:chute>
                 -DCASE=${CMAKE_CURRENT_SOURCE_DIR}/cases/mesh/head_chute_edge_5mm.yaml
                 -DCOMMAND=mesh "-DEXTRA_ARGS=-o;${CMAKE_CURRENT_BINARY_DIR}/mesh_edge_5mm"
                 "-DEXPECT=triangle count check failed" -DNO_FILE_CHECK=ON
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cases/expect_input_error.cmake)
set_tests_properties(cli:mesh_edge_5mm_refused PROPERTIES LABELS "unit;cli" TIMEOUT 60)
add_test(NAME cli:mesh_head_chute_rock_box
         COMMAND ${CMAKE_COMMAND} -DCHUTE=$<TARGET_FILE:chute>
                 -DCASE=${CMAKE_CURRENT_SOURCE_DIR}/cases/mesh/head_chute_rock_box.yaml
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/mesh_head_chute_rock_box
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cases/mesh/check_rock_box.cmake)
add_test(NAME cli:head_chute_impact_plate
         COMMAND ${CMAKE_COMMAND} -DCHUTE=$<TARGET_FILE:chute>
                 -DCASE=${CMAKE_CURRENT_SOURCE_DIR}/cases/mesh/head_chute_impact_plate.yaml
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/head_chute_impact_plate
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cases/mesh/check_impact_plate.cmake)
set_tests_properties(cli:mesh_head_chute cli:mesh_import_plate cli:mesh_head_chute_rock_box
                     cli:head_chute_impact_plate PROPERTIES LABELS "unit;cli")
add_test(NAME cli:mesh_import_broken COMMAND ${CMAKE_COMMAND} -DCHUTE=$<TARGET_FILE:chute>
         -DCASE=${CMAKE_CURRENT_SOURCE_DIR}/cases/mesh/import_broken.yaml -DCOMMAND=mesh
         -DEXTRA_ARGS=-o\;${CMAKE_CURRENT_BINARY_DIR}/mesh_import_broken -DNO_FILE_CHECK=ON
         -P ${CMAKE_CURRENT_SOURCE_DIR}/cases/expect_input_error.cmake)
add_test(NAME cli:mesh_import_unknown_liner COMMAND ${CMAKE_COMMAND} -DCHUTE=$<TARGET_FILE:chute>
         -DCASE=${CMAKE_CURRENT_SOURCE_DIR}/cases/mesh/import_unknown_liner.yaml -DCOMMAND=mesh
         -DEXTRA_ARGS=-o\;${CMAKE_CURRENT_BINARY_DIR}/mesh_import_unknown_liner
         -P ${CMAKE_CURRENT_SOURCE_DIR}/cases/expect_input_error.cmake)
# A design that ends without a spoon has no chute to mesh or verify: exit 3, the constraint named.
add_test(NAME cli:mesh_no_chute_to_mesh
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cases/mesh/check_no_chute_to_mesh.sh
                 $<TARGET_FILE:chute> ${PROJECT_SOURCE_DIR}/examples/05_head_chute_design/case.yaml
                 ${CMAKE_CURRENT_BINARY_DIR}/mesh_no_chute_to_mesh)
set_tests_properties(cli:mesh_no_chute_to_mesh PROPERTIES LABELS "unit;cli" PASS_REGULAR_EXPRESSION
                     "^ok")
# --edge-length overrides mesh.target_edge_length; out of range it is refused naming the option.
add_test(NAME cli:mesh_edge_length_option
         COMMAND chute mesh ${CMAKE_CURRENT_SOURCE_DIR}/cases/mesh/head_chute_coarse.yaml
                 -o ${CMAKE_CURRENT_BINARY_DIR}/mesh_edge_length_option --edge-length "120 mm")
set_tests_properties(cli:mesh_edge_length_option PROPERTIES LABELS "unit;cli"
                     PASS_REGULAR_EXPRESSION "target edge 120 mm")
add_test(NAME cli:mesh_edge_length_option_out_of_range
         COMMAND chute mesh ${CMAKE_CURRENT_SOURCE_DIR}/cases/mesh/head_chute_coarse.yaml
                 -o ${CMAKE_CURRENT_BINARY_DIR}/mesh_edge_length_bad --edge-length "1 um")
set_tests_properties(cli:mesh_edge_length_option_out_of_range PROPERTIES LABELS "unit;cli"
                     PASS_REGULAR_EXPRESSION "error: --edge-length = 1e-06 m is out of range")
add_test(NAME cli:mesh_empty_section COMMAND ${CMAKE_COMMAND} -DCHUTE=$<TARGET_FILE:chute>
         -DCASE=${CMAKE_CURRENT_SOURCE_DIR}/cases/mesh/import_empty_mesh.yaml -DCOMMAND=mesh
         -DEXTRA_ARGS=-o\;${CMAKE_CURRENT_BINARY_DIR}/mesh_empty_section
         -P ${CMAKE_CURRENT_SOURCE_DIR}/cases/expect_input_error.cmake)
set_tests_properties(cli:mesh_empty_section PROPERTIES LABELS "unit;cli")
add_test(NAME cli:mesh_import_nonmanifold COMMAND ${CMAKE_COMMAND} -DCHUTE=$<TARGET_FILE:chute>
         -DCASE=${CMAKE_CURRENT_SOURCE_DIR}/cases/mesh/import_nonmanifold.yaml -DCOMMAND=mesh
         -DEXTRA_ARGS=-o\;${CMAKE_CURRENT_BINARY_DIR}/mesh_import_nonmanifold -DNO_FILE_CHECK=ON
         -P ${CMAKE_CURRENT_SOURCE_DIR}/cases/expect_input_error.cmake)
# A sliver face is dropped with a note (not a "self-intersection"); a binary STL whose header
# starts with "solid" is read as binary: both import their two faces.
add_test(NAME cli:mesh_import_collinear
         COMMAND chute mesh ${CMAKE_CURRENT_SOURCE_DIR}/cases/mesh/import_collinear.yaml
                 -o ${CMAKE_CURRENT_BINARY_DIR}/mesh_import_collinear)
set_tests_properties(cli:mesh_import_collinear PROPERTIES PASS_REGULAR_EXPRESSION
                     "impact_plate +ceramic +2 .*removed 1 zero-area faces")
add_test(NAME cli:mesh_import_binary_solid
         COMMAND chute mesh ${CMAKE_CURRENT_SOURCE_DIR}/cases/mesh/import_binary_solid.yaml
                 -o ${CMAKE_CURRENT_BINARY_DIR}/mesh_import_binary_solid)
set_tests_properties(cli:mesh_import_binary_solid PROPERTIES PASS_REGULAR_EXPRESSION
                     "impact_plate +ceramic +2 ")
set_tests_properties(cli:mesh_import_broken cli:mesh_import_unknown_liner
                     cli:mesh_import_nonmanifold cli:mesh_import_collinear
                     cli:mesh_import_binary_solid
                     PROPERTIES LABELS "unit;cli")
# Liner regions of an imported mesh (mesh.import[].regions; geometry/liner_regions.h): the split
# as a unit test (with the DEM wall test to show a region seam on a flat liner feels no edge),
# a bent plate split into regions through the CLI, and malformed regions (exit code 2).
set(CHUTE_TEST_LIBS chute_geometry chute_dem_wall)
chute_add_test_executable(test_liner_regions geometry/test_liner_regions.cpp)
# bent_chute.stl: impact panel 2 triangles, sqrt(1.25) m^2; side walls 4 triangles, 1 m^2 each;
# a box beside the chute none (a warning); the flat lead-in (unclaimed) 2 triangles, 1 m^2.
add_test(NAME cli:mesh_import_regions COMMAND ${CMAKE_COMMAND} -DCHUTE=$<TARGET_FILE:chute>
         -DCASE=${CMAKE_CURRENT_SOURCE_DIR}/cases/mesh/import_regions.yaml
         -DOUT=${CMAKE_CURRENT_BINARY_DIR}/mesh_import_regions
         "-DREGIONS=impact_plate=2=1.1180339:1.1180340;left_wall=4=0.9999999:1.0000001;right_wall=4=0.9999999:1.0000001;misplaced=0=0:0;(rest)=2=0.9999999:1.0000001"
         "-DPARTS=impact_plate;left_wall;right_wall;chute" "-DWARN=region 'misplaced' got no triangle"
         -P ${CMAKE_CURRENT_SOURCE_DIR}/cases/mesh/check_regions.cmake)
set_tests_properties(cli:mesh_import_regions PROPERTIES LABELS "unit;cli")
foreach(case import_regions_bad_box import_regions_unknown_liner import_regions_zero_normal
             import_regions_bad_angle import_regions_duplicate_name import_regions_unknown_key
             import_regions_name_taken)
  add_test(NAME cli:mesh_${case} COMMAND ${CMAKE_COMMAND} -DCHUTE=$<TARGET_FILE:chute>
           -DCASE=${CMAKE_CURRENT_SOURCE_DIR}/cases/mesh/${case}.yaml -DCOMMAND=mesh
           -DEXTRA_ARGS=-o\;${CMAKE_CURRENT_BINARY_DIR}/mesh_${case}
           -P ${CMAKE_CURRENT_SOURCE_DIR}/cases/expect_input_error.cmake)
  set_tests_properties(cli:mesh_${case} PROPERTIES LABELS "unit;cli")
endforeach()

# Whole-file errors that cannot live in the corpus as files: a missing file and a directory.
add_test(NAME cli:missing_file COMMAND ${CMAKE_COMMAND} -DCHUTE=$<TARGET_FILE:chute>
         -DCASE=${CMAKE_CURRENT_BINARY_DIR}/no_such_case.yaml -DEXPECT=does\ not\ exist
         -P ${CMAKE_CURRENT_SOURCE_DIR}/cases/expect_input_error.cmake)
add_test(NAME cli:directory COMMAND ${CMAKE_COMMAND} -DCHUTE=$<TARGET_FILE:chute>
         -DCASE=${CMAKE_CURRENT_SOURCE_DIR}/cases -DEXPECT=directory
         -P ${CMAKE_CURRENT_SOURCE_DIR}/cases/expect_input_error.cmake)
add_test(NAME cli:output_not_a_folder COMMAND ${CMAKE_COMMAND} -DCHUTE=$<TARGET_FILE:chute>
         -DCASE=${CMAKE_CURRENT_SOURCE_DIR}/cases/liner_angle_base.yaml -DEXTRA_ARGS=-o\;/etc/passwd
         -DEXPECT=cannot\ create\ this\ output\ folder -DNO_FILE_CHECK=ON
         -P ${CMAKE_CURRENT_SOURCE_DIR}/cases/expect_input_error.cmake)
set_tests_properties(cli:missing_file cli:directory cli:output_not_a_folder
                     PROPERTIES LABELS "unit;cli")
# Outputs whole or not at all (issue 17 item 9): under a file-size limit `material` and `mesh`
# exit 2 naming the file they could not write, leaving no truncated and no .part file.
add_test(NAME cli:output_whole_under_file_size_limit
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cases/cli/check_output_whole.sh $<TARGET_FILE:chute>
                 ${PROJECT_SOURCE_DIR}/examples/01_ucid_characterisation/case.yaml
                 ${CMAKE_CURRENT_SOURCE_DIR}/cases/mesh/head_chute_coarse.yaml
                 ${CMAKE_CURRENT_BINARY_DIR}/output_whole)
set_tests_properties(cli:output_whole_under_file_size_limit PROPERTIES LABELS "unit;cli" TIMEOUT 120)

# Every shipped example runs and writes finite JSON: each case file of an example's folder (a
# second case in one folder is named example:<folder>:<file>).
file(GLOB example_cases CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/examples/*/*.yaml)
list(FILTER example_cases EXCLUDE REGEX "/examples/library/")
foreach(case ${example_cases})
  get_filename_component(dir ${case} DIRECTORY)
  get_filename_component(example ${dir} NAME)
  get_filename_component(stem ${case} NAME_WE)
  if(NOT stem STREQUAL "case")
    set(example "${example}:${stem}")
  endif()
  add_test(NAME example:${example}
           COMMAND ${CMAKE_COMMAND} -DCHUTE=$<TARGET_FILE:chute> -DCASE=${case}
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/examples/${example}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/examples/run_example.cmake)
  set_tests_properties(example:${example} PROPERTIES LABELS example FIXTURES_SETUP html_reports)
endforeach()

set(CHUTE_TEST_LIBS chute_design)
chute_add_test_executable(test_design_flow design/test_stream_flow.cpp design/test_stream_layers.cpp
                          design/test_head_chute.cpp design/test_head_chute_evaluation.cpp
                          design/test_surface_adhesion.cpp
                          design/uncertainty/test_design_uncertainty.cpp)

set(CHUTE_TEST_LIBS chute_design)
chute_add_test_executable(test_design_impact design/test_impact_buildup_rockbox.cpp
                          design/test_rock_box_design.cpp)

# Example 05 at a 2 m drop: no room for a rock box, the hood and spoon still designed.
add_test(NAME cli:design_rock_box_no_room
         COMMAND ${CMAKE_COMMAND} -DCHUTE=$<TARGET_FILE:chute>
                 -DEXAMPLE=${PROJECT_SOURCE_DIR}/examples/05_head_chute_design/case.yaml
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/design_rock_box_no_room
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cases/design/check_rock_box_no_room.cmake)
set_tests_properties(cli:design_rock_box_no_room PROPERTIES LABELS "unit;cli")
# Example 05 at LCID 8 %: the design's tau_wa from the sample's residual-mass tests, as liner-angle's.
add_test(NAME cli:design_calibrated_tau_wa
         COMMAND ${CMAKE_COMMAND} -DCHUTE=$<TARGET_FILE:chute>
                 -DEXAMPLE=${PROJECT_SOURCE_DIR}/examples/05_head_chute_design/case.yaml
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/design_calibrated_tau_wa
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cases/design/check_calibrated_tau_wa.cmake)
set_tests_properties(cli:design_calibrated_tau_wa PROPERTIES LABELS "unit;cli")

set(CHUTE_TEST_LIBS chute_geometry)
chute_add_test_executable(test_geometry geometry/test_geometry.cpp)
# Side walls as the chute section, skirts, rock boxes (CGAL 2-D mesher).
chute_add_test_executable(test_transfer_meshes geometry/test_transfer_meshes.cpp)

add_subdirectory(dem)
add_subdirectory(calibration)

# chute verify on the shipped head chute (example 05), short: the pipeline design -> mesh -> DEM
# -> report runs and gives a verdict per liner part. Release only (label verify): the DEM of a
# 4000 t/h stream is too slow for the sanitizer build.
add_test(NAME cli:verify_head_chute_quick
         COMMAND ${CMAKE_COMMAND} -DCHUTE=$<TARGET_FILE:chute>
                 -DCASE=${PROJECT_SOURCE_DIR}/examples/05_head_chute_design/case.yaml
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/verify_head_chute
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cases/check_verify.cmake)
add_test(NAME cli:verify_head_chute_quick_np2
         COMMAND ${CMAKE_COMMAND} -DCHUTE=$<TARGET_FILE:chute>
                 -DCASE=${PROJECT_SOURCE_DIR}/examples/05_head_chute_design/case.yaml
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/verify_head_chute_np2 "-DEXTRA_ARGS=--np;2"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cases/check_verify.cmake)
# A full verification runs the critical angle by DEM, and its second run at a low wall
# restitution when no residual-mass target fixed the pair's (docs/verification.md).
add_test(NAME cli:verify_dem_critical_angle
         COMMAND ${CMAKE_COMMAND} -DCHUTE=$<TARGET_FILE:chute>
                 -DCASE=${PROJECT_SOURCE_DIR}/examples/05_head_chute_design/case.yaml
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/verify_dem_critical_angle -DEND_TIME=2.5s
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cases/check_verify_critical_angle.cmake)
set_tests_properties(cli:verify_dem_critical_angle PROPERTIES LABELS "verify" TIMEOUT 600)
# The same verdicts on one rank and on two (issue 22 item 10).
add_test(NAME cli:verify_np2_same_verdicts
         COMMAND ${CMAKE_COMMAND} -DCHUTE=$<TARGET_FILE:chute>
                 -DCASE=${PROJECT_SOURCE_DIR}/examples/05_head_chute_design/case.yaml
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/verify_np2_same_verdicts
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cases/check_verify_np_same.cmake)
# Without verify.sizes: the resolution rule's size, capped by verify.max_particles (1000 here),
# and with --quick by verify.quick_max_particles when that is the smaller (1000 against 1e5).
add_test(NAME cli:verify_default_size_quick
         COMMAND ${CMAKE_COMMAND} -DCHUTE=$<TARGET_FILE:chute>
                 -DCASE=${PROJECT_SOURCE_DIR}/examples/05_head_chute_design/case.yaml
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/verify_default_size -DCAP_KEY=max_particles
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cases/check_verify_default_size.cmake)
add_test(NAME cli:verify_default_size_quick_cap
         COMMAND ${CMAKE_COMMAND} -DCHUTE=$<TARGET_FILE:chute>
                 -DCASE=${PROJECT_SOURCE_DIR}/examples/05_head_chute_design/case.yaml
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/verify_default_size_quick_cap
                 -DCAP_KEY=quick_max_particles
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cases/check_verify_default_size.cmake)
add_test(NAME cli:verify_export_liggghts
         COMMAND ${CMAKE_COMMAND} -DCHUTE=$<TARGET_FILE:chute>
                 -DCASE=${PROJECT_SOURCE_DIR}/examples/05_head_chute_design/case.yaml
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/verify_export_liggghts
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cases/check_verify_export.cmake)
set_tests_properties(cli:verify_export_liggghts PROPERTIES LABELS "unit;cli")
set_tests_properties(cli:verify_head_chute_quick cli:verify_head_chute_quick_np2
                     cli:verify_default_size_quick cli:verify_default_size_quick_cap
                     cli:verify_np2_same_verdicts PROPERTIES LABELS "verify" TIMEOUT 600)
set_tests_properties(cli:verify_head_chute_quick_np2 cli:verify_np2_same_verdicts
                     PROPERTIES PROCESSORS 2 ENVIRONMENT "OMPI_MCA_mpi_yield_when_idle=1")
# verify.slice_width (docs/verification.md "Periodic slice"): refused when read (zero), against
# the particle size and the chute width before the DEM starts, and with more than one rank.
foreach(slice_case zero too_narrow wider_than_chute)
  add_test(NAME cli:verify_slice_${slice_case}
           COMMAND ${CMAKE_COMMAND} -DCHUTE=$<TARGET_FILE:chute> -DCOMMAND=verify
                   -DCASE=${CMAKE_CURRENT_SOURCE_DIR}/cases/verify_slice/${slice_case}.yaml
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/cases/expect_input_error.cmake)
  set_tests_properties(cli:verify_slice_${slice_case} PROPERTIES LABELS "unit;cli" TIMEOUT 120)
endforeach()
# Under mpirun every rank throws the collective error and rank 0 alone prints it: once.
add_test(NAME cli:verify_slice_np2
         COMMAND $<TARGET_FILE:chute> verify ${CMAKE_CURRENT_SOURCE_DIR}/cases/verify_slice/np2.yaml
                 --np 2)
set_tests_properties(cli:verify_slice_np2 PROPERTIES LABELS "unit;cli" TIMEOUT 120 PROCESSORS 2
                     ENVIRONMENT "OMPI_MCA_mpi_yield_when_idle=1"
                     PASS_REGULAR_EXPRESSION "error: [^\n]*verify.slice_width = 0.4 m asks for a periodic slice, which runs on one rank only"
                     FAIL_REGULAR_EXPRESSION "asks for a periodic slice[^@]*asks for a periodic slice")
add_subdirectory(verification)

# The command line itself: --version, help [COMMAND], a mistyped command, no command, bash
# completion, and `cmake --install` into a scratch prefix (bin/chute and the completion file).
foreach(check version help typo no_command)
  add_test(NAME cli:${check}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cases/cli/check_cli.sh $<TARGET_FILE:chute>
                   ${check})
endforeach()
add_test(NAME cli:completion
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cases/cli/check_cli.sh $<TARGET_FILE:chute>
                 completion ${PROJECT_SOURCE_DIR}/app/completion/chute.bash)
add_test(NAME cli:install
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cases/cli/check_cli.sh $<TARGET_FILE:chute>
                 install ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/install_prefix)
add_test(NAME cli:init
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cases/cli/check_init.sh $<TARGET_FILE:chute>)
set_tests_properties(cli:version cli:help cli:typo cli:no_command cli:completion cli:install
                     cli:init PROPERTIES LABELS "unit;cli")
# JSON of tables with a unit per row: SI numbers with the SI unit (issue 16, item 6).
target_sources(test_app PRIVATE app/test_quantity_table.cpp)

# Every command's JSON against the documented schema (docs/json.md, docs/chute-output.schema.json),
# on the outputs the tests above write (their fixture: `ctest -R json:` re-runs them first), and
# the checker's own self-test on spoiled documents. Release only: verify and calibrate are.
if(CHUTE_PYTHON3 AND NOT CHUTE_SANITIZE)
  set(json_producers cli:verify_head_chute_quick cli:mesh_head_chute cli:dem_settle_box
                     cli:calibrate_small)
  foreach(example ${example_cases})
    get_filename_component(dir ${example} DIRECTORY)
    get_filename_component(name ${dir} NAME)
    list(APPEND json_producers example:${name})
  endforeach()
  set_tests_properties(${json_producers} PROPERTIES FIXTURES_SETUP json_outputs)
  add_test(NAME json:schema
           COMMAND ${CHUTE_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/json/check_json_schema.py
                   ${PROJECT_SOURCE_DIR}/docs/chute-output.schema.json
                   ${CMAKE_CURRENT_BINARY_DIR}/examples ${CMAKE_CURRENT_BINARY_DIR}/verify_head_chute
                   ${CMAKE_CURRENT_BINARY_DIR}/mesh_head_chute
                   ${CMAKE_CURRENT_BINARY_DIR}/dem_settle_box
                   ${CMAKE_CURRENT_BINARY_DIR}/calibrate_small/run --expect material liner-angle
                   design trajectory mesh simulate verify calibrate)
  set_tests_properties(json:schema PROPERTIES LABELS "cli" FIXTURES_REQUIRED json_outputs)
  add_test(NAME json:schema_self_test
           COMMAND ${CHUTE_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/json/check_json_schema.py
                   --self-test ${PROJECT_SOURCE_DIR}/docs/chute-output.schema.json)
  set_tests_properties(json:schema_self_test PROPERTIES LABELS "unit;cli")
endif()
# Source checks (tests/lint): every project include follows docs/ARCHITECTURE.md's module graph;
# no doctest case name holds ';' (ctest would split it and run none of the case). Each is also run
# on its fixture of what it must refuse.
if(CHUTE_PYTHON3)
  add_test(NAME lint:include_graph COMMAND ${CHUTE_PYTHON3}
           ${CMAKE_CURRENT_SOURCE_DIR}/lint/check_include_graph.py ${PROJECT_SOURCE_DIR})
  add_test(NAME lint:include_graph_refuses COMMAND ${CHUTE_PYTHON3}
           ${CMAKE_CURRENT_SOURCE_DIR}/lint/check_include_graph.py
           ${CMAKE_CURRENT_SOURCE_DIR}/lint/fixtures/against_graph)
  add_test(NAME lint:test_names COMMAND ${CHUTE_PYTHON3}
           ${CMAKE_CURRENT_SOURCE_DIR}/lint/check_test_names.py ${CMAKE_CURRENT_SOURCE_DIR})
  add_test(NAME lint:test_names_refuses COMMAND ${CHUTE_PYTHON3}
           ${CMAKE_CURRENT_SOURCE_DIR}/lint/check_test_names.py
           ${CMAKE_CURRENT_SOURCE_DIR}/lint/fixtures/test_names)
  set_tests_properties(lint:include_graph lint:include_graph_refuses lint:test_names
                       lint:test_names_refuses PROPERTIES LABELS "unit;lint")
  set_tests_properties(lint:include_graph PROPERTIES PASS_REGULAR_EXPRESSION
                       "checked [0-9]+ files: 0 include")
  set_tests_properties(lint:include_graph_refuses PROPERTIES PASS_REGULAR_EXPRESSION
                       "FAIL design/reaches_downstream.h: includes geometry/mesh.h[^\n]*\nFAIL dem/reaches_into_design.h: includes design/checks.h")
  set_tests_properties(lint:test_names PROPERTIES PASS_REGULAR_EXPRESSION
                       "checked [0-9]+ test cases: 0 with")
  set_tests_properties(lint:test_names_refuses PROPERTIES PASS_REGULAR_EXPRESSION
                       "split_name.cpp:2: 'first part. second part'")
endif()
