#pragma once
// The ore the uncertainty tests share: one ore on ceramic at 6 % and 12 % moisture whose wall tests
// scatter about a WYL with adhesion rising with moisture (the wetter ore is the stickier) and
// whose IYL points scatter about a linear locus.

#include "design/material/characterisation.h"

#include <array>
#include <cmath>
#include <cstddef>
#include <numbers>

namespace chute::testing {

inline design::MaterialInput scattered_ore() {
  using namespace design;
  constexpr double deg = std::numbers::pi / 180.0;
  MaterialInput in;
  in.liners = {{"ceramic", "", std::nullopt}};
  Ore ore;
  ore.name = "ore";
  ore.d50 = 4e-3;
  const std::array<double, 8> wiggle = {0.04, -0.03, 0.02, -0.05, 0.03, -0.01, 0.05, -0.04};
  for (const auto& [mc, tau_wa] : {std::pair{0.06, 30.0}, std::pair{0.12, 450.0}}) {
    OreSample s;
    s.moisture_content = mc;
    s.bulk_density = 2100.0;
    std::size_t k = 0;
    for (const double sigma_pre : {3000.0, 6000.0, 10000.0}) {
      ShearTest t;
      t.pre_shear = {sigma_pre, 500.0 + 0.75 * sigma_pre};
      for (const double f : {0.2, 0.4, 0.6, 0.8}) {
        const double sigma = f * sigma_pre;
        t.points.push_back({sigma, (500.0 + 0.75 * sigma) * (1.0 + wiggle[k++ % 8])});
      }
      s.shear_tests.push_back(t);
    }
    WallData w;
    w.liner = "ceramic";
    for (const double consolidation : {5000.0, 10000.0}) {
      WallTest wt;
      wt.consolidation = consolidation;
      for (const double f : {0.2, 0.4, 0.7, 1.0}) {
        const double sigma = f * consolidation;
        // Scatter of 0.5 % of the shear stress: about 10 Pa on tau_wa's estimate.
        wt.points.push_back(
            {sigma, (tau_wa + std::tan(25 * deg) * sigma) * (1 + 0.1 * wiggle[k++ % 8])});
      }
      w.tests.push_back(wt);
    }
    s.walls.push_back(w);
    ore.samples.push_back(s);
  }
  in.ores.push_back(ore);
  return in;
}

} // namespace chute::testing
