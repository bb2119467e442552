#include "app/report/calibration_report.h"

#include "calibration/bulk_stage.h"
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

/// A wall pair's secant wall friction angle, from the wall shear test or the sliding layer.
bool is_slip_angle(const std::string& response) {
  return response.rfind("wall_shear.secant_angle", 0) == 0 ||
         response.rfind("sliding_layer.secant_angle", 0) == 0;
}

bool is_shear_cell_angle(const std::string& response) {
  return response.rfind("shear_cell.", 0) == 0 &&
         response != calibration::shear_cell_bulk_density_response;
}

/// The response of each confirmed target (inverse.targets runs in the same order).
std::string response_of(const calibration::CalibrationResult& r, std::size_t target) {
  return r.inverse.targets.at(target).response;
}

/// Where a stage's rows come from in the tables: the bulk stage, or the pair's liner.
constexpr const char* bulk_row = "bulk";
constexpr const char* draw_down_row = "draw-down";

/// The display unit of a varied property (as the case file writes it).
std::pair<std::string, double> parameter_unit(const std::string& field) {
  if (field == "cohesion_energy_density")
    return {"kJ/m^3", 1e-3};
  if (field == "pull_off_force")
    return {"N", 1.0};
  if (field == "surface_energy")
    return {"J/m^2", 1.0};
  if (field == calibration::sphere_density_field)
    return {"kg/m^3", 1.0};
  return {"-", 1.0};
}

Table targets_table(const std::optional<CalibratedBulk>& bulk,
                    const std::optional<CalibratedDrawDown>& draw_down,
                    const std::vector<CalibratedPair>& pairs) {
  Table t("targets", "Targets against the confirmation runs at the calibrated values",
          {columns::text("liner", "pair"), columns::text("target", "target"),
           columns::text("unit", "unit"), columns::plain("measured", "lab", Provenance::measured),
           columns::plain("tolerance", "+/-", Provenance::derived),
           columns::plain("predicted", "surface", Provenance::derived),
           columns::plain("achieved", "DEM", Provenance::derived),
           columns::plain("spread", "s (runs)", Provenance::derived),
           columns::text("status", "status")});
  const auto rows = [&t](const std::string& pair, const calibration::CalibrationResult& r) {
    for (std::size_t i = 0; i < r.targets.size(); ++i) {
      const calibration::ConfirmedTarget& c = r.targets[i];
      t.add_row({pair, c.name, response_unit(response_of(r, i)), c.measured, c.tolerance,
                 c.predicted, c.achieved, c.achieved_spread, calibration::to_string(c.status)});
    }
  };
  if (bulk)
    rows(bulk_row, bulk->outcome.result);
  if (draw_down)
    rows(draw_down_row, draw_down->outcome.result);
  for (const CalibratedPair& p : pairs)
    rows(p.liner, p.outcome.result);
  return t;
}

/// The rows of one stage: its parameters in their boxes. `group` is the rig material group the
/// fields belong to (particle_wall, particle_particle).
void parameter_rows(Table& t, const std::string& pair, const std::vector<std::string>& fields,
                    const std::vector<calibration::Parameter>& first,
                    const dem::rigs::RigMaterials& materials, const std::string& group,
                    const calibration::CalibrationResult& r,
                    const std::vector<calibration::Parameter>& boxes, bool refined) {
  for (std::size_t j = 0; j < first.size(); ++j) {
    const calibration::Parameter& par = boxes.at(j);
    const auto [unit, scale] = parameter_unit(fields[j]);
    // The ore-ore stages' fields include the sphere density, the particle species' own.
    const double was = calibration::rig_material(
        materials, group == "particle_particle" ? calibration::bulk_rig_field(fields[j])
                                                : group + "." + fields[j]);
    const double v = r.inverse.parameters.at(j);
    const double span = par.upper - par.lower;
    const bool at_bound = std::min(v - par.lower, par.upper - v) <= 1e-6 * span;
    std::string remark;
    if (at_bound)
      remark = refined ? "at a bound of the refined box" : "at a bound of the box: widen it";
    if (refined)
      remark += fmt::format("{}refined from [{:.4g}, {:.4g}]", remark.empty() ? "" : "; ",
                            first[j].lower * scale, first[j].upper * scale);
    if (fields[j] == calibration::sphere_density_field)
      remark += std::string(remark.empty() ? "" : "; ") +
                "bulk-calibrated against the bulk density, not the solid density";
    t.add_row({pair, par.key, unit, was * scale, par.lower * scale, par.upper * scale, v * scale,
               remark});
  }
}

Table parameters_table(const std::optional<CalibratedBulk>& bulk,
                       const std::optional<CalibratedDrawDown>& draw_down,
                       const std::vector<CalibratedPair>& pairs) {
  Table t("parameters", "Calibrated DEM values",
          {columns::text("liner", "pair"), columns::text("key", "case-file key"),
           columns::text("unit", "unit"), columns::plain("before", "before", Provenance::measured),
           columns::plain("lower", "low"), columns::plain("upper", "high"),
           columns::plain("calibrated", "calibrated"), columns::text("remark", "remark")});
  if (bulk)
    parameter_rows(t, bulk_row, bulk->stage.fields, bulk->stage.parameters, bulk->stage.materials,
                   "particle_particle", bulk->outcome.result, bulk->outcome.boxes,
                   !bulk->outcome.first_boxes.empty());
  if (draw_down)
    parameter_rows(t, draw_down_row, draw_down->stage.fields, draw_down->stage.parameters,
                   draw_down->stage.materials, "particle_particle", draw_down->outcome.result,
                   draw_down->outcome.boxes, !draw_down->outcome.first_boxes.empty());
  for (const CalibratedPair& p : pairs)
    parameter_rows(t, p.liner, p.stage.fields, p.stage.parameters, p.stage.materials,
                   "particle_wall", p.outcome.result, p.outcome.boxes,
                   !p.outcome.first_boxes.empty());
  return t;
}

