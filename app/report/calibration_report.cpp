#include "app/report/calibration_report.h"

#include "calibration/dem_rigs.h"

#include "app/report/columns.h"
#include "app/report/svg_plot.h"

#include <Eigen/Core>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace chute::app {
namespace {

using units::Dimension;
constexpr double degree = std::numbers::pi / 180.0;

bool is_slip_angle(const std::string& response) {
  return response.rfind("wall_shear.secant_angle", 0) == 0;
}

std::string unit_of(const std::string& response) {
  return is_slip_angle(response) ? "deg" : "kg/m^2";
}

/// The display unit of a varied property (as the case file writes it).
std::pair<std::string, double> parameter_unit(const std::string& field) {
  if (field == "cohesion_energy_density")
    return {"kJ/m^3", 1e-3};
  if (field == "pull_off_force")
    return {"N", 1.0};
  if (field == "surface_energy")
    return {"J/m^2", 1.0};
  return {"-", 1.0};
}

Table targets_table(const std::vector<CalibratedPair>& pairs) {
  Table t("targets", "Targets against the confirmation runs at the calibrated values",
          {columns::text("liner", "liner"), columns::text("target", "target"),
           columns::text("unit", "unit"), columns::plain("measured", "lab", Provenance::measured),
           columns::plain("tolerance", "+/-", Provenance::derived),
           columns::plain("predicted", "surface", Provenance::derived),
           columns::plain("achieved", "DEM", Provenance::derived),
           columns::plain("spread", "s (runs)", Provenance::derived),
           columns::text("status", "status")});
  for (const CalibratedPair& p : pairs)
    for (const calibration::ConfirmedTarget& c : p.outcome.result.targets) {
      std::string response;
      for (const calibration::TargetOutcome& o : p.outcome.result.inverse.targets)
        if (o.name == c.name)
          response = o.response;
      t.add_row({p.liner, c.name, unit_of(response), c.measured, c.tolerance, c.predicted,
                 c.achieved, c.achieved_spread, calibration::to_string(c.status)});
    }
  return t;
}

Table parameters_table(const std::vector<CalibratedPair>& pairs) {
  Table t("parameters", "Calibrated DEM values",
          {columns::text("liner", "liner"), columns::text("key", "case-file key"),
           columns::text("unit", "unit"), columns::plain("before", "before", Provenance::measured),
           columns::plain("lower", "low"), columns::plain("upper", "high"),
           columns::plain("calibrated", "calibrated"), columns::text("remark", "remark")});
  for (const CalibratedPair& p : pairs)
    for (std::size_t j = 0; j < p.stage.parameters.size(); ++j) {
      const calibration::Parameter& par = p.outcome.boxes.at(j);
      const auto [unit, scale] = parameter_unit(p.stage.fields[j]);
      const double was =
          calibration::rig_material(p.stage.materials, "particle_wall." + p.stage.fields[j]);
      const double v = p.outcome.result.inverse.parameters.at(j);
      const double span = par.upper - par.lower;
      const bool at_bound = std::min(v - par.lower, par.upper - v) <= 1e-6 * span;
      std::string remark;
      if (at_bound)
        remark = p.outcome.first_boxes.empty() ? "at a bound of the box: widen it"
                                               : "at a bound of the refined box";
      if (!p.outcome.first_boxes.empty())
        remark +=
            fmt::format("{}refined from [{:.4g}, {:.4g}]", remark.empty() ? "" : "; ",
                        p.stage.parameters[j].lower * scale, p.stage.parameters[j].upper * scale);
      t.add_row({p.liner, par.key, unit, was * scale, par.lower * scale, par.upper * scale,
                 v * scale, remark});
    }
  return t;
}

Table surfaces_table(const std::vector<CalibratedPair>& pairs) {
  Table t("surfaces", "Response surfaces (quadratic in the coded parameters)",
          {columns::text("liner", "liner"), columns::text("response", "response"),
           columns::text("unit", "unit"),
           Column("points", "n", std::nullopt, "", Provenance::standard, 4),
           columns::plain("r_squared", "R^2", Provenance::standard),
           columns::plain("rmse", "RMSE", Provenance::standard),
           columns::plain("loo_rmse", "PRESS RMSE", Provenance::standard),
           columns::plain("replicate_scatter", "rig scatter", Provenance::standard)});
  for (const CalibratedPair& p : pairs) {
    const calibration::CalibrationResult& r = p.outcome.result;
    for (std::size_t k = 0; k < r.surfaces.size(); ++k) {
      const calibration::SurfaceFit& s = r.surfaces[k];
      t.add_row({p.liner, s.response, unit_of(s.response), static_cast<double>(s.points),
                 s.r_squared, s.rmse, cell(s.loo_rmse),
                 k < r.replicate_scatter.size() ? Cell(r.replicate_scatter[k]) : Cell()});
    }
  }
  return t;
}

Table rigs_table(const std::vector<CalibratedPair>& pairs) {
  Table t("rigs", "Rigs and the laboratory values their targets come from",
          {columns::text("liner", "liner"), columns::angle("phi_w", "phi_w", Provenance::measured),
           Column("tau_wa", "tau_wa", Dimension::stress, "Pa", Provenance::measured),
           Column("low_stress", "sigma_w low", Dimension::stress, "kPa", Provenance::measured),
           columns::angle("low_target", "phi_secant"),
           Column("high_stress", "sigma_w high", Dimension::stress, "kPa", Provenance::measured),
           columns::angle("high_target", "phi_secant"),
           Column("sphere_diameter", "d rig", Dimension::length, "mm", Provenance::measured),
           Column("impact_velocity", "v_i plate", Dimension::velocity, "m/s", Provenance::measured),
           Column("plate_area", "A_ws", Dimension::area, "cm^2", Provenance::measured),
           Column("rig_runs", "runs", std::nullopt, "", Provenance::standard, 4)});
  for (const CalibratedPair& p : pairs) {
    const auto& rm = p.stage.lab.residual_mass;
    const auto& c = p.outcome.loads;
    t.add_row({p.liner, p.stage.lab.phi_w, p.stage.lab.tau_wa, c.front().normal_stress,
               c.front().target, c.back().normal_stress, c.back().target,
               2.0 * p.stage.particle_radius, rm ? Cell(rm->impact_velocity) : Cell(),
               rm ? Cell(rm->sample_area) : Cell(),
               static_cast<double>(p.outcome.result.evaluations_run +
                                   p.outcome.result.evaluations_cached)});
  }
  return t;
}

std::string file_part(std::string s) {
  for (char& ch : s)
    if (!std::isalnum(static_cast<unsigned char>(ch)))
      ch = '_';
  return s;
}

/// Response k against parameter j: the rig runs, the surface through the solution (the other
/// parameters held there), the target and its band.
std::string response_plot(const CalibratedPair& p, std::size_t k, std::size_t j,
                          const std::string& target_name) {
  const calibration::CalibrationResult& r = p.outcome.result;
  const calibration::Parameter& par = p.outcome.boxes.at(j);
  const auto [unit, scale] = parameter_unit(p.stage.fields[j]);
  const std::string response = r.surfaces[k].response;
  SvgPlot plot(fmt::format("{} against {}", target_name, p.stage.fields[j]),
               fmt::format("{} [{}]", p.stage.fields[j], unit),
               fmt::format("{} [{}]",
                           is_slip_angle(response) ? "secant wall friction angle" : "retained",
                           unit_of(response)));
  std::vector<double> x, y;
  for (const calibration::Evaluation& e : r.experiments) {
    x.push_back(e.parameters[j] * scale);
    y.push_back(e.responses[k]);
  }
  plot.markers("rig runs (design)", x, y, plot_colour::conveyor);
  Eigen::VectorXd coded = r.inverse.coded;
  std::vector<double> sx, sy;
  for (int i = 0; i <= 40; ++i) {
    coded[static_cast<Eigen::Index>(j)] = -1.0 + 2.0 * i / 40.0;
    sx.push_back(par.from_coded(coded[static_cast<Eigen::Index>(j)]) * scale);
    sy.push_back(r.surfaces[k].value(coded));
  }
  plot.line("surface through the solution", sx, sy, plot_colour::liner(0));
  for (const calibration::ConfirmedTarget& t : r.targets)
    if (t.name == target_name) {
      const double lo = par.lower * scale, hi = par.upper * scale;
      plot.line("lab target", {lo, hi}, {t.measured, t.measured}, plot_colour::ore(0), true);
      plot.line("tolerance", {lo, hi}, {t.measured + t.tolerance, t.measured + t.tolerance},
                plot_colour::ore(1), true);
      plot.line("", {lo, hi}, {t.measured - t.tolerance, t.measured - t.tolerance},
                plot_colour::ore(1), true);
      std::vector<double> cx, cy;
      for (const calibration::Evaluation& e : r.confirmations) {
        cx.push_back(r.inverse.parameters[j] * scale);
        cy.push_back(e.responses[k]);
      }
      plot.markers("confirmation runs", cx, cy, plot_colour::liner(1));
    }
  return plot.render();
}

/// Retained mass per area against plate angle: the test, and the confirmation runs at the
/// calibrated values.
std::string residual_mass_plot(const CalibratedPair& p) {
  const auto& lab = *p.stage.lab.residual_mass;
  SvgPlot plot(fmt::format("Residual mass on {}: test and calibrated DEM", p.liner),
               "plate angle beta [deg]", "retained m_1 / A_ws [kg/m^2]");
  std::vector<double> x, y;
  for (const auto& pt : lab.points) {
    x.push_back(pt.plate_angle / degree);
    y.push_back(pt.retained_mass / lab.sample_area);
  }
  plot.markers("test", x, y, plot_colour::ore(0));
  std::vector<double> dy;
  for (const calibration::ConfirmedTarget& t : p.outcome.result.targets)
    if (t.name.rfind("retained", 0) == 0)
      dy.push_back(t.achieved);
  if (dy.size() == x.size())
    plot.line("DEM at the calibrated values (mean of the confirmation runs)", x, dy,
              plot_colour::liner(0));
  plot.y_from_zero();
  return plot.render();
}

} // namespace

