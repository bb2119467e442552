#include "design/flow/chute_flow.h"

#include "core/errors.h"
#include "design/ode/cvode_solver.h"
#include "design/stream/checks.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace chute::design {

using namespace stream_detail;

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double min_arc_angle = 1e-4; // below this a curved segment uses the straight forms

void validate_profile(const ChuteProfile& p) {
  require_angle(p.psi_0, -pi, pi, p.key + ".psi_0");
  require_finite(p.x_0, p.key + ".x_0", "m");
  require_finite(p.y_0, p.key + ".y_0", "m");
  if (p.segments.empty())
    throw InputError(p.key + ".segments", "is empty; a chute needs at least one segment");
  for (std::size_t i = 0; i < p.segments.size(); ++i) {
    const ChuteSegment& s = p.segments[i];
    const std::string k = fmt::format("{}.segments[{}]", p.key, i);
    if (s.kind == ChuteSegment::Kind::concave || s.kind == ChuteSegment::Kind::convex)
      require_positive(s.R, k + ".R", "m");
    if (s.kind == ChuteSegment::Kind::transition) {
      require_finite(s.kappa_start, k + ".kappa_start", "1/m");
      require_finite(s.kappa_end, k + ".kappa_end", "1/m");
    }
    require_positive(s.length, k + ".length", "m");
  }
}

void validate_inflow(const ChuteInflow& in) {
  require_non_negative(in.mdot, in.key + ".mdot", "kg/s");
  require_positive(in.rho_s, in.key + ".rho_s", "kg/m^3");
  require_positive(in.b_w, in.key + ".b_w", "m");
  require_positive(in.v_0, in.key + ".v_0", "m/s");
}

void validate_friction(const ChuteFriction& f) {
  require_non_negative(f.mu, f.key + ".mu", "");
  require_non_negative(f.K_v, f.key + ".K_v", "");
  require_positive(f.lambda_sw, f.key + ".lambda_sw", "");
  require_non_negative(f.tau_wa, f.key + ".tau_wa", "Pa");
}

void validate_options(const FlowOptions& o) {
  require_gravity(o.g);
  require_positive(o.v_stall, "flow.v_stall", "m/s");
  if (o.stations_per_segment < 1)
    out_of_range("flow.stations_per_segment", fmt::format("{}", o.stations_per_segment), ">= 1");
  require_positive(o.rtol, "flow.rtol", "");
  require_positive(o.atol, "flow.atol", "");
}

// First x in [x0, x1] with f(x) <= 0: a scan of 2000 steps, then bisection.
template <class F> std::optional<double> first_non_positive(F&& f, double x0, double x1) {
  if (f(x0) <= 0.0)
    return x0;
  constexpr int n = 2000;
  double prev = x0;
  for (int k = 1; k <= n; ++k) {
    const double x = x0 + (x1 - x0) * k / n;
    if (f(x) <= 0.0)
      return bisect_root(f, prev, x);
    prev = x;
  }
  return std::nullopt;
}

// The stream model along one profile.
struct Model {
  double g, mu, c_sw, e, mdot, rho_s, b_w;
  double side; // +1: stream on top of the surface; -1: on its underside (a hood)
  static double speed(double E) { return std::sqrt(std::max(2.0 * E, 0.0)); }
  double normal(double psi, double kappa, double E) const {
    return side * g * std::cos(psi) + 2.0 * kappa * E;
  }
  double mu_E(double v) const { return c_sw > 0.0 ? mu * (1.0 + c_sw / v) : mu; }
};

FlowStation make_station(const Model& m, double s, std::span<const double> y, double kappa,
                         std::size_t segment) {
  FlowStation st;
  st.s = s;
  st.x = y[1];
  st.y = y[2];
  st.psi = y[3];
  st.v = Model::speed(y[0]);
  st.h = st.v > 0.0 ? m.mdot / (m.rho_s * m.b_w * st.v) : inf;
  st.p = st.v > 0.0 ? m.rho_s * st.h * std::max(m.normal(st.psi, kappa, y[0]), 0.0) : 0.0;
  st.mu_E = st.v > 0.0 ? m.mu_E(st.v) : m.mu;
  st.segment = segment;
  st.kappa = kappa;
  return st;
}

bool is_curve(const ChuteSegment& s) {
  return (s.kind == ChuteSegment::Kind::concave || s.kind == ChuteSegment::Kind::convex) &&
         s.length / s.R >= min_arc_angle;
}

bool is_straight(const ChuteSegment& s) {
  return s.kind == ChuteSegment::Kind::straight ||
         ((s.kind == ChuteSegment::Kind::concave || s.kind == ChuteSegment::Kind::convex) &&
          !is_curve(s));
}

