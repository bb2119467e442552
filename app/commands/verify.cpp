#include "calibration/lab_targets.h"
#include "verification/dem_critical_angle.h"
#include "verification/liner_loads.h"
#include "verification/resolution.h"
#include "verification/verification.h"

#include "app/case_file.h"
#include "app/commands/commands.h"
#include "app/commands/design_input.h"
#include "app/commands/output.h"
#include "app/report/columns.h"
#include "app/report/input_tables.h"
#include "app/report/quantity_table.h"
#include "app/report/svg_plot.h"
#include "core/errors.h"
#include "dem/contact/coarse_graining.h"
#include "dem/io/liggghts_export.h"
#include "dem/io/vtk.h"
#include "dem/parallel/communicator.h"
#include "dem/run.h"
#include "dem/simulation.h"
#include "design/head_chute/head_chute_evaluation.h"
#include "geometry/head_chute_mesh.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <iostream>
#include <memory>
#include <numbers>
#include <optional>
#include <sstream>

namespace chute::app {
namespace {

double max_radius(const std::vector<dem::SizeClass>& sizes) {
  double r = 0.0;
  for (const auto& sc : sizes)
    r = std::max(r, sc.radius);
  return r;
}

using verification::PartVerdict;
using verification::VerificationProbes;
using verification::VerificationResult;

Cell number_or_empty(const std::optional<double>& v) {
  return v ? Cell(*v) : Cell(std::monostate{});
}

std::string history_csv(const VerificationResult& r, const std::vector<PartVerdict>& parts) {
  std::ostringstream out;
  out << "time [s],mass_inserted [kg],mass_out [kg],mass_in_domain [kg],fill [-],"
         "lip_mass_flow [kg/s]";
  for (const auto& p : parts)
    out << ",retained_" << p.part << " [kg]";
  out << ",delivered [kg],in_stream [kg],spilled [kg],carried_back [kg],balance_residual [kg]\n";
  for (const auto& h : r.history) {
    out << fmt::format("{:.9g},{:.9g},{:.9g},{:.9g},{:.6g},{:.6g}", h.t, h.mass_inserted,
                       h.mass_out, h.mass_in_domain, h.fill, h.lip_mass_flow);
    for (const double m : h.retained)
      out << fmt::format(",{:.9g}", m);
    out << fmt::format(",{:.9g},{:.9g},{:.9g},{:.9g},{:.3g}\n", h.delivered, h.in_stream, h.spilled,
                       h.carried_back, h.balance_residual());
  }
  return out.str();
}

std::string profile_svg(const design::HeadChuteDesign& d, const VerificationResult& r) {
  SvgPlot plot("Designed chute, predicted stream and DEM particles", "x [m]", "y [m]");
  plot.equal_aspect();
  std::vector<double> px, py;
  for (const auto& p : r.snapshot) {
    px.push_back(p.x);
    py.push_back(p.y);
  }
  if (!px.empty())
    plot.markers("DEM particles (last sample)", px, py, plot_colour::dem);
  const auto outline = [&](const std::vector<design::Point2>& points, const std::string& name,
                           int colour) {
    std::vector<double> x, y;
    for (const auto& p : points) {
      x.push_back(p.x);
      y.push_back(p.y);
    }
    plot.line(name, x, y, colour);
  };
  outline(d.hood_outline(), fmt::format("{} (with its extension)", d.deflector_name()),
          plot_colour::deflector);
  outline(d.spoon_outline(), "spoon (with its lead-in)", plot_colour::spoon);
  // The envelopes are flown freely: drawn only up to where they meet the hood.
  const auto hood_points = d.hood_outline(0.02);
  const auto below_hood = [&](double x, double y) {
    for (std::size_t k = 1; k < hood_points.size(); ++k)
      if ((hood_points[k - 1].x - x) * (hood_points[k].x - x) <= 0.0)
        return y < std::max(hood_points[k - 1].y, hood_points[k].y) && x >= d.deflector_entry().x;
    return false;
  };
  const auto traj = [&](const std::optional<design::Trajectory>& t, const std::string& name) {
    if (!t)
      return;
    std::vector<double> x, y;
    for (const auto& s : t->stations) {
      x.push_back(s.x);
      y.push_back(s.y);
      if (s.x > hood_points.back().x || below_hood(s.x, s.y))
        break;
    }
    plot.line(name, x, y, plot_colour::stream, true);
  };
  traj(d.envelopes.lower, "predicted envelope");
  traj(d.envelopes.upper, "");
  std::vector<double> sx, lo, hi;
  for (const auto& st : r.stations)
    if (st.sim_low && st.sim_high) {
      sx.push_back(st.x);
      lo.push_back(*st.sim_low);
      hi.push_back(*st.sim_high);
    }
  if (!sx.empty()) {
    // Brown squares and triangles (style groups 1 and 2): seen on top of the particles' dots.
    plot.markers("DEM envelope 5 %", sx, lo, 5 + 10);
    plot.markers("DEM envelope 95 %", sx, hi, 5 + 20);
  }
  return plot.render(900, 700);
}

/// Batch means of y(t) over `batch` samples (the steady-state detector's batches), at the
/// batches' mean times.
void batch_means(const std::vector<double>& t, const std::vector<double>& y, std::size_t batch,
                 std::vector<double>& bt, std::vector<double>& by) {
  for (std::size_t k = 0; k + batch <= t.size(); k += batch) {
    double st = 0.0, sy = 0.0;
    for (std::size_t j = k; j < k + batch; ++j) {
      st += t[j];
      sy += y[j];
    }
    bt.push_back(st / static_cast<double>(batch));
    by.push_back(sy / static_cast<double>(batch));
  }
}

/// Mass flow against time: the outflow and the flow past the spoon lip (0.1 s means, the
/// steady-state detector's batches), the design throughput, and the averaging window marked.
std::string flow_svg(const VerificationResult& r) {
  SvgPlot plot("Mass flow against time, with the averaging window", "t [s]", "mass flow [kg/s]");
  std::vector<double> t_out, q_out, t_lip, q_lip;
  for (std::size_t k = 1; k < r.history.size(); ++k) {
    const auto& a = r.history[k - 1];
    const auto& b = r.history[k];
    if (b.t > a.t) {
      t_out.push_back(b.t);
      q_out.push_back((b.mass_out - a.mass_out) / (b.t - a.t));
    }
  }
  for (const auto& h : r.history) {
    t_lip.push_back(h.t);
    q_lip.push_back(h.lip_mass_flow);
  }
  std::vector<double> bt, bq, lt, lq;
  batch_means(t_out, q_out, 5, bt, bq);
  batch_means(t_lip, q_lip, 5, lt, lq);
  const double t_end = r.history.empty() ? 0.0 : r.history.back().t;
  plot.line("design throughput", {0.0, t_end}, {r.inflow_rate, r.inflow_rate}, plot_colour::stream,
            true);
  if (!bt.empty())
    plot.line("out of the domain (0.1 s means)", bt, bq, plot_colour::receiving_belt);
  if (!lt.empty())
    plot.line("past the spoon lip (0.1 s means)", lt, lq, plot_colour::spoon);
  double top = r.inflow_rate;
  for (const double q : bq)
    top = std::max(top, q);
  for (const double q : lq)
    top = std::max(top, q);
  plot.line(r.steady ? "start of the steady window" : "start of the second half (NOT steady)",
            {r.window_start, r.window_start}, {0.0, 1.05 * top}, plot_colour::dem, true);
  plot.line("outflow over the window (slope of the mass out)", {r.window_start, t_end},
            {r.outflow_rate, r.outflow_rate}, plot_colour::conveyor);
  plot.note(r.window_start, 1.05 * top,
            r.steady ? fmt::format("steady from {:.2f} s", r.window_start)
                     : std::string("NOT steady: second half"));
  plot.x_from_zero();
  plot.y_from_zero();
  return plot.render();
}

/// The comparison of the along-belt landing speed, with both values; nothing without them.
const verification::Comparison* landing_comparison(const VerificationResult& r) {
  const verification::Comparison* c =
      verification::find_comparison(r, verification::landing_speed_quantity);
  return c && c->predicted && c->simulated ? c : nullptr;
}

/// The ore arriving on the receiving belt: the DEM's flux-weighted along-belt speed by distance
/// past the lip (each bin at its middle), the DEM's exit component v cos beta at the lip, and the
/// design's along-belt speed, which its fall keeps. Empty when no ore arrived.
std::string landing_svg(const VerificationResult& r) {
  SvgPlot plot("Ore arriving on the receiving belt: along-belt speed past the spoon lip",
               "distance past the lip [mm]", "along-belt speed [m/s]");
  const verification::Comparison* c = landing_comparison(r);
  if (r.landing_profile.empty() || c == nullptr)
    return plot.render();
  // Bins carrying under 2 % of the arriving flux are shown apart: their few particles
  // (scattered, bouncing) would otherwise draw the eye from where the ore lands.
  std::vector<double> x, v, x_few, v_few;
  for (const auto& b : r.landing_profile) {
    (b.flux_share >= 0.02 ? x : x_few).push_back(500.0 * (b.from + b.to));
    (b.flux_share >= 0.02 ? v : v_few).push_back(b.along);
  }
  // The level lines run over the footprint with ore in it and on to the design's landing point.
  const double end = std::max(1e3 * r.landing_profile.back().to, 1e3 * r.design_landing_distance);
  plot.line("design (its fall keeps v_x)", {0.0, end}, {*c->predicted, *c->predicted},
            plot_colour::stream, true);
  if (!x.empty()) {
    plot.line("DEM, flux-weighted per bin", x, v, plot_colour::dem);
    plot.markers("", x, v, plot_colour::dem);
  }
  if (!x_few.empty())
    plot.markers("DEM, bins under 2 % of the flux", x_few, v_few, plot_colour::dem + 10);
  const verification::Comparison* speed =
      verification::find_comparison(r, "exit speed at the spoon lip");
  const verification::Comparison* direction =
      verification::find_comparison(r, "exit direction below horizontal");
  if (speed && speed->simulated && direction && direction->simulated) {
    const double along =
        *speed->simulated * std::cos(*direction->simulated * std::numbers::pi / 180.0);
    plot.line("DEM exit at the lip, v cos beta", {0.0, end}, {along, along}, plot_colour::dem,
              true);
  }
  double low = *c->predicted;
  for (const auto& b : r.landing_profile)
    low = std::min(low, b.along);
  const double design_landing = 1e3 * r.design_landing_distance;
  plot.line("design landing point", {design_landing, design_landing}, {low, *c->predicted},
            plot_colour::conveyor, true);
  plot.x_from_zero();
  return plot.render(900, 560);
}

/// The stream in free flight from the discharge to the deflector: the design's lower, centroid
/// and upper paths against the DEM's 5 %, mean and 95 % heights at the stations.
std::string envelope_svg(const design::HeadChuteDesign& d, const VerificationResult& r) {
  SvgPlot plot("Stream envelope in free flight: design against DEM", "x [m]", "y [m]");
  plot.equal_aspect();
  double x_lo = std::numeric_limits<double>::infinity(), x_hi = -x_lo;
  for (const auto& st : r.stations) {
    x_lo = std::min(x_lo, st.x);
    x_hi = std::max(x_hi, st.x);
  }
  if (r.stations.empty())
    return plot.render();
  x_lo -= 0.3;
  x_hi += 0.3;
  const auto path = [&](const std::optional<design::Trajectory>& t, const std::string& name,
                        bool dashed) {
    if (!t)
      return;
    std::vector<double> x, y;
    for (const auto& s : t->stations) {
      if (!x.empty() && s.x < x.back())
        break; // the first pass only
      if (s.x >= x_lo && s.x <= x_hi) {
        x.push_back(s.x);
        y.push_back(s.y);
      }
    }
    if (!x.empty())
      plot.line(name, x, y, plot_colour::stream, dashed);
  };
  path(d.envelopes.centroid, "design centroid", false);
  path(d.envelopes.lower, "design lower and upper boundaries", true);
  path(d.envelopes.upper, "", true);
  std::vector<double> hx, hy;
  for (const auto& p : d.hood_outline())
    if (p.x >= x_lo && p.x <= x_hi) {
      hx.push_back(p.x);
      hy.push_back(p.y);
    }
  if (!hx.empty())
    plot.line(d.deflector_name(), hx, hy, plot_colour::deflector);
  std::vector<double> sx, lo, mid, hi;
  for (const auto& st : r.stations)
    if (st.sim_low && st.sim_mean && st.sim_high) {
      sx.push_back(st.x);
      lo.push_back(*st.sim_low);
      mid.push_back(*st.sim_mean);
      hi.push_back(*st.sim_high);
    }
  if (!sx.empty()) {
    plot.markers("DEM 5 % height", sx, lo, plot_colour::dem + 10);
    plot.markers("DEM mean height", sx, mid, plot_colour::dem);
    plot.markers("DEM 95 % height", sx, hi, plot_colour::dem + 20);
  }
  return plot.render(900, 600);
}

/// Side view of the particles at the end, by speed: where ore rests, crawls and flies.
std::string particles_svg(const design::HeadChuteDesign& d, const design::HeadChuteInput& in,
                          const VerificationResult& r, double rest_speed, double feed_belt_length,
                          std::vector<design::Point2> section,
                          const std::optional<std::pair<design::Point2, design::Point2>>& back) {
  SvgPlot plot(fmt::format("Side view of the DEM particles at t = {:.2f} s, by speed",
                           r.history.empty() ? 0.0 : r.history.back().t),
               "x [m]", "y [m]");
  plot.equal_aspect();
  const auto outline = [&](const std::vector<design::Point2>& points, const std::string& name,
                           int colour, bool dashed = false) {
    std::vector<double> x, y;
    for (const auto& p : points) {
      x.push_back(p.x);
      y.push_back(p.y);
    }
    plot.line(name, x, y, colour, dashed);
  };
  // Speed bands: at rest (the verdicts' rest speed), creeping, and three bands of moving ore.
  struct Band {
    double below;
    std::string name;
    int style;
  };
  const std::vector<Band> bands = {
      {rest_speed, fmt::format("at rest (< {:g} m/s)", rest_speed), 9},
      {1.0, "below 1 m/s", 6},
      {3.0, "1 to 3 m/s", 8},
      {5.0, "3 to 5 m/s", 5},
      {std::numeric_limits<double>::infinity(), "5 m/s and faster", plot_colour::dem}};
  std::vector<std::vector<double>> bx(bands.size()), by(bands.size());
  for (const auto& p : r.snapshot)
    for (std::size_t k = 0; k < bands.size(); ++k)
      if (p.speed < bands[k].below) {
        bx[k].push_back(p.x);
        by[k].push_back(p.y);
        break;
      }
  for (std::size_t k = 0; k < bands.size(); ++k)
    if (!bx[k].empty())
      plot.markers(bands[k].name, bx[k], by[k], bands[k].style);
  // The chute over the particles, so that its parts show where the ore is; the side walls'
  // outline (the chute's section) shows where ore outside it has escaped.
  if (!section.empty()) {
    section.push_back(section.front());
    outline(section, "side walls (the chute's section)", plot_colour::conveyor, true);
  }
  outline(d.hood_outline(), d.deflector_name(), plot_colour::deflector);
  outline(d.spoon_outline(), "spoon", plot_colour::spoon);
  if (back)
    outline({back->first, back->second}, "back plate", plot_colour::conveyor);
  const double R_s = in.pulley.R_h + in.pulley.t_belt;
  std::vector<design::Point2> pulley;
  for (int k = 0; k <= 72; ++k) {
    const double a = 2.0 * std::numbers::pi * k / 72.0;
    pulley.push_back({R_s * std::cos(a), R_s * std::sin(a)});
  }
  outline(pulley, "head pulley", plot_colour::conveyor);
  outline({{-feed_belt_length, R_s}, {0.0, R_s}}, "feed belt", plot_colour::conveyor);
  double x_min = 0.0, x_max = d.spoon.x_end + 1.0;
  for (const auto& p : r.snapshot) {
    x_min = std::min(x_min, p.x);
    x_max = std::max(x_max, p.x);
  }
  outline({{x_min, in.receiving.surface_y}, {x_max, in.receiving.surface_y}}, "receiving belt",
          plot_colour::receiving_belt);
  return plot.render(1100, 600);
}

std::string mass_svg(const VerificationResult& r) {
  SvgPlot plot("Mass inserted, out and held in the chute", "t [s]", "mass [kg]");
  std::vector<double> t, in, out, held;
  for (const auto& h : r.history) {
    t.push_back(h.t);
    in.push_back(h.mass_inserted);
    out.push_back(h.mass_out);
    held.push_back(h.mass_in_domain);
  }
  plot.line("inserted", t, in, 9);
  plot.line("out", t, out, plot_colour::receiving_belt);
  plot.line("in the domain", t, held, plot_colour::dem);
  // Each part in the drawing's colour (hood or plate, spoon); other parts in the colours left.
  int other = 0;
  const auto part_colour = [&](const std::string& part) {
    if (part == "hood" || part == "impact_plate")
      return plot_colour::deflector;
    if (part.rfind("spoon", 0) == 0)
      return plot_colour::spoon;
    constexpr std::array<int, 3> free_colours = {5, 6, 8};
    const int k = other++;
    return free_colours[static_cast<std::size_t>(k % 3)] + 10 * (k / 3);
  };
  for (std::size_t k = 0; k < r.parts.size(); ++k) {
    std::vector<double> m;
    for (const auto& h : r.history)
      m.push_back(h.retained[k]);
    plot.line("retained on " + r.parts[k].part, t, m, part_colour(r.parts[k].part), true);
  }
  plot.x_from_zero();
  plot.y_from_zero();
  return plot.render();
}

/// `chute verify` serial (comm null) or on every rank of `comm`: the design and meshing run on
/// every rank (milliseconds, identical), the DEM is domain-decomposed, the probes gather the
/// particles on rank 0, and rank 0 alone prints and writes. Input errors are collective.
/// The DEM materials' provenance, and a calibrated block carried from its spheres to the
/// verification's parcels by the rule it records (docs/calibration.md §6, §8).
void carry_over_materials(const CaseFile& c, const std::vector<dem::SizeClass>& sizes,
                          dem::SimulationSetup& setup, std::vector<std::string>& notes,
                          std::vector<std::string>& warnings) {
  if (!c.dem_calibration) {
    warnings.emplace_back(
        "the DEM materials are hand-set, not calibrated against this case's tests "
        "(chute calibrate writes a calibrated dem.materials block; "
        "docs/calibration.md §8)");
    return;
  }
  const CalibratedMaterials& cal = *c.dem_calibration;
  double mass = 0.0, weighted = 0.0;
  for (const dem::SizeClass& sc : sizes) {
    mass += sc.mass_fraction;
    weighted += sc.mass_fraction * 2.0 * sc.radius;
  }
  const double d = mass > 0.0 ? weighted / mass : cal.particle_diameter;
  const double scale = d / cal.particle_diameter;
  std::vector<std::string> caveats;
  setup.properties = dem::coarse_grained(setup.properties, setup.model, scale, cal.rule, &caveats);
  std::size_t met = 0;
  for (const auto& t : cal.targets)
    met += t.status == "met" ? 1U : 0U;
  notes.push_back(fmt::format(
      "DEM materials calibrated by chute calibrate on {} ({} at {:g} %, {:g} mm spheres; {} of "
      "{} targets met); carried to {:.3g} mm parcels (s = {:.3g}) by the {} rule",
      cal.source_case, cal.ore, 100 * cal.moisture_content.value_or(0.0),
      1e3 * cal.particle_diameter, met, cal.targets.size(), 1e3 * d, scale,
      dem::name_of(cal.rule)));
  if (!cal.all_targets_met) {
    // Which ones, by status: a verdict read against an ore whose draw-down or strength is out of
    // reach is read differently from one whose last angle missed by a degree.
    std::string which;
    for (const char* status : {"out of reach", "not met"}) {
      std::string names;
      for (const auto& t : cal.targets)
        if (t.status == status)
          names += (names.empty() ? "" : "; ") + t.name;
      if (!names.empty())
        which += fmt::format("{}{}: {}", which.empty() ? "" : "; ", status, names);
    }
    warnings.push_back(fmt::format("the calibrated DEM materials (calibrated on {}) did not "
                                   "meet every target: {} of {} met{}{} (the materials file's "
                                   "calibration block; docs/calibration.md §8)",
                                   cal.source_case, met, cal.targets.size(),
                                   which.empty() ? "" : "; ", which));
  }
  for (const std::string& w : caveats)
    warnings.push_back("coarse graining: " + w);
}

/// Each prediction beside the DEM's measurement and how it was measured.
Table comparison_table(const VerificationResult& r) {
  Table compare("comparison", "Design prediction against the DEM",
                {Column("quantity", "quantity"), Column("unit", "unit"),
                 Column("predicted", "predicted", std::nullopt, "", Provenance::derived),
                 Column("simulated", "DEM", std::nullopt, "", Provenance::derived),
                 Column("note", "how measured")});
  for (const auto& q : r.comparisons)
    compare.add_row(
        {q.quantity, q.unit, number_or_empty(q.predicted), number_or_empty(q.simulated), q.note});
  return compare;
}

/// Retained mass, deposit, growth and verdict per liner part.
Table parts_table(const VerificationResult& r) {
  Table parts(
      "parts", "Build-up per liner part (DEM)",
      {Column("part", "part"),
       Column("retained_mass", "retained", units::Dimension::mass, "kg", Provenance::derived),
       Column("thickness", "deposit", units::Dimension::length, "mm", Provenance::derived),
       Column("growth_rate", "growth [kg/s]", std::nullopt, "", Provenance::derived),
       Column("verdict", "verdict")});
  for (const auto& p : r.parts)
    parts.add_row({p.part, p.retained_mass, p.thickness, p.growth_rate, p.verdict});
  return parts;
}

/// The free flight: the design's envelope against the DEM's heights at the stations.
Table envelope_table(const VerificationResult& r) {
  Table stations(
      "envelope", "Stream envelope in free flight: height y at x",
      {Column("x", "x", units::Dimension::length, "m", Provenance::standard),
       Column("lower", "design lower", units::Dimension::length, "m", Provenance::standard),
       Column("sim_low", "DEM 5 %", units::Dimension::length, "m", Provenance::derived),
       Column("centroid", "design centroid", units::Dimension::length, "m", Provenance::standard),
       Column("sim_mean", "DEM mean", units::Dimension::length, "m", Provenance::derived),
       Column("upper", "design upper", units::Dimension::length, "m", Provenance::standard),
       Column("sim_high", "DEM 95 %", units::Dimension::length, "m", Provenance::derived)});
  for (const auto& st : r.stations)
    stations.add_row({st.x, number_or_empty(st.lower), number_or_empty(st.sim_low),
                      number_or_empty(st.centroid), number_or_empty(st.sim_mean),
                      number_or_empty(st.upper), number_or_empty(st.sim_high)});
  return stations;
}

Table liner_loads_table(const std::vector<verification::PartLoads>& part_loads,
                        const design::HeadChuteDesign& d) {
  // Liner loads per part over the second half (pressure, shear, slip and the Archard indicator as
  // cell data in liner_loads.vtp): area-weighted percentiles over the loaded triangles, and the
  // design's peak stream pressure on hood and spoon beside them.
  const auto kpa = [](const char* key, const char* title) {
    return Column(key, title, units::Dimension::stress, "kPa", Provenance::derived);
  };
  Table liner_loads(
      "liner_loads",
      "Pressure and shear on the liners over the second half (DEM), percentiles over "
      "the loaded triangles by area",
      {Column("part", "part"), kpa("mean_pressure", "mean pressure"), kpa("pressure_p50", "p50"),
       kpa("pressure_p95", "p95"), kpa("pressure_p99", "p99"), kpa("max_pressure", "max"),
       kpa("shear_p50", "shear p50"), kpa("shear_p95", "shear p95"), kpa("shear_p99", "shear p99"),
       Column("archard_p99", "p v_slip p99 [W/m2]", std::nullopt, "", Provenance::derived),
       kpa("design_pressure", "design peak")});
  for (const auto& pl : part_loads) {
    const bool liner = pl.part == d.deflector_part() || pl.part == "spoon";
    const bool loaded = pl.loaded_area > 0.0;
    const auto or_empty = [&](double x) { return loaded ? Cell(x) : Cell(std::monostate{}); };
    liner_loads.add_row({pl.part, or_empty(pl.mean_pressure), or_empty(pl.pressure_p50),
                         or_empty(pl.pressure_p95), or_empty(pl.pressure_p99), pl.max_pressure,
                         or_empty(pl.shear_p50), or_empty(pl.shear_p95), or_empty(pl.shear_p99),
                         or_empty(pl.archard_p99),
                         liner ? Cell(d.max_pressure) : Cell(std::monostate{})});
  }
  return liner_loads;
}

/// The DEM's wall friction on the deflector and the spoon against the wall yield locus the
/// design slides its stream on (docs/verification.md "Wall friction in the run"), by pressure
/// band and overall, with a line for each part whose wall drags by more than the agreement band
/// off the locus.
struct WallFrictionReport {
  Table table;
  std::vector<std::string> lines;
};

WallFrictionReport wall_friction_report(const std::vector<dem::MeshWall>& walls,
                                        const verification::TriangleLoads& loads,
                                        const design::HeadChuteDesign& d,
                                        const design::HeadChuteInput& in, double band_percent) {
  const auto ratio = [](const char* key, const char* title) {
    return Column(key, title, std::nullopt, "", Provenance::derived);
  };
  WallFrictionReport out{
      Table("wall_friction",
            fmt::format("Wall friction in the run (DEM, second half) against the design's wall "
                        "yield locus tau_w = {:.0f} Pa + p x {:.3f} at the same pressures",
                        in.liner.tau_wa, in.liner.mu_w),
            {Column("part", "part"), Column("band", "pressure band"),
             Column("area", "loaded area", units::Dimension::area, "m^2", Provenance::derived),
             Column("mean_pressure", "mean pressure", units::Dimension::stress, "kPa",
                    Provenance::derived),
             ratio("dem_ratio", "DEM tau / p"), ratio("locus_ratio", "locus tau_w / p"),
             Column("excess", "DEM against locus", units::Dimension::fraction, "%",
                    Provenance::derived)}),
      {}};
  const verification::WallLocus locus{in.liner.mu_w, in.liner.tau_wa};
  const auto band_label = [](const verification::WallFrictionBand& b) {
    return std::isfinite(b.p_high) ? fmt::format("{:g}-{:g} kPa", b.p_low / 1e3, b.p_high / 1e3)
                                   : fmt::format("above {:g} kPa", b.p_low / 1e3);
  };
  for (const std::string& part : {std::string(d.deflector_part()), std::string("spoon")}) {
    const auto f = verification::wall_friction(walls, loads, part, locus);
    if (!f)
      continue;
    for (const verification::WallFrictionBand& b : f->bands)
      out.table.add_row({part, band_label(b), b.area, b.mean_pressure, b.dem_ratio, b.locus_ratio,
                         b.dem_ratio / b.locus_ratio - 1.0});
    out.table.add_row({part, std::string("all"), f->loaded_area, Cell(std::monostate{}),
                       Cell(std::monostate{}), Cell(std::monostate{}), f->excess});
    if (std::abs(f->excess) * 100.0 <= band_percent)
      continue;
    // The bands that carry a quarter or more of the locus's shear force on the part (the drag
    // the stream feels), each with its share and its own excess.
    const auto locus_force = [](const verification::WallFrictionBand& b) {
      return b.locus_ratio * b.mean_pressure * b.area;
    };
    double total = 0.0;
    for (const verification::WallFrictionBand& b : f->bands)
      total += locus_force(b);
    std::string where;
    for (const verification::WallFrictionBand& b : f->bands)
      if (locus_force(b) >= 0.25 * total)
        where += fmt::format("{}{}, {:.0f} % of the shear, {:+.0f} %", where.empty() ? "" : "; ",
                             band_label(b), 100.0 * locus_force(b) / total,
                             100.0 * (b.dem_ratio / b.locus_ratio - 1.0));
    out.lines.push_back(fmt::format(
        "wall friction: the DEM's wall on the {} carries {:.0f} % {} shear than the design's wall "
        "yield locus (tau_wa {:.0f} Pa, tan phi_w {:.3f}) at the pressures of the run ({}); the "
        "DEM stream there is slowed {} than the design's by its material, whatever the flow "
        "model: set its speeds against this before reading them as the design's error",
        part, 100.0 * std::abs(f->excess), f->excess > 0.0 ? "MORE" : "LESS", in.liner.tau_wa,
        in.liner.mu_w, where, f->excess > 0.0 ? "more" : "less"));
  }
  return out;
}

Table agreement_table(const VerificationResult& r) {
  // The agreement (docs/verification.md "Agreement"): each prediction's deviation from the DEM
  // over the steady window, its band and judgement; the headline heads the summary.
  Table agreement("agreement",
                  "Agreement of the analytic design with the DEM (over the steady window)",
                  {Column("quantity", "quantity"), Column("unit", "unit"),
                   Column("predicted", "design", std::nullopt, "", Provenance::derived),
                   Column("simulated", "DEM", std::nullopt, "", Provenance::derived),
                   Column("deviation", "deviation [%]", std::nullopt, "", Provenance::derived),
                   Column("band", "band +- [%]", std::nullopt, "", Provenance::derived),
                   Column("judgement", "judgement"), Column("basis", "% of"),
                   Column("reason", "not judged because")});
  for (const auto& a : r.agreement.items)
    agreement.add_row({a.quantity, a.unit, number_or_empty(a.predicted),
                       number_or_empty(a.simulated), number_or_empty(a.deviation), a.band,
                       std::string(verification::name_of(a.judgement)), a.basis, a.reason});
  return agreement;
}

/// The landing footprint: how far past the lip the ore arrives on the receiving belt and at what
/// along-belt speed, beside the design's, which its fall from the lip keeps.
Table landing_table(const VerificationResult& r) {
  Table landing(
      "landing", "Ore arriving on the receiving belt by distance past the spoon lip (DEM)",
      {Column("from", "from", units::Dimension::length, "mm", Provenance::derived),
       Column("to", "to", units::Dimension::length, "mm", Provenance::derived),
       Column("flux_share", "share of the arriving flux", std::nullopt, "", Provenance::derived),
       Column("along", "DEM along-belt speed", units::Dimension::velocity, "m/s",
              Provenance::derived),
       Column("design", "design along-belt speed", units::Dimension::velocity, "m/s",
              Provenance::standard)});
  // The profile exists only where ore arrived, and then the landing speed is compared.
  const verification::Comparison* c = landing_comparison(r);
  if (c == nullptr)
    return landing;
  for (const auto& b : r.landing_profile)
    landing.add_row({b.from, b.to, b.flux_share, b.along, *c->predicted});
  return landing;
}

/// Why the landing speed differs, when the footprint shows it (verification::landing_slowdown).
std::optional<std::string> landing_line(const VerificationResult& r) {
  const auto s = verification::landing_slowdown(r);
  if (!s)
    return std::nullopt;
  const auto pct = [&](double v) { return 100.0 * (v / s->design_along - 1.0); };
  return fmt::format(
      "landing: the ore arriving within {:.0f} mm of the lip runs at {:.2f} m/s along the belt "
      "({:+.1f} % of the design's {:.2f} m/s), the whole footprint's at {:.2f} m/s ({:+.1f} %): "
      "the stream slows before its centre reaches the burden (design landing {:.0f} mm past the "
      "lip), where its leading ore lands on the ore laid before it; the design's fall keeps v_x "
      "(docs/verification.md \"Where the landing speed is lost\")",
      1e3 * s->near_to, s->near_along, pct(s->near_along), s->design_along, s->footprint_along,
      pct(s->footprint_along), 1e3 * s->design_landing_distance);
}

/// The falling stream against gravity and against what the ore's tensile strength allows.
std::optional<std::string> falling_line(const VerificationResult& r) {
  if (!r.falling_stream)
    return std::nullopt;
  const verification::FallingStream& f = *r.falling_stream;
  std::string line = fmt::format(
      "falling stream: between y = {:.2f} and {:.2f} m the DEM's stream gains speed at {:.3f} g "
      "({} tracked pairs), {:.2f} m/s short of a ballistic fall over its {:.3f} s there (the "
      "design's fall is ballistic)",
      f.y_top, f.y_bottom, f.share_of_g, f.measured.pairs, f.speed_loss, f.band_time);
  if (f.loss_at_tensile_bound) {
    line += fmt::format(
        "; held back by nothing but the ore's tensile strength (at most C / tan phi_t = {:.2f} "
        "kPa, design.build_up's locus) a stream entering at {:.2f} m/s loses at most {:.2f} m/s",
        1e-3 * *f.tensile_strength, f.entry_speed, *f.loss_at_tensile_bound);
    line += f.held_beyond_strength()
                ? ": the DEM ore holds its falling stream back harder than the ore can, and the "
                  "speeds downstream carry that (docs/verification.md \"The falling stream\")"
                : ": within what the ore's strength allows";
  }
  return line;
}

/// Inserted = delivered + retained per part + in the stream + spilled + carried back, at the
/// end, with the residual.
Table mass_balance_table(const VerificationResult& r) {
  Table balance("mass_balance", "Mass balance at the end of the run (DEM)",
                {Column("class", "class"),
                 Column("mass", "mass", units::Dimension::mass, "kg", Provenance::derived),
                 Column("share", "share of inserted", std::nullopt, "", Provenance::derived)});
  if (!r.history.empty()) {
    const auto& last = r.history.back();
    const double in = last.mass_inserted > 0.0 ? last.mass_inserted : 1.0;
    const auto row = [&](const std::string& name, double m) { balance.add_row({name, m, m / in}); };
    row("inserted", last.mass_inserted);
    row("delivered (left the domain)", last.delivered);
    for (std::size_t k = 0; k < r.parts.size(); ++k)
      row("retained on " + r.parts[k].part, last.retained[k]);
    row("in the stream (moving, on the belts)", last.in_stream);
    row("spilled", last.spilled);
    row("carried back", last.carried_back);
    row("residual", last.balance_residual());
  }
  return balance;
}

/// The findings (blockage, spills, steady state, agreement, mass balance): a table row each, and
/// the lines the text report and the warnings give.
struct Findings {
  Table table;
  std::vector<std::string> lines;
};

Findings findings_of(const VerificationResult& r, double blockage_fill_fraction) {
  Findings out{Table("findings", "Findings (DEM)",
                     {Column("finding", "finding"), Column("place", "where"),
                      Column("mass", "mass", units::Dimension::mass, "kg", Provenance::derived),
                      Column("time", "from", units::Dimension::time, "s", Provenance::derived),
                      Column("note", "note")}),
               {}};
  const std::string held_where =
      r.blockage_place.empty()
          ? std::string("no liner part holds ore at rest: the hold-up is in the moving stream")
          : fmt::format("most retained mass on the {} ({:.1f} kg)", r.blockage_place,
                        r.blockage_place_mass);
  if (r.blocked) {
    const std::string how =
        r.blockage_cause == "fill level"
            ? fmt::format("ore at rest fills {:.0f} % of the chute (verify.blockage_fill_fraction)",
                          100.0 * blockage_fill_fraction)
            : std::string("the outflow stays below half the inflow while the hold-up grows");
    out.lines.push_back(fmt::format("the chute BLOCKS from t = {:.2f} s: {}; {}", *r.blockage_time,
                                    how, held_where));
    out.table.add_row({std::string("blocks"),
                       r.blockage_place.empty() ? std::string("the stream") : r.blockage_place,
                       r.blockage_place_mass, *r.blockage_time, how});
  } else
    out.table.add_row({std::string("does not block"), std::string("-"), Cell(std::monostate{}),
                       Cell(std::monostate{}),
                       fmt::format("peak fill level {:.1f} %", 100.0 * r.peak_fill)});
  for (const auto& sp : r.spills) {
    out.lines.push_back(fmt::format("the chute SPILLS {} : {:.1f} kg ({} particles) from "
                                    "t = {:.2f} s",
                                    sp.place, sp.mass, sp.particles, sp.first_time));
    out.table.add_row({std::string("spills"), sp.place, sp.mass, sp.first_time,
                       fmt::format("{} particles left the chute's envelope here", sp.particles)});
  }
  out.table.add_row({std::string(r.steady ? "steady" : "not steady"), std::string("-"),
                     Cell(std::monostate{}),
                     r.steady ? Cell(r.steady_from) : Cell(std::monostate{}), r.steady_note});
  out.lines.push_back(r.steady_note);
  out.lines.insert(out.lines.begin(), r.agreement.headline);
  out.table.add_row({std::string(r.agreement.judged ? "agreement" : "agreement not judged"),
                     std::string("-"), Cell(std::monostate{}), Cell(std::monostate{}),
                     r.agreement.headline});
  if (!r.history.empty()) {
    const auto& last = r.history.back();
    out.table.add_row({std::string("mass balance"), std::string("-"), last.balance_residual(),
                       last.t,
                       std::string("inserted - (delivered + retained + in the stream + spilled + "
                                   "carried back) at the end")});
  }
  return out;
}

/// The critical angle by DEM (issue 22 item 7): the plate rig with the calibrated ore on the
/// design's liner, at the calibration's sphere size, around the design's critical angle. Nothing
/// without a calibration, a liner-angle study or an analytic angle to hold it against.
struct CriticalAngleByDem {
  Table table;
  std::string line;
  nlohmann::json json;
};

/// The DEM bracket in words: "between A and B deg" or why there is none.
std::string dem_bracket(const verification::DemCriticalAngle& ca) {
  const double deg = 180.0 / std::numbers::pi;
  return ca.first_clean && ca.last_retaining
             ? fmt::format("between {:.1f} and {:.1f} deg", *ca.last_retaining * deg,
                           *ca.first_clean * deg)
             : std::string("no bracket in the range tested");
}

/// A wall restitution for the plate rig's sensitivity run: wet ore barely rebounds, and the rig
/// accepts e > 0.05.
constexpr double low_wall_restitution = 0.1;

std::optional<CriticalAngleByDem> critical_angle_by_dem(const CaseFile& c, const DesignContext& ctx,
                                                        const std::string& species) {
  if (!(c.dem_calibration && c.liner_angle && ctx.input.liner.critical_angle > 0.0))
    return std::nullopt;
  verification::DemCriticalAngleInput ci;
  const dem::ContactProperties& props = c.dem->properties;
  std::size_t ore_species = 0, liner_species = 0;
  for (std::size_t i = 0; i < props.species.size(); ++i) {
    if (props.species[i].name == species)
      ore_species = i;
    if (props.species[i].name == ctx.liner)
      liner_species = i;
  }
  ci.materials = dem::rigs::materials_of(*c.dem, ore_species, liner_species);
  ci.particle_radius = 0.5 * c.dem_calibration->particle_diameter;
  ci.impact_velocity = c.liner_angle->impact_velocity;
  ci.analytic_angle = ctx.input.liner.critical_angle;
  // A striking sphere sticks or rebounds by the pair's restitution (docs/calibration.md §8): when
  // no residual-mass target on this liner fixed the pair, the rig runs again at a low one, so the
  // report shows how much of the DEM's angle rests on that uncalibrated value.
  const std::string plate_target = calibration::residual_mass_target_prefix(ctx.liner);
  const bool restitution_calibrated =
      std::any_of(c.dem_calibration->targets.begin(), c.dem_calibration->targets.end(),
                  [&](const auto& t) { return t.name.rfind(plate_target, 0) == 0; });
  const double e_pw = ci.materials.particle_wall.restitution;
  const bool sensitivity = !restitution_calibrated && e_pw > low_wall_restitution + 1e-9;
  std::cerr << fmt::format(
      "verify: the critical angle by DEM (plate rig, 7 angles{})\n",
      sensitivity ? fmt::format(", and again at e_pw = {:g}", low_wall_restitution) : "");
  const verification::DemCriticalAngle ca = verification::dem_critical_angle(ci);
  std::optional<verification::DemCriticalAngle> low;
  if (sensitivity) {
    verification::DemCriticalAngleInput lo = ci;
    lo.materials.particle_wall.restitution = low_wall_restitution;
    low = verification::dem_critical_angle(lo);
  }
  std::vector<Column> cols{columns::angle("plate_angle", "beta", Provenance::derived),
                           Column("retained", "m_1/A_ws", units::Dimension::areal_density, "kg/m^2",
                                  Provenance::derived),
                           columns::text("state", "plate")};
  if (low) {
    cols.emplace_back("retained_low_restitution", fmt::format("at e_pw {:g}", low_wall_restitution),
                      units::Dimension::areal_density, "kg/m^2", Provenance::derived);
    cols.push_back(columns::text("state_low_restitution", "plate"));
  }
  CriticalAngleByDem out{Table("dem_critical_angle",
                               low ? fmt::format("The critical liner angle by DEM: the plate rig "
                                                 "around the design's angle, at the pair's "
                                                 "restitution {:g} and at {:g}",
                                                 e_pw, low_wall_restitution)
                                   : std::string("The critical liner angle by DEM: the plate rig "
                                                 "around the design's angle"),
                               cols),
                         {},
                         {}};
  const auto state = [](const verification::DemCriticalAngle& a, std::size_t k) {
    return a.points[k].retained_mass_per_area <= a.clean_limit ? "clean" : "keeps ore";
  };
  for (std::size_t k = 0; k < ca.points.size(); ++k) {
    std::vector<Cell> row{ca.points[k].plate_angle, ca.points[k].retained_mass_per_area,
                          std::string(state(ca, k))};
    if (low) {
      row.emplace_back(low->points[k].retained_mass_per_area);
      row.emplace_back(std::string(state(*low, k)));
    }
    out.table.add_row(row);
  }
  const double deg = 180.0 / std::numbers::pi;
  out.line = fmt::format(
      "critical angle on {}: design {:.1f} deg; DEM {}; {}{}", ctx.liner, ci.analytic_angle * deg,
      dem_bracket(ca), ca.verdict,
      ca.disagreement > 0.0 ? fmt::format(" (by {:.1f} deg)", ca.disagreement * deg) : "");
  if (low)
    out.line += fmt::format(
        "; no residual-mass test fixed the pair's wall restitution ({:g}), which decides whether "
        "a striking sphere sticks: at {:g} the DEM is {}, {}",
        e_pw, low_wall_restitution, dem_bracket(*low), low->verdict);
  const auto angle = [](const std::optional<double>& a) {
    return a ? nlohmann::json(*a) : nlohmann::json();
  };
  out.json = {{"liner", ctx.liner},
              {"design_angle_rad", ci.analytic_angle},
              {"dem_last_retaining_rad", angle(ca.last_retaining)},
              {"dem_first_clean_rad", angle(ca.first_clean)},
              {"verdict", ca.verdict},
              {"disagreement_rad", ca.disagreement},
              {"wall_restitution", e_pw},
              {"wall_restitution_calibrated", restitution_calibrated},
              {"summary", out.line}};
  if (low)
    out.json["at_low_wall_restitution"] = {{"wall_restitution", low_wall_restitution},
                                           {"dem_last_retaining_rad", angle(low->last_retaining)},
                                           {"dem_first_clean_rad", angle(low->first_clean)},
                                           {"verdict", low->verdict},
                                           {"disagreement_rad", low->disagreement}};
  return out;
}

/// What a verification run was, for its report: the settings the resolution rule left, its
/// figures and the run's own.
struct RunFacts {
  bool quick = false;
  bool sizes_from_rule = false;
  bool quick_caps = false; ///< --quick's particle-count cap applied
  double particle_cap = 0.0;
  const char* particle_cap_key = "";
  verification::HoldUp hold_up;
  verification::Resolution resolution;
  double end_time = 0.0;
  double flow_scale = 1.0; ///< b_s / w of a slice, else 1
  double inflow = 0.0;     ///< the DEM's inflow [kg/s]
  double mean_d = 0.0;     ///< mass-weighted mean particle diameter [m]
  double run_particles = 0.0;
  double time_step = 0.0;
  std::string contact_law;
  std::string slice_line;
  std::size_t particles_at_end = 0;
  double wall_seconds = 0.0, particle_steps_per_second = 0.0;
  double inflow_height = 0.0, inflow_width = 0.0, inflow_solid_fraction = 0.0;
};

/// The resolution rule's verdict on the run's particle size (docs/verification.md "Resolution").
std::string resolution_note_of(const RunFacts& f, const VerifySection& v,
                               const design::HeadChuteDesign& d, double particles_across_lip) {
  const std::string rule_asks = fmt::format(
      "the resolution rule asks for at least {:g} particles across the design's {:.1f} mm stream "
      "at the spoon lip: {:.1f} mm spheres, about {:.3g} particles in the domain",
      v.particles_across, 1e3 * d.exit_thickness, 1e3 * f.resolution.rule_diameter,
      f.resolution.rule_particles);
  if (f.sizes_from_rule)
    return f.resolution.capped
               ? fmt::format("particle size from the resolution rule CAPPED: {}; {} = {:g} "
                             "allows {:.1f} mm, {:.2g} particles across (the thickness is not "
                             "judged)",
                             rule_asks, f.particle_cap_key, f.particle_cap,
                             1e3 * f.resolution.diameter, f.resolution.achieved_across)
               : fmt::format("particle size from the resolution rule: {}", rule_asks);
  return particles_across_lip >= v.particles_across
             ? fmt::format("verify.sizes resolve the stream: {:.2g} particles across the design's "
                           "{:.1f} mm at the spoon lip (the rule: at least {:g})",
                           particles_across_lip, 1e3 * d.exit_thickness, v.particles_across)
             : fmt::format("verify.sizes do NOT resolve the stream: {:.2g} particles across the "
                           "design's {:.1f} mm at the spoon lip; {} (the thickness is not judged)",
                           particles_across_lip, 1e3 * d.exit_thickness, rule_asks);
}

/// The DEM run as it ran: time, slice, mesh, particles, the resolution rule's figures and the
/// estimated cost beside the particles at the end, the contact law and the time step.
Table run_table(const RunFacts& f, const VerifySection& v, const VerifySection& given,
                const design::HeadChuteDesign& d, const geometry::HeadChuteMeshOptions& mo,
                const VerificationResult& r) {
  Table run_inputs("dem_run", "The DEM run",
                   {Column("quantity", "quantity"), Column("value", "value"),
                    Column("unit", "unit"), Column("provenance", "provenance")});
  run_inputs.add_row({std::string("simulated time"), fmt::format("{:.4g}", f.end_time),
                      std::string("s"), std::string("INPUT")});
  if (v.slice_width) {
    run_inputs.add_row({std::string("periodic slice width (verify.slice_width)"),
                        fmt::format("{:.4g}", *v.slice_width), std::string("m"),
                        std::string("INPUT")});
    run_inputs.add_row({std::string("the design's stream width b_s on hood and spoon"),
                        fmt::format("{:.4g}", d.stream.b_s), std::string("m"), std::string("DER")});
    run_inputs.add_row({std::string("mass flow into the slice (design x w / b_s)"),
                        fmt::format("{:.4g}", f.inflow), std::string("kg/s"), std::string("DER")});
  }
  run_inputs.add_row({std::string("mesh edge length"),
                      fmt::format("{:.4g}", 1e3 * mo.target_edge_length), std::string("mm"),
                      std::string(v.mesh_edge_length ? "INPUT" : "DER")});
  run_inputs.add_row(
      {std::string("inflow onto the feed belt (verify.inflow)"),
       std::string(v.packed_inflow ? "packed" : "loose"), std::string("-"),
       std::string(given.packed_inflow == VerifySection{}.packed_inflow ? "DER" : "INPUT")});
  run_inputs.add_row({std::string("inflow height over the belt"),
                      fmt::format("{:.4g}", 1e3 * f.inflow_height), std::string("mm"),
                      std::string("DER")});
  run_inputs.add_row({std::string("the design's burden height h_b (rectangular equivalent)"),
                      fmt::format("{:.4g}", 1e3 * d.discharge.burden.h_b), std::string("mm"),
                      std::string("DER")});
  run_inputs.add_row({std::string("inflow width"), fmt::format("{:.4g}", 1e3 * f.inflow_width),
                      std::string("mm"), std::string("DER")});
  run_inputs.add_row({std::string("inflow solid fraction as inserted"),
                      fmt::format("{:.3f}", f.inflow_solid_fraction), std::string("-"),
                      std::string("DER")});
  run_inputs.add_row(
      {std::string("particle species"), v.species, std::string("-"), std::string("INPUT")});
  for (const auto& sc : v.sizes)
    run_inputs.add_row({std::string("particle radius"), fmt::format("{:.4g}", 1e3 * sc.radius),
                        std::string("mm"), std::string(f.sizes_from_rule ? "DER" : "INPUT")});
  // The resolution (docs/verification.md "Resolution"): the rule, what it asks for, and what the
  // run has, with the particle-count estimate beside the count the DEM ended with.
  const auto row = [&](std::string q, double value, const char* unit, const char* tag) {
    run_inputs.add_row(
        {std::move(q), fmt::format("{:.4g}", value), std::string(unit), std::string(tag)});
  };
  row("design stream thickness at the spoon lip", 1e3 * d.exit_thickness, "mm", "DER");
  row(fmt::format("particles across it (the rule: at least {:g})", v.particles_across),
      r.particles_across_lip, "-", "DER");
  if (r.dem_particles_across_lip)
    row("particles across the DEM's stream at the lip (its thickness from the flux)",
        *r.dem_particles_across_lip, "-", "DER");
  row("diameter the rule asks for (thickness / N)", 1e3 * f.resolution.rule_diameter, "mm", "DER");
  row(v.slice_width ? "estimated ore in the slice at steady flow"
                    : "estimated ore in the domain at steady flow",
      f.hold_up.mass, "kg", "DER");
  row("estimated particles at the rule's diameter", f.resolution.rule_particles, "-", "DER");
  if (f.quick_caps)
    row("particle-count cap for the default size with --quick (verify.quick_max_particles)",
        v.quick_max_particles, "-",
        given.quick_max_particles == verification::VerifySettings{}.quick_max_particles ? "DER"
                                                                                        : "INPUT");
  else
    row("particle-count cap for the default size (verify.max_particles)", v.max_particles, "-",
        given.max_particles == verification::VerifySettings{}.max_particles ? "DER" : "INPUT");
  row("estimated particles at this run's mean diameter", f.run_particles, "-", "DER");
  row("estimated particle-steps of this run (particles x T / dt)",
      f.run_particles * f.end_time / f.time_step, "-", "DER");
  row("particles in the domain at the end (DEM)", static_cast<double>(f.particles_at_end), "-",
      "DER");
  run_inputs.add_row(
      {std::string("contact law"), f.contact_law, std::string("-"), std::string("INPUT")});
  run_inputs.add_row({std::string("time step"), fmt::format("{:.4g}", f.time_step),
                      std::string("s"), std::string("DER")});
  return run_inputs;
}

/// verify.json's own part (docs/json.md): the agreement, the resolution, the slice, verdicts,
/// spills, the mass balance, blockage and steady state, the run's performance.
nlohmann::json verify_json(const RunFacts& f, const VerifySection& v,
                           const design::HeadChuteDesign& d,
                           const design::HeadChuteDesign& compared, const VerificationResult& r,
                           const std::string& resolution_note) {
  nlohmann::json verdicts = nlohmann::json::object();
  for (const auto& p : r.parts)
    verdicts[p.part] = p.verdict;
  nlohmann::json spills = nlohmann::json::array();
  for (const auto& sp : r.spills)
    spills.push_back({{"place", sp.place},
                      {"mass_kg", sp.mass},
                      {"particles", sp.particles},
                      {"first_time_s", sp.first_time}});
  nlohmann::json mass_balance = nlohmann::json::object();
  if (!r.history.empty()) {
    const auto& last = r.history.back();
    nlohmann::json retained = nlohmann::json::object();
    for (std::size_t k = 0; k < r.parts.size(); ++k)
      retained[r.parts[k].part] = last.retained[k];
    mass_balance = {{"inserted_kg", last.mass_inserted},
                    {"delivered_kg", last.delivered},
                    {"retained_kg", retained},
                    {"in_stream_kg", last.in_stream},
                    {"spilled_kg", last.spilled},
                    {"carried_back_kg", last.carried_back},
                    {"residual_kg", last.balance_residual()}};
  }
  nlohmann::json judged = nlohmann::json::array();
  const auto or_null = [](const std::optional<double>& x) {
    return x ? nlohmann::json(*x) : nlohmann::json();
  };
  for (const auto& a : r.agreement.items) {
    // In SI, as every JSON number (docs/json.md); the display unit stays beside it.
    const auto si = si_conversion(a.unit);
    const double factor = si ? si->to_si : 1.0;
    const auto in_si = [&](const std::optional<double>& x) {
      return x ? nlohmann::json(*x * factor) : nlohmann::json();
    };
    judged.push_back({{"key", machine_key(a.quantity)},
                      {"quantity", a.quantity},
                      {"unit", si ? si->si_symbol : a.unit},
                      {"display_unit", a.unit},
                      {"predicted", in_si(a.predicted)},
                      {"simulated", in_si(a.simulated)},
                      {"deviation_percent", or_null(a.deviation)},
                      {"band_percent", a.band},
                      {"judgement", verification::name_of(a.judgement)},
                      {"basis", a.basis},
                      {"reason", a.reason}});
  }
  return {
      {"agreement",
       {{"headline", r.agreement.headline},
        {"judged", r.agreement.judged},
        {"quantities", judged}}},
      {"resolution",
       {{"particles_across_rule", v.particles_across},
        {"particles_across_lip", r.particles_across_lip},
        {"dem_particles_across_lip", r.dem_particles_across_lip
                                         ? nlohmann::json(*r.dem_particles_across_lip)
                                         : nlohmann::json()},
        {"design_thickness_m", d.exit_thickness},
        {"rule_diameter_m", f.resolution.rule_diameter},
        {"rule_particles", f.resolution.rule_particles},
        {"max_particles", f.particle_cap},
        {"max_particles_key", f.particle_cap_key},
        {"sizes_from_rule", f.sizes_from_rule},
        {"capped", f.sizes_from_rule && f.resolution.capped},
        {"mean_diameter_m", f.mean_d},
        {"estimated_hold_up_kg", f.hold_up.mass},
        {"estimated_particles", f.run_particles},
        {"particles_at_end", f.particles_at_end},
        {"note", resolution_note}}},
      {"inflow",
       {{"packing", v.packed_inflow ? "packed" : "loose"},
        {"height_m", f.inflow_height},
        {"width_m", f.inflow_width},
        {"solid_fraction", f.inflow_solid_fraction},
        {"design_burden_height_m", d.discharge.burden.h_b}}},
      {"slice", v.slice_width
                    ? nlohmann::json{{"width_m", *v.slice_width},
                                     {"design_stream_width_m", d.stream.b_s},
                                     {"flow_scale", f.flow_scale},
                                     {"dem_inflow_kg_per_s", f.inflow},
                                     {"dem_outflow_kg_per_s", r.outflow_rate},
                                     {"outflow_full_width_kg_per_s", f.flow_scale * r.outflow_rate},
                                     {"design_exit_speed_as_slice_m_per_s", compared.exit_speed},
                                     {"design_slice_burden_depth_m", compared.discharge.burden.h_b},
                                     {"design_exit_speed_m_per_s", d.exit_speed},
                                     {"note", f.slice_line}}
                    : nlohmann::json()},
      {"verdicts", verdicts},
      {"spills", spills},
      {"mass_balance", mass_balance},
      {"blocked", r.blocked},
      {"blockage_cause", r.blockage_cause},
      {"blockage_place", r.blockage_place},
      {"steady", r.steady},
      {"steady_from_s", r.steady ? nlohmann::json(r.steady_from) : nlohmann::json()},
      {"averaging_window_start_s", r.window_start},
      {"smoke_run", f.quick},
      {"peak_fill_fraction", r.peak_fill},
      {"performance",
       {{"wall_time_s", f.wall_seconds},
        {"particle_steps_per_second", f.particle_steps_per_second}}}};
}

int run_verify_on(const CommonOptions& options, bool quick, const std::string& liggghts_dir,
                  SourceMap& source, const dem::parallel::Communicator* comm) {
  const bool root = comm == nullptr || comm->rank() == 0;
  const auto on_every_rank = [&](const auto& f) {
    if (comm == nullptr)
      f();
    else
      comm->collective(f);
  };
  std::optional<CaseFile> read;
  on_every_rank([&] {
    read.emplace(read_case_file(options.case_file, source));
    require_material(*read);
    if (!read->verify)
      throw InputError("verify", "is missing (chute verify needs the DEM particle species and "
                                 "sizes of the stream: verify.species, verify.sizes)");
    if (!root || options.output_dir.empty())
      return;
    make_output_folder(options.output_dir);
  });
  const CaseFile& c = *read;
  // A copy: without verify.sizes the resolution rule sets them below.
  VerifySection v = *c.verify;
  std::optional<DesignContext> context;
  std::optional<design::HeadChuteDesign> designed;
  std::optional<geometry::MeshAssembly> meshed;
  geometry::HeadChuteMeshOptions mo;
  const bool sizes_from_rule = v.sizes.empty();
  verification::HoldUp hold_up;
  verification::Resolution resolution;
  // The default size's particle-count cap: a smoke run (--quick) stays seconds long.
  const bool quick_caps = quick && v.quick_max_particles < v.max_particles;
  const double particle_cap = quick_caps ? v.quick_max_particles : v.max_particles;
  const char* const particle_cap_key =
      quick_caps ? "verify.quick_max_particles" : "verify.max_particles";
  double ore_density = 0.0;
  on_every_rank([&] {
    context.emplace(design_context(c));
    designed.emplace(design::design_head_chute(context->input));
    require_built_chute(*designed, "verify");
    mo.feed_belt_length = v.feed_belt_length;
    if (c.conveyor && !c.conveyor->belt_liner.empty())
      mo.belt_liner = c.conveyor->belt_liner;
    const auto edge_length = [&] {
      double R_max = 0.0;
      for (const auto& sc : v.sizes)
        R_max = std::max(R_max, sc.radius);
      return v.mesh_edge_length ? *v.mesh_edge_length : std::clamp(4.0 * R_max, 0.05, 0.15);
    };
    mo.target_edge_length = edge_length();
    meshed.emplace(geometry::mesh_head_chute(*designed, context->input, mo));
    // The resolution rule (docs/verification.md "Resolution"): the hold-up comes from the design
    // and the mesh's receiving belt; meshing again at the chosen size costs milliseconds.
    CHUTE_REQUIRE(c.dem, "verify needs the dem section");
    const dem::Material* ore = nullptr;
    for (const auto& sp : c.dem->properties.species)
      if (sp.name == v.species && !sp.is_wall)
        ore = &sp;
    if (ore == nullptr)
      throw InputError("verify.species",
                       fmt::format("= '{}' is not a particle species of dem.species", v.species));
    ore_density = ore->density;
    hold_up =
        verification::estimate_hold_up(*designed, context->input, *meshed, v.feed_belt_length);
    // A periodic slice holds its share w / b_s of the stream: the rule's particle-count cap
    // applies to the slice, which is what lets it resolve a stream the full width cannot.
    if (v.slice_width)
      hold_up.mass *= *v.slice_width / designed->stream.b_s;
    resolution = verification::resolve_particle_size(designed->exit_thickness, v.particles_across,
                                                     hold_up.mass, ore->density, particle_cap);
    if (sizes_from_rule) {
      dem::SizeClass one;
      one.radius = 0.5 * resolution.diameter;
      one.mass_fraction = 1.0;
      v.sizes = {one};
      mo.target_edge_length = edge_length();
      meshed.emplace(geometry::mesh_head_chute(*designed, context->input, mo));
    }
    // The slice's width against the particles and the chute, and its one rank, before any run.
    if (v.slice_width) {
      verification::check_slice_width(*v.slice_width, v, context->input.chute_width);
      if (comm != nullptr && comm->size() > 1)
        throw InputError("verify.slice_width",
                         fmt::format("= {:.4g} m asks for a periodic slice, which runs on one "
                                     "rank only (the DEM's periodic boundary is serial; run with "
                                     "--np 1, or without verify.slice_width)",
                                     *v.slice_width));
    }
  });
  const DesignContext& ctx = *context;
  const design::HeadChuteDesign& d = *designed;
  const geometry::MeshAssembly& chute = *meshed;
  if (root)
    std::cerr << fmt::format("verify: design {} ({}), meshing at {:.0f} mm\n",
                             design::name_of(d.status), ctx.liner, 1e3 * mo.target_edge_length);

  const double end_time = quick ? v.quick_end_time : v.end_time;
  std::optional<dem::SimulationSetup> setup;
  std::vector<std::string> material_notes, material_warnings;
  // A periodic slice (docs/verification.md "Periodic slice") is set beside the same chute judged
  // as the slice runs it: no side-wall term, and the slice's own uniform burden.
  std::optional<design::HeadChuteDesign> frictionless;
  on_every_rank([&] {
    CHUTE_REQUIRE(c.dem, "verify needs the dem section");
    if (v.slice_width)
      frictionless.emplace(design::as_periodic_slice(ctx.input, d));
    try {
      setup.emplace(verification::verification_setup(*c.dem, v, d, ctx.input, chute, end_time));
    } catch (const InputError& e) {
      // Sizes from the rule are too coarse for the burden only through the particle-count cap.
      if (!sizes_from_rule || e.key() != "verify.sizes")
        throw;
      throw InputError(particle_cap_key,
                       fmt::format("= {:g} caps the default particle size at {:.0f} mm: {} (raise "
                                   "{} or give verify.sizes)",
                                   particle_cap, 1e3 * resolution.diameter, e.detail(),
                                   particle_cap_key));
    }
    carry_over_materials(c, v.sizes, *setup, material_notes, material_warnings);
    // The step-count limit (dem/insertion/time_step.h) names the key the end time came from.
    setup->end_time_key = quick ? "verify.quick_end_time" : "verify.end_time";
  });
  std::unique_ptr<dem::Simulation> made = comm == nullptr
                                              ? std::make_unique<dem::Simulation>(*setup)
                                              : std::make_unique<dem::Simulation>(*setup, *comm);
  dem::Simulation& sim = *made;
  if (!liggghts_dir.empty()) {
    // The same run for LIGGGHTS, with chute's time step so both step alike.
    if (root) {
      dem::SimulationSetup exported = *setup;
      exported.time_step = sim.time_step();
      const dem::LiggghtsExport e = dem::write_liggghts_case(exported, liggghts_dir);
      for (const auto& w : e.warnings)
        std::cerr << "warning: " << w << "\n";
      std::cout << fmt::format("wrote the verification's DEM as a LIGGGHTS 3.8 input {} ({} steps "
                               "of {:.4g} s)\n",
                               e.script.string(), e.steps, e.time_step);
    }
    return 0;
  }
  // The liner loads are integrated over the second half of the run (the steady window the
  // probes find afterwards is not known while it runs).
  const double steady_from = 0.5 * end_time;
  // The design the probes hold the DEM against: the slice's is the stream without side walls.
  const design::HeadChuteDesign& compared = frictionless ? *frictionless : d;
  VerificationProbes probes(compared, ctx.input, chute, mo, v, end_time);
  // The run's cost before it starts (docs/verification.md "Resolution"), so a run too large for
  // the machine can be stopped at once.
  double mean_d = 0.0, fractions = 0.0;
  for (const auto& sc : v.sizes) {
    mean_d += sc.mass_fraction * 2.0 * sc.radius;
    fractions += sc.mass_fraction;
  }
  mean_d = fractions > 0.0 ? mean_d / fractions : 0.0;
  const double run_particles = verification::particle_count(hold_up.mass, ore_density, mean_d);
  if (root)
    std::cerr << fmt::format("verify: {:.1f} mm particles ({}), {:.2g} across the design's "
                             "stream at the lip; about {:.3g} particles in the domain at steady "
                             "flow, {:.3g} particle-steps\n",
                             1e3 * mean_d, sizes_from_rule ? "the resolution rule" : "verify.sizes",
                             d.exit_thickness / std::max(mean_d, 1e-12), run_particles,
                             run_particles * end_time / sim.time_step());
  const double flow_scale = verification::slice_flow_scale(v, d);
  const std::string slice_line =
      v.slice_width
          ? fmt::format("a PERIODIC SLICE {:.3g} m wide across the chute ({:.1f} particle "
                        "diameters; no side walls or skirts), fed {:.4g} kg/s, the design's "
                        "{:.0f} kg/s over its {:.3g} m stream, per unit width; DEM mass flows are "
                        "scaled by b_s / w = {:.4g} to the full stream; compared with the design "
                        "judged as the slice runs it, without side-wall friction and from the "
                        "slice's uniform {:.0f} mm burden (exit speed {:.3g} m/s against the "
                        "design's {:.3g} m/s)",
                        *v.slice_width, *v.slice_width / std::max(2.0 * max_radius(v.sizes), 1e-12),
                        ctx.input.load.mdot / flow_scale, ctx.input.load.mdot, d.stream.b_s,
                        flow_scale, 1e3 * compared.discharge.burden.h_b, compared.exit_speed,
                        d.exit_speed)
          : std::string();
  if (root && v.slice_width)
    std::cerr << "verify: " << slice_line << '\n';
  if (root)
    std::cerr << fmt::format("verify: DEM of {:.0f} kg/s over {:.3g} s, {}, dt = {:.3g} s{}\n",
                             ctx.input.load.mdot / flow_scale, end_time, sim.contact_law_name(),
                             sim.time_step(),
                             comm != nullptr ? fmt::format(", {} ranks", comm->size()) : "");
  bool loads_tracked = false;
  const dem::RunObserver observer{v.sample_interval, [&](const dem::Simulation& s) {
                                    probes.sample(s);
                                    // Liner loads over the steady period only.
                                    if (!loads_tracked && s.time() >= steady_from) {
                                      sim.track_wall_loads();
                                      loads_tracked = true;
                                    }
                                  }};
  dem::RunSummary run;
  dem::Simulation::WallLoads loads;
  const auto run_dem = [&] {
    run = dem::run_with_output(sim, options.output_dir, root ? &std::cerr : nullptr, observer);
    loads = sim.wall_loads(); // collective
  };
  if (comm == nullptr)
    run_dem();
  else
    comm->abort_on_error(run_dem);
  if (!root)
    return 0;
  if (comm != nullptr)
    std::cerr << dem::decomposition_summary(run.final, comm->size()) << '\n';
  const VerificationResult r = probes.evaluate(
      ctx.carry_back ? std::optional<double>(ctx.carry_back->carry_back_rate) : std::nullopt);
  RunFacts facts;
  facts.quick = quick;
  facts.sizes_from_rule = sizes_from_rule;
  facts.quick_caps = quick_caps;
  facts.particle_cap = particle_cap;
  facts.particle_cap_key = particle_cap_key;
  facts.hold_up = hold_up;
  facts.resolution = resolution;
  facts.end_time = end_time;
  facts.flow_scale = flow_scale;
  facts.inflow = ctx.input.load.mdot / flow_scale;
  facts.mean_d = mean_d;
  facts.run_particles = run_particles;
  facts.time_step = sim.time_step();
  facts.contact_law = sim.contact_law_name();
  facts.slice_line = slice_line;
  facts.particles_at_end = run.final.particles;
  {
    const dem::StreamInsertion& inflow = sim.setup().streams.front();
    facts.inflow_height = 2.0 * dem::norm(inflow.half_u);
    facts.inflow_width = 2.0 * dem::norm(inflow.half_v);
    facts.inflow_solid_fraction =
        inflow.mass_flow_rate /
        (sim.setup().properties.species[inflow.species].density * dem::norm(inflow.velocity) *
         facts.inflow_height * facts.inflow_width);
  }
  facts.wall_seconds = run.wall_seconds;
  facts.particle_steps_per_second = run.particle_steps_per_second;
  const std::string resolution_note = resolution_note_of(facts, v, d, r.particles_across_lip);
  // The walls are the chute's parts in order (verification_setup), so the probes' per-triangle
  // slip lines up with the loads.
  const verification::TriangleLoads stress =
      verification::triangle_loads(sim.setup().meshes, loads, probes.slip_speeds());
  const std::vector<verification::PartLoads> part_loads =
      verification::part_loads(sim.setup().meshes, stress);

  const Table compare = comparison_table(r);
  const Table parts = parts_table(r);
  const Table stations = envelope_table(r);
  const Table landing = landing_table(r);
  const Table liner_loads = liner_loads_table(part_loads, d);
  const WallFrictionReport wall_friction = wall_friction_report(
      sim.setup().meshes, stress, compared, ctx.input, v.agreement_tolerance * 100.0);
  const Table agreement = agreement_table(r);
  const Findings found = findings_of(r, v.blockage_fill_fraction);
  const Table balance = mass_balance_table(r);
  const std::optional<CriticalAngleByDem> critical =
      quick ? std::nullopt : critical_angle_by_dem(c, ctx, v.species);
  Report rep;
  rep.tables = {found.table, agreement,          compare, parts, balance, stations, landing,
                liner_loads, wall_friction.table};
  rep.warnings = sim.warnings();
  if (critical && !critical->table.rows.empty()) {
    rep.tables.push_back(critical->table);
    if (critical->line.find("agrees") == std::string::npos)
      rep.warnings.push_back(critical->line);
  }
  for (const auto& line : found.lines)
    rep.warnings.push_back(line);
  for (const auto& line : wall_friction.lines)
    rep.warnings.push_back(line);
  if (const auto line = landing_line(r))
    rep.warnings.push_back(*line);
  if (const auto line = falling_line(r))
    rep.warnings.push_back(*line);
  for (const std::string& w : material_warnings)
    rep.warnings.push_back(w);
  rep.warnings.push_back(resolution_note);
  if (v.slice_width) {
    rep.warnings.push_back(slice_line);
    const double across = *v.slice_width / std::max(2.0 * max_radius(v.sizes), 1e-12);
    if (across < verification::advised_slice_diameters)
      rep.warnings.push_back(fmt::format(
          "the periodic slice is only {:.1f} particle diameters wide (at least {:g} advised): its "
          "period may order the stream",
          across, verification::advised_slice_diameters));
  }
  if (quick)
    rep.warnings.push_back(fmt::format("--quick: a SMOKE RUN of {:.3g} s that checks the set-up "
                                       "runs; it verifies nothing (run without --quick, "
                                       "verify.end_time, for the comparison)",
                                       end_time));
  if (!options.output_dir.empty())
    dem::write_walls_vtp(std::filesystem::path(options.output_dir) / "liner_loads.vtp",
                         sim.setup().meshes,
                         {{"pressure_Pa", stress.pressure},
                          {"shear_Pa", stress.shear},
                          {"slip_speed_m_per_s", stress.slip_speed},
                          {"archard_p_vslip_W_per_m2", stress.archard},
                          {"archard_mean_field_W_per_m2", stress.archard_mean_field}});
  rep.files = {
      {"verify_profile.svg", profile_svg(d, r)},
      {"verify_flow.svg", flow_svg(r)},
      {"verify_envelope.svg", envelope_svg(d, r)},
      {"verify_particles.svg",
       particles_svg(d, ctx.input, r, v.rest_speed, v.feed_belt_length,
                     geometry::side_wall_outline(d, ctx.input, mo, 0.02),
                     mo.back_plate ? geometry::back_plate_line(d, ctx.input, mo) : std::nullopt)},
      {"verify_mass.svg", mass_svg(r)},
      {"verify_history.csv", history_csv(r, r.parts)}};
  rep.captions = {
      {"verify_profile.svg", "The designed chute, the predicted stream and the DEM"},
      {"verify_flow.svg", "Mass flow against time; the comparison averages over the window marked"},
      {"verify_envelope.svg", "The stream in free flight: the design's envelope and the DEM's"},
      {"verify_particles.svg", "The particles at the end of the run, by speed"},
      {"verify_mass.svg", "Mass inserted, leaving and held in the chute"}};
  if (!r.landing_profile.empty() && landing_comparison(r) != nullptr) {
    rep.files.emplace_back("verify_landing.svg", landing_svg(r));
    rep.captions.emplace_back("verify_landing.svg",
                              "The ore arriving on the receiving belt: along-belt speed by "
                              "distance past the spoon lip, DEM against the design");
  }
  rep.html_title = fmt::format("Verification by DEM: {} on {} ({})", ctx.ore, ctx.liner, c.name);
  rep.summary.push_back(fmt::format("design {}; DEM of {:.0f} kg/s over {:.3g} s{}, {}, "
                                    "dt = {:.3g} s; {}",
                                    design::name_of(d.status), ctx.input.load.mdot, end_time,
                                    quick ? " (--quick: a smoke run)" : "", sim.contact_law_name(),
                                    sim.time_step(),
                                    r.blocked ? "the chute BLOCKS" : "the chute does not block"));
  rep.summary.insert(rep.summary.begin(), r.agreement.headline);
  if (v.slice_width)
    rep.summary.insert(rep.summary.begin() + 1, slice_line);
  if (critical)
    rep.summary.push_back(critical->line);
  for (const auto& p : r.parts)
    rep.summary.push_back(fmt::format("{}: {}", p.part, p.verdict));
  for (const std::string& n : material_notes)
    rep.summary.push_back(n);
  const Table run_inputs = run_table(facts, v, *c.verify, d, mo, r);
  rep.inputs = {conveyor_inputs(ctx), run_inputs, liner_inputs(c.material)};
  rep.case_files = source.files();
  rep.extra_json = verify_json(facts, v, d, compared, r, resolution_note);
  if (critical)
    rep.extra_json["dem_critical_angle"] = critical->json;
  emit(rep, "verify", options,
       {{"command", "verify"},
        {"case_file", options.case_file},
        {"case_name", c.name},
        {"design_status", design::name_of(d.status)}});
  return 0;
}

} // namespace

int run_verify(const CommonOptions& options, bool quick, const std::string& liggghts_dir,
               SourceMap& source) {
  if (!dem::parallel::MpiEnvironment::running())
    return run_verify_on(options, quick, liggghts_dir, source, nullptr);
  const dem::parallel::Communicator world = dem::parallel::Communicator::world();
  return run_verify_on(options, quick, liggghts_dir, source, &world);
}

} // namespace chute::app