Report calibration_report(const std::vector<CalibratedPair>& pairs, const CalibrationSection& cal,
                          double moisture_content) {
  Report rep;
  rep.tables = {targets_table(pairs), parameters_table(pairs), surfaces_table(pairs),
                rigs_table(pairs)};
  for (const CalibratedPair& p : pairs) {
    const calibration::CalibrationResult& r = p.outcome.result;
    rep.summary.push_back(
        fmt::format("{} on {}: {}", cal.species, p.liner,
                    r.all_met ? "every target met" : "NOT every target met (see the warnings)"));
    // A summary of targets not met already lists the fit warnings and the bounds reached.
    if (!r.all_met) {
      rep.warnings.push_back(fmt::format("{} on {}: {}", cal.species, p.liner, r.summary));
    } else {
      for (const std::string& w : r.warnings)
        rep.warnings.push_back(fmt::format("{} on {}: {}", cal.species, p.liner, w));
      for (const std::string& b : r.inverse.at_bounds)
        rep.warnings.push_back(fmt::format("{} on {}: {}", cal.species, p.liner, b));
    }
    for (std::size_t k = 0; k < r.surfaces.size(); ++k) {
      std::string target_name;
      for (const calibration::TargetOutcome& o : r.inverse.targets)
        if (o.response == r.surfaces[k].response)
          target_name = o.name;
      // The wall shear responses and the residual mass at the shallowest angle, per parameter.
      const std::size_t loads = p.outcome.loads.size();
      if (!is_slip_angle(r.surfaces[k].response) && k != loads)
        continue;
      for (std::size_t j = 0; j < p.stage.parameters.size(); ++j) {
        const std::string what =
            k < loads ? fmt::format("wall_friction_{:g}kPa", p.outcome.loads[k].normal_stress / 1e3)
                      : std::string("retained");
        const std::string name = fmt::format("calibration_{}_{}_{}.svg", file_part(p.liner), what,
                                             file_part(p.stage.fields[j]));
        rep.files.emplace_back(name, response_plot(p, k, j, target_name));
        rep.captions.emplace_back(
            name, fmt::format("{} on {}: the rig runs of the design, the quadratic surface "
                              "through the calibrated point, the lab target with its "
                              "tolerance, and the confirmation runs",
                              target_name, p.liner));
      }
    }
    if (p.stage.lab.residual_mass) {
      const std::string name = fmt::format("calibration_{}_residual_mass.svg", file_part(p.liner));
      rep.files.emplace_back(name, residual_mass_plot(p));
      rep.captions.emplace_back(name, fmt::format("Residual mass on {} against plate angle: the "
                                                  "test and the calibrated DEM",
                                                  p.liner));
    }
  }
  rep.summary.insert(rep.summary.begin(),
                     fmt::format("{} ({} at {:g} % moisture) calibrated with {:g} mm spheres; "
                                 "coarse graining to other sizes by the {} rule",
                                 cal.species, cal.ore, 100 * moisture_content,
                                 1e3 * cal.particle_diameter, dem::name_of(cal.rule)));
  return rep;
}

} // namespace chute::app
