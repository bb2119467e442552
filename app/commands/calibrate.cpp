// `chute calibrate`: the case's DEM ore calibrated against the case's own laboratory tests
// (docs/calibration.md §7-8): per liner pair, the wall shear test against the wall yield locus and
// the plate rig against the residual-mass tests, then a materials file the dem section includes.

#include "calibration/wall_pair.h"

#include "app/case_file.h"
#include "app/commands/commands.h"
#include "app/commands/design_input.h"
#include "app/commands/output.h"
#include "app/report/calibration_report.h"
#include "core/errors.h"
#include "dem/contact/registry.h"
#include "design/material/characterisation.h"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <numbers>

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
                           const std::vector<CalibratedPair>& pairs, double moisture_content) {
  const dem::ContactProperties& p = calibrated.properties;
  bool all_met = true;
  for (const CalibratedPair& pair : pairs)
    all_met = all_met && pair.outcome.result.all_met;
  std::string y = fmt::format(
      "# DEM materials written by chute calibrate from {} (case '{}'). The dem section takes\n"
      "# them with  dem: {{materials: {{include: <this file>}}, ...}}  (docs/calibration.md §8).\n"
      "calibration:\n  provenance: calibrated\n  case: '{}'\n  ore: {}\n  moisture_content: {} "
      "%\n  particle_diameter: {} mm\n  coarse_graining: {}\n  all_targets_met: {}\n  targets:\n",
      case_file, c.name, case_file, cal.ore, number(100 * moisture_content),
      number(1e3 * cal.particle_diameter), dem::name_of(cal.rule), all_met ? "true" : "false");
  for (const CalibratedPair& pair : pairs)
    for (const calibration::ConfirmedTarget& t : pair.outcome.result.targets) {
      const bool angle = t.name.rfind("wall friction", 0) == 0;
      const char* unit = angle ? "deg" : "kg/m^2";
      y += fmt::format("  - {{name: '{}', measured: {} {}, achieved: {} {}, tolerance: {} {}, "
                       "status: {}}}\n",
                       t.name, number(t.measured), unit, number(t.achieved), unit,
                       number(t.tolerance), unit, calibration::to_string(t.status));
    }
  const dem::ContactModelSpec& m = calibrated.model;
  y += fmt::format("contact: {{normal: {}, cohesion: {}, rolling: {}, limit_force: {}, "
                   "tangential_damping: {}, tangential_reduce: {}}}\n",
                   dem::case_file_word(m.normal), dem::case_file_word(m.cohesion),
                   dem::case_file_word(m.rolling), p.options.limit_force ? "true" : "false",
                   p.options.tangential_damping ? "true" : "false",
                   p.options.tangential_reduce ? "true" : "false");
  y += "species:\n";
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
  if (m.cohesion == dem::CohesionModel::easo || m.cohesion == dem::CohesionModel::sjkr_easo)
    y += fmt::format("liquid_bridge: {{surface_tension: {} N/m, viscosity: {} Pa s, "
                     "min_separation_ratio: {} -, max_separation_ratio: {} -}}\n",
                     number(p.liquid.surface_tension), number(p.liquid.viscosity),
                     number(p.liquid.min_separation_ratio), number(p.liquid.max_separation_ratio));
  if (m.normal == dem::NormalModel::eepa)
    y += fmt::format("eepa: {{overlap_exponent: {} -, adhesion_exponent: {} -}}\n",
                     number(p.eepa.overlap), number(p.eepa.adhesion));
  return y;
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

  // Every pair is checked before the first rig runs.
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
    const dem::ContactProperties& p = c.dem->properties;
    stage.materials.particle = p.species[particle];
    stage.materials.wall = p.species[wall];
    stage.materials.particle_particle = p.interaction(particle, particle);
    stage.materials.particle_wall = p.interaction(particle, wall);
    stage.materials.model = c.dem->model;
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
    stage.retained_mass_tolerance = cal.retained_mass_tolerance;
    stage.design = cal.design;
    stage.confirmations = cal.confirmations;
    stage.refinements = cal.refinements;
    stage.threads = cal.threads;
    if (!options.output_dir.empty())
      stage.cache_file = std::filesystem::path(options.output_dir) /
                         fmt::format("calibration_runs_{}.csv", pair.liner);
    stages.push_back(std::move(stage));
  }
  if (!options.output_dir.empty())
    make_output_folder(options.output_dir);

  std::vector<CalibratedPair> results;
  dem::SimulationSetup calibrated = *c.dem;
  for (std::size_t i = 0; i < stages.size(); ++i) {
    const calibration::WallPairStage& stage = stages[i];
    const auto points =
        static_cast<std::size_t>(calibration::design_points(stage.parameters, stage.design).rows());
    Progress progress(fmt::format("{} on {}", cal.species, stage.lab.liner),
                      (points + stage.confirmations) * (1 + stage.refinements));
    CalibratedPair done{
        stage.lab.liner,
        calibration::calibrate_wall_pair(stage, cal.pairs[i].key, [&progress] { progress.step(); }),
        stage};
    const std::size_t wall = species_index(*c.dem, stage.lab.liner, true, cal.pairs[i].key);
    calibrated.properties.interaction(particle, wall) = done.outcome.calibrated;
    calibrated.properties.interaction(wall, particle) = done.outcome.calibrated;
    results.push_back(std::move(done));
  }

  Report report = calibration_report(results, cal, ore->samples[sample].moisture_content);
  report.html_title = fmt::format("DEM calibration: {}", c.name);
  report.case_files = source.files();
  const std::string yaml = materials_yaml(c, calibrated, cal, options.case_file, results,
                                          ore->samples[sample].moisture_content);
  report.files.emplace_back(cal.output, yaml);
  nlohmann::json header = {{"command", "calibrate"},
                           {"case_file", options.case_file},
                           {"case_name", c.name},
                           {"ore", cal.ore},
                           {"species", cal.species}};
  emit(report, "calibrate", options, header);
  bool all_met = true;
  for (const CalibratedPair& r : results)
    all_met = all_met && r.outcome.result.all_met;
  return all_met ? 0 : 3;
}

} // namespace chute::app
