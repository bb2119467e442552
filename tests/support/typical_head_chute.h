#pragma once
// The reference head-chute input shared by the design and geometry tests and the mesh benchmark:
// a 1600 mm belt at 4.5 m/s carrying 4000 t/h of 2.2 t/m^3 ore over a 1250 mm pulley onto a belt
// 5 m below, a ceramic-lined chute (phi_w 25 deg, tau_wa 150 Pa) with a 28 deg critical angle.

#include "design/head_chute/head_chute.h"

#include <cmath>
#include <numbers>

namespace chute::testing {

inline design::HeadChuteInput typical_head_chute() {
  constexpr double deg = std::numbers::pi / 180.0;
  design::HeadChuteInput in;
  in.load.mdot = 4000.0 / 3.6;
  in.load.rho_bulk = 2200.0;
  in.load.V_b = 4.5;
  in.load.section = design::BeltSection::rectangular;
  in.load.b_w = 0.9 * 1.6 - 0.05;
  in.pulley.R_h = 0.625;
  in.pulley.t_belt = 0.02;
  in.liner = {"ceramic", std::tan(25 * deg), 150.0, 28 * deg, 0.4};
  in.receiving = {4.5, -5.0, 0.5, 4.5, 0.1};
  in.chute_width = 1.6;
  in.rho_s = 2200.0;
  return in;
}

} // namespace chute::testing