// Closed-form v = 0 location within a segment from its entry state, where one exists.
std::optional<double> closed_form_stall(const ChuteSegment& seg, double psi_in, double v_in,
                                        const ChuteFriction& f, const ChuteInflow& in, double g) {
  if (f.tau_wa > 0.0)
    return std::nullopt;
  if (is_straight(seg)) {
    if (f.K_v == 0.0)
      return straight_chute_stall_distance(v_in, psi_in, f.mu, g);
    return side_wall_distance(side_wall_coefficients(psi_in, f, in.mdot, in.rho_s, in.b_w, g), v_in,
                              0.0);
  }
  if (!is_curve(seg) || f.K_v > 0.0)
    return std::nullopt;
  const double turn = seg.length / seg.R;
  if (seg.kind == ChuteSegment::Kind::concave) {
    const double theta_0 = 0.5 * pi - psi_in;
    const auto th = concave_stall_angle(v_in, theta_0, theta_0 + turn, f.mu, seg.R, g);
    return th ? std::optional<double>(seg.R * (*th - theta_0)) : std::nullopt;
  }
  const auto th = convex_stall_angle(v_in, psi_in, psi_in + turn, f.mu, seg.R, g);
  return th ? std::optional<double>(seg.R * (*th - psi_in)) : std::nullopt;
}

} // namespace

// ---- profile ----

ChuteSegment ChuteSegment::straight(double length) {
  ChuteSegment s;
  s.kind = Kind::straight;
  s.length = length;
  return s;
}

ChuteSegment ChuteSegment::concave(double R, double turn) {
  ChuteSegment s;
  s.kind = Kind::concave;
  s.R = R;
  s.length = R * turn;
  return s;
}

ChuteSegment ChuteSegment::convex(double R, double turn) {
  ChuteSegment s = concave(R, turn);
  s.kind = Kind::convex;
  return s;
}

ChuteSegment ChuteSegment::transition(double length, double kappa_start, double kappa_end) {
  ChuteSegment s;
  s.kind = Kind::transition;
  s.length = length;
  s.kappa_start = kappa_start;
  s.kappa_end = kappa_end;
  return s;
}

double ChuteSegment::curvature(double s) const {
  switch (kind) {
  case Kind::straight:
    return 0.0;
  case Kind::concave:
    return 1.0 / R;
  case Kind::convex:
    return -1.0 / R;
  case Kind::transition:
    return kappa_start + (kappa_end - kappa_start) * (s / length);
  }
  return 0.0;
}

const char* name_of(ChuteSegment::Kind k) {
  switch (k) {
  case ChuteSegment::Kind::straight:
    return "straight";
  case ChuteSegment::Kind::concave:
    return "concave";
  case ChuteSegment::Kind::convex:
    return "convex";
  case ChuteSegment::Kind::transition:
    return "transition";
  }
  return "?";
}

const char* name_of(FlowStatus s) {
  switch (s) {
  case FlowStatus::exits:
    return "exits";
  case FlowStatus::stall:
    return "stall";
  case FlowStatus::separation:
    return "separation";
  case FlowStatus::no_stream:
    return "no_stream";
  }
  return "?";
}

ChuteProfile straight_chute(double theta_c, double length) {
  ChuteProfile p;
  p.psi_0 = theta_c;
  p.segments.push_back(ChuteSegment::straight(length));
  return p;
}

ChuteProfile concave_chute(double R, double theta_0, double theta_1) {
  ChuteProfile p;
  p.psi_0 = 0.5 * pi - theta_0;
  p.segments.push_back(ChuteSegment::concave(R, theta_1 - theta_0));
  return p;
}

ChuteProfile convex_chute(double R, double theta_0, double theta_1) {
  ChuteProfile p;
  p.psi_0 = theta_0;
  p.segments.push_back(ChuteSegment::convex(R, theta_1 - theta_0));
  return p;
}

// ---- closed forms ----

double equivalent_friction(const ChuteFriction& f, double mdot, double rho_s, double b_w,
                           double v) {
  CHUTE_REQUIRE(v > 0.0 && rho_s > 0.0 && b_w > 0.0, "mu_E needs v, rho_s, b_w > 0");
  return f.mu * (1.0 + f.lambda_sw * f.K_v * mdot / (rho_s * b_w * b_w * v));
}

double straight_chute_v2(double v_0, double theta_c, double mu_E, double s, double g) {
  return v_0 * v_0 + 2.0 * g * s * (std::sin(theta_c) - mu_E * std::cos(theta_c));
}

