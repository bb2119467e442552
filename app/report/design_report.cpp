#include "app/report/design_report.h"

#include "app/report/chute_drawing.h"
#include "app/report/svg_plot.h"
#include "core/errors.h"
#include "design/rock_box/rock_box_design.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

namespace chute::app {
namespace {

using design::HeadChuteDesign;
using units::Dimension;
constexpr double deg = std::numbers::pi / 180.0;
constexpr auto STD = Provenance::standard;
constexpr auto PUBR = Provenance::published_rederived;
constexpr auto PUB = Provenance::published;
constexpr auto DER = Provenance::derived;
constexpr auto IN = Provenance::measured;

// A list of named quantities: the summary of a design. JSON rows carry SI values.
Table summary_table(std::string key, std::string title) {
  return Table(std::move(key), std::move(title),
               {Column("quantity", "quantity"), Column("symbol", "symbol"),
                Column("value", "value"), Column("unit", "unit"),
                Column("provenance", "provenance")});
}

void add(Table& t, const std::string& name, const std::string& symbol, double si, Dimension dim,
         const std::string& unit, Provenance p) {
  if (!std::isfinite(si)) { // a value that does not exist (a failed design's missing stage)
    t.add_row({name, symbol, std::string("-"), unit, std::string(tag(p))});
    return;
  }
  double shown = units::from_si(si, unit, dim);
  if (shown == 0.0)
    shown = 0.0; // no "-0"
  t.add_row({name, symbol, shown, unit, std::string(tag(p))});
}

// A summary quantity: its machine key (snake_case, stable across releases: docs/json.md), the
// prose name and symbol the tables show, and its SI value.
struct SummaryQuantity {
  std::string key;
  std::string name;
  std::string symbol;
  double si;
  Dimension dimension;
  Provenance provenance;
};

// Summary rows in JSON, keyed by machine key: SI value (null where it does not exist), SI unit,
// provenance, and the symbol and name of the text table.
nlohmann::json summary_json(const std::vector<SummaryQuantity>& q) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& e : q) {
    if (j.contains(e.key))
      throw InternalError(fmt::format("design summary key '{}' used twice", e.key));
    j[e.key] = {{"value", std::isfinite(e.si) ? nlohmann::json(e.si) : nlohmann::json(nullptr)},
                {"unit", std::string(units::si_symbol(e.dimension))},
                {"provenance", std::string(tag(e.provenance))},
                {"symbol", e.symbol},
                {"quantity", e.name}};
  }
  return j;
}

std::vector<double> xs(const std::vector<design::TrajectoryStation>& st) {
  std::vector<double> v;
  v.reserve(st.size());
  for (const auto& s : st)
    v.push_back(s.x);
  return v;
}
std::vector<double> ys(const std::vector<design::TrajectoryStation>& st) {
  std::vector<double> v;
  v.reserve(st.size());
  for (const auto& s : st)
    v.push_back(s.y);
  return v;
}

// Stations of a trajectory up to a vertical level or a horizontal reach, for drawing.
std::vector<design::TrajectoryStation> clip(const std::vector<design::TrajectoryStation>& st,
                                            double x_max, double y_min) {
  std::vector<design::TrajectoryStation> out;
  for (const auto& s : st) {
    if (s.x > x_max || s.y < y_min)
      break;
    out.push_back(s);
  }
  return out;
}

} // namespace

std::vector<design::TrajectoryStation> flight_up_to(const design::Trajectory& t,
                                                    const std::vector<design::Point2>& outline,
                                                    double x_max, double y_min) {
  const auto hit = design::first_crossing(t, outline);
  if (!hit)
    return clip(t.stations, x_max, y_min);
  std::vector<design::TrajectoryStation> out(
      t.stations.begin(), t.stations.begin() + static_cast<std::ptrdiff_t>(hit->station));
  design::TrajectoryStation end = t.stations[hit->station];
  end.x = hit->at.x;
  end.y = hit->at.y;
  out.push_back(end);
  return out;
}

namespace {

void draw_conveyor(SvgPlot& p, const DesignContext& ctx, const design::PulleyDischarge& dis) {
  const double R_h = ctx.input.pulley.R_h, R_s = dis.R_s;
  std::vector<double> cx, cy;
  for (int i = 0; i <= 72; ++i) {
    cx.push_back(R_h * std::cos(i * 5 * deg));
    cy.push_back(R_h * std::sin(i * 5 * deg));
  }
  p.line("head pulley", cx, cy, plot_colour::conveyor);
  // The carrying belt approaching the tangent point, and the return run.
  const double a = ctx.input.pulley.alpha_b;
  const double tx = R_s * std::sin(-a), ty = R_s * std::cos(-a);
  p.line("feed belt", {tx - 4.0 * std::cos(a), tx}, {ty - 4.0 * std::sin(a), ty},
         plot_colour::conveyor);
  p.line("", {-4.0, 0.0}, {-R_s, -R_s}, plot_colour::conveyor);
}

} // namespace

