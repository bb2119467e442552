# verification/: the DEM check of a designed head chute (docs/verification.md, issues 7 and 22):
# the verification run's set-up from a design and its meshes, the probes that sample the running
# simulation (stream sections, the chute's envelope, the mass balance), the steady-state detector,
# the liner loads and wear, and their evaluation against the design's predictions. It takes typed
# inputs (the case's DEM set-up and the verify settings), never the case file; app/ keeps the
# command and the report. Data flows one way: design -> geometry -> dem -> verification -> app.
add_library(chute_verification
  verification.cpp
  blockage.cpp
  steady_state.cpp
  stream_section.cpp
  falling_stream.cpp
  chute_envelope.cpp
  liner_loads.cpp
  dem_critical_angle.cpp
  agreement.cpp
  resolution.cpp)
target_link_libraries(chute_verification
  PUBLIC chute_core chute_design chute_geometry chute_dem chute_dem_rigs
  PRIVATE chute_dem_parallel fmt::fmt)
chute_target_defaults(chute_verification)
