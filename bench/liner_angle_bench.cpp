// Benchmark (not a test): the full liner-angle table for 3 ores x 3 liners x 10 moisture levels,
// from raw Jenike and wall data to verdicts and thresholds, as `chute liner-angle` computes it.
// Prints the median and spread of the wall time over repeated runs.

#include "design/adhesion/liner_angle_study.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <numbers>
#include <vector>

using namespace chute::design;

namespace {

constexpr double deg = std::numbers::pi / 180.0;

// Synthetic but realistic data: Warren Spring loci and wall loci whose strengths rise with MC.
MaterialInput make_input() {
  MaterialInput in;
  const std::array<const char*, 3> liners = {"ceramic", "uhmwpe", "steel_400"};
  const std::array<double, 3> phi_w = {25.0, 18.0, 30.0};
  for (const char* l : liners)
    in.liners.push_back({l, "", std::nullopt});
  const std::array<const char*, 3> ores = {"UCID", "LCID", "Denatured"};
  for (int o = 0; o < 3; ++o) {
    Ore ore;
    ore.name = ores[static_cast<std::size_t>(o)];
    ore.key = fmt::format("ores[{}]", o);
    ore.d50 = 4e-3;
    ore.particle_density = 4200.0;
    for (int m = 0; m < 10; ++m) {
      const double mc = 0.05 + 0.008 * m;
      OreSample s;
      s.moisture_content = mc;
      s.bulk_density = 2100.0 + 20.0 * m;
      for (const double sP : {2000.0, 5000.0, 10000.0}) {
        const YieldLocus l =
            YieldLocus::warren_spring(0.08 * sP + (3000.0 + 1000.0 * o) * mc, 0.07 * sP, 1.3);
        ShearTest t;
        t.pre_shear = {sP, 0.98 * l.tau(sP)};
        for (const double f : {0.2, 0.4, 0.6, 0.8})
          t.points.push_back({f * sP, l.tau(f * sP)});
        s.shear_tests.push_back(t);
      }
      for (int k = 0; k < 3; ++k) {
        WallData w;
        w.liner = liners[static_cast<std::size_t>(k)];
        for (const double cons : {4000.0, 8000.0}) {
          WallTest t;
          t.consolidation = cons;
          const double tau_wa = 80.0 + 0.01 * cons + (2000.0 + 800.0 * o) * mc;
          for (const double sw : {1000.0, 2500.0, 4000.0, 5500.0})
            t.points.push_back(
                {sw, tau_wa + sw * std::tan(phi_w[static_cast<std::size_t>(k)] * deg)});
          w.tests.push_back(t);
        }
        s.walls.push_back(w);
      }
      ore.samples.push_back(s);
    }
    in.ores.push_back(ore);
  }
  return in;
}

} // namespace

int main() {
  const MaterialInput material = make_input();
  validate(material);
  LinerAngleSettings settings;
  settings.impact_velocity = 6.0;
  settings.stream_thickness = 0.09; // about 6000 t/h at 6 m/s on a 1600 mm belt
  settings.installed_angle = 60 * deg;

  std::vector<double> ms;
  std::size_t rows = 0;
  for (int run = 0; run < 41; ++run) {
    const auto t0 = std::chrono::steady_clock::now();
    LinerAngleInput in;
    in.material = &material;
    in.settings = settings;
    for (const auto& ore : material.ores)
      in.characterised.push_back(characterise(ore, material.liners));
    validate(in);
    const LinerAngleStudy study = liner_angle_study(in);
    const auto t1 = std::chrono::steady_clock::now();
    rows = study.rows.size();
    if (run > 0) // the first run warms caches
      ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
  }
  std::sort(ms.begin(), ms.end());
  fmt::print("liner-angle table: {} rows (3 ores x 3 liners x 10 MC), from raw shear data\n", rows);
  fmt::print("  median {:.2f} ms   min {:.2f} ms   max {:.2f} ms   over {} runs\n",
             ms[ms.size() / 2], ms.front(), ms.back(), ms.size());
  fmt::print("  target < 20 ms: {}\n", ms[ms.size() / 2] < 20.0 ? "met" : "NOT met");
  return 0;
}
