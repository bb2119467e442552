# The verification suite: the whole solver against analytic answers (docs/models.md §6.7).
set(CHUTE_TEST_LIBS chute_dem chute_dem_rigs)
chute_add_test_executable(test_dem_verification test_chung_ooi.cpp test_closed_forms.cpp)

# The verification pipeline (verification/, docs/verification.md): set-up, probes, mass balance,
# spillage, the steady-state detector and the stream probes.
set(CHUTE_TEST_LIBS chute_verification chute_geometry)
chute_add_test_executable(test_verification pipeline/test_fill_level.cpp
  pipeline/test_mass_balance.cpp pipeline/test_steady_state.cpp pipeline/test_stream_section.cpp pipeline/test_liner_loads.cpp
  pipeline/test_agreement.cpp pipeline/test_agreement_probes.cpp pipeline/test_resolution.cpp
  pipeline/test_dem_critical_angle.cpp pipeline/test_slice.cpp pipeline/test_spillage.cpp
  pipeline/test_inflow.cpp pipeline/test_blockage.cpp pipeline/test_falling_stream.cpp)