Report design_report(const DesignContext& ctx, const HeadChuteDesign& d,
                     const std::optional<design::RockBoxDesign>& rock_box, const Report& extra,
                     const DrawingInfo& info) {
  Report rep;
  const auto& in = ctx.input;
  // A failed design shows its least-bad candidate, marked, and writes no drawing of it.
  const bool designed = d.status == HeadChuteDesign::Status::designed;
  Table summary = summary_table(
      "summary", fmt::format("Head-chute design: {} on {} at {:.3g} % moisture — {}{}", ctx.ore,
                             ctx.liner, 100 * ctx.moisture_content, design::name_of(d.status),
                             designed ? "" : " (INFEASIBLE: the least-bad candidate is shown)"));
  constexpr double none = std::numeric_limits<double>::quiet_NaN();
  const auto opt = [](const std::optional<double>& v) { return v ? *v : none; };
  const auto spoon = [&](double v) { return d.spoon_built ? v : none; };
  const auto built = [&](double v) { return d.deflector_built ? v : none; };
  const auto lip = [&](double v) { return d.lip_required_angle ? v : none; };
  std::vector<SummaryQuantity> q;
  auto put = [&](const std::string& key, const std::string& name, const std::string& sym, double si,
                 Dimension dim, const std::string& unit, Provenance p) {
    add(summary, name, sym, si, dim, unit, p);
    q.push_back({key, name, sym, si, dim, p});
  };
  const auto& c = d.discharge.centroid;
  put("discharge_angle", "discharge angle from top dead centre", "theta_d", c.theta_d,
      Dimension::angle, "deg", STD);
  put("discharge_speed", "discharge speed", "V_d", c.V_d, Dimension::velocity, "m/s", STD);
  put("burden_height", "burden height (rectangular equivalent)", "h_b", d.discharge.burden.h_b,
      Dimension::length, "mm", STD);
  put("critical_liner_angle",
      "critical liner angle, liner study (vertical-stream screening; does not govern)", "beta_crit",
      in.liner.critical_angle, Dimension::angle, "deg", DER);
  put("free_fall_to_deflector", "free fall of the upper boundary before the deflector", "H_ff",
      opt(d.free_fall_to_deflector), Dimension::length, "m", STD);
  if (const auto& ip = d.impact_plate) {
    put("impact_plate_slope", "impact plate slope", "psi_p", ip->slope, Dimension::angle, "deg",
        DER);
    put("impact_plate_entry_x", "impact plate entry (upper boundary), ahead of the pulley centre",
        "x_1", ip->entry.x, Dimension::length, "m", DER);
    put("impact_point_x", "impact point (centroid), ahead of the pulley centre", "x_P",
        ip->impact.x, Dimension::length, "m", STD);
    put("impact_point_y", "impact point height", "y_P", ip->impact.y, Dimension::length, "m", STD);
    put("stream_slope_at_impact", "stream slope at the impact", "alpha_p", ip->stream_slope,
        Dimension::angle, "deg", STD);
    put("impact_angle", "impact angle", "phi_imp", ip->phi_imp, Dimension::angle, "deg", STD);
    put("impact_speed", "stream speed at the impact", "v_in", ip->v_in, Dimension::velocity, "m/s",
        STD);
    put("plate_exit_speed", "stream speed leaving the plate (impact model, used)", "v_out",
        ip->v_out, Dimension::velocity, "m/s", PUBR);
    put("plate_exit_speed_flow_round",
        "stream speed leaving the plate (flow-round model, gravity-free)", "v_a",
        ip->v_out_flow_round, Dimension::velocity, "m/s", DER);
    put("impact_pressure", "impact pressure on the plate", "p_imp", ip->pressure, Dimension::stress,
        "kPa", PUBR);
    put("impact_plate_lip_x", "impact plate lip, ahead of the pulley centre", "x_2", ip->lip.x,
        Dimension::length, "m", DER);
    put("impact_plate_lip_y", "impact plate lip height", "y_2", ip->lip.y, Dimension::length, "m",
        DER);
  } else {
    put("hood_radius", "hood radius", "R_1", built(d.hood.radius), Dimension::length, "m", DER);
    put("hood_entry_x", "hood entry, ahead of the pulley centre", "x_1", built(d.hood.x_start),
        Dimension::length, "m", DER);
    put("hood_entry_slope", "hood entry slope", "psi_1", built(d.hood.psi_start), Dimension::angle,
        "deg", DER);
    put("hood_lip_slope", "hood lip slope", "psi_2", built(d.hood.psi_end), Dimension::angle, "deg",
        DER);
    put("hood_entry_speed", "stream speed entering the hood", "v_1", built(d.hood_entry_speed),
        Dimension::velocity, "m/s", PUBR);
    put("hood_exit_speed", "stream speed at the hood lip", "v_2", lip(d.hood_exit_speed),
        Dimension::velocity, "m/s", PUBR);
  }
  put("spoon_radius", "spoon radius", "R_2", spoon(d.spoon.radius), Dimension::length, "m", DER);
  put("spoon_entry_slope", "spoon entry slope", "psi_3", spoon(d.spoon.psi_start), Dimension::angle,
      "deg", DER);
  put("spoon_lip_slope", "spoon lip slope", "beta_exit", spoon(d.exit_angle), Dimension::angle,
      "deg", DER);
  put("spoon_lip_normal_stress",
      "spoon lip: normal stress of the stream's weight rho_s g h cos beta", "p_lip",
      opt(d.lip_normal_stress), Dimension::stress, "kPa", DER);
  put("spoon_lip_required_slope", "spoon lip: flattest slope that slides with adhesion at p_lip",
      "beta_req", opt(d.lip_required_angle), Dimension::angle, "deg", DER);
  put("spoon_lip_x", "spoon lip, ahead of the pulley centre", "x_lip", spoon(d.spoon.x_end),
      Dimension::length, "m", DER);
  put("spoon_lip_y", "spoon lip height below the pulley centre", "y_lip", spoon(d.spoon.y_end),
      Dimension::length, "m", DER);
  put("receiving_burden_depth",
      "burden the stream lays on the receiving belt, mdot / (rho_b V_b2 b_s); the lip clears it",
      "h_rb", d.receiving_burden_depth, Dimension::length, "mm", STD);
  if (d.fall.hit) {
    put("spoon_impact_x", "impact point on the spoon, x", "x_imp", d.fall.hit->at.x,
        Dimension::length, "m", STD);
    put("spoon_impact_y", "impact point on the spoon, y", "y_imp", d.fall.hit->at.y,
        Dimension::length, "m", STD);
    put("spoon_impact_speed", "impact speed on the spoon", "v_imp", d.fall.hit->at.speed,
        Dimension::velocity, "m/s", STD);
    put("spoon_impingement_angle", "impingement angle on the spoon", "phi_imp",
        d.fall.hit->impingement, Dimension::angle, "deg", STD);
  }
  put("spoon_entry_speed", "stream speed entering the spoon", "v_3", lip(d.spoon_entry_speed),
      Dimension::velocity, "m/s", PUBR);
  put("exit_speed", "exit speed", "v_exit", lip(d.exit_speed), Dimension::velocity, "m/s", PUBR);
  put("exit_speed_along_belt", "exit speed along the receiving belt", "v_exit cos beta",
      lip(d.exit_speed_along_belt), Dimension::velocity, "m/s", PUBR);
  put("landing_normal_speed",
      "landing speed normal to the receiving belt (with the fall from the lip to the burden)",
      "v_n", opt(d.landing_normal_speed), Dimension::velocity, "m/s", STD);
  put("landing_speed_ratio", "along-belt speed over the belt speed", "r",
      opt(d.landing_speed_ratio), Dimension::fraction, "-", STD);
  put("receiving_belt_speed", "receiving belt speed", "V_b2", in.receiving.speed,
      Dimension::velocity, "m/s", IN);
  put("stream_width", "stream width on deflector and spoon", "b_s", d.stream.b_s, Dimension::length,
      "m", DER);
  summary.add_row({std::string("stream width from"), std::string("-"),
                   fmt::format("{}{}", design::name_of(d.stream.source),
                               d.stream.confined ? ", on the side walls" : ", free flanks"),
                   std::string("-"), std::string("DER")});
  put("exit_thickness", "exit stream thickness", "h_exit", lip(d.exit_thickness), Dimension::length,
      "mm", STD);
  put("max_pressure",
      d.impact_plate ? "largest normal pressure on impact plate and spoon"
                     : "largest normal pressure on hood and spoon",
      "p_max", lip(d.max_pressure), Dimension::stress, "kPa", PUBR);
  if (d.spoon_build_up) {
    put("spoon_build_up_height", "build-up height where the stream lands on the spoon", "H_b",
        d.spoon_build_up->H_b, Dimension::length, "mm", DER);
    summary.add_row({std::string("build-up on the spoon"), std::string("-"),
                     std::string(design::name_of(d.spoon_build_up->status)), std::string("-"),
                     std::string("DER")});
  }
  std::vector<std::string> carry_back_warnings;
  if (ctx.carry_back) {
    // Carry-back (§2.8, §2.8a): the film the wrap leaves, and what passes the belt cleaners.
    const auto& cb = *ctx.carry_back;
    const auto& cl = cb.cleaning;
    const auto text_row = [&](const std::string& name, const std::string& value, const char* p) {
      summary.add_row({name, std::string("-"), value, std::string("-"), std::string(p)});
    };
    put("carry_back_film", "belt carry-back film", "t_bc", cb.carry_back.t_bc, Dimension::length,
        "mm", DER);
    text_row("failure at the belt surface", design::name_of(cl.failure_mode), "DER");
    put("carry_back_uncleaned", "carry-back, uncleaned", "q_0", cl.uncleaned.q,
        Dimension::areal_density, "g/m^2", DER);
    put("carry_back_rate_uncleaned", "carry-back rate, uncleaned", "m_cb,0", cl.uncleaned.rate,
        Dimension::mass_flow, "t/h", DER);
    if (cl.uncleaned.fraction)
      put("carry_back_fraction_uncleaned", "carry-back, uncleaned, of the throughput",
          "m_cb,0/mdot", *cl.uncleaned.fraction, Dimension::fraction, "%", DER);
    text_row("carry-back level, uncleaned", design::name_of(cl.uncleaned.level), "PUB");
    text_row("belt cleaning system", design::name_of(cl.system), "INPUT");
    if (cl.system != design::CleaningSystem::none) {
      put("cleaner_removal_fraction", "fraction removed by the cleaners", "1 - prod(1 - eta)",
          cl.removed, Dimension::fraction, "%", PUB);
      put("carry_back_cleaned", "carry-back after cleaning", "q", cl.cleaned.q,
          Dimension::areal_density, "g/m^2", DER);
      put("carry_back_rate_cleaned", "carry-back rate after cleaning", "m_cb", cl.cleaned.rate,
          Dimension::mass_flow, "t/h", DER);
      if (cl.cleaned.fraction)
        put("carry_back_fraction_cleaned", "carry-back after cleaning, of the throughput",
            "m_cb/mdot", *cl.cleaned.fraction, Dimension::fraction, "%", DER);
      text_row("carry-back level after cleaning", design::name_of(cl.cleaned.level), "PUB");
    }
    rep.extra_json["carry_back"] = {
        {"cleaning_system", design::name_of(cl.system)},
        {"failure_mode", design::name_of(cl.failure_mode)},
        {"level_uncleaned", design::name_of(cl.uncleaned.level)},
        {"level_cleaned", design::name_of(cl.cleaned.level)},
        {"plausibility_limit", {{"value", cl.plausibility_limit}, {"unit", "kg/m^2"}}},
        {"implausible", cl.implausible}};
    carry_back_warnings = cl.warnings;
  }

  if (d.adhesion) {
    // Where the §4.8b criteria govern, so the engineer sees the station behind each margin.
    const auto& a = *d.adhesion;
    const auto where = [&](std::size_t i) {
      const auto& st = a.stations[i];
      return fmt::format("{}{} at s = {:.2f} m, slope {:.1f} deg", st.part,
                         st.landing ? " landing" : "", st.s, st.psi / deg);
    };
    const auto text_row = [&](const std::string& name, const std::string& value) {
      summary.add_row({name, std::string("-"), value, std::string("-"), std::string("DER")});
    };
    if (a.worst_station) {
      if (std::isfinite(a.worst_t_b))
        put("thickest_running_layer", "thickest running layer along the chute", "t_b,max",
            a.worst_t_b, Dimension::length, "mm", DER);
      text_row("thickest running layer, where", std::isfinite(a.worst_t_b)
                                                    ? where(*a.worst_station)
                                                    : "builds up at " + where(*a.worst_station));
    }
    if (a.sliding_station) {
      const auto& st = a.stations[*a.sliding_station];
      if (st.sliding_slope)
        put("sliding_slope_required",
            "slope the stream needs to slide with adhesion, governing station", "psi_sl",
            *st.sliding_slope, Dimension::angle, "deg", DER);
      text_row("sliding with adhesion governs at",
               st.sliding_slope ? where(*a.sliding_station)
                                : "no slope slides the stream at " + where(*a.sliding_station));
    }
    // Which adhesion criterion governs: the one with the least margin relative to its own
    // threshold (the running layer against t_min, the slope against the slope it needs); the
    // shut-down layer is a flag, named apart.
    if (in.adhesion && a.worst_station) {
      const double t_min = in.adhesion->props.t_min;
      const double coat = std::isfinite(a.worst_t_b) ? (t_min - a.worst_t_b) / t_min : -1.0;
      std::string name = "running layer within t_min";
      double least = coat;
      if (a.sliding_station && a.sliding_margin) {
        const auto& st = a.stations[*a.sliding_station];
        const double slide = st.sliding_slope ? *a.sliding_margin / *st.sliding_slope : -1.0;
        if (slide < least) {
          least = slide;
          name = "sliding with adhesion";
        }
      }
      text_row("adhesion criterion that governs (least relative margin)",
               fmt::format("{}, {:+.0f} % of its threshold in hand{}", name, 100.0 * least,
                           a.shutdown_station ? "; the shut-down layer is flagged below" : ""));
    }
  }

  Table constraints("constraints",
                    "Design constraints (margin >= 0 is met; active: the optimum sits on it; -: "
                    "the stage it checks was never reached)",
                    {Column("constraint", "constraint"),
                     Column("margin", "margin", std::nullopt, "", DER, 4), Column("unit", "unit"),
                     Column("met", "met"), Column("active", "active")});
  for (const auto& k : d.constraints)
    constraints.add_row({k.name, cell(k.margin), k.unit, std::string(k.satisfied() ? "yes" : "NO"),
                         std::string(k.active ? "active" : "")});

  Table profile("profile", "Stream along the chute (CVODE, side walls and adhesion)",
                {Column("part", "part"), Column("s", "s", Dimension::length, "m", STD),
                 Column("x", "x", Dimension::length, "m", STD),
                 Column("y", "y", Dimension::length, "m", STD),
                 Column("psi", "slope", Dimension::angle, "deg", STD),
                 Column("v", "v", Dimension::velocity, "m/s", PUBR),
                 Column("h", "h", Dimension::length, "mm", STD),
                 Column("p", "p", Dimension::stress, "kPa", PUBR)});
  std::string csv = "part,s_m,x_m,y_m,slope_rad,v_m_per_s,h_m,p_Pa\n";
  std::vector<double> s_h, v_h, h_h, p_h, s_s, v_s, h_s, p_s;
  auto rows = [&](const char* part, const design::ChuteFlowResult& f, std::vector<double>& S,
                  std::vector<double>& V, std::vector<double>& H, std::vector<double>& P) {
    for (std::size_t i = 0; i < f.stations.size(); ++i) {
      const auto& st = f.stations[i];
      csv += fmt::format("{},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g}\n", part, st.s, st.x,
                         st.y, st.psi, st.v, st.h, st.p);
      S.push_back(st.s);
      V.push_back(st.v);
      H.push_back(1e3 * st.h);
      P.push_back(st.p / 1e3);
      if (i % 8 == 0 || i + 1 == f.stations.size())
        profile.add_row({std::string(part), st.s, st.x, st.y, st.psi, st.v, st.h, st.p});
    }
  };
  rows("hood", d.hood_flow, s_h, v_h, h_h, p_h);
  rows("spoon", d.spoon_flow, s_s, v_s, h_s, p_s);
  if (designed)
    rep.files.emplace_back("profile.csv", csv);

  // Adhesion along the designed surfaces (§4.8b): every landing and every station, thinned like
  // the profile table for the text (the JSON holds them all through the same rows).
  Table adhesion("adhesion", "Bond depth along the chute (§4.8b, derived model)",
                 {Column("part", "part"), Column("s", "s", Dimension::length, "m", STD),
                  Column("psi", "slope", Dimension::angle, "deg", STD),
                  Column("p_s", "p_s", Dimension::stress, "kPa", DER),
                  Column("tau_s", "tau_s", Dimension::stress, "kPa", DER),
                  Column("tau_wa", "tau_wa", Dimension::stress, "kPa", DER),
                  Column("t_b", "t_b", Dimension::length, "mm", DER), Column("failure", "failure"),
                  Column("verdict", "verdict"),
                  Column("sliding_slope", "slides above", Dimension::angle, "deg", DER),
                  Column("shutdown_layer", "shut-down layer", Dimension::length, "mm", DER)});
  if (d.adhesion) {
    const auto& a = *d.adhesion;
    for (std::size_t i = 0; i < a.stations.size(); ++i) {
      const auto& st = a.stations[i];
      const bool keep = st.landing || i + 1 == a.stations.size() || i % 6 == 0 ||
                        i == a.worst_station || i == a.sliding_station || i == a.shutdown_station ||
                        i + 1 == a.stations.size() || a.stations[i + 1].part != st.part;
      if (!keep)
        continue;
      const Cell t_b = st.bond.status == design::BondDepthStatus::zero_bond_depth ? Cell(0.0)
                       : std::isfinite(st.bond.t_b) &&
                               st.bond.status != design::BondDepthStatus::strips_thin_holds_thick
                           ? Cell(st.bond.t_b)
                           : Cell(std::string("unbounded"));
      const Cell slides = st.sliding_slope     ? Cell(*st.sliding_slope)
                          : st.no_slope_slides ? Cell(std::string("none <= 90 deg"))
                                               : Cell();
      const Cell rest = std::isfinite(st.shutdown_layer) ? Cell(st.shutdown_layer)
                                                         : Cell(std::string("does not shed"));
      adhesion.add_row({std::string(st.landing ? st.part + " (landing)" : st.part), st.s, st.psi,
                        st.traction.p_s, st.traction.tau_s, st.tau_wa, t_b,
                        std::string(design::name_of(st.failure.location)),
                        std::string(design::name_of(st.verdict)), slides, rest});
    }
  }

  // The drawing, to scale.
  SvgPlot draw(fmt::format("{} on {}: head chute to scale ({})", ctx.ore, ctx.liner,
                           design::name_of(d.status)),
               "x [m] (forward from the head-pulley centre)", "y [m]");
  draw.equal_aspect();
  draw_conveyor(draw, ctx, d.discharge);
  const double y_floor = in.receiving.surface_y;
  const std::array<const char*, 3> names = {"stream lower boundary", "stream centroid",
                                            "stream upper boundary"};
  const design::Point2 entry = d.deflector_entry();
  std::size_t k = 0;
  for (const auto* t : {&d.envelopes.lower, &d.envelopes.centroid, &d.envelopes.upper}) {
    if (*t) {
      const auto st = flight_up_to(**t, d.hood_outline(), entry.x + 0.3, entry.y - 0.5);
      draw.line(names[k], xs(st), ys(st), plot_colour::stream, k != 1);
    }
    ++k;
  }
  std::vector<double> hx, hy, sx, sy;
  for (const auto& p : d.hood_outline())
    hx.push_back(p.x), hy.push_back(p.y);
  draw.line(d.deflector_name(), hx, hy, plot_colour::deflector);
  for (const auto& p : d.spoon_outline())
    sx.push_back(p.x), sy.push_back(p.y);
  draw.line("spoon", sx, sy, plot_colour::spoon);
  if (!d.fall.stations.empty())
    draw.line(d.impact_plate ? "stream, impact plate to spoon" : "stream, hood lip to spoon",
              xs(d.fall.stations), ys(d.fall.stations), plot_colour::stream, true);
  draw.line("receiving belt", {in.receiving.x_min - 0.5, in.receiving.x_max + 0.5},
            {y_floor, y_floor}, plot_colour::receiving_belt);
  if (d.spoon_built && d.receiving_burden_depth > 0.0) {
    // The burden the stream lays, from the lip on: the lip must clear its top (§4.8).
    const double top = y_floor + d.receiving_burden_depth;
    draw.line(fmt::format("burden top on the receiving belt (h_rb {:.0f} mm)",
                          d.receiving_burden_depth * 1e3),
              {d.spoon.x_end, in.receiving.x_max + 0.5}, {top, top}, plot_colour::receiving_belt,
              true);
  }
  if (const auto& ip = d.impact_plate)
    draw.note(ip->impact.x + 0.15, ip->impact.y,
              fmt::format("impact plate {:.1f} deg, impact {:.1f} deg", ip->slope / deg,
                          ip->phi_imp / deg));
  else
    draw.note(d.hood.centre_x, d.hood.centre_y, fmt::format("hood R {:.2f} m", d.hood.radius));
  draw.note(d.spoon.x_end + 0.1, d.spoon.y_end + 0.15,
            fmt::format("spoon R {:.2f} m, lip {:.1f} deg", d.spoon.radius, d.exit_angle / deg));
  draw.note(0.2, y_floor + 0.2, fmt::format("drop {:.2f} m to the receiving belt", -y_floor));
  draw.note(d.spoon.x_end, y_floor - 0.25, fmt::format("lip at x = {:.2f} m", d.spoon.x_end));
  const std::string drawing = draw.render(900, 720);
  if (designed)
    rep.files.emplace_back("design.svg", drawing);

  auto along = [&](const std::string& title, const std::string& ylabel,
                   const std::vector<double>& yh, const std::vector<double>& ysp) {
    SvgPlot p(title,
              d.impact_plate ? "distance along the spoon s [m] from its entry"
                             : "distance along the chute s [m] (hood, then spoon from its entry)",
              ylabel);
    p.x_from_zero();
    p.y_from_zero();
    if (!s_h.empty()) // an impact plate carries no flow (§4.8a)
      p.line("hood", s_h, yh, plot_colour::deflector);
    p.line("spoon", s_s, ysp, plot_colour::spoon);
    return p.render();
  };
  const std::string pv = along("Stream speed", "v [m/s]", v_h, v_s);
  const std::string ph = along("Stream thickness", "h [mm]", h_h, h_s);
  const std::string pp = along("Normal pressure on the liner", "p [kPa]", p_h, p_s);
  std::string pb;
  if (d.spoon_build_up && !d.spoon_build_up->history.empty()) {
    SvgPlot p("Build-up on the spoon, layer by layer (§4.6)", "layer i",
              "height [mm]   (solid: build-up H_b; dashed: bond depth of the layer)");
    p.x_from_zero();
    p.y_from_zero();
    std::vector<double> i_s, h_s2, t_s;
    for (const auto& inc : d.spoon_build_up->history) {
      i_s.push_back(static_cast<double>(inc.i));
      h_s2.push_back(1e3 * inc.h_i);
      t_s.push_back(std::isfinite(inc.t_b) ? 1e3 * inc.t_b
                                           : std::numeric_limits<double>::quiet_NaN());
    }
    // Both on the spoon: the spoon's colour, the bond depth in the next style group's dashes.
    p.line("build-up height H_b", i_s, h_s2, plot_colour::spoon);
    p.markers("", i_s, h_s2, plot_colour::spoon);
    p.line("bond depth t_b of the layer", i_s, t_s, plot_colour::spoon + 10, true);
    pb = p.render();
    if (designed)
      rep.files.emplace_back("build_up.svg", pb);
  }
  // The running layer and the shut-down layer along hood and spoon against t_min (§4.8b); layers
  // that grow without bound are drawn at the top of the scale.
  std::string pa;
  if (d.adhesion && !d.adhesion->stations.empty() && in.adhesion) {
    const double t_min = in.adhesion->props.t_min, cap = 4.0 * t_min;
    SvgPlot p("Bond depth along the chute (§4.8b, derived model)",
              "distance along the part s [m] (hood, then spoon from the landing)",
              "layer [mm]   (solid: running; dashed: after a shut-down; capped at 4 t_min)");
    p.x_from_zero();
    p.y_from_zero();
    double s_end = 0.0;
    for (const std::string& part : {std::string(d.deflector_part()), std::string("spoon")}) {
      std::vector<double> s_k, run, rest;
      for (const auto& st : d.adhesion->stations) {
        const bool mine =
            part == "spoon" ? st.part.rfind("spoon", 0) == 0 : st.part.rfind("spoon", 0) != 0;
        if (!mine || st.landing)
          continue;
        const double t = st.bond.status == design::BondDepthStatus::zero_bond_depth ? 0.0
                         : std::isfinite(st.bond.t_b) &&
                                 st.bond.status != design::BondDepthStatus::strips_thin_holds_thick
                             ? st.bond.t_b
                             : cap;
        s_k.push_back(st.s);
        run.push_back(1e3 * std::min(t, cap));
        rest.push_back(1e3 * std::min(st.shutdown_layer, cap));
      }
      if (s_k.empty())
        continue;
      // The drawing's and the profiles' colours.
      const int colour = part == "spoon" ? plot_colour::spoon : plot_colour::deflector;
      p.line(part + " running", s_k, run, colour);
      p.line(part + " after a shut-down", s_k, rest, colour, true);
      s_end = std::max(s_end, s_k.back());
    }
    if (!p.empty())
      p.line("t_min", {0.0, s_end}, {1e3 * t_min, 1e3 * t_min}, plot_colour::conveyor, true);
    pa = p.render();
  }
  if (designed) {
    if (!pa.empty())
      rep.files.emplace_back("bond_depth.svg", pa);
    rep.files.emplace_back("velocity.svg", pv);
    rep.files.emplace_back("thickness.svg", ph);
    rep.files.emplace_back("pressure.svg", pp);
  }

  // The engineering drawing (app/report/chute_drawing.h), beside the plot: SVG and DXF.
  if (designed) {
    const Drawing sheet = chute_drawing(ctx, d, info);
    const auto plot = std::find_if(rep.files.begin(), rep.files.end(),
                                   [](const auto& f) { return f.first == "design.svg"; });
    rep.files.insert(plot == rep.files.end() ? plot : plot + 1, {"drawing.svg", sheet.svg()});
    rep.files.emplace_back("chute.dxf", sheet.dxf());
  }

  // A parameter on a bound of its search range: physical (said why), or a range that a wider
  // one may beat.
  for (const auto& b : d.on_bounds)
    rep.warnings.push_back(
        fmt::format("{} ends on the {} of its search range ({}, {:.4g}): {}", b.parameter,
                    b.at_max ? "maximum" : "minimum", b.key,
                    b.parameter.find("slope") != std::string::npos ? b.value / deg : b.value,
                    b.physical ? "physical bound, " + b.reason : b.reason));
  if (d.discharge.slip_angle)
    rep.warnings.push_back(
        fmt::format("the burden slips on the belt from {:.1f} deg after top dead "
                    "centre, before it discharges: the discharge speed falls "
                    "below the belt speed",
                    *d.discharge.slip_angle / deg));
  rep.tables = {summary, constraints, profile, adhesion};
  std::string page_rock_box;
  if (rock_box) {
    // The rock-box alternative (docs/models.md §5.1): its verdict, and the sizing when a box fits.
    const auto& r = rock_box->result;
    const auto& rbi = ctx.rock_box;
    Table box = summary_table("rock_box", "Rock-box alternative: " + rock_box->reason);
    std::vector<SummaryQuantity> qb;
    auto putb = [&](const std::string& key, const std::string& name, const std::string& sym,
                    double si, Dimension dim, const std::string& unit, Provenance p) {
      add(box, name, sym, si, dim, unit, p);
      qb.push_back({key, name, sym, si, dim, p});
    };
    auto textb = [&](const std::string& name, const std::string& value) {
      box.add_row({name, std::string("-"), value, std::string("-"), std::string("DER")});
    };
    textb("verdict", design::name_of(rock_box->verdict));
    textb("cohesive-ore gate (ff_c < 4, tau_wa with wet and sticky ore, coating)",
          fmt::format("{} ({})",
                      !rock_box->gate.cohesive()  ? "passes"
                      : rock_box->gate.overridden ? "fires, overridden"
                                                  : "fires: not recommended",
                      std::isfinite(rbi.ff_c) ? fmt::format("ff_c {:.2f}", rbi.ff_c)
                                              : std::string("no unconfined strength")));
    if (rock_box->sized) {
      putb("lip_x", "lip, ahead of the pulley centre", "x_lip", rock_box->lip_x, Dimension::length,
           "m", DER);
      putb("box_width", "box width, lip to back wall", "W_rb", rock_box->width, Dimension::length,
           "m", DER);
      putb("floor_y", "box floor height", "y_floor", rbi.floor_y, Dimension::length, "m", IN);
      putb("lip_height", "lip height", "h_s", rbi.lip_height, Dimension::length, "m", IN);
      putb("static_shear_angle",
           rock_box->static_angle_estimated ? "static shear angle (ESTIMATED atan mu_int + 5 deg)"
                                            : "static shear angle (measured)",
           "gamma_s", rbi.static_angle, Dimension::angle, "deg",
           rock_box->static_angle_estimated ? DER : IN);
      putb("static_zone_width", "static zone width", "W_s", r.zone.W_s, Dimension::length, "m",
           DER);
      if (r.impact_point.status != design::ImpactPointStatus::misses) {
        putb("impact_x_from_lip", "impact on the static zone, from the lip", "x_imp",
             r.impact_point.x, Dimension::length, "m", DER);
        putb("impact_speed", "impact speed", "v_imp", r.impact_point.v, Dimension::velocity, "m/s",
             STD);
        textb("dynamic layer (h_d, v_lip fixed point)", design::name_of(r.layer.status));
        if (r.h_d) {
          putb("dynamic_layer_depth", "dynamic layer depth (consistent)", "h_d", *r.h_d,
               Dimension::length, "m", DER);
          putb("lip_speed", "speed over the lip", "v_lip", r.v_lip, Dimension::velocity, "m/s",
               DER);
          putb("drain_angle", "drain angle atan(mu_eff)", "", r.drain_angle, Dimension::angle,
               "deg", DER);
          putb("drain_margin", "drain margin gamma_s - atan(mu_eff)", "",
               r.zone.gamma_s - r.drain_angle, Dimension::angle, "deg", DER);
          putb("dynamic_layer_top", "top of the flowing layer above the floor", "",
               r.top_of_dynamic_layer.value_or(0), Dimension::length, "m", DER);
          putb("room_above_floor", "room above the floor", "H_clear", r.zone.H_avail,
               Dimension::length, "m", DER);
          putb("room_over_lip", "room over the lip crest, under the incoming stream", "",
               r.lip_room, Dimension::length, "m", DER);
          putb("lip_capacity", "lip discharge capacity", "m_cap", r.lip_capacity,
               Dimension::mass_flow, "t/h", DER);
          putb("throughput", "throughput", "m", rbi.mdot, Dimension::mass_flow, "t/h", IN);
        } else if (r.s_stop) {
          putb("layer_stop_distance", "the layer stops after", "s_stop", *r.s_stop,
               Dimension::length, "m", DER);
        }
      }
      if (rock_box->landing) {
        const auto& l = *rock_box->landing;
        putb("fall_to_belt", "fall from the lip crest to the belt", "", l.drop, Dimension::length,
             "m", STD);
        putb("landing_normal_speed", "landing speed normal to the belt", "v_n", l.v_normal,
             Dimension::velocity, "m/s", STD);
        putb("landing_along_speed", "landing speed along the belt (+ with it)", "v_t", l.v_along,
             Dimension::velocity, "m/s", STD);
        putb("belt_slip_speed", "belt speed minus the along-belt speed", "", l.slip,
             Dimension::velocity, "m/s", STD);
        putb("landing_x", "landing point, ahead of the pulley centre", "x_land", l.x,
             Dimension::length, "m", STD);
      }
    }
    rep.tables.push_back(box);
    rep.extra_json["rock_box"] = summary_json(qb);
    // The overall answer (gate, static angle, physics); the §5 physics verdict on its own.
    rep.extra_json["rock_box_recommendation"] = design::name_of(rock_box->verdict);
    rep.extra_json["rock_box_sizing"] = design::name_of(rock_box->recommendation);
    rep.extra_json["rock_box_reason"] = rock_box->reason;
    page_rock_box = "Rock-box alternative: " + rock_box->reason;
    if (rock_box->landing && rock_box->landing->v_along < 0.0)
      rep.warnings.push_back(fmt::format(
          "rock box: the ore leaves its lip back toward the pulley and lands on the belt at "
          "{:.2f} m/s along it ({:.2f} m/s normal to it); the belt at {:.2f} m/s must accelerate "
          "it by {:.2f} m/s (belt wear, spillage)",
          rock_box->landing->v_along, rock_box->landing->v_normal, rbi.belt_speed,
          rock_box->landing->slip));
    if (rock_box->gate.cohesive() && rock_box->gate.overridden)
      rep.warnings.emplace_back(
          "rock box: sized for cohesive ore by design.rock_box.allow_cohesive; "
          "rock boxes with cohesive ore are among the top three chute mistakes "
          "(Jenike & Johanson)");
  }
  rep.warnings.insert(rep.warnings.begin(), ctx.notes.begin(), ctx.notes.end());
  if (d.adhesion && d.adhesion->shutdown_station) {
    // The no-flow criterion (§4.8b): reported, not a constraint, because the restarted stream
    // strips what the shut-down leaves wherever the running layer is within t_min.
    const auto& a = *d.adhesion;
    const auto& st = a.stations[*a.shutdown_station];
    rep.warnings.push_back(fmt::format(
        "shut-down: when the belt stops, a layer thicker than the running one stays on {} of {} "
        "stations; thickest on the {} at s = {:.2f} m, slope {:.1f} deg: {} (the running layer "
        "there is {:.1f} mm); the restarted stream strips it only where the running layer is "
        "within t_min, so a chute that stands long enough for it to dry needs a steeper face, "
        "another liner or cleaning",
        a.shutdown_stations, a.stations.size(), st.part, st.s, st.psi / deg,
        std::isfinite(st.shutdown_layer) ? fmt::format("{:.1f} mm", 1e3 * st.shutdown_layer)
                                         : std::string("it never sheds"),
        1e3 * (std::isfinite(st.bond.t_b) ? st.bond.effective_t_b() : 0.0)));
  }
  rep.warnings.insert(rep.warnings.end(), carry_back_warnings.begin(), carry_back_warnings.end());
  if (d.status != HeadChuteDesign::Status::designed)
    for (const auto& k2 : d.constraints)
      if (!k2.satisfied())
        rep.warnings.push_back(
            fmt::format("INFEASIBLE: constraint not met: {} (margin {})", k2.name,
                        k2.margin ? fmt::format("{:.4g} {}", *k2.margin, k2.unit)
                                  : std::string("-: the stage it checks was never reached")));

  // The HTML page (written by emit): headline lines, captions; every SVG above is embedded.
  rep.html_title = summary.title;
  if (designed) {
    rep.summary.push_back(fmt::format("{}: exit speed {:.2f} m/s at {:.1f} deg, {:.2f} m/s along "
                                      "the belt (belt {:.2f} m/s)",
                                      design::name_of(d.status), d.exit_speed, d.exit_angle / deg,
                                      d.exit_speed_along_belt, in.receiving.speed));
    const std::string deflector =
        d.impact_plate
            ? fmt::format("impact plate at {:.1f} deg struck at {:.1f} deg ({:.2f} to {:.2f} m/s)",
                          d.impact_plate->slope / deg, d.impact_plate->phi_imp / deg,
                          d.impact_plate->v_in, d.impact_plate->v_out)
            : fmt::format("hood R {:.2f} m from {:.1f} to {:.1f} deg", d.hood.radius,
                          d.hood.psi_start / deg, d.hood.psi_end / deg);
    rep.summary.push_back(fmt::format("{}; spoon R {:.2f} m from {:.1f} to {:.1f} deg; {} "
                                      "candidates searched",
                                      deflector, d.spoon.radius, d.spoon.psi_start / deg,
                                      d.exit_angle / deg, d.candidates));
  } else {
    std::string failing;
    for (const auto& k2 : d.constraints)
      if (!k2.satisfied())
        failing += (failing.empty() ? "" : "; ") + k2.name;
    rep.summary.push_back(fmt::format("{}: INFEASIBLE, fails: {}", design::name_of(d.status),
                                      failing.empty() ? std::string("-") : failing));
  }
  if (!page_rock_box.empty())
    rep.summary.push_back(page_rock_box);
  rep.summary.insert(rep.summary.end(), extra.summary.begin(), extra.summary.end());
  rep.tables.insert(rep.tables.end(), extra.tables.begin(), extra.tables.end());
  rep.warnings.insert(rep.warnings.end(), extra.warnings.begin(), extra.warnings.end());
  rep.files.insert(rep.files.end(), extra.files.begin(), extra.files.end());
  rep.extra_json.update(extra.extra_json);
  rep.captions = {{"design.svg", "The head chute to scale"},
                  {"drawing.svg", "Engineering drawing: side elevation with dimensions"},
                  {"velocity.svg", "Stream speed along the chute"},
                  {"thickness.svg", "Stream thickness along the chute"},
                  {"pressure.svg", "Normal pressure along the chute"},
                  {"bond_depth.svg", "Bond depth along the chute"},
                  {"build_up.svg", "Build-up growth on the spoon"}};
  rep.captions.insert(rep.captions.end(), extra.captions.begin(), extra.captions.end());
  if (!designed) {
    rep.summary.emplace_back("INFEASIBLE: no drawing, profile or DXF is written for a design that "
                             "does not meet its constraints; the tables show the least-bad "
                             "candidate and what it misses.");
  }
  rep.extra_json["design"] = summary_json(q);
  rep.extra_json["status"] = design::name_of(d.status);
  return rep;
}