Table surfaces_table(const std::optional<CalibratedBulk>& bulk,
                     const std::optional<CalibratedDrawDown>& draw_down,
                     const std::vector<CalibratedPair>& pairs) {
  Table t("surfaces", "Response surfaces (quadratic in the coded parameters)",
          {columns::text("liner", "pair"), columns::text("response", "response"),
           columns::text("unit", "unit"),
           // Dimensionless: a plain column would take the row's unit (deg -> rad in the JSON).
           Column("points", "n", Dimension::fraction, "-", Provenance::standard, 4),
           Column("r_squared", "R^2", Dimension::fraction, "-", Provenance::standard, 4),
           columns::plain("rmse", "RMSE", Provenance::standard),
           columns::plain("loo_rmse", "PRESS RMSE", Provenance::standard),
           columns::plain("replicate_scatter", "rig scatter", Provenance::standard)});
  const auto rows = [&t](const std::string& pair, const calibration::CalibrationResult& r) {
    for (std::size_t k = 0; k < r.surfaces.size(); ++k) {
      const calibration::SurfaceFit& s = r.surfaces[k];
      t.add_row({pair, s.response, response_unit(s.response), static_cast<double>(s.points),
                 s.r_squared, s.rmse, cell(s.loo_rmse),
                 k < r.replicate_scatter.size() ? Cell(r.replicate_scatter[k]) : Cell()});
    }
  };
  if (bulk)
    rows(bulk_row, bulk->outcome.result);
  if (draw_down)
    rows(draw_down_row, draw_down->outcome.result);
  for (const CalibratedPair& p : pairs)
    rows(p.liner, p.outcome.result);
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

/// The calibrated pairs in the sliding layer (docs/calibration.md §2c) against the locus.
Table in_flow_table(const std::vector<CalibratedPair>& pairs) {
  const auto ratio = [](const char* key, const char* title) {
    return Column(key, title, std::nullopt, "", Provenance::derived);
  };
  Table t(
      "wall_pairs_in_flow",
      "The calibrated pairs in flow: the sliding layer's wall shear over pressure against the "
      "wall yield locus's at the same stress",
      {columns::text("liner", "liner"),
       Column("normal_stress", "p", Dimension::stress, "kPa", Provenance::measured),
       columns::angle("slope", "slope"), columns::text("slid", "slid"),
       Column("speed_low", "speeds from", Dimension::velocity, "m/s", Provenance::derived),
       Column("speed_high", "to", Dimension::velocity, "m/s", Provenance::derived),
       ratio("dem_ratio", "DEM tau / p"), ratio("locus_ratio", "locus tau_w / p"),
       Column("deviation", "DEM against locus", Dimension::fraction, "%", Provenance::derived)});
  for (const CalibratedPair& p : pairs)
    for (const calibration::WallFlowPoint& f : p.in_flow)
      t.add_row({p.liner, f.normal_stress, f.slope,
                 std::string(f.slid ? "yes" : "no: held, tau/p at least tan slope"),
                 f.slid ? Cell(f.speed_low) : Cell(), f.slid ? Cell(f.speed_high) : Cell(),
                 f.dem_ratio, f.locus_ratio, f.dem_ratio / f.locus_ratio - 1.0});
  return t;
}

/// The pairs calibrated in flow, in the laboratory's slow wall shear test (docs/calibration.md
/// §2a) against the locus.
Table in_shear_test_table(const std::vector<CalibratedPair>& pairs) {
  Table t("wall_pairs_in_shear_test",
          "The pairs calibrated in flow, in the slow wall shear test: its secant angle against the "
          "wall yield locus's at the same stress",
          {columns::text("liner", "liner"),
           Column("normal_stress", "sigma_w", Dimension::stress, "kPa", Provenance::measured),
           columns::angle("dem_angle", "DEM secant angle"),
           columns::angle("locus_angle", "locus secant angle"),
           columns::angle("difference", "DEM - locus")});
  for (const CalibratedPair& p : pairs)
    for (const calibration::WallShearCheck& c : p.in_shear_test)
      t.add_row(
          {p.liner, c.normal_stress, c.dem_angle, c.locus_angle, c.dem_angle - c.locus_angle});
  return t;
}

Table shear_cell_table(const CalibratedBulk& b) {
  Table t("shear_cell", "Shear cell and the Jenike level its targets come from",
          {Column("pre_shear_stress", "sigma_P", Dimension::stress, "kPa", Provenance::measured),
           Column("pre_shear_shear", "tau_P", Dimension::stress, "kPa", Provenance::measured),
           Column("shear_points", "points", std::nullopt, "", Provenance::measured, 4),
           Column("bulk_density", "rho_b lab", Dimension::density, "kg/m^3", Provenance::measured),
           Column("sphere_diameter", "d rig", Dimension::length, "mm", Provenance::measured),
           Column("particles", "spheres", std::nullopt, "", Provenance::measured, 4),
           Column("replicates", "packings per point", std::nullopt, "", Provenance::measured, 4),
           Column("rig_runs", "runs", std::nullopt, "", Provenance::standard, 4)});
  const calibration::CalibrationResult& r = b.outcome.result;
  t.add_row({b.stage.level.pre_shear.sigma, b.stage.level.pre_shear.tau,
             static_cast<double>(b.stage.level.points.size()), b.stage.bulk_density,
             2.0 * b.stage.particle_radius, static_cast<double>(b.stage.particle_count),
             static_cast<double>(b.stage.replicates),
             static_cast<double>(r.evaluations_run + r.evaluations_cached)});
  return t;
}

/// σ_c against σ_1 per Jenike level: the lab's and the cell's at the calibrated values, both by
/// the linear-IYL construction (calibration/shear_cell_fit.h).
Table flow_function_table(const CalibratedBulk& b) {
  Table t(
      "flow_function",
      "Flow function: unconfined yield strength against major consolidation stress, lab "
      "levels and the DEM shear cell at the calibrated values (linear IYL at both)",
      {Column("pre_shear_stress", "sigma_P", Dimension::stress, "kPa", Provenance::measured),
       Column("lab_sigma_1", "sigma_1 lab", Dimension::stress, "kPa", Provenance::derived),
       Column("lab_sigma_c", "sigma_c lab", Dimension::stress, "kPa", Provenance::derived),
       Column("dem_sigma_1", "sigma_1 DEM", Dimension::stress, "kPa", Provenance::derived),
       Column("dem_sigma_c", "sigma_c DEM", Dimension::stress, "kPa", Provenance::derived),
       Column("dem_sigma_c_spread", "s (packings)", Dimension::stress, "kPa", Provenance::derived),
       Column("lab_ff_c", "ff_c lab", Dimension::fraction, "-", Provenance::derived, 4),
       Column("dem_ff_c", "ff_c DEM", Dimension::fraction, "-", Provenance::derived, 4),
       Column("packings", "packings", std::nullopt, "", Provenance::measured, 4),
       columns::text("calibrated", "calibrated level")});
  const auto ratio = [](double sigma_1, double sigma_c) {
    return cell(sigma_c > 0.0 ? std::optional<double>(sigma_1 / sigma_c) : std::nullopt);
  };
  for (const calibration::FlowFunctionPoint& p : b.flow_function)
    t.add_row({p.lab.sigma_P, p.lab.sigma_1, p.lab.sigma_c, p.dem_sigma_1, p.dem_sigma_c,
               p.dem_sigma_c_spread, ratio(p.lab.sigma_1, p.lab.sigma_c),
               ratio(p.dem_sigma_1, p.dem_sigma_c), static_cast<double>(p.dem.size()),
               std::string(p.lab.sigma_P == b.stage.level.pre_shear.sigma ? "yes" : "")});
  return t;
}

Table draw_down_table(const CalibratedDrawDown& d) {
  Table t(
      "draw_down", "Slot-discharge rig and the draw-down test its targets come from",
      {Column("slot_width", "B", Dimension::length, "mm", Provenance::measured),
       Column("slot_length", "L lab", Dimension::length, "mm", Provenance::measured),
       Column("mass_flow", "W lab", Dimension::mass_flow, "kg/s", Provenance::measured),
       Column("bulk_density", "rho_b lab", Dimension::density, "kg/m^3", Provenance::measured),
       Column("ore_d50", "d50 lab", Dimension::length, "mm", Provenance::measured),
       Column("lab_flow_coefficient", "C lab", Dimension::fraction, "-", Provenance::derived, 4),
       columns::angle("drained_angle", "eps_D lab", Provenance::measured),
       Column("sphere_diameter", "d rig", Dimension::length, "mm", Provenance::measured),
       Column("slot_diameters", "B / d rig", Dimension::fraction, "-", Provenance::derived, 4),
       Column("box_width", "box width", Dimension::length, "mm", Provenance::derived),
       Column("box_depth", "box depth (periodic)", Dimension::length, "mm", Provenance::derived),
       Column("particles", "spheres", std::nullopt, "", Provenance::measured, 4),
       Column("replicates", "packings per point", std::nullopt, "", Provenance::measured, 4),
       Column("rig_runs", "runs", std::nullopt, "", Provenance::standard, 4)});
  const calibration::DrawDownLab& lab = d.stage.lab;
  const dem::rigs::SlotDischargeSetup& rig = d.outcome.rig;
  const calibration::CalibrationResult& r = d.outcome.result;
  // Optional cells through cell(): a ternary per cell trips GCC 12's maybe-uninitialized.
  const auto if_rate = [&lab](double v) {
    return cell(lab.mass_flow ? std::optional<double>(v) : std::nullopt);
  };
  std::vector<Cell> row;
  row.emplace_back(lab.slot_width);
  row.push_back(if_rate(lab.slot_length));
  row.push_back(cell(lab.mass_flow));
  row.push_back(if_rate(lab.bulk_density));
  row.push_back(cell(lab.particle_diameter > 0.0 ? std::optional<double>(lab.particle_diameter)
                                                 : std::nullopt));
  row.push_back(if_rate(d.outcome.lab_flow_coefficient));
  row.push_back(cell(lab.drained_angle));
  for (const double v : {2.0 * rig.particle_radius, rig.slot_width / (2.0 * rig.particle_radius),
                         rig.box_width, rig.box_depth, static_cast<double>(rig.particle_count),
                         static_cast<double>(d.stage.replicates),
                         static_cast<double>(r.evaluations_run + r.evaluations_cached)})
    row.emplace_back(v);
  t.add_row(std::move(row));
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
std::string response_plot(const calibration::CalibrationResult& r,
                          const std::vector<calibration::Parameter>& boxes,
                          const std::vector<std::string>& fields, std::size_t k, std::size_t j,
                          const std::string& target_name) {
  const calibration::Parameter& par = boxes.at(j);
  const auto [unit, scale] = parameter_unit(fields[j]);
  const std::string response = r.surfaces[k].response;
  const std::string quantity =
      is_slip_angle(response)                                        ? "secant wall friction angle"
      : is_shear_cell_angle(response)                                ? "secant angle tau/sigma"
      : response == calibration::shear_cell_bulk_density_response    ? "bulk density"
      : response == calibration::draw_down_flow_coefficient_response ? "Beverloo flow coefficient C"
      : response == calibration::draw_down_drained_angle_response    ? "drained angle"
                                                                     : "retained";
  SvgPlot plot(fmt::format("{} against {}", target_name, fields[j]),
               fmt::format("{} [{}]", fields[j], unit),
               fmt::format("{} [{}]", quantity, response_unit(response)));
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

/// The measured yield locus beside the DEM's at the calibrated values: the level's pre-shear and
/// shear points (σ, τ) and, at the same σ, τ = σ tan θ of each confirmation run's secant angle θ.
std::string yield_locus_plot(const CalibratedBulk& b) {
  const design::ShearTest& level = b.stage.level;
  const calibration::CalibrationResult& r = b.outcome.result;
  SvgPlot plot(fmt::format("Yield locus of {}: test and calibrated DEM", b.stage.name),
               "normal stress sigma [kPa]", "shear stress tau [kPa]");
  std::vector<double> sigma{level.pre_shear.sigma / 1e3}, tau{level.pre_shear.tau / 1e3};
  for (const design::StressPoint& p : level.points) {
    sigma.push_back(p.sigma / 1e3);
    tau.push_back(p.tau / 1e3);
  }
  plot.markers("Jenike test: pre-shear and IYL points", sigma, tau, plot_colour::ore(0));
  // The shear cell's responses: the pre-shear angle, then one secant angle per shear point.
  std::vector<double> dx, dy;
  for (const calibration::Evaluation& e : r.confirmations)
    for (std::size_t i = 0; i < sigma.size() && i < e.responses.size(); ++i) {
      dx.push_back(sigma[i]);
      dy.push_back(sigma[i] * std::tan(e.responses[i] * degree));
    }
  plot.markers("DEM shear cell at the calibrated values (confirmation runs)", dx, dy,
               plot_colour::dem);
  plot.x_from_zero();
  plot.y_from_zero();
  return plot.render();
}

/// τ_w against σ_w on the pair's liner: the laboratory's wall shear points and their pooled
/// locus, the DEM's at the calibrated values in the calibration's rig (every confirmation run)
/// and in the other rig (the pair in flow, or in the slow wall shear test).
std::string wall_yield_locus_plot(const CalibratedPair& p) {
  const calibration::WallLab& lab = p.stage.lab;
  SvgPlot plot(fmt::format("Wall yield locus on {}: test and calibrated DEM", p.liner),
               "wall normal stress sigma_w [kPa]", "wall shear stress tau_w [kPa]");
  std::vector<double> lx, ly;
  double top = 0.0;
  for (const design::StressPoint& q : p.lab_wall_points) {
    lx.push_back(q.sigma / 1e3);
    ly.push_back(q.tau / 1e3);
    top = std::max(top, q.sigma);
  }
  if (!lx.empty())
    plot.markers("wall shear tests (lab)", lx, ly, plot_colour::ore(0));
  for (const calibration::WallShearLoad& load : p.outcome.loads)
    top = std::max(top, load.normal_stress);
  top *= 1.1;
  plot.line(fmt::format("wall yield locus, pooled: phi_w {:.1f} deg, tau_wa {:.3g} kPa",
                        lab.phi_w / degree, lab.tau_wa / 1e3),
            {0.0, top / 1e3}, {lab.tau_wa / 1e3, (lab.tau_wa + top * std::tan(lab.phi_w)) / 1e3},
            plot_colour::ore(0));
  // The calibration rig's responses: one secant angle [deg] per load, first in every run.
  std::vector<double> dx, dy;
  for (const calibration::Evaluation& e : p.outcome.result.confirmations)
    for (std::size_t k = 0; k < p.outcome.loads.size() && k < e.responses.size(); ++k) {
      const double sigma = p.outcome.loads[k].normal_stress;
      dx.push_back(sigma / 1e3);
      dy.push_back(sigma * std::tan(e.responses[k] * degree) / 1e3);
    }
  const bool in_flow = p.stage.rig == calibration::WallRig::sliding_layer;
  plot.markers(fmt::format("DEM {} at the calibrated values (confirmation runs)",
                           in_flow ? "sliding layer" : "wall shear test"),
               dx, dy, plot_colour::dem);
  std::vector<double> ox, oy;
  bool held = false;
  for (const calibration::WallFlowPoint& f : p.in_flow) {
    ox.push_back(f.normal_stress / 1e3);
    oy.push_back(f.dem_ratio * f.normal_stress / 1e3);
    held = held || !f.slid;
  }
  for (const calibration::WallShearCheck& c : p.in_shear_test) {
    ox.push_back(c.normal_stress / 1e3);
    oy.push_back(c.normal_stress * std::tan(c.dem_angle) / 1e3);
  }
  if (!ox.empty())
    plot.markers(in_flow ? std::string("DEM slow wall shear test, the same pair")
                         : std::string("DEM sliding layer (in flow), the same pair") +
                               (held ? "; a layer that held: at least this" : ""),
                 ox, oy, plot_colour::liner(1));
  plot.x_from_zero();
  plot.y_from_zero();
  return plot.render();
}

/// σ_c against σ_1: the lab's levels joined, the cell's packings and their means joined.
std::string flow_function_plot(const CalibratedBulk& b) {
  SvgPlot plot(fmt::format("Flow function of {}: test and calibrated DEM", b.stage.name),
               "major consolidation stress sigma_1 [kPa]",
               "unconfined yield strength sigma_c [kPa]");
  // In consolidation order, so that the lines join the levels however the case lists them.
  std::vector<calibration::FlowFunctionPoint> levels = b.flow_function;
  std::sort(levels.begin(), levels.end(),
            [](const auto& l, const auto& r) { return l.lab.sigma_P < r.lab.sigma_P; });
  std::vector<double> lx, ly, mx, my, px, py;
  for (const calibration::FlowFunctionPoint& p : levels) {
    lx.push_back(p.lab.sigma_1 / 1e3);
    ly.push_back(p.lab.sigma_c / 1e3);
    mx.push_back(p.dem_sigma_1 / 1e3);
    my.push_back(p.dem_sigma_c / 1e3);
    for (const calibration::ShearCellFit& f : p.dem) {
      px.push_back(f.sigma_1 / 1e3);
      py.push_back(f.sigma_c / 1e3);
    }
  }
  plot.markers("Jenike test levels", lx, ly, plot_colour::ore(0));
  plot.line("", lx, ly, plot_colour::ore(0), true);
  // DEM colours apart from the test's (ore 0 and liner 0 share a colour).
  plot.markers("DEM shear cell, each packing", px, py, plot_colour::conveyor);
  plot.markers("DEM, mean of the packings", mx, my, plot_colour::dem);
  plot.line("", mx, my, plot_colour::dem);
  plot.x_from_zero();
  plot.y_from_zero();
  return plot.render();
}

/// "48.0 deg", or the bound the one-layer angle is known by.
std::string one_layer_angle_text(const design::EffectiveAngleFromTests& a) {
  switch (a.status) {
  case design::EffectiveAngleStatus::interpolated:
    return fmt::format("{:.1f} deg", a.beta / degree);
  case design::EffectiveAngleStatus::below_at_every_angle:
    return fmt::format("at or below {:.0f} deg (the flattest plate)", a.beta / degree);
  case design::EffectiveAngleStatus::above_at_every_angle:
    break;
  }
  return fmt::format("above {:.0f} deg (the steepest plate)", a.beta / degree);
}

/// Retained mass per area against plate angle: the test, the confirmation runs at the calibrated
/// values, and with the design beside the test, one particle layer and its critical angle.
std::string residual_mass_plot(const CalibratedPair& p) {
  const auto& lab = *p.stage.lab.residual_mass;
  SvgPlot plot(fmt::format("Residual mass on {}: test, calibrated DEM and the design", p.liner),
               "plate angle beta [deg]", "retained m_1 / A_ws [kg/m^2]");
  std::vector<double> x, y;
  for (const auto& pt : lab.points) {
    x.push_back(pt.plate_angle / degree);
    y.push_back(pt.retained_mass / lab.sample_area);
  }
  plot.markers("test", x, y, plot_colour::ore(0));
  const std::vector<double> dy = calibration::retained_achieved(p.outcome.result, p.liner);
  if (dy.size() == x.size())
    plot.line("DEM at the calibrated values (mean of the confirmation runs)", x, dy,
              plot_colour::liner(0));
  if (p.design) {
    const DesignBesideTest& d = *p.design;
    double top = 0.0;
    for (std::size_t k = 0; k < y.size(); ++k)
      top = std::max({top, y[k], k < dy.size() ? dy[k] : 0.0});
    top = std::max(top, d.one_layer) * 1.05;
    const double lo = std::min(x.front(), d.critical_angle.value_or(x.front()) / degree) - 5.0;
    plot.line(fmt::format("one particle layer, rho_b d50 = {:.2f} kg/m^2", d.one_layer), {lo, 90.0},
              {d.one_layer, d.one_layer}, plot_colour::ore(0), true);
    if (d.critical_angle) {
      const double b = *d.critical_angle / degree;
      plot.line(fmt::format("design's {}critical liner angle {:.1f} deg ({} governs, {:g} m/s)",
                            d.running_only ? "running " : "", b, d.governs, d.impact_velocity),
                {b, b}, {0.0, top}, plot_colour::liner(1), true);
    }
  }
  plot.y_from_zero();
  return plot.render();
}

/// The test's and the DEM's retained mass at each plate angle beside the design's critical angle.
Table residual_mass_table(const CalibratedPair& p) {
  const auto& lab = *p.stage.lab.residual_mass;
  Table t(fmt::format("residual_mass_{}", file_part(p.liner)),
          fmt::format("Residual mass on {}: the test, the calibrated DEM and the design's critical "
                      "liner angle",
                      p.liner),
          {columns::angle("plate_angle", "beta", Provenance::measured),
           Column("test_retained", "m_1/A_ws test", Dimension::areal_density, "kg/m^2",
                  Provenance::measured),
           Column("dem_retained", "m_1/A_ws DEM", Dimension::areal_density, "kg/m^2",
                  Provenance::derived),
           Column("test_layers", "layers test", Dimension::fraction, "-", Provenance::derived, 4),
           Column("dem_layers", "layers DEM", Dimension::fraction, "-", Provenance::derived, 4),
           columns::text("beside_design", "against the design's critical angle")});
  const std::vector<double> dy = calibration::retained_achieved(p.outcome.result, p.liner);
  for (std::size_t k = 0; k < lab.points.size(); ++k) {
    const double beta = lab.points[k].plate_angle;
    const double test = lab.points[k].retained_mass / lab.sample_area;
    const std::optional<double> dem = k < dy.size() ? std::optional<double>(dy[k]) : std::nullopt;
    std::optional<double> test_layers, dem_layers;
    std::string beside;
    if (p.design) {
      test_layers = test / p.design->one_layer;
      if (dem)
        dem_layers = *dem / p.design->one_layer;
      if (p.design->critical_angle)
        beside = beta >= *p.design->critical_angle ? "steeper: design keeps it clean"
                                                   : "flatter: design lets it coat";
    }
    t.add_row({beta, test, cell(dem), cell(test_layers), cell(dem_layers), beside});
  }
  return t;
}

/// The design's critical angle beside the test's and the DEM's one-layer angles, one row.
Table design_beside_test_table(const CalibratedPair& p) {
  const DesignBesideTest& d = *p.design;
  Table t(
      fmt::format("design_beside_residual_mass_{}", file_part(p.liner)),
      fmt::format("The design's critical liner angle on {} beside the angle where the "
                  "retained mass falls below one particle layer, rho_b d50, in the test and "
                  "in the calibrated DEM",
                  p.liner),
      {columns::angle("critical_angle", "beta_c design"), columns::text("kind", "angle"),
       columns::text("governs", "governs"),
       Column("impact_velocity", "v", Dimension::velocity, "m/s", Provenance::measured),
       Column("one_layer", "rho_b d50", Dimension::areal_density, "kg/m^2", Provenance::derived),
       columns::angle("test_angle", "one layer, test"), columns::text("test_status", "test"),
       columns::angle("dem_angle", "one layer, DEM"), columns::text("dem_status", "DEM"),
       columns::angle("dem_minus_test", "DEM - test"),
       columns::angle("test_minus_design", "test - design")});
  const auto interpolated = [](const design::EffectiveAngleFromTests& a) {
    return a.status == design::EffectiveAngleStatus::interpolated;
  };
  Cell dem_minus_test = cell(std::nullopt), test_minus_design = cell(std::nullopt);
  if (interpolated(d.test_angle) && interpolated(d.dem_angle))
    dem_minus_test = d.dem_angle.beta - d.test_angle.beta;
  if (interpolated(d.test_angle) && d.critical_angle)
    test_minus_design = d.test_angle.beta - *d.critical_angle;
  t.add_row({cell(d.critical_angle),
             std::string(!d.critical_angle ? "none"
                         : d.running_only  ? "running critical"
                                           : "critical"),
             d.governs, d.impact_velocity, d.one_layer, d.test_angle.beta,
             std::string(design::name_of(d.test_angle.status)), d.dem_angle.beta,
             std::string(design::name_of(d.dem_angle.status)), dem_minus_test, test_minus_design});
  return t;
}

/// One line: the design's critical angle beside the test's and the DEM's one-layer angles, and
/// by how much they differ.
std::string design_beside_test_line(const CalibratedPair& p, const std::string& species) {
  const DesignBesideTest& d = *p.design;
  std::string line = fmt::format("{} on {}: ", species, p.liner);
  if (d.critical_angle)
    line += fmt::format("the design's {}critical liner angle is {:.1f} deg ({} governs, at {:g} "
                        "m/s{})",
                        d.running_only ? "running " : "", *d.critical_angle / degree, d.governs,
                        d.impact_velocity,
                        d.running_only ? fmt::format("; {}", d.no_angle_reason) : "");
  else
    line += fmt::format("the design gives no critical liner angle ({})", d.no_angle_reason);
  line += fmt::format("; the retained mass falls below one particle layer (rho_b d50 = {:.2f} "
                      "kg/m^2) in the test {}, in the calibrated DEM {}",
                      d.one_layer, one_layer_angle_text(d.test_angle),
                      one_layer_angle_text(d.dem_angle));
  const bool both = d.test_angle.status == design::EffectiveAngleStatus::interpolated &&
                    d.dem_angle.status == design::EffectiveAngleStatus::interpolated;
  if (both)
    line +=
        fmt::format(" (DEM - test {:+.1f} deg)", (d.dem_angle.beta - d.test_angle.beta) / degree);
  if (d.critical_angle && d.test_angle.status == design::EffectiveAngleStatus::interpolated)
    line += fmt::format("; the test's angle is {:.1f} deg {} the design's",
                        std::abs(d.test_angle.beta - *d.critical_angle) / degree,
                        d.test_angle.beta >= *d.critical_angle ? "steeper than" : "flatter than");
  return line;
}

/// A stage's summary line and warnings. `who` names the stage ("LCID on ceramic"), `note` follows
/// the status ("" or " (each design point averaged over 2 packings)"). The summary of targets not
/// met already lists the fit warnings and the bounds reached, so they are added only when every
/// target is met.
void stage_summary(Report& rep, const std::string& who, const calibration::CalibrationResult& r,
                   const std::string& note) {
  rep.summary.push_back(fmt::format(
      "{}: {}{}", who, r.all_met ? "every target met" : "NOT every target met (see the warnings)",
      note));
  if (!r.all_met) {
    rep.warnings.push_back(fmt::format("{}: {}", who, r.summary));
    return;
  }
  for (const std::string& w : r.warnings)
    rep.warnings.push_back(fmt::format("{}: {}", who, w));
  for (const std::string& b : r.inverse.at_bounds)
    rep.warnings.push_back(fmt::format("{}: {}", who, b));
}

/// The name of the target on `response` ("" when the response is only reported by the rigs).
std::string target_on(const calibration::CalibrationResult& r, const std::string& response) {
  std::string name;
  for (const calibration::TargetOutcome& o : r.inverse.targets)
    if (o.response == response)
      name = o.name;
  return name;
}

} // namespace

std::string response_unit(const std::string& named) {
  // A further Jenike level's cell answers in its first level's units.
  const std::string response = calibration::without_level_prefix(named);
  if (response == calibration::shear_cell_bulk_density_response ||
      response == calibration::draw_down_bulk_density_response)
    return "kg/m^3";
  if (response == calibration::draw_down_flow_coefficient_response)
    return "-";
  if (response == calibration::draw_down_drained_angle_response)
    return "deg";
  return is_slip_angle(response) || is_shear_cell_angle(response) ? "deg" : "kg/m^2";
}

Report calibration_report(const std::optional<CalibratedBulk>& bulk,
                          const std::optional<CalibratedDrawDown>& draw_down,
                          const std::vector<CalibratedPair>& pairs, const CalibrationSection& cal,
                          double moisture_content) {
  Report rep;
  rep.tables = {targets_table(bulk, draw_down, pairs), parameters_table(bulk, draw_down, pairs),
                surfaces_table(bulk, draw_down, pairs)};
  if (!pairs.empty()) {
    rep.tables.push_back(rigs_table(pairs));
    rep.tables.push_back(in_flow_table(pairs));
    rep.tables.push_back(in_shear_test_table(pairs));
  }
  const auto ore_of = [](const CalibratedPair& p) {
    return p.stage.materials.particle.name.empty() ? std::string("the ore")
                                                   : p.stage.materials.particle.name;
  };
  const double deg = 180.0 / std::numbers::pi;
  for (const CalibratedPair& p : pairs)
    for (const calibration::WallShearCheck& c : p.in_shear_test)
      if (std::abs(c.dem_angle - c.locus_angle) > p.stage.slip_angle_tolerance)
        rep.warnings.push_back(fmt::format(
            "{} on {} calibrated in flow reads {:.1f} deg in the slow wall shear test at {:g} kPa "
            "against the locus's {:.1f} deg ({:+.1f} deg): the two rigs read the pair differently "
            "(docs/calibration.md §2a, §2c); the verification uses the pair in flow",
            ore_of(p), p.liner, c.dem_angle * deg, c.normal_stress / 1e3, c.locus_angle * deg,
            (c.dem_angle - c.locus_angle) * deg));
  for (const CalibratedPair& p : pairs)
    for (const calibration::WallFlowPoint& f : p.in_flow)
      if (std::abs(f.dem_ratio / f.locus_ratio - 1.0) > calibration::wall_flow_band)
        rep.warnings.push_back(fmt::format(
            "{} on {} in flow at {:g} kPa: the sliding layer's tau/p is {}{:.3f} against the "
            "wall yield locus's {:.3f} ({:+.0f} %): a stream on this liner is held {} than the "
            "locus says (docs/calibration.md §2c)",
            ore_of(p), p.liner, f.normal_stress / 1e3, f.slid ? "" : "at least ", f.dem_ratio,
            f.locus_ratio, 100.0 * (f.dem_ratio / f.locus_ratio - 1.0),
            f.dem_ratio > f.locus_ratio ? "harder" : "less"));
  if (bulk) {
    rep.tables.push_back(shear_cell_table(*bulk));
    const calibration::CalibrationResult& r = bulk->outcome.result;
    const std::string who = fmt::format("{} on {} (bulk)", cal.species, cal.species);
    stage_summary(
        rep, who, r,
        fmt::format(" (each design point averaged over {} packings)", bulk->stage.replicates));
    // The pre-shear angle and the lowest-stress IYL point (where cohesion shows most), per
    // parameter; the yield loci side by side.
    for (std::size_t k = 0; k < r.surfaces.size() && k < 2; ++k) {
      const std::string target_name = target_on(r, r.surfaces[k].response);
      for (std::size_t j = 0; j < bulk->stage.fields.size(); ++j) {
        const std::string name =
            fmt::format("calibration_bulk_{}_{}.svg", k == 0 ? "pre_shear" : "lowest_iyl_point",
                        file_part(bulk->stage.fields[j]));
        rep.files.emplace_back(
            name, response_plot(r, bulk->outcome.boxes, bulk->stage.fields, k, j, target_name));
        rep.captions.emplace_back(
            name, fmt::format("{} in the shear cell: the rig runs of the design (every packing), "
                              "the quadratic surface through the calibrated point, the lab "
                              "target with its tolerance, and the confirmation runs",
                              target_name));
      }
    }
    rep.files.emplace_back("calibration_bulk_yield_locus.svg", yield_locus_plot(*bulk));
    rep.captions.emplace_back("calibration_bulk_yield_locus.svg",
                              "The Jenike level's pre-shear and IYL points beside the DEM shear "
                              "cell's at the calibrated particle-particle values");
    if (!bulk->flow_function.empty()) {
      const std::vector<calibration::FlowFunctionPoint>& ff = bulk->flow_function;
      // The lowest and the highest consolidation, whatever order the case lists its levels in.
      const auto by_stress = [](const calibration::FlowFunctionPoint& a,
                                const calibration::FlowFunctionPoint& b) {
        return a.lab.sigma_P < b.lab.sigma_P;
      };
      const calibration::FlowFunctionPoint& low =
          *std::min_element(ff.begin(), ff.end(), by_stress);
      const calibration::FlowFunctionPoint& high =
          *std::max_element(ff.begin(), ff.end(), by_stress);
      rep.tables.push_back(flow_function_table(*bulk));
      rep.files.emplace_back("calibration_bulk_flow_function.svg", flow_function_plot(*bulk));
      rep.captions.emplace_back(
          "calibration_bulk_flow_function.svg",
          "Unconfined yield strength against major consolidation stress at every Jenike level "
          "of the sample: the test, and the DEM shear cell at the calibrated particle-particle "
          "values (one level fitted, the others predicted)");
      // The trend in one line: the lab's and the DEM's σ_c from the lowest level to the highest.
      rep.summary.push_back(fmt::format(
          "{} flow function over {} levels: sigma_c from {:.3g} to {:.3g} kPa in the test "
          "(sigma_1 {:.3g} to {:.3g} kPa), {:.3g} to {:.3g} kPa in the DEM cell (sigma_1 {:.3g} "
          "to {:.3g} kPa)",
          who, ff.size(), low.lab.sigma_c / 1e3, high.lab.sigma_c / 1e3, low.lab.sigma_1 / 1e3,
          high.lab.sigma_1 / 1e3, low.dem_sigma_c / 1e3, high.dem_sigma_c / 1e3,
          low.dem_sigma_1 / 1e3, high.dem_sigma_1 / 1e3));
      const bool lab_rises = high.lab.sigma_c > low.lab.sigma_c;
      const bool dem_rises = high.dem_sigma_c > low.dem_sigma_c;
      if (lab_rises != dem_rises)
        rep.warnings.push_back(fmt::format(
            "{}: the DEM's sigma_c {} with consolidation where the test's {}: the calibrated "
            "values fit one level and do not carry its trend",
            who, dem_rises ? "rises" : "does not rise", lab_rises ? "rises" : "does not"));
      // Level by level against the test's flow function at the DEM's σ_1: a DEM ore stronger
      // than the ore arches and holds deposits the ore would not at that consolidation.
      const std::vector<double> ratio = calibration::flow_function_strength_ratio(ff);
      const double band = calibration::flow_function_strength_band;
      for (std::size_t i = 0; i < ff.size(); ++i)
        if (std::isfinite(ratio[i]) && (ratio[i] > band || ratio[i] < 1.0 / band))
          rep.warnings.push_back(fmt::format(
              "{} flow function at sigma_P = {:.3g} kPa: the DEM cell's sigma_c {:.3g} kPa is "
              "{:.0f} % {} the test's {:.3g} kPa at its sigma_1 of {:.3g} kPa (band x{:g}): "
              "the DEM ore is {} than the ore at that consolidation, so it {} where the ore "
              "would {} (docs/calibration.md §7)",
              who, ff[i].lab.sigma_P / 1e3, ff[i].dem_sigma_c / 1e3,
              100.0 * std::abs(ratio[i] - 1.0), ratio[i] > 1.0 ? "above" : "below",
              ff[i].dem_sigma_c / ratio[i] / 1e3, ff[i].dem_sigma_1 / 1e3, band,
              ratio[i] > 1.0 ? "stronger" : "weaker",
              ratio[i] > 1.0 ? "may arch or hold deposits" : "may flow",
              ratio[i] > 1.0 ? "flow" : "arch or hold them"));
      for (const calibration::FlowFunctionPoint& p : ff)
        for (const std::string& why : p.refused)
          rep.warnings.push_back(fmt::format(
              "{} flow function at sigma_P = {:.3g} kPa: a DEM packing left out, its yield locus "
              "not fitted ({})",
              who, p.lab.sigma_P / 1e3, why));
    }
  }
  if (draw_down) {
    rep.tables.push_back(draw_down_table(*draw_down));
    const calibration::CalibrationResult& r = draw_down->outcome.result;
    const std::string who = fmt::format("{} draw-down", cal.species);
    stage_summary(
        rep, who, r,
        fmt::format(" (each design point averaged over {} packings)", draw_down->stage.replicates));
    // Each targeted response (C, ε_D) against each parameter.
    for (std::size_t k = 0; k < r.surfaces.size(); ++k) {
      const std::string target_name = target_on(r, r.surfaces[k].response);
      if (target_name.empty())
        continue;
      for (std::size_t j = 0; j < draw_down->stage.fields.size(); ++j) {
        const std::string name =
            fmt::format("calibration_draw_down_{}_{}.svg",
                        r.surfaces[k].response == calibration::draw_down_flow_coefficient_response
                            ? "flow_coefficient"
                            : "drained_angle",
                        file_part(draw_down->stage.fields[j]));
        rep.files.emplace_back(name, response_plot(r, draw_down->outcome.boxes,
                                                   draw_down->stage.fields, k, j, target_name));
        rep.captions.emplace_back(
            name, fmt::format("{} in the slot-discharge rig: the rig runs of the design (every "
                              "packing; an arched pack at C = 0 and 90 deg), the quadratic "
                              "surface through the calibrated point, the lab target with its "
                              "tolerance, and the confirmation runs",
                              target_name));
      }
    }
  }
  for (const CalibratedPair& p : pairs) {
    const calibration::CalibrationResult& r = p.outcome.result;
    stage_summary(rep, fmt::format("{} on {}", cal.species, p.liner), r, "");
    for (std::size_t k = 0; k < r.surfaces.size(); ++k) {
      const std::string target_name = target_on(r, r.surfaces[k].response);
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
        rep.files.emplace_back(
            name, response_plot(r, p.outcome.boxes, p.stage.fields, k, j, target_name));
        rep.captions.emplace_back(
            name, fmt::format("{} on {}: the rig runs of the design, the quadratic surface "
                              "through the calibrated point, the lab target with its "
                              "tolerance, and the confirmation runs",
                              target_name, p.liner));
      }
    }
    {
      const std::string name =
          fmt::format("calibration_{}_wall_yield_locus.svg", file_part(p.liner));
      rep.files.emplace_back(name, wall_yield_locus_plot(p));
      rep.captions.emplace_back(
          name, fmt::format("Wall yield locus on {}: the laboratory's wall shear points and pooled "
                            "locus beside the DEM's at the calibrated values, in the calibration's "
                            "rig and in the other",
                            p.liner));
    }
    if (p.stage.lab.residual_mass) {
      const std::string name = fmt::format("calibration_{}_residual_mass.svg", file_part(p.liner));
      rep.files.emplace_back(name, residual_mass_plot(p));
      rep.captions.emplace_back(
          name, fmt::format("Residual mass on {} against plate angle: the test, the calibrated "
                            "DEM, one particle layer and the design's critical liner angle",
                            p.liner));
      rep.tables.push_back(residual_mass_table(p));
      if (p.design) {
        rep.tables.push_back(design_beside_test_table(p));
        rep.summary.push_back(design_beside_test_line(p, cal.species));
      }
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
