#pragma once
// The physical ranges of the design inputs (docs/case-file.md, "Physical ranges"): beyond them a
// value is a typing error or a unit slip, not a bulk-handling case, and it would reach the reports
// as a number without meaning (ff_c = inf, a belt kilometres wide). Generous on purpose: each
// bound lies well beyond any plant or test the models were written for.

namespace chute::design::ranges {

/// Normal and shear stresses of shear, wall and pull-off tests [Pa]: Jenike and ring shear testers
/// work below about 100 kPa (ASTM D6128, D6773); 1 MPa bounds every bulk-solids tester.
constexpr double max_test_stress = 1e6;
/// Bulk and particle densities [kg/m^3]: from coal and wet clay (~ 800) to iron and heavier ores.
constexpr double min_density = 100.0, max_density = 20000.0;
/// d50, agglomerate and DEM particle sizes [m].
constexpr double max_particle_size = 1.0;
/// Liner roughness R_a [m].
constexpr double max_roughness = 1e-3;
/// Liner thickness as installed [m]: wear liners run 6 to 100 mm (ceramic tiles on rubber, AR
/// plate, UHMWPE sheet); 300 mm leaves room for cast blocks.
constexpr double max_liner_thickness = 0.3;
/// Conveyor belt speeds, feed and receiving [m/s]: the fastest overland belts run about 10 m/s.
constexpr double max_belt_speed = 20.0;
/// Belt widths and pulley diameters [m]: the widest belts are about 3.2 m.
constexpr double max_belt_width = 5.0, max_pulley_diameter = 5.0;
/// Throughput [kg/s]: 100 000 t/h, beyond the largest ship loaders.
constexpr double max_throughput = 1e8 / 3600.0;
/// Stream speeds striking a liner [m/s].
constexpr double max_stream_speed = 50.0;
/// Stream thicknesses [m].
constexpr double max_stream_thickness = 2.0;
/// A chute's width [m]: chutes are about as wide as their belts (0.3 to 5 m); a width of
/// 1e-300 m reached the flow ODE (a CVODE failure).
constexpr double min_chute_width = 0.1, max_chute_width = 10.0;
/// Lengths of a test rig: pull-off separations and sample heights [m] (a few mm to cm in a
/// tester's cell).
constexpr double max_test_length = 1.0;
/// Residual-mass tests: the wall sample's area [m^2] and the mass left on it [kg] (grams on a
/// sample of a few hundred cm^2).
constexpr double max_sample_area = 10.0, max_residual_mass = 1000.0;

} // namespace chute::design::ranges
