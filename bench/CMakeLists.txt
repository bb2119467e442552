# Benchmarks: built with the project, never run by ctest (no timing assertions in tests).
add_executable(bench_liner_angle liner_angle_bench.cpp)
target_link_libraries(bench_liner_angle PRIVATE chute_design fmt::fmt)
chute_target_defaults(bench_liner_angle)

add_executable(bench_design design_bench.cpp)
target_link_libraries(bench_design PRIVATE chute_design fmt::fmt)
chute_target_defaults(bench_design)

add_executable(bench_mesh mesh_bench.cpp)
target_link_libraries(bench_mesh PRIVATE chute_geometry fmt::fmt)
chute_target_defaults(bench_mesh)

add_executable(bench_dem_settle dem_settle_bench.cpp)
target_link_libraries(bench_dem_settle PRIVATE chute_dem chute_dem_parallel fmt::fmt)
chute_target_defaults(bench_dem_settle)

add_executable(bench_head_chute_evaluation head_chute_evaluation_bench.cpp)
target_link_libraries(bench_head_chute_evaluation PRIVATE chute_app chute_design fmt::fmt)
target_compile_definitions(bench_head_chute_evaluation PRIVATE CHUTE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
chute_target_defaults(bench_head_chute_evaluation)

add_executable(bench_uncertainty uncertainty_bench.cpp)
target_link_libraries(bench_uncertainty PRIVATE chute_app chute_design fmt::fmt)
target_compile_definitions(bench_uncertainty PRIVATE CHUTE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
chute_target_defaults(bench_uncertainty)

# The shear cell's coarse-graining pair and packing scatter with replicate packings (docs/calibration.md §2b, §6).
add_executable(bench_shear_cell_scaling shear_cell_scaling_bench.cpp)
target_link_libraries(bench_shear_cell_scaling PRIVATE chute_dem_rigs chute_calibration fmt::fmt)
chute_target_defaults(bench_shear_cell_scaling)
