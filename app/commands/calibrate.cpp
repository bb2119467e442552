// `chute calibrate`: the case's DEM ore calibrated against the case's own laboratory tests
// (docs/calibration.md §7-8): first the ore-ore interaction in the shear cell against a Jenike
// level (calibration.bulk), then per liner pair, with those values, the wall shear test against
// the wall yield locus and the plate rig against the residual-mass tests; then a materials file
// the dem section includes.

#include "calibration/bulk_stage.h"
#include "calibration/draw_down_stage.h"
#include "calibration/wall_pair.h"

#include "app/case_file.h"
#include "app/commands/commands.h"
#include "app/commands/design_input.h"
#include "app/commands/output.h"
#include "app/report/calibration_report.h"
#include "core/errors.h"
#include "dem/contact/registry.h"
#include "design/adhesion/liner_angle_study.h"
#include "design/material/characterisation.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <numbers>
#include <optional>

namespace chute::app {
namespace {

constexpr double degree = std::numbers::pi / 180.0;

std::size_t species_index(const dem::SimulationSetup& s, const std::string& name, bool wall,
                          const std::string& key) {
  for (std::size_t i = 0; i < s.properties.species.size(); ++i)
    if (s.properties.species[i].name == name) {
      if (s.properties.species[i].is_wall != wall)
        throw InputError(key,
                         fmt::format("= '{}' is a {} species in dem.species (expected a {} "
                                     "species)",
                                     name, wall ? "particle" : "wall", wall ? "wall" : "particle"));
      return i;
    }
  throw InputError(key, fmt::format("= '{}' is not a species of dem.species", name));
}

/// A progress line on stderr: runs done, elapsed and time left at the mean rate so far.
class Progress {
public:
  Progress(std::string what, std::size_t total) : what_(std::move(what)), total_(total) {}
  /// Called from the rig threads.
  void step() {
    const std::lock_guard<std::mutex> lock(mutex_);
    ++done_;
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const double left =
        done_ < total_ ? elapsed / static_cast<double>(done_) * static_cast<double>(total_ - done_)
                       : 0.0;
    std::cerr << fmt::format("calibrate {}: rig run {} of about {}, {:.0f} s elapsed, about "
                             "{:.0f} s left\n",
                             what_, done_, total_, elapsed, left);
  }

private:
  std::string what_;
  std::size_t total_ = 0, done_ = 0;
  std::mutex mutex_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

std::string number(double v) {
  return fmt::format("{:.6g}", v);
}

std::string interaction_yaml(const std::string& a, const std::string& b,
                             const dem::Interaction& in) {
  std::string s =
      fmt::format("- {{between: [{}, {}], restitution: {} -, friction: {} -, "
                  "rolling_friction: {} -",
                  a, b, number(in.restitution), number(in.friction), number(in.rolling_friction));
  if (in.cohesion_energy_density != 0.0)
    s += fmt::format(", cohesion_energy_density: {} kJ/m^3",
                     number(in.cohesion_energy_density / 1e3));
  if (in.unloading_stiffness_ratio != 1.0)
    s += fmt::format(", unloading_stiffness_ratio: {} -", number(in.unloading_stiffness_ratio));
  if (in.pull_off_force != 0.0)
    s += fmt::format(", pull_off_force: {} N", number(in.pull_off_force));
  if (in.surface_energy != 0.0)
    s += fmt::format(", surface_energy: {} J/m^2", number(in.surface_energy));
  return s + "}\n";
}

/// The `dem.materials` file: the case's contact law and species with the calibrated
/// interactions, and where they came from (read back by read_dem_calibration).
std::string materials_yaml(const CaseFile& c, const dem::SimulationSetup& calibrated,
                           const CalibrationSection& cal, const std::string& case_file,
                           const std::optional<CalibratedBulk>& bulk,
                           const std::optional<CalibratedDrawDown>& draw_down,
                           const std::vector<CalibratedPair>& pairs, double moisture_content) {
  const dem::ContactProperties& p = calibrated.properties;
  bool all_met =
      (!bulk || bulk->outcome.result.all_met) && (!draw_down || draw_down->outcome.result.all_met);
  for (const CalibratedPair& pair : pairs)
    all_met = all_met && pair.outcome.result.all_met;
  std::string y = fmt::format(
      "# DEM materials written by chute calibrate from {} (case '{}'). The dem section takes\n"
      "# them with  dem: {{materials: {{include: <this file>}}, ...}}  (docs/calibration.md §8).\n"
      "calibration:\n  provenance: calibrated\n  case: '{}'\n  ore: {}\n  moisture_content: {} "
      "%\n  particle_diameter: {} mm\n  coarse_graining: {}\n  all_targets_met: {}\n  targets:\n",
      case_file, c.name, case_file, cal.ore, number(100 * moisture_content),
      number(1e3 * cal.particle_diameter), dem::name_of(cal.rule), all_met ? "true" : "false");
  const auto targets_of = [&y](const calibration::CalibrationResult& r) {
    for (std::size_t i = 0; i < r.targets.size(); ++i) {
      const calibration::ConfirmedTarget& t = r.targets[i];
      const std::string unit = response_unit(r.inverse.targets.at(i).response);
      y += fmt::format("  - {{name: '{}', measured: {} {}, achieved: {} {}, tolerance: {} {}, "
                       "status: {}}}\n",
                       t.name, number(t.measured), unit, number(t.achieved), unit,
                       number(t.tolerance), unit, calibration::to_string(t.status));
    }
  };
  if (bulk)
    targets_of(bulk->outcome.result);
  if (draw_down)
    targets_of(draw_down->outcome.result);
  for (const CalibratedPair& pair : pairs)
    targets_of(pair.outcome.result);
  const dem::ContactModelSpec& m = calibrated.model;
  y += fmt::format("contact: {{normal: {}, cohesion: {}, rolling: {}, limit_force: {}, "
                   "tangential_damping: {}, tangential_reduce: {}}}\n",
                   dem::case_file_word(m.normal), dem::case_file_word(m.cohesion),
                   dem::case_file_word(m.rolling), p.options.limit_force ? "true" : "false",
                   p.options.tangential_damping ? "true" : "false",
                   p.options.tangential_reduce ? "true" : "false");
  y += "species:\n";
  if (bulk && calibration::varies_sphere_density(bulk->stage.fields))
    y += fmt::format("# {}'s density is bulk-calibrated against the sample's bulk density, not "
                     "its solid density\n# (docs/calibration.md §8).\n",
                     cal.species);
  for (const dem::Material& s : p.species) {
    y += fmt::format("- {{name: {}{}, youngs_modulus: {} MPa, poisson_ratio: {} -", s.name,
                     s.is_wall ? ", wall: true" : "", number(s.youngs_modulus / 1e6),
                     number(s.poisson_ratio));
    if (!s.is_wall)
      y += fmt::format(", density: {} kg/m^3", number(s.density));
    if (s.contact_angle != 0.0)
      y += fmt::format(", contact_angle: {} deg", number(s.contact_angle / degree));
    if (s.liquid_content != 0.0)
      y += fmt::format(", liquid_content: {} -", number(s.liquid_content));
    y += "}\n";
  }
  y += "interactions:\n";
  const std::size_t n = p.species_count();
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = a; b < n; ++b)
      if (!(p.species[a].is_wall && p.species[b].is_wall))
        y += interaction_yaml(p.species[a].name, p.species[b].name, p.interaction(a, b));
  if (dem::moves_liquid(m)) // the liquid bridge's settings
    y += fmt::format("liquid_bridge: {{surface_tension: {} N/m, viscosity: {} Pa s, "
                     "min_separation_ratio: {} -, max_separation_ratio: {} -}}\n",
                     number(p.liquid.surface_tension), number(p.liquid.viscosity),
                     number(p.liquid.min_separation_ratio), number(p.liquid.max_separation_ratio));
  if (m.normal == dem::NormalModel::eepa)
    y += fmt::format("eepa: {{overlap_exponent: {} -, adhesion_exponent: {} -}}\n",
                     number(p.eepa.overlap), number(p.eepa.adhesion));
  return y;
}

/// The case-file key behind a key of the shear cell or its stage (shear_cell.materials.
/// particle_particle.friction -> calibration.bulk.vary.friction), for an error the rig's own
/// check raises at a point of the box.
std::string case_key_of(const std::string& rig_key, const CalibrationBulk& bulk) {
  const std::string varied = "shear_cell.materials.particle_particle.";
  if (rig_key.rfind(varied, 0) == 0) {
    const std::string field = rig_key.substr(varied.size());
    if (std::find(bulk.fields.begin(), bulk.fields.end(), field) != bulk.fields.end())
      return bulk.key + ".vary." + field;
  }
  if (rig_key == "shear_cell.materials.particle.density" &&
      calibration::varies_sphere_density(bulk.fields))
    return bulk.key + ".vary.density";
  if (rig_key == "shear_cell.particle_count")
    return bulk.key + ".particles";
  if (rig_key == "shear_cell.replicates")
    return bulk.key + ".replicates";
  if ((rig_key == "shear_cell.pre_shear_stress" || rig_key.rfind("shear_cell.level", 0) == 0) &&
      bulk.consolidation)
    return bulk.consolidation_key;
  // shear_cell.more_levels[k]...: the level more_consolidations[k] named.
  const std::string more = "shear_cell.more_levels[";
  if (rig_key.rfind(more, 0) == 0) {
    const std::size_t k = std::stoul(rig_key.substr(more.size()));
    if (k < bulk.more_consolidation_keys.size())
      return bulk.more_consolidation_keys[k];
  }
  return bulk.key;
}

/// The case-file key behind a key of the slot-discharge rig or the draw-down stage.
std::string case_key_of(const std::string& rig_key, const CalibrationDrawDown& draw_down) {
  const std::string varied = "slot_discharge.materials.particle_particle.";
  if (rig_key.rfind(varied, 0) == 0) {
    const std::string field = rig_key.substr(varied.size());
    if (std::find(draw_down.fields.begin(), draw_down.fields.end(), field) !=
        draw_down.fields.end())
      return draw_down.key + ".vary." + field;
  }
  if (rig_key == "slot_discharge.particle_count")
    return draw_down.key + ".particles";
  if (rig_key == "slot_discharge.slot_width" || rig_key == "slot_discharge.box_width")
    return draw_down.key + ".slot_width";
  const std::string stage = "calibration.draw_down";
  if (rig_key.rfind(stage, 0) == 0)
    return draw_down.key + rig_key.substr(stage.size());
  return draw_down.key;
}

/// The Jenike level of the sample whose pre-shear normal stress is nearest `wanted` (within
/// 20 %, else an InputError naming `key`), or the lowest without one.
std::size_t nearest_level(const design::OreSample& sample, std::optional<double> wanted,
                          const std::string& key, const std::string& bulk_key,
                          const std::string& sample_text) {
  const std::vector<design::ShearTest>& levels = sample.shear_tests;
  if (levels.empty())
    throw InputError(bulk_key, fmt::format("is given, but the {} sample has no shear tests to "
                                           "match the shear cell to",
                                           sample_text));
  std::size_t best = 0;
  const double w = wanted.value_or(0.0);
  for (std::size_t i = 1; i < levels.size(); ++i)
    if (std::abs(levels[i].pre_shear.sigma - w) < std::abs(levels[best].pre_shear.sigma - w))
      best = i;
  if (wanted && std::abs(levels[best].pre_shear.sigma - w) > 0.2 * w) {
    std::string there;
    for (const design::ShearTest& l : levels)
      there += fmt::format("{}{:.3g} kPa", there.empty() ? "" : ", ", l.pre_shear.sigma / 1e3);
    throw InputError(key, fmt::format("= {:.3g} kPa is not a consolidation level of the {} sample "
                                      "(expected a pre-shear normal stress within 20 % of one of "
                                      "{})",
                                      w / 1e3, sample_text, there));
  }
  return best;
}

/// The Jenike level of the sample the shear cell is matched to: the one whose pre-shear normal
/// stress is nearest `bulk.consolidation` (within 20 %), else the lowest.
std::size_t consolidation_level(const design::OreSample& sample, const CalibrationBulk& bulk,
                                const std::string& sample_text) {
  return nearest_level(sample, bulk.consolidation, bulk.consolidation_key, bulk.key, sample_text);
}

/// The levels `bulk.more_consolidations` name, each matched as the first; a level named twice,
/// or the first level again, is refused by its key.
std::vector<std::size_t> more_consolidation_levels(const design::OreSample& sample,
                                                   const CalibrationBulk& bulk, std::size_t first,
                                                   const std::string& sample_text) {
  std::vector<std::size_t> out;
  for (std::size_t k = 0; k < bulk.more_consolidations.size(); ++k) {
    const std::string& key = bulk.more_consolidation_keys[k];
    const std::size_t level =
        nearest_level(sample, bulk.more_consolidations[k], key, bulk.key, sample_text);
    if (level == first || std::find(out.begin(), out.end(), level) != out.end())
      throw InputError(key,
                       fmt::format("= {:.3g} kPa names the {:.3g} kPa level of the {} "
                                   "sample, which is fitted already (expected another level)",
                                   bulk.more_consolidations[k] / 1e3,
                                   sample.shear_tests[level].pre_shear.sigma / 1e3, sample_text));
    out.push_back(level);
  }
  return out;
}

/// The run options every stage takes from the section: its design, refinements and threads, at
/// least as many confirmation runs as packings per point (the achieved value then averages as
/// many packings as the design did), and its run cache in the output folder.
template <class Stage>
void stage_run_options(Stage& stage, const CalibrationSection& cal, std::size_t replicates,
                       const std::string& output_dir, const std::string& cache_name) {
  stage.design = cal.design;
  stage.confirmations = std::max(cal.confirmations, replicates);
  stage.refinements = cal.refinements;
  stage.threads = cal.threads;
  if (!output_dir.empty())
    stage.cache_file = std::filesystem::path(output_dir) / cache_name;
}

/// The rig runs a stage makes at most, for its progress line: the design's points times the
/// packings per point plus the confirmations, for the first design and each refinement.
template <class Stage> std::size_t stage_runs(const Stage& stage, std::size_t replicates) {
  const auto points =
      static_cast<std::size_t>(calibration::design_points(stage.parameters, stage.design).rows());
  return (points * replicates + stage.confirmations) * (1 + stage.refinements);
}

/// The case's liner_angle study (as `chute liner-angle` computes it), the design the residual-mass
/// plot sets beside the test; none without a liner_angle section. Checked before any rig runs.
std::optional<design::LinerAngleStudy> design_liner_angles(const CaseFile& c) {
  if (!c.liner_angle)
    return std::nullopt;
  return design::liner_angle_study(liner_angle_input(c, *c.liner_angle));
}

/// The design's critical angle for the sample on `liner` and the one-layer angles of the test
/// and of the calibrated DEM (the confirmation runs' retained masses, in the test's angle order).
DesignBesideTest design_beside_test(const design::LinerAngleStudy& study, const design::Ore& ore,
                                    std::size_t sample, const std::string& liner, double d50,
                                    const calibration::ResidualMassLab& lab,
                                    const calibration::CalibrationResult& result) {
  DesignBesideTest d;
  for (const design::LinerAngleRow& row : study.rows)
    if (row.ore == ore.name && row.liner == liner && row.sample == sample) {
      d.critical_angle = row.critical_angle ? row.critical_angle : row.running_critical_angle;
      d.running_only = !row.critical_angle && row.running_critical_angle;
      d.governs = row.governs ? design::name_of(*row.governs) : "";
      d.no_angle_reason = row.no_angle_reason;
      d.impact_velocity = row.v;
    }
  const double rho_b = ore.samples.at(sample).bulk_density;
  d.one_layer = rho_b * d50;
  std::vector<design::ResidualMassTest> test, dem;
  const std::vector<double> achieved = calibration::retained_achieved(result, liner);
  CHUTE_REQUIRE(achieved.size() == lab.points.size(), "one residual-mass target per test angle");
  for (std::size_t k = 0; k < lab.points.size(); ++k) {
    test.push_back({lab.points[k].plate_angle, lab.points[k].retained_mass, lab.sample_area, {}});
    dem.push_back({lab.points[k].plate_angle, achieved[k] * lab.sample_area, lab.sample_area, {}});
  }
  d.test_angle = design::effective_angle_from_tests(test, rho_b, d50);
  d.dem_angle = design::effective_angle_from_tests(dem, rho_b, d50);
  return d;
}
} // namespace

int run_calibrate(const CommonOptions& options, SourceMap& source) {
  const CaseFile c = read_case_file(options.case_file, source);
  if (!c.calibration)
    throw InputError("calibration", "is missing (chute calibrate runs the case's calibration "
                                    "section; docs/case-file.md)");
  if (!c.dem)
    throw InputError("dem", "is missing; chute calibrate takes the contact law and the values "
                            "it does not vary from the dem section");
  const CalibrationSection& cal = *c.calibration;
  const design::Ore* ore = nullptr;
  std::size_t ore_index = 0;
  for (std::size_t i = 0; i < c.material.ores.size(); ++i)
    if (c.material.ores[i].name == cal.ore) {
      ore = &c.material.ores[i];
      ore_index = i;
    }
  if (ore == nullptr)
    throw InputError("calibration.ore", fmt::format("= '{}' is not an ore of the case", cal.ore));
  const std::size_t sample =
      select_sample(*ore, cal.moisture_content, "calibration.moisture_content");
  const design::MaterialResult characterised = design::characterise(*ore, c.material.liners);
  const design::SampleResult& lab_sample = characterised.samples.at(sample);
  const std::size_t particle =
      species_index(*c.dem, cal.species, false,
                    c.calibration->species == cal.ore ? "calibration.ore" : "calibration.species");

  const std::string sample_text =
      fmt::format("{} {:g} %", ore->name, 100 * ore->samples[sample].moisture_content);

  // The bulk stage and every pair are checked before the first rig runs.
  std::optional<calibration::BulkStage> bulk_stage;
  if (cal.bulk) {
    const CalibrationBulk& b = *cal.bulk;
    const design::OreSample& lab = ore->samples[sample];
    const std::size_t level = consolidation_level(lab, b, sample_text);
    calibration::BulkStage stage;
    // The cell has no liner: its unused wall species is the ore's own material.
    stage.materials = dem::rigs::materials_of(*c.dem, particle, particle);
    stage.fields = b.fields;
    stage.parameters = b.parameters;
    stage.level = lab.shear_tests[level];
    for (const std::size_t more : more_consolidation_levels(lab, b, level, sample_text))
      stage.more_levels.push_back(lab.shear_tests[more]);
    stage.bulk_density = lab.bulk_density;
    stage.fit_bulk_density = b.fit_bulk_density;
    stage.name = sample_text;
    stage.particle_radius = 0.5 * cal.particle_diameter;
    stage.particle_count = b.particles;
    stage.cohesionless_preparation = b.cohesionless_preparation;
    stage.angle_tolerance = b.angle_tolerance / degree;
    stage.density_tolerance = b.density_tolerance;
    stage.replicates = b.replicates;
    stage_run_options(stage, cal, b.replicates, options.output_dir,
                      fmt::format("calibration_runs_{}_{}.csv", cal.species, cal.species));
    try {
      calibration::check_bulk_stage(stage, "shear_cell");
    } catch (const InputError& e) {
      throw InputError(case_key_of(e.key(), b), e.detail() + " (the shear cell's " + e.key() +
                                                    ", at a point of the box or the level)");
    }
    // The flow function's cells at every level of the sample, checked before any run too.
    if (lab.shear_tests.size() > 1) {
      try {
        calibration::check_flow_function(stage, lab.shear_tests, b.replicates, "shear_cell");
      } catch (const InputError& e) {
        throw InputError(b.key, fmt::format("{} (the shear cell's {}, matched to a Jenike level "
                                            "of the {} sample for the flow function)",
                                            e.detail(), e.key(), sample_text));
      }
    }
    bulk_stage = std::move(stage);
  }
  std::optional<calibration::DrawDownStage> draw_down_stage;
  if (cal.draw_down) {
    const CalibrationDrawDown& d = *cal.draw_down;
    const design::OreSample& lab = ore->samples[sample];
    calibration::DrawDownStage stage;
    // The box is the ore's own material (its base under a dead layer of ore): the stage's
    // responses are the bulk's, not a liner's. Its values follow the bulk stage's at run time.
    stage.materials = dem::rigs::materials_of(*c.dem, particle, particle);
    stage.fields = d.fields;
    stage.parameters = d.parameters;
    stage.lab.slot_width = d.slot_width;
    stage.lab.mass_flow = d.mass_flow;
    stage.lab.slot_length = d.slot_length;
    stage.lab.drained_angle = d.drained_angle;
    stage.lab.bulk_density = lab.bulk_density;
    stage.lab.particle_diameter = ore->d50.value_or(0.0);
    stage.name = sample_text;
    stage.particle_radius = 0.5 * cal.particle_diameter;
    stage.particle_count = d.particles;
    stage.flow_tolerance = d.flow_tolerance;
    stage.angle_tolerance = d.angle_tolerance / degree;
    stage.flow_weight = d.flow_weight;
    stage.angle_weight = d.angle_weight;
    stage.replicates = d.replicates;
    stage_run_options(stage, cal, d.replicates, options.output_dir,
                      fmt::format("calibration_runs_{}_draw_down.csv", cal.species));
    try {
      calibration::check_draw_down_stage(stage, "calibration.draw_down");
    } catch (const InputError& e) {
      const std::string key = case_key_of(e.key(), d);
      throw InputError(key, key == e.key() ? e.detail()
                                           : e.detail() + " (the slot-discharge rig's " + e.key() +
                                                 ", at a point of the box)");
    }
    draw_down_stage = std::move(stage);
  }
  std::vector<calibration::WallPairStage> stages;
  for (const CalibrationPair& pair : cal.pairs) {
    const std::size_t wall = species_index(*c.dem, pair.liner, true, pair.key + ".liner");
    const design::WallResult* walls = nullptr;
    for (const design::WallResult& w : lab_sample.walls)
      if (w.liner == pair.liner)
        walls = &w;
    if (walls == nullptr)
      throw InputError(pair.key + ".liner",
                       fmt::format("= '{}': the {} sample of {} at {:g} % has no wall tests on "
                                   "it, so the wall shear test has no target",
                                   pair.liner, ore->name, ore->name,
                                   100 * ore->samples[sample].moisture_content));
    calibration::WallPairStage stage;
    stage.materials = dem::rigs::materials_of(*c.dem, particle, wall);
    stage.fields = pair.fields;
    stage.parameters = pair.parameters;
    stage.lab.liner = pair.liner;
    stage.lab.phi_w = walls->pooled.phi_w;
    stage.lab.tau_wa = walls->pooled.tau_wa;
    for (const design::ResidualMassData& rm : c.residual_mass.at(ore_index))
      if (rm.sample == sample && rm.liner == pair.liner) {
        if (!rm.tests.impact_velocity)
          throw InputError(pair.key + ".liner",
                           fmt::format("= '{}': its residual-mass tests give no impact_velocity, "
                                       "which the plate rig needs",
                                       pair.liner));
        calibration::ResidualMassLab lab;
        lab.sample_area = rm.tests.sample_area;
        lab.impact_velocity = *rm.tests.impact_velocity;
        for (const auto& [beta, m_1] : rm.tests.tests)
          lab.points.push_back({beta, m_1});
        stage.lab.residual_mass = lab;
      }
    stage.particle_radius = 0.5 * cal.particle_diameter;
    stage.slip_angle_tolerance = cal.slip_angle_tolerance;
    stage.normal_stresses = cal.normal_stresses;
    stage.rig = cal.wall_rig;
    stage.retained_mass_tolerance = cal.retained_mass_tolerance;
    // The wall shear test scatters a hundredth of the coupon's, the sliding layer at 1 kPa by
    // degrees (§2c, §7): calibration.wall_replicates packings per point.
    stage.replicates = cal.wall_replicates;
    stage_run_options(stage, cal, stage.replicates, options.output_dir,
                      fmt::format("calibration_runs_{}.csv", pair.liner));
    try {
      calibration::check_wall_pair(stage, pair.key);
    } catch (const InputError& e) {
      // A rig's refusal at a corner of the box names the rig's field: name the case's key.
      const std::string varied = ".materials.particle_wall.";
      const std::size_t at = e.key().find(varied);
      if (at == std::string::npos)
        throw;
      const std::string field = e.key().substr(at + varied.size());
      if (std::find(pair.fields.begin(), pair.fields.end(), field) == pair.fields.end())
        throw;
      throw InputError(pair.key + ".vary." + field,
                       e.detail() + " (the rig's " + e.key() + ", at a point of the box)");
    }
    stages.push_back(std::move(stage));
  }
  // The design beside the residual-mass tests: refused here, before any rig runs, if its
  // section is bad.
  const std::optional<design::LinerAngleStudy> liner_angles = design_liner_angles(c);
  if (!options.output_dir.empty())
    make_output_folder(options.output_dir);

  dem::SimulationSetup calibrated = *c.dem;
  // The bulk first: the wall shear test's bed fails at the wall or inside it by its internal
  // friction, so the pairs are calibrated with the calibrated particle-particle values.
  std::optional<CalibratedBulk> bulk_result;
  if (bulk_stage) {
    Progress progress(fmt::format("{} on {} (bulk)", cal.species, cal.species),
                      stage_runs(*bulk_stage, bulk_stage->replicates));
    CalibratedBulk done{calibration::calibrate_bulk_stage(*bulk_stage, cal.bulk->key,
                                                          [&progress] { progress.step(); }),
                        *bulk_stage,
                        {}};
    // The consolidation trend a one-level calibration does not fit: the cell at the calibrated
    // values at every Jenike level of the sample, beside the lab's flow function.
    const std::vector<design::ShearTest>& levels = ore->samples[sample].shear_tests;
    if (levels.size() > 1) {
      Progress trend(fmt::format("{} on {} (flow function)", cal.species, cal.species),
                     levels.size() * bulk_stage->replicates);
      done.flow_function = calibration::flow_function(
          *bulk_stage, done.outcome.calibrated, levels, bulk_stage->replicates, cal.bulk->key,
          [&trend] { trend.step(); },
          options.output_dir.empty()
              ? std::filesystem::path()
              : std::filesystem::path(options.output_dir) /
                    fmt::format("calibration_runs_{}_flow_function.csv", cal.species),
          done.outcome.particle_density);
    }
    calibrated.properties.interaction(particle, particle) = done.outcome.calibrated;
    calibrated.properties.species[particle].density = done.outcome.particle_density;
    for (calibration::WallPairStage& stage : stages) {
      stage.materials.particle_particle = done.outcome.calibrated;
      stage.materials.particle.density = done.outcome.particle_density;
    }
    if (draw_down_stage) {
      draw_down_stage->materials.particle_particle = done.outcome.calibrated;
      draw_down_stage->materials.particle_wall = done.outcome.calibrated;
      draw_down_stage->materials.particle.density = done.outcome.particle_density;
    }
    bulk_result = std::move(done);
  }
  // The draw-down after the bulk (its fields are refused if the bulk varies them too), before
  // the pairs, which then run with both stages' values.
  std::optional<CalibratedDrawDown> draw_down_result;
  if (draw_down_stage) {
    Progress progress(fmt::format("{} draw-down", cal.species),
                      stage_runs(*draw_down_stage, draw_down_stage->replicates));
    CalibratedDrawDown done{
        calibration::calibrate_draw_down_stage(*draw_down_stage, cal.draw_down->key,
                                               [&progress] { progress.step(); }),
        *draw_down_stage};
    calibrated.properties.interaction(particle, particle) = done.outcome.calibrated;
    for (calibration::WallPairStage& stage : stages)
      stage.materials.particle_particle = done.outcome.calibrated;
    draw_down_result = std::move(done);
  }
  std::vector<CalibratedPair> results;
  for (std::size_t i = 0; i < stages.size(); ++i) {
    const calibration::WallPairStage& stage = stages[i];
    Progress progress(fmt::format("{} on {}", cal.species, stage.lab.liner),
                      stage_runs(stage, stage.replicates));
    CalibratedPair done{
        stage.lab.liner,
        calibration::calibrate_wall_pair(stage, cal.pairs[i].key, [&progress] { progress.step(); }),
        stage,
        {},
        {},
        {},
        {}};
    // The calibrated pair in the other rig (docs/calibration.md §2c): a pair met in the slow
    // wall shear test is run in flow, one met in flow in the laboratory's slow test.
    const auto cache = [&](const char* suffix) {
      return options.output_dir.empty()
                 ? std::filesystem::path()
                 : std::filesystem::path(options.output_dir) /
                       fmt::format("calibration_runs_{}_{}.csv", stage.lab.liner, suffix);
    };
    if (stage.rig == calibration::WallRig::sliding_layer) {
      Progress slow(fmt::format("{} on {} (wall shear test)", cal.species, stage.lab.liner), 1);
      done.in_shear_test =
          calibration::wall_pair_in_shear_test(stage, done.outcome.calibrated, cache("shear_test"));
      slow.step();
    } else {
      Progress in_flow(fmt::format("{} on {} (in flow)", cal.species, stage.lab.liner),
                       stage.normal_stresses.size());
      done.in_flow = calibration::wall_pair_in_flow(
          stage, done.outcome.calibrated, [&in_flow] { in_flow.step(); }, cache("in_flow"));
    }
    for (const design::WallData& w : ore->samples[sample].walls)
      if (w.liner == stage.lab.liner)
        for (const design::WallTest& t : w.tests)
          done.lab_wall_points.insert(done.lab_wall_points.end(), t.points.begin(), t.points.end());
    if (stage.lab.residual_mass && liner_angles && ore->d50)
      done.design = design_beside_test(*liner_angles, *ore, sample, stage.lab.liner, *ore->d50,
                                       *stage.lab.residual_mass, done.outcome.result);
    const std::size_t wall = species_index(*c.dem, stage.lab.liner, true, cal.pairs[i].key);
    calibrated.properties.interaction(particle, wall) = done.outcome.calibrated;
    calibrated.properties.interaction(wall, particle) = done.outcome.calibrated;
    results.push_back(std::move(done));
  }

  Report report = calibration_report(bulk_result, draw_down_result, results, cal,
                                     ore->samples[sample].moisture_content);
  for (const CalibratedPair& r : results)
    if (r.stage.lab.residual_mass && !r.design)
      report.warnings.push_back(fmt::format(
          "{} on {}: the residual-mass plot has no design beside it: {}", cal.species, r.liner,
          liner_angles ? "the ore has no d50 for the one-layer threshold rho_b d50"
                       : "the case has no liner_angle section (give it the chute's impact "
                         "velocity and stream, docs/case-file.md)"));
  // The DEM pack's bulk density is φ ρ_p: a sphere density other than the ore's solid density
  // moves ρ_b by the same factor and hides the packing's error (docs/calibration.md §8).
  const double sphere_density = calibrated.properties.species[particle].density;
  const bool density_calibrated = cal.bulk && calibration::varies_sphere_density(cal.bulk->fields);
  if (density_calibrated) {
    std::string line = fmt::format(
        "The DEM sphere density of {} is bulk-calibrated to {:.0f} kg/m^3 against the sample's "
        "bulk density (docs/calibration.md §8): it carries the mass of the voids the spheres "
        "cannot pack",
        cal.species, sphere_density);
    if (ore->particle_density)
      line += fmt::format(", {:.2f} times the ore's particle_density of {:g} kg/m^3",
                          sphere_density / *ore->particle_density, *ore->particle_density);
    report.summary.push_back(line + ".");
  } else if (ore->particle_density &&
             std::abs(sphere_density - *ore->particle_density) > 0.01 * *ore->particle_density)
    report.warnings.push_back(fmt::format(
        "dem.species[{}].density = {:g} kg/m^3 is not the ore's particle_density of {:g} "
        "kg/m^3: the DEM pack's bulk density is its solid fraction times the sphere density, so "
        "the rigs' spheres should have the ore's solid density (docs/calibration.md §8)",
        cal.species, sphere_density, *ore->particle_density));
  report.html_title = fmt::format("DEM calibration: {}", c.name);
  report.case_files = source.files();
  const std::string yaml =
      materials_yaml(c, calibrated, cal, options.case_file, bulk_result, draw_down_result, results,
                     ore->samples[sample].moisture_content);
  report.files.emplace_back(cal.output, yaml);
  nlohmann::json header = {{"command", "calibrate"},
                           {"case_file", options.case_file},
                           {"case_name", c.name},
                           {"ore", cal.ore},
                           {"species", cal.species}};
  emit(report, "calibrate", options, header);
  bool all_met = (!bulk_result || bulk_result->outcome.result.all_met) &&
                 (!draw_down_result || draw_down_result->outcome.result.all_met);
  for (const CalibratedPair& r : results)
    all_met = all_met && r.outcome.result.all_met;
  return all_met ? 0 : 3;
}

} // namespace chute::app