std::optional<double> straight_chute_stall_distance(double v_0, double theta_c, double mu_E,
                                                    double g) {
  const double decel = mu_E * std::cos(theta_c) - std::sin(theta_c);
  if (!(decel > 0.0))
    return std::nullopt;
  return v_0 * v_0 / (2.0 * g * decel);
}

std::optional<double> SideWallCoefficients::v_star() const {
  if (a > 0.0 && b > 0.0)
    return b / a;
  return std::nullopt;
}

SideWallCoefficients side_wall_coefficients(double theta_c, const ChuteFriction& f, double mdot,
                                            double rho_s, double b_w, double g) {
  CHUTE_REQUIRE(rho_s > 0.0 && b_w > 0.0, "side-wall coefficients need rho_s, b_w > 0");
  SideWallCoefficients c;
  c.a = g * (std::sin(theta_c) - f.mu * std::cos(theta_c));
  c.b = g * f.mu * std::cos(theta_c) * f.lambda_sw * f.K_v * mdot / (rho_s * b_w * b_w);
  return c;
}

std::optional<double> side_wall_distance(const SideWallCoefficients& c, double v_0, double v) {
  CHUTE_REQUIRE(v_0 > 0.0 && v >= 0.0, "speeds must be v_0 > 0, v >= 0");
  CHUTE_REQUIRE(c.b >= 0.0, "b must be >= 0");
  const double a = c.a, b = c.b;
  if (v == v_0)
    return 0.0;
  if (b == 0.0) {
    if (a == 0.0 || (a > 0.0) != (v > v_0))
      return std::nullopt;
    return (v * v - v_0 * v_0) / (2.0 * a);
  }
  const double w_0 = a * v_0 - b;
  if (w_0 == 0.0)
    return std::nullopt; // v_0 = v*: the stream stays there
  const bool decelerates = w_0 < 0.0;
  if (decelerates != (v < v_0))
    return std::nullopt;
  if (a == 0.0 || std::abs(a * v_0 / b) < 1e-3) {
    // The a^3 division cancels catastrophically here: series in a v / b (decelerating branch).
    const double v02 = v_0 * v_0, v2 = v * v;
    return ((v02 * v_0 - v2 * v) / 3.0 + a * (v02 * v02 - v2 * v2) / (4.0 * b) +
            a * a * (v02 * v02 * v_0 - v2 * v2 * v) / (5.0 * b * b)) /
           b;
  }
  const double w = a * v - b;
  return (0.5 * (w * w - w_0 * w_0) + 2.0 * b * (w - w_0) + b * b * std::log(w / w_0)) /
         (a * a * a);
}

double concave_v2(double v_0, double theta_0, double theta, double mu, double R, double g) {
  const double C = 2.0 * g * R / (1.0 + 4.0 * mu * mu);
  const auto f = [&](double th) {
    return (1.0 - 2.0 * mu * mu) * std::sin(th) + 3.0 * mu * std::cos(th);
  };
  // K e^(-2 mu theta) with K = (v_0^2 - C f(theta_0)) e^(2 mu theta_0).
  return C * f(theta) + (v_0 * v_0 - C * f(theta_0)) * std::exp(-2.0 * mu * (theta - theta_0));
}

double convex_v2(double v_0, double theta_0, double theta, double mu, double R, double g) {
  const double C = 2.0 * g * R / (1.0 + 4.0 * mu * mu);
  const auto f = [&](double th) {
    return (2.0 * mu * mu - 1.0) * std::cos(th) - 3.0 * mu * std::sin(th);
  };
  return C * f(theta) + (v_0 * v_0 - C * f(theta_0)) * std::exp(2.0 * mu * (theta - theta_0));
}

std::optional<double> concave_stall_angle(double v_0, double theta_0, double theta_1, double mu,
                                          double R, double g) {
  return first_non_positive([&](double th) { return concave_v2(v_0, theta_0, th, mu, R, g); },
                            theta_0, theta_1);
}

std::optional<double> convex_stall_angle(double v_0, double theta_0, double theta_1, double mu,
                                         double R, double g) {
  return first_non_positive([&](double th) { return convex_v2(v_0, theta_0, th, mu, R, g); },
                            theta_0, theta_1);
}

std::optional<double> convex_separation_angle(double v_0, double theta_0, double theta_1, double mu,
                                              double R, double g) {
  return first_non_positive(
      [&](double th) { return g * R * std::cos(th) - convex_v2(v_0, theta_0, th, mu, R, g); },
      theta_0, theta_1);
}

// ---- integrated flow ----

LaunchState ChuteFlowResult::launch() const {
  return {end.x, end.y, end.v * std::cos(end.psi), -end.v * std::sin(end.psi)};
}