Report trajectory_report(const DesignContext& ctx, const design::PulleyDischarge& dis,
                         const design::StreamTrajectories& env) {
  Report rep;
  Table summary = summary_table("summary", fmt::format("Discharge and trajectory: {} ({})", ctx.ore,
                                                       design::name_of(dis.status)));
  std::vector<SummaryQuantity> q;
  auto put = [&](const std::string& key, const std::string& name, const std::string& sym, double si,
                 Dimension dim, const std::string& unit, Provenance p) {
    add(summary, name, sym, si, dim, unit, p);
    q.push_back({key, name, sym, si, dim, p});
  };
  put("burden_area", "burden cross-section", "A_b", dis.burden.A_b, Dimension::area, "m^2", STD);
  put("burden_height", "burden height (rectangular equivalent)", "h_b", dis.burden.h_b,
      Dimension::length, "mm", STD);
  put("burden_centroid_radius", "burden-centroid radius", "R_b", dis.R_b, Dimension::length, "m",
      STD);
  for (const auto& [name, layer] :
       {std::pair{"lower", &dis.lower}, std::pair{"centroid", &dis.centroid},
        std::pair{"upper", &dis.upper}}) {
    put(fmt::format("{}_discharge_angle", name),
        fmt::format("{} layer: discharge angle from TDC", name), "theta_d", layer->theta_d,
        Dimension::angle, "deg", STD);
    put(fmt::format("{}_speed", name), fmt::format("{} layer: speed", name), "V_d", layer->V_d,
        Dimension::velocity, "m/s", STD);
    put(fmt::format("{}_discharge_parameter", name),
        fmt::format("{} layer: own discharge parameter V_d^2/(g R)", name), "X", layer->X,
        Dimension::fraction, "-", STD);
    // §3.2: classical kinematics sends every layer off with the burden block.
    summary.add_row({fmt::format("{} layer: leaves", name), std::string("-"),
                     std::string(layer->with_burden ? "with the burden (centroid's condition)"
                                                    : "by its own condition"),
                     std::string("-"), std::string("DER")});
  }
  Table path("trajectory", "Stream centroid trajectory",
             {Column("t", "t", Dimension::time, "s", STD),
              Column("x", "x", Dimension::length, "m", STD),
              Column("y", "y", Dimension::length, "m", STD),
              Column("speed", "|v|", Dimension::velocity, "m/s", STD),
              Column("L", "L", Dimension::length, "mm", STD)});
  if (env.centroid) {
    const auto st = clip(env.centroid->stations, 1e9, ctx.input.receiving.surface_y);
    for (std::size_t i = 0; i < st.size(); i += 5)
      path.add_row({st[i].t, st[i].x, st[i].y, st[i].speed, st[i].L});
  }
  SvgPlot draw(fmt::format("{}: stream leaving the head pulley", ctx.ore),
               "x [m] (forward from the head-pulley centre)", "y [m]");
  draw.equal_aspect();
  draw_conveyor(draw, ctx, dis);
  const std::array<const char*, 3> names = {"lower boundary", "centroid", "upper boundary"};
  std::size_t k = 0;
  for (const auto* t : {&env.lower, &env.centroid, &env.upper}) {
    if (*t) {
      const auto st = clip((*t)->stations, 1e9, ctx.input.receiving.surface_y);
      draw.line(names[k], xs(st), ys(st), plot_colour::stream, k != 1);
    }
    ++k;
  }
  draw.line("receiving belt", {ctx.input.receiving.x_min, ctx.input.receiving.x_max},
            {ctx.input.receiving.surface_y, ctx.input.receiving.surface_y},
            plot_colour::receiving_belt);
  rep.files.emplace_back("trajectory.svg", draw.render(900, 720));
  rep.captions.emplace_back("trajectory.svg", "The stream leaving the head pulley, to scale");
  rep.html_title = summary.title;
  rep.summary.push_back(fmt::format(
      "{}: the centroid leaves at {:.1f} deg from top dead centre at {:.2f} m/s",
      design::name_of(dis.status),
      std::abs(dis.centroid.theta_d) < 5e-4 ? 0.0 : dis.centroid.theta_d / deg, // no "-0.0"
      dis.centroid.V_d));
  rep.tables = {summary, path};
  rep.extra_json["discharge"] = summary_json(q);
  rep.warnings = ctx.notes;
  return rep;
}

} // namespace chute::app
