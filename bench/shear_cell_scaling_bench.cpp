// The shear cell's packing scatter and its coarse-graining pair (docs/calibration.md §2b and §6),
// measured with replicate packings: too slow for ctest (part 1 about two minutes in Release, a
// 4000-sphere cell costing 30 s a run; part 2 about 40 s), so it lives here and ctest runs the
// cheap part (tests/dem/rigs/test_shear_cell.cpp, "half-size spheres").
//
// Part 1, the scaled pack: three seeds at R = 5 mm (500 spheres) and at R = 2.5 mm (4000, the
// same bed height in the same annulus), SJKR k = 300 kJ/m³ kept (the cohesive-stress rule keeps k
// for SJKR on Hertz, dem/contact/coarse_graining.h), pre-sheared at 4 kPa and sheared at 3 kPa.
// Responses: the pre-shear yield ratio τ_P/σ_P and the secant tan φ = τ/σ at 3 kPa; means,
// standard deviations, the standard error of the difference of the means and the difference in
// standard errors.
// Part 2, the packing scatter at R = 5 mm, CED 0, 150 and 300 kJ/m³ with the full three-point
// procedure: the IYL fit's C, σ_c and τ_P per seed (§2b's numbers).
//
//   bench_shear_cell_scaling [part [fine R in mm]]   part = 1, 2 or both (default); fine R
//   2.5 mm (default, s = 2), 3.75 mm (s = 4/3) or 5 mm (the coarse pack against itself)

#include "calibration/shear_cell_fit.h"

#include "dem/rigs/shear_cell.h"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

using namespace chute::dem;
using namespace chute::dem::rigs;

namespace {

/// The test file's small cell: E = 10 MPa, ρ_p = 2500 kg/m³, e = 0.3, μ_r = 0.1 EPSD2, SJKR,
/// r_i = 30 mm, r_o = 60 mm, σ_P = 4 kPa.
ShearCellSetup small_cell(double mu_pp, double ced) {
  ShearCellSetup rig;
  rig.materials.particle = {"ore", 1e7, 0.3, 2500.0, 0.0, 0.0, false};
  rig.materials.wall = {"liner", 1e9, 0.25, 0.0, 0.0, 0.0, true};
  rig.materials.particle_particle = {0.3, mu_pp, 0.1, ced};
  rig.materials.particle_wall = {0.3, 0.3, 0.1, 0.0};
  rig.materials.model = {NormalModel::hertz, CohesionModel::sjkr, RollingModel::epsd2};
  return rig;
}

struct Stats {
  double mean = 0.0, sd = 0.0;
};

Stats stats(const std::vector<double>& v) {
  Stats s;
  for (const double x : v)
    s.mean += x / static_cast<double>(v.size());
  for (const double x : v)
    s.sd += (x - s.mean) * (x - s.mean) / static_cast<double>(v.size() - 1);
  s.sd = std::sqrt(s.sd);
  return s;
}

void scaled_pack(double fine_radius) {
  std::array<std::vector<double>, 2> ratio, secant, phi;
  const std::array<double, 2> radii = {0.005, fine_radius};
  for (std::size_t size = 0; size < 2; ++size)
    for (const std::uint64_t seed : {2026U, 2027U, 2028U}) {
      ShearCellSetup rig = small_cell(0.5, 3e5);
      rig.particle_radius = radii[size];
      // The same bed height in the same annulus: 500 (R_c / R)³ spheres.
      rig.particle_count =
          static_cast<std::uint64_t>(std::llround(500.0 * std::pow(radii[0] / radii[size], 3)));
      rig.shear_stresses = {3000.0};
      rig.seed = seed;
      const ShearCellResult r = run_shear_cell(rig);
      ratio[size].push_back(r.pre_shear.shear_stress / r.pre_shear.normal_stress);
      secant[size].push_back(r.shear_points[0].shear_stress / r.shear_points[0].normal_stress);
      phi[size].push_back(r.solid_fraction);
      fmt::print("R {:.1f} mm seed {}: tau_P/sigma_P {:.4f}, tau/sigma at 3 kPa {:.4f}, phi "
                 "{:.4f}; {:.1f} s\n",
                 radii[size] * 1e3, seed, ratio[size].back(), secant[size].back(), phi[size].back(),
                 r.wall_seconds);
      std::fflush(stdout);
    }
  for (const auto& [name, v] : {std::pair{"tau_P/sigma_P", ratio},
                                std::pair{"tau/sigma 3 kPa", secant}, std::pair{"phi", phi}}) {
    const Stats c = stats(v[0]), f = stats(v[1]);
    const double se = std::sqrt(c.sd * c.sd / 3.0 + f.sd * f.sd / 3.0);
    fmt::print("{}: 5 mm {:.4f} +- {:.4f}, fine {:.4f} +- {:.4f}; difference {:+.4f} "
               "({:+.1f} %), standard error {:.4f}, {:.2f} of them\n",
               name, c.mean, c.sd, f.mean, f.sd, f.mean - c.mean,
               100.0 * (f.mean - c.mean) / c.mean, se, (f.mean - c.mean) / se);
  }
}

void packing_scatter() {
  for (const double ced : {0.0, 1.5e5, 3e5})
    for (const std::uint64_t seed : {2026U, 2027U, 2028U}) {
      ShearCellSetup rig = small_cell(0.5, ced);
      rig.seed = seed;
      const ShearCellResult r = run_shear_cell(rig);
      const chute::calibration::ShearCellFit f = chute::calibration::fit_shear_cell(r);
      fmt::print("CED {:g} kJ/m3 seed {}: tau_P {:.0f} Pa, C {:.0f} Pa, sigma_c {:.0f} Pa, phi_t "
                 "{:.1f} deg, phi {:.3f}; {:.1f} s\n",
                 ced / 1e3, seed, f.tau_P, f.cohesion, f.sigma_c,
                 f.phi_t * 180.0 / std::numbers::pi, r.solid_fraction, r.wall_seconds);
      std::fflush(stdout);
    }
}

} // namespace

int main(int argc, char** argv) {
  const std::string part = argc > 1 ? argv[1] : "both";
  const double fine_mm = argc > 2 ? std::atof(argv[2]) : 2.5;
  // The radii whose rings of glued spheres fill the 30 mm annulus exactly (30 / 2R whole) and
  // that were measured: 2.5 mm (s = 2) and 3.75 mm (s = 4/3), and 5 mm against itself.
  if ((part != "1" && part != "2" && part != "both") ||
      !(fine_mm == 2.5 || fine_mm == 5.0 || fine_mm == 3.75)) {
    fmt::print(stderr,
               "usage: bench_shear_cell_scaling [1|2|both] [fine R in mm: 2.5, 3.75 or 5]\n");
    return 2;
  }
  if (part != "2")
    scaled_pack(fine_mm * 1e-3);
  if (part != "1")
    packing_scatter();
  return 0;
}