ChuteFlowResult chute_flow(const ChuteProfile& profile, const ChuteInflow& in,
                           const ChuteFriction& f, const FlowOptions& o) {
  validate_profile(profile);
  validate_inflow(in);
  validate_friction(f);
  validate_options(o);

  ChuteFlowResult r;
  const bool curved = std::any_of(profile.segments.begin(), profile.segments.end(),
                                  [](const ChuteSegment& s) { return !is_straight(s); });
  r.provenance = f.tau_wa > 0.0                          ? Provenance::derived
                 : (f.K_v > 0.0 && f.mu > 0.0) || curved ? Provenance::published_rederived
                                                         : Provenance::standard;
  std::array<double, 4> y{0.5 * in.v_0 * in.v_0, profile.x_0, profile.y_0, profile.psi_0};
  if (in.mdot == 0.0) {
    // No stream: h = 0 and the adhesion drag tau_wa / (rho_s h) is infinite (§4.7): skip.
    r.status = FlowStatus::no_stream;
    r.end.x = profile.x_0;
    r.end.y = profile.y_0;
    r.end.psi = profile.psi_0;
    r.end.v = in.v_0;
    r.end.mu_E = f.mu;
    return r;
  }
  const Model m{o.g,
                f.mu,
                f.lambda_sw * f.K_v * in.mdot / (in.rho_s * in.b_w * in.b_w),
                f.tau_wa * in.b_w / in.mdot,
                in.mdot,
                in.rho_s,
                in.b_w,
                profile.underside ? -1.0 : 1.0};
  const double E_stall = 0.5 * o.v_stall * o.v_stall;

  CvodeSolver::Options so;
  so.rtol = o.rtol;
  so.atol = o.atol;

  double s_offset = 0.0;
  r.status = FlowStatus::exits;
  for (std::size_t i = 0; i < profile.segments.size(); ++i) {
    const ChuteSegment& seg = profile.segments[i];
    const double psi_in = y[3], v_in = Model::speed(y[0]);
    const auto rhs = [&m, &seg](double s, std::span<const double> q, std::span<double> dq) {
      const double E = q[0], psi = q[3], kappa = seg.curvature(s);
      if (E <= 0.0 && m.c_sw > 0.0)
        throw RecoverableError("side-wall friction is singular at v = 0");
      const double v = Model::speed(E);
      const double N = std::max(m.normal(psi, kappa, E), 0.0);
      dq[0] = m.g * std::sin(psi) - (v > 0.0 ? m.mu_E(v) : m.mu) * N - m.e * v;
      dq[1] = std::cos(psi);
      dq[2] = -std::sin(psi);
      dq[3] = -m.side * kappa;
    };
    using Event = CvodeSolver::Event;
    std::array<Event, 2> events;
    events[0].g = [E_stall](double, std::span<const double> q) { return q[0] - E_stall; };
    events[0].direction = Event::Direction::decreasing;
    events[1].g = [&m, &seg](double s, std::span<const double> q) {
      return m.normal(q[3], seg.curvature(s), q[0]);
    };
    events[1].direction = Event::Direction::decreasing;

    const auto station = [&](double s, std::span<const double> q) {
      return make_station(m, s_offset + s, q, seg.curvature(s), i);
    };
    // Already stalled or off the surface at the segment entry.
    const double N_in = m.normal(psi_in, seg.curvature(0.0), y[0]);
    if (y[0] <= E_stall || N_in < -1e-12 * o.g) {
      r.status = y[0] <= E_stall ? FlowStatus::stall : FlowStatus::separation;
      r.end = station(0.0, y);
      r.segment = i;
      if (r.stations.empty())
        r.stations.push_back(r.end);
      break;
    }

    CvodeSolver solver(4, rhs, so);
    // Every segment's entry station is kept, also at a joint, where it repeats the previous
    // segment's last point with this segment's curvature: the normal pressure jumps there (a
    // straight lead-in into an arc takes rho_s h v^2 / R at once), and the peak must be sampled.
    const auto observe = [&](double s, std::span<const double> q) {
      r.stations.push_back(station(s, q));
    };
    const auto out =
        solver.integrate(0.0, y, seg.length, events, observe, seg.length / o.stations_per_segment);
    r.end = station(out.t, y);
    r.segment = i;
    if (out.status == CvodeSolver::Outcome::Status::event) {
      if (*out.event == 0) {
        r.status = FlowStatus::stall;
        // The closed forms are for a stream on top of the surface.
        if (const auto s_cf =
                profile.underside ? std::nullopt : closed_form_stall(seg, psi_in, v_in, f, in, o.g))
          r.s_stall_closed_form = s_offset + *s_cf;
      } else {
        r.status = FlowStatus::separation;
      }
      break;
    }
    s_offset += seg.length;
  }
  return r;
}

} // namespace chute::design
