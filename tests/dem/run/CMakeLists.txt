# tests/dem/run: the batched pair pass against the scalar one (same bits); a run's limits checked before it starts (the wall grid's cost) and a run that
# dies mid-way still closing its outputs (run_with_output; docs/dem/output-and-export.md).
set(CHUTE_TEST_LIBS chute_dem chute_dem_rigs)
chute_add_test_executable(test_dem_run test_run.cpp test_force_pass.cpp)
