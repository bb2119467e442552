add_library(chute_design
  material/regression.cpp
  material/yield_locus.cpp
  material/mohr.cpp
  material/wall_yield_locus.cpp
  material/characterisation.cpp
  adhesion/bond_depth.cpp
  adhesion/critical_angle.cpp
  adhesion/carry_back.cpp
  adhesion/belt_cleaning.cpp
  adhesion/calibration.cpp
  adhesion/liner_angle_study.cpp
  adhesion/verdict.cpp)
find_package(Boost 1.74 REQUIRED)
target_link_libraries(chute_design PUBLIC chute_core PRIVATE Eigen3::Eigen Boost::headers)
chute_target_defaults(chute_design)

# Stream and chute flow (issue 4). SUNDIALS is private to chute_design; only
# ode/cvode_solver.cpp includes its headers.
find_package(SUNDIALS REQUIRED)
target_sources(chute_design PRIVATE
  ode/cvode_solver.cpp
  stream/discharge.cpp
  stream/trajectory.cpp
  stream/stream_width.cpp
  flow/chute_flow.cpp
  head_chute/head_chute_evaluation.cpp
  head_chute/head_chute.cpp
  head_chute/surface_adhesion.cpp
  head_chute/ore_on_liner.cpp)
# NLopt (Debian libnlopt-cxx-dev) for the head-chute search's continuous local refinement
# (docs/models.md §4.8); private: only head_chute/head_chute.cpp includes it.
# pkg-config names the C++ build (nlopt_cxx) exactly; Debian ships two NLoptConfig.cmake.
find_package(PkgConfig REQUIRED)
pkg_check_modules(NLOPT_CXX REQUIRED IMPORTED_TARGET nlopt_cxx)
target_link_libraries(chute_design PRIVATE
  PkgConfig::NLOPT_CXX
  SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared
  SUNDIALS::sunlinsoldense_shared SUNDIALS::sunmatrixdense_shared)

# Impact plate, flow-round zone, build-up and rock boxes (docs/models.md §4.4-4.7, §5).
target_sources(chute_design PRIVATE
  impact/impact_plate.cpp
  impact/flow_round.cpp
  buildup/build_up.cpp
  rock_box/rock_box.cpp
  rock_box/rock_box_design.cpp)

# Design under uncertainty (issue 19; docs/models.md §7): input distributions, seeded sampling of
# the unit cube, estimates with their sampling errors. Eigen is public here: the sampling and fit
# interfaces hand over Eigen matrices. parallel_for (sampling.h) runs on std::thread.
find_package(Threads REQUIRED)
target_sources(chute_design PRIVATE
  uncertainty/distribution.cpp
  uncertainty/sampling.cpp
  uncertainty/statistics.cpp
  uncertainty/liner_angle_uncertainty.cpp
  uncertainty/design_uncertainty.cpp)
target_link_libraries(chute_design PUBLIC Eigen3::Eigen Threads::Threads)
