#include "design/impact/flow_round.h"

#include "core/errors.h"
#include "design/impact/detail.h"

#include <algorithm>
#include <cmath>

namespace chute::design {

using namespace impact_detail;

namespace {

constexpr int scan_steps = 2000; // event scan over the turn, then bisection

std::string prefixed(const std::string& prefix, const char* field) {
  return prefix.empty() ? std::string(field) : prefix + "." + field;
}

void validate(const FlowRoundInput& in) {
  const std::string& k = in.key;
  require_non_negative(in.mdot, prefixed(k, "mdot"), "kg/s");
  require_positive(in.rho_s, prefixed(k, "rho_s"), "kg/m^3");
  require_positive(in.b_w, prefixed(k, "b_w"), "m");
  require_positive(in.v_p, prefixed(k, "v_p"), "m/s");
  require_friction(in.mu_f, prefixed(k, "mu_f"));
  if (in.R_OZ)
    require_positive(*in.R_OZ, prefixed(k, "R_OZ"), "m");
  require_gravity(in.g, prefixed(k, "g"));
  if (in.stations < 2)
    out_of_range(prefixed(k, "stations"), fmt::format("{}", in.stations), ">= 2");
}

// Entry quantities common to both models; false when there is no stream.
bool fill_entry(const FlowRoundInput& in, FlowRoundResult& r) {
  if (in.mdot == 0.0) {
    r.status = FlowRoundStatus::no_stream;
    return false;
  }
  r.A_p = in.mdot / (in.rho_s * in.v_p);
  r.h_p = r.A_p / in.b_w;
  r.R_OZ = in.R_OZ.value_or(r.h_p);
  CHUTE_REQUIRE(r.R_OZ > 0.0, "turn radius must be positive");
  r.v_a_gravity_free = flow_round_gravity_free_v_a(in.v_p, in.mu_f, r.phi_imp);
  r.impact = impact_exit(in.v_p, r.phi_imp, in.mu_f, 1.0, in.mdot, 0.0);
  return true;
}

void finish_exit(const FlowRoundInput& in, FlowRoundResult& r, double v_a) {
  r.status = FlowRoundStatus::exits;
  r.v_a = v_a;
  r.A_a = in.mdot / (in.rho_s * v_a);
  r.h_a = *r.A_a / in.b_w;
}

} // namespace

double concave_turn_v2(double v_0, double theta_0, double theta, double mu, double R, double g) {
  require_non_negative(v_0, "v_0", "m/s");
  require_finite(theta_0, "theta_0", "rad");
  require_finite(theta, "theta", "rad");
  require_friction(mu, "mu");
  require_positive(R, "R", "m");
  require_gravity(g, "g");
  const double A = 2.0 * g * R / (1.0 + 4.0 * mu * mu);
  const auto F = [mu](double th) {
    return (1.0 - 2.0 * mu * mu) * std::sin(th) + 3.0 * mu * std::cos(th);
  };
  // K e^(-2 mu theta) with K = K' e^(2 mu theta_0): the exponent stays bounded.
  const double K_prime = v_0 * v_0 - A * F(theta_0);
  return A * F(theta) + K_prime * std::exp(-2.0 * mu * (theta - theta_0));
}

double flow_round_gravity_free_v_a(double v_p, double mu_f, double phi_imp) {
  require_non_negative(v_p, "v_p", "m/s");
  require_friction(mu_f, "mu_f");
  require_angle(phi_imp, 0.0, pi / 2, "phi_imp");
  return v_p * std::exp(-mu_f * phi_imp);
}

const char* name_of(FlowRoundStatus s) {
  switch (s) {
  case FlowRoundStatus::exits:
    return "exits";
  case FlowRoundStatus::stalls:
    return "stalls";
  case FlowRoundStatus::separates:
    return "separates";
  case FlowRoundStatus::misses_plate:
    return "misses_plate";
  case FlowRoundStatus::no_stream:
    return "no_stream";
  }
  return "?";
}

const char* name_of(FlowRoundModel m) {
  switch (m) {
  case FlowRoundModel::concave_closed_form:
    return "concave_closed_form";
  case FlowRoundModel::gravity_free:
    return "gravity_free";
  }
  return "?";
}

FlowRoundResult flow_round(const FlowRoundInput& in, double alpha_p, double beta_p,
                           PlateFacing facing) {
  validate(in);
  require_angle(alpha_p, -pi / 2, pi / 2, prefixed(in.key, "alpha_p"));
  require_angle(beta_p, 0.0, pi / 2, prefixed(in.key, "beta_p"));

  FlowRoundResult r;
  r.model = FlowRoundModel::concave_closed_form;
  const PlanarImpact imp = planar_impact(alpha_p, beta_p, facing);
  r.phi_imp = imp.phi_imp;
  r.turned_down = facing == PlateFacing::facing && alpha_p + beta_p > pi / 2;
  r.theta_0 = r.turned_down ? alpha_p - pi / 2 : pi / 2 - alpha_p;
  r.theta_1 = r.theta_0 + r.phi_imp;
  if (imp.status == ImpactGeometryStatus::misses_plate) {
    r.status = in.mdot == 0.0 ? FlowRoundStatus::no_stream : FlowRoundStatus::misses_plate;
    return r;
  }
  if (!fill_entry(in, r))
    return r;

  const double R = r.R_OZ, g = in.g, th0 = r.theta_0;
  const auto v2 = [&](double phi) {
    return concave_turn_v2(in.v_p, th0, th0 + phi, in.mu_f, R, g);
  };
  // Normal acceleration into the turn, g sin theta + v^2 / R: the pressure divided by rho_s h.
  const auto pressed = [&](double phi) { return g * std::sin(th0 + phi) + v2(phi) / R; };

  // First event along the turn: stall (v^2 <= 0) or separation (pressed < 0).
  double phi_end = r.phi_imp;
  r.status = FlowRoundStatus::exits;
  if (pressed(0.0) < 0.0) {
    r.status = FlowRoundStatus::separates;
    phi_end = 0.0;
  } else {
    double prev = 0.0;
    for (int k = 1; k <= scan_steps; ++k) {
      const double phi = r.phi_imp * k / scan_steps;
      const bool stall = v2(phi) <= 0.0, off = pressed(phi) < 0.0;
      if (!stall && !off) {
        prev = phi;
        continue;
      }
      // Both may fail inside one step: take the earlier crossing.
      const double phi_stall = stall ? bisect_root(v2, prev, phi) : inf;
      const double phi_off = off ? bisect_root(pressed, prev, phi) : inf;
      r.status = phi_stall <= phi_off ? FlowRoundStatus::stalls : FlowRoundStatus::separates;
      phi_end = std::min(phi_stall, phi_off);
      break;
    }
  }

  // A stall point itself is left out: h is unbounded there.
  const int n_out = r.status == FlowRoundStatus::stalls ? in.stations - 1 : in.stations;
  for (int k = 0; k < n_out; ++k) {
    const double phi = phi_end * k / (in.stations - 1);
    const double w = v2(phi);
    if (!(w > 0.0))
      break;
    FlowRoundStation st;
    st.phi_f = phi;
    st.theta = th0 + phi;
    st.v = std::sqrt(w);
    st.h = in.mdot / (in.rho_s * in.b_w * st.v);
    st.p = in.rho_s * st.h * (g * std::sin(st.theta) + w / R);
    r.profile.push_back(st);
  }

  switch (r.status) {
  case FlowRoundStatus::exits: {
    const double w = v2(r.phi_imp);
    if (w > 0.0) {
      finish_exit(in, r, std::sqrt(w));
    } else { // rounding at a stall exactly at the exit
      r.status = FlowRoundStatus::stalls;
      r.v_a = 0.0;
      r.phi_f_end = r.phi_imp;
    }
    break;
  }
  case FlowRoundStatus::stalls:
    r.v_a = 0.0;
    r.phi_f_end = phi_end;
    break;
  default:
    r.phi_f_end = phi_end;
    break;
  }
  return r;
}

FlowRoundResult flow_round(const FlowRoundInput& in, const StreamDirection& stream,
                           const PlateOrientation& plate) {
  validate(in);
  const std::string& k = in.key;
  require_angle(stream.alpha_p, -pi / 2, pi / 2, prefixed(k, "alpha_p"));
  require_angle(stream.theta_a, -2 * pi, 2 * pi, prefixed(k, "theta_a"));
  require_angle(plate.beta_p, 0.0, pi / 2, prefixed(k, "beta_p"));
  require_angle(plate.alpha_i, -2 * pi, 2 * pi, prefixed(k, "alpha_i"));

  FlowRoundResult r;
  r.model = FlowRoundModel::gravity_free;
  const ImpactGeometry geo = impact_geometry(stream, plate);
  r.phi_imp = geo.phi_imp;
  r.theta_0 = 0.0;
  r.theta_1 = r.phi_imp;
  if (geo.status == ImpactGeometryStatus::misses_plate) {
    r.status = in.mdot == 0.0 ? FlowRoundStatus::no_stream : FlowRoundStatus::misses_plate;
    return r;
  }
  if (!fill_entry(in, r))
    return r;
  for (int j = 0; j < in.stations; ++j) {
    const double phi = r.phi_imp * j / (in.stations - 1);
    FlowRoundStation st;
    st.phi_f = phi;
    st.theta = phi;
    st.v = in.v_p * std::exp(-in.mu_f * phi);
    st.h = in.mdot / (in.rho_s * in.b_w * st.v);
    st.p = in.rho_s * st.h * st.v * st.v / r.R_OZ;
    r.profile.push_back(st);
  }
  CHUTE_REQUIRE(r.v_a_gravity_free > 0.0, "gravity-free exit speed must be positive");
  finish_exit(in, r, r.v_a_gravity_free);
  return r;
}

} // namespace chute::design
