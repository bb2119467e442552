#include "calibration/wall_pair.h"

#include "calibration/dem_rigs.h"

#include "core/errors.h"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

namespace chute::calibration {

namespace {
constexpr double degree = std::numbers::pi / 180.0;
} // namespace

double in_flow_slope(const WallPairStage& stage, double sigma) {
  const double locus = std::tan(stage.lab.phi_w) + stage.lab.tau_wa / sigma;
  return std::min(std::atan(2.0 * locus), 75.0 * degree);
}

dem::rigs::WallShearSetup stage_wall_shear(const WallPairStage& stage) {
  dem::rigs::WallShearSetup rig;
  rig.materials = stage.materials;
  rig.particle_radius = stage.particle_radius;
  rig.particle_count = 300;
  rig.frame_half_length = 8.0 * stage.particle_radius;
  rig.normal_stresses = stage.normal_stresses;
  return rig;
}

dem::rigs::ResidualMassSetup stage_plate(const WallPairStage& stage) {
  dem::rigs::ResidualMassSetup rig;
  rig.materials = stage.materials;
  rig.particle_radius = stage.particle_radius;
  return rig;
}

namespace {

/// The stage's plan and rigs, checked as far as it can be without the rigs' own checks.
struct WallPairCalibration {
  WallPairOutcome out; ///< the rigs and loads filled in
  CalibrationPlan plan;
  RigSet rigs;
  std::vector<std::string> rig_fields;
};

WallPairCalibration wall_pair_calibration(const WallPairStage& stage, const std::string& key) {
  if (stage.fields.size() != stage.parameters.size() || stage.fields.empty())
    throw InputError(key + ".vary", "is empty (expected at least one particle-wall property)");
  if (!(stage.particle_radius > 0.0) || !std::isfinite(stage.particle_radius))
    throw InputError(
        key + ".particle_diameter",
        fmt::format("= {} m is out of range (expected > 0)", 2 * stage.particle_radius));
  std::vector<std::string> rig_fields;
  for (const std::string& f : stage.fields)
    rig_fields.push_back("particle_wall." + f);

  WallPairCalibration built;
  WallPairOutcome& out = built.out;
  CalibrationPlan& plan = built.plan;
  std::vector<RigSet> sets;
  plan.parameters = stage.parameters;
  out.wall_shear_rig = stage_wall_shear(stage);
  const bool in_flow = stage.rig == WallRig::sliding_layer;
  if (in_flow) {
    std::vector<double> slopes;
    for (const double sigma : stage.normal_stresses)
      slopes.push_back(in_flow_slope(stage, sigma));
    sets.push_back(sliding_layer_rig_set(stage_sliding_layer(stage), stage.normal_stresses, slopes,
                                         rig_fields));
  } else {
    sets.push_back(wall_shear_rig_set(out.wall_shear_rig, rig_fields));
  }
  for (const double sigma : stage.normal_stresses) {
    WallShearLoad load;
    load.normal_stress = sigma;
    load.target = wall_locus_slip_angle(stage.lab.phi_w, stage.lab.tau_wa, sigma);
    load.response = in_flow ? sliding_layer_response(sigma) : wall_shear_response(sigma);
    plan.targets.push_back({fmt::format("wall friction on {} at {:g} kPa{}", stage.lab.liner,
                                        sigma / 1e3, in_flow ? " in flow" : ""),
                            load.response, load.target / degree,
                            stage.slip_angle_tolerance / degree, 1.0});
    out.loads.push_back(load);
  }
  if (stage.lab.residual_mass) {
    out.residual_mass_rig = matched_residual_mass_rig(stage_plate(stage), *stage.lab.residual_mass,
                                                      key + ".residual_mass_tests");
    sets.push_back(residual_mass_rig_set(*out.residual_mass_rig, rig_fields));
    for (Target& t : residual_mass_targets(*stage.lab.residual_mass, *out.residual_mass_rig,
                                           stage.retained_mass_tolerance, stage.lab.liner))
      plan.targets.push_back(std::move(t));
  }
  plan.design = stage.design;
  plan.design_replicates = stage.replicates;
  plan.confirmations = std::max(stage.confirmations, stage.replicates);
  plan.threads = stage.threads;
  plan.cache_file = stage.cache_file;
  built.rigs = combined_rig_set(sets);
  built.rig_fields = std::move(rig_fields);
  return built;
}

} // namespace

dem::rigs::SlidingLayerSetup stage_sliding_layer(const WallPairStage& stage) {
  dem::rigs::SlidingLayerSetup rig;
  rig.materials = stage.materials;
  rig.particle_radius = stage.particle_radius;
  const double periods = stage.flow_layer_length / 20.0;
  CHUTE_REQUIRE(periods >= 0.5 && periods <= 10.0, "the sliding layer's period is 10 R to 200 R");
  rig.particle_count = static_cast<std::uint64_t>(std::lround(600.0 * periods * periods));
  rig.box_length = stage.flow_layer_length * stage.particle_radius;
  rig.box_width = 0.5 * stage.flow_layer_length * stage.particle_radius;
  return rig;
}

namespace {

/// One line of text that fixes an in-flow check's result: the rig, both materials, the stresses.
std::string in_flow_identity(const dem::rigs::SlidingLayerSetup& rig,
                             const std::vector<double>& stresses) {
  std::string s = fmt::format(
      "# chute wall pair in flow v1: R {} n {} box {} {} settle {} run {} sample {} window {} "
      "dt {} seed {}; {}; stresses",
      rig.particle_radius, rig.particle_count, rig.box_length, rig.box_width, rig.settle_time,
      rig.run_time, rig.sample_interval, rig.window, rig.rayleigh_fraction, rig.seed,
      describe(rig.materials));
  for (const double sigma : stresses)
    s += fmt::format(" {}", sigma);
  return s + "\n";
}

/// The rows of a check's cache file whose first line is `identity` (which ends in a newline);
/// empty for another file or an unreadable one.
std::vector<std::string> cached_rows(const std::filesystem::path& path,
                                     const std::string& identity) {
  std::ifstream in(path, std::ios::binary);
  std::string header, line;
  std::vector<std::string> rows;
  if (!in || !std::getline(in, header) || header + "\n" != identity)
    return rows;
  while (std::getline(in, line))
    rows.push_back(line);
  return rows;
}

/// Writes a check's cache file: `identity`, then one row per line.
void write_cache(const std::filesystem::path& path, const std::string& identity,
                 const std::vector<std::string>& rows) {
  std::ofstream file(path, std::ios::binary | std::ios::trunc);
  file << identity;
  for (const std::string& row : rows)
    file << row << '\n';
  if (!file)
    throw Error("calibration: cannot write " + path.string());
}

/// The points of a cache file written for `identity`; empty for another or an unreadable one.
std::vector<WallFlowPoint> read_in_flow(const std::filesystem::path& path,
                                        const std::string& identity, std::size_t count) {
  std::vector<WallFlowPoint> points;
  for (const std::string& line : cached_rows(path, identity)) {
    WallFlowPoint p;
    int slid = 0;
    std::istringstream row(line);
    char c1 = 0, c2 = 0, c3 = 0, c4 = 0, c5 = 0, c6 = 0;
    if (!(row >> p.normal_stress >> c1 >> p.slope >> c2 >> slid >> c3 >> p.dem_ratio >> c4 >>
          p.locus_ratio >> c5 >> p.speed_low >> c6 >> p.speed_high))
      return {};
    p.slid = slid != 0;
    points.push_back(p);
  }
  return points.size() == count ? points : std::vector<WallFlowPoint>{};
}

} // namespace

std::vector<WallFlowPoint> wall_pair_in_flow(const WallPairStage& stage,
                                             const dem::Interaction& calibrated,
                                             const std::function<void()>& after_run,
                                             const std::filesystem::path& cache_file) {
  dem::rigs::SlidingLayerSetup base = stage_sliding_layer(stage);
  base.materials.particle_wall = calibrated;
  const std::string identity = in_flow_identity(base, stage.normal_stresses);
  if (!cache_file.empty()) {
    std::vector<WallFlowPoint> cached =
        read_in_flow(cache_file, identity, stage.normal_stresses.size());
    if (!cached.empty())
      return cached;
  }
  std::vector<WallFlowPoint> out;
  for (const double sigma : stage.normal_stresses) {
    dem::rigs::SlidingLayerSetup rig = base;
    rig.normal_stress = sigma;
    WallFlowPoint pt;
    pt.normal_stress = sigma;
    pt.locus_ratio = std::tan(stage.lab.phi_w) + stage.lab.tau_wa / sigma;
    pt.slope = in_flow_slope(stage, sigma);
    rig.slope = pt.slope;
    const dem::rigs::SlidingLayerResult r = dem::rigs::run_sliding_layer(rig);
    pt.dem_ratio = dem::rigs::sliding_wall_friction(r, rig.slope);
    pt.slid = r.slid && pt.dem_ratio < std::tan(rig.slope);
    bool first = true;
    for (const dem::rigs::SlidingLayerPoint& p : r.points)
      if (p.speed > 0.0 && p.wall_speed >= 0.9 * p.speed) {
        pt.speed_low = first ? p.speed : std::min(pt.speed_low, p.speed);
        pt.speed_high = std::max(pt.speed_high, p.speed);
        first = false;
      }
    out.push_back(pt);
    if (after_run)
      after_run();
  }
  if (!cache_file.empty()) {
    std::vector<std::string> rows;
    for (const WallFlowPoint& p : out)
      rows.push_back(fmt::format("{},{},{},{},{},{},{}", p.normal_stress, p.slope, p.slid ? 1 : 0,
                                 p.dem_ratio, p.locus_ratio, p.speed_low, p.speed_high));
    write_cache(cache_file, identity, rows);
  }
  return out;
}

std::vector<WallShearCheck> wall_pair_in_shear_test(const WallPairStage& stage,
                                                    const dem::Interaction& calibrated,
                                                    const std::filesystem::path& cache_file) {
  dem::rigs::WallShearSetup rig = stage_wall_shear(stage);
  rig.materials.particle_wall = calibrated;
  const std::string identity =
      "# chute wall pair in the shear test v1: " + wall_shear_identity(rig) + "\n";
  const auto locus = [&](double sigma) {
    return wall_locus_slip_angle(stage.lab.phi_w, stage.lab.tau_wa, sigma);
  };
  if (!cache_file.empty()) {
    std::vector<WallShearCheck> cached;
    for (const std::string& line : cached_rows(cache_file, identity)) {
      WallShearCheck c;
      char comma = 0;
      std::istringstream row(line);
      if (!(row >> c.normal_stress >> comma >> c.dem_angle))
        break;
      c.locus_angle = locus(c.normal_stress);
      cached.push_back(c);
    }
    if (cached.size() == rig.normal_stresses.size())
      return cached;
  }
  const dem::rigs::WallShearResult r = dem::rigs::run_wall_shear(rig);
  std::vector<WallShearCheck> out;
  std::vector<std::string> rows;
  for (const dem::rigs::WallShearPoint& p : r.points) {
    out.push_back({p.target_stress, p.secant_angle, locus(p.target_stress)});
    rows.push_back(fmt::format("{},{}", p.target_stress, p.secant_angle));
  }
  if (!cache_file.empty())
    write_cache(cache_file, identity, rows);
  return out;
}

void check_wall_pair(const WallPairStage& stage, const std::string& key) {
  const WallPairCalibration built = wall_pair_calibration(stage, key);
  check_plan(built.plan, built.rigs);
}

std::vector<double> retained_achieved(const CalibrationResult& result, const std::string& liner) {
  std::vector<double> achieved;
  const std::string prefix = residual_mass_target_prefix(liner);
  for (const ConfirmedTarget& t : result.targets)
    if (t.name.rfind(prefix, 0) == 0)
      achieved.push_back(t.achieved);
  return achieved;
}

WallPairOutcome calibrate_wall_pair(const WallPairStage& stage, const std::string& key,
                                    const std::function<void()>& after_run) {
  WallPairCalibration built = wall_pair_calibration(stage, key);
  WallPairOutcome out = std::move(built.out);
  const CalibrationPlan& plan = built.plan;
  const std::vector<std::string>& rig_fields = built.rig_fields;
  const RigSet rigs = with_after_run(std::move(built.rigs), after_run);
  RefinedCalibration refined = calibrate_refined(plan, rigs, stage.refinements);
  out.result = std::move(refined.result);
  out.boxes = std::move(refined.boxes);
  out.first_boxes = std::move(refined.first_boxes);
  const dem::rigs::RigMaterials solved =
      solved_materials(stage.materials, rig_fields, out.result.inverse.parameters);
  out.calibrated = solved.particle_wall;
  return out;
}

} // namespace chute::calibration
