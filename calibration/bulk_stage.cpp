#include "calibration/bulk_stage.h"

#include "calibration/dem_rigs.h"
#include "calibration/lab_targets.h"

#include "core/errors.h"

#include <fmt/core.h>

#include <algorithm>
#include <atomic>
#include <charconv>
#include <cmath>
#include <exception>
#include <fstream>
#include <limits>
#include <map>
#include <mutex>
#include <optional>
#include <sstream>
#include <thread>
#include <utility>

namespace chute::calibration {

bool varies_sphere_density(const std::vector<std::string>& fields) {
  return std::find(fields.begin(), fields.end(), sphere_density_field) != fields.end();
}

std::string bulk_rig_field(const std::string& field) {
  return field == sphere_density_field ? "particle.density" : "particle_particle." + field;
}

dem::rigs::ShearCellSetup stage_shear_cell(const BulkStage& stage) {
  dem::rigs::ShearCellSetup rig;
  rig.materials = stage.materials;
  rig.particle_radius = stage.particle_radius;
  rig.particle_count = stage.particle_count;
  rig.cohesionless_preparation = stage.cohesionless_preparation;
  // The rig's defaults (30 and 60 mm for R = 5 mm) in sphere radii: the cell keeps its shape in
  // diameters at any sphere size, so the packing's wall layers take the same share of it.
  rig.inner_radius = 6.0 * stage.particle_radius;
  rig.outer_radius = 12.0 * stage.particle_radius;
  return rig;
}

BulkCalibration bulk_calibration(const BulkStage& stage, const std::string& key) {
  if (stage.fields.size() != stage.parameters.size() || stage.fields.empty())
    throw InputError(key + ".vary", "is empty (expected at least one particle-particle property)");
  if (!(stage.particle_radius > 0.0) || !std::isfinite(stage.particle_radius))
    throw InputError(
        key + ".particle_diameter",
        fmt::format("= {} m is out of range (expected > 0)", 2 * stage.particle_radius));
  if (stage.replicates < 1 || stage.replicates > 10)
    throw InputError(key + ".replicates",
                     fmt::format("= {} is out of range (expected 1 to 10)", stage.replicates));
  if (!(stage.angle_tolerance > 0.0 && stage.angle_tolerance <= 10.0))
    throw InputError(key + ".tolerances.angle",
                     fmt::format("= {} deg is out of range (expected above 0 to 10 deg)",
                                 stage.angle_tolerance));
  if (!(stage.density_tolerance > 0.0 && stage.density_tolerance <= 0.5))
    throw InputError(
        key + ".tolerances.bulk_density",
        fmt::format("= {} is out of range (expected above 0 to 50 %)", stage.density_tolerance));
  BulkCalibration built;
  for (const std::string& f : stage.fields)
    built.rig_fields.push_back(bulk_rig_field(f));
  if (varies_sphere_density(stage.fields) && !(stage.fit_bulk_density && stage.bulk_density > 0.0))
    throw InputError(key + ".vary.density",
                     "is varied, but the sample's bulk density is not a fitted target (only it "
                     "pins the sphere density: give the sample's bulk_density and fit it)");
  built.rig = matched_shear_cell_rig(stage_shear_cell(stage), stage.level, key + ".level");
  built.rigs = shear_cell_rig_set(built.rig, built.rig_fields);
  CalibrationPlan& plan = built.plan;
  plan.parameters = stage.parameters;
  plan.targets = shear_cell_targets(stage.level, stage.bulk_density, stage.name,
                                    stage.angle_tolerance, stage.density_tolerance);
  if (!stage.fit_bulk_density)
    for (Target& t : plan.targets)
      if (t.response == shear_cell_bulk_density_response)
        t.weight = 0.0; // reported against the confirmation runs, not fitted
  // More levels: a cell each, its responses and targets prefixed; the density is the sample's
  // and is fitted (or reported) on the first level's cell only.
  std::vector<RigSet> sets{built.rigs};
  for (std::size_t k = 0; k < stage.more_levels.size(); ++k) {
    const design::ShearTest& level = stage.more_levels[k];
    built.more_rigs.push_back(matched_shear_cell_rig(stage_shear_cell(stage), level,
                                                     fmt::format("{}.more_levels[{}]", key, k)));
    RigSet set = shear_cell_rig_set(built.more_rigs.back(), built.rig_fields);
    const std::string prefix = more_level_prefix(k);
    for (std::string& r : set.responses)
      r.insert(0, prefix);
    sets.push_back(std::move(set));
    const std::string name = fmt::format("{} level {}", stage.name, k + 2);
    for (Target t : shear_cell_targets(level, 0.0, name, stage.angle_tolerance)) {
      t.response.insert(0, prefix);
      plan.targets.push_back(std::move(t));
    }
  }
  if (sets.size() > 1)
    built.rigs = combined_rig_set(sets);
  plan.design = stage.design;
  plan.design_replicates = stage.replicates;
  plan.confirmations = stage.confirmations;
  plan.threads = stage.threads;
  plan.cache_file = stage.cache_file;
  return built;
}

std::string more_level_prefix(std::size_t k) {
  return fmt::format("level[{}].", k + 2);
}

std::string without_level_prefix(const std::string& response) {
  if (response.rfind("level[", 0) != 0)
    return response;
  const std::size_t end = response.find("].");
  return end == std::string::npos ? response : response.substr(end + 2);
}

void check_bulk_stage(const BulkStage& stage, const std::string& key) {
  const BulkCalibration built = bulk_calibration(stage, key);
  check_plan(built.plan, built.rigs);
}

BulkOutcome run_bulk_calibration(const BulkStage& stage, BulkCalibration built,
                                 const std::function<void()>& after_run) {
  const RigSet rigs = with_after_run(std::move(built.rigs), after_run);
  RefinedCalibration refined = calibrate_refined(built.plan, rigs, stage.refinements);
  BulkOutcome out;
  out.result = std::move(refined.result);
  out.boxes = std::move(refined.boxes);
  out.first_boxes = std::move(refined.first_boxes);
  out.rig = built.rig;
  const dem::rigs::RigMaterials solved =
      solved_materials(stage.materials, built.rig_fields, out.result.inverse.parameters);
  out.calibrated = solved.particle_particle;
  out.particle_density = solved.particle.density;
  return out;
}

BulkOutcome calibrate_bulk_stage(const BulkStage& stage, const std::string& key,
                                 const std::function<void()>& after_run) {
  return run_bulk_calibration(stage, bulk_calibration(stage, key), after_run);
}

namespace {

/// The matched cells, `packings` per level in level order, and the levels' lab fits.
std::vector<dem::rigs::ShearCellSetup>
flow_function_rigs(const BulkStage& stage, const dem::Interaction& interaction,
                   const std::vector<design::ShearTest>& levels, std::size_t packings,
                   const std::string& key, std::vector<FlowFunctionPoint>& points,
                   double particle_density) {
  if (packings < 1 || packings > 10)
    throw InputError(key + ".replicates",
                     fmt::format("= {} is out of range (expected 1 to 10)", packings));
  dem::rigs::ShearCellSetup base = stage_shear_cell(stage);
  base.materials.particle_particle = interaction;
  if (particle_density > 0.0)
    base.materials.particle.density = particle_density;
  std::vector<dem::rigs::ShearCellSetup> rigs;
  points.assign(levels.size(), {});
  for (std::size_t i = 0; i < levels.size(); ++i) {
    const std::string level_key = fmt::format("{}.levels[{}]", key, i);
    points[i].lab = fit_level(levels[i], level_key);
    dem::rigs::ShearCellSetup rig = matched_shear_cell_rig(base, levels[i], level_key);
    rig.validate();
    for (std::size_t r = 0; r < packings; ++r) {
      rig.seed = base.seed + r;
      rigs.push_back(rig);
    }
    points[i].dem.resize(packings);
  }
  return rigs;
}

/// One line of text that fixes a flow-function run's result: the cell, its materials, the level.
std::string cell_identity(const dem::rigs::ShearCellSetup& rig) {
  const dem::rigs::RigMaterials& m = rig.materials;
  const dem::Interaction& i = m.particle_particle;
  std::string s = fmt::format(
      "R {} n {} radii {} {} seed {} E {} nu {} rho {} model {} {} {} pp {} {} {} {} {} {} {} "
      "pre {} stresses",
      rig.particle_radius, rig.particle_count, rig.inner_radius, rig.outer_radius, rig.seed,
      m.particle.youngs_modulus, m.particle.poisson_ratio, m.particle.density, m.model.normal.word,
      m.model.cohesion.word, m.model.rolling.word, i.restitution, i.friction, i.rolling_friction,
      i.cohesion_energy_density, i.unloading_stiffness_ratio, i.pull_off_force, i.surface_energy,
      rig.pre_shear_stress);
  for (const double sigma : rig.shear_stresses)
    s += fmt::format(" {}", sigma);
  return s + describe_settings(m);
}

/// A run's measured points as a cache row: σ_P, τ_P, then σ, τ of each shear point, then ρ_b.
std::vector<double> result_row(const dem::rigs::ShearCellResult& r) {
  std::vector<double> row{r.pre_shear.normal_stress, r.pre_shear.shear_stress};
  for (const dem::rigs::ShearCellPoint& p : r.shear_points) {
    row.push_back(p.normal_stress);
    row.push_back(p.shear_stress);
  }
  row.push_back(r.bulk_density);
  return row;
}

dem::rigs::ShearCellResult result_of(const std::vector<double>& row) {
  dem::rigs::ShearCellResult r;
  const auto point = [](double sigma, double tau) {
    dem::rigs::ShearCellPoint p;
    p.normal_stress = sigma;
    p.shear_stress = tau;
    return p;
  };
  r.pre_shear = point(row[0], row[1]);
  for (std::size_t i = 2; i + 2 < row.size(); i += 2)
    r.shear_points.push_back(point(row[i], row[i + 1]));
  r.bulk_density = row.back();
  return r;
}

/// The flow function's runs by index, read from and appended to a CSV file: a magic line, one
/// identity line per run (its cell), then rows "index,values...". A file for other cells, or one
/// unreadable, is started afresh; a truncated last row is dropped.
class FlowFunctionCache {
public:
  FlowFunctionCache(std::filesystem::path path, const std::vector<dem::rigs::ShearCellSetup>& rigs)
      : path_(std::move(path)) {
    if (path_.empty())
      return;
    std::string header = "# chute flow function cache v1\n";
    for (const dem::rigs::ShearCellSetup& rig : rigs)
      header += "# cell: " + cell_identity(rig) + "\n";
    std::string text;
    {
      std::ifstream in(path_, std::ios::binary);
      std::ostringstream buffer;
      buffer << in.rdbuf();
      text = buffer.str();
    }
    if (text.rfind(header, 0) == 0) {
      std::size_t start = header.size();
      while (start < text.size()) {
        const std::size_t end = text.find('\n', start);
        if (end == std::string::npos)
          break; // an interrupted write
        parse(text.substr(start, end - start), rigs);
        start = end + 1;
      }
    }
    std::ofstream rewrite(path_, std::ios::binary | std::ios::trunc);
    rewrite << header;
    for (const auto& [k, row] : rows_)
      rewrite << line(k, row);
    rewrite.close();
    out_.open(path_, std::ios::binary | std::ios::app);
    if (!out_)
      throw Error("calibration: cannot write " + path_.string());
  }

  const std::vector<double>* find(std::size_t k) const {
    const auto it = rows_.find(k);
    return it == rows_.end() ? nullptr : &it->second;
  }

  void store(std::size_t k, const std::vector<double>& row) {
    const std::lock_guard<std::mutex> lock(mutex_);
    rows_[k] = row;
    if (!out_.is_open())
      return;
    out_ << line(k, row);
    out_.flush();
    if (!out_)
      throw Error("calibration: cannot write " + path_.string());
  }

private:
  static std::string line(std::size_t k, const std::vector<double>& row) {
    std::string s = std::to_string(k);
    for (const double v : row)
      s += fmt::format(",{}", v); // the shortest form that reads back to the same double
    return s + "\n";
  }

  void parse(const std::string& text, const std::vector<dem::rigs::ShearCellSetup>& rigs) {
    std::vector<double> values;
    std::size_t start = 0;
    while (start <= text.size()) {
      const std::size_t end = std::min(text.find(',', start), text.size());
      double v = 0.0;
      const auto [ptr, ec] = std::from_chars(text.data() + start, text.data() + end, v);
      if (ec != std::errc() || ptr != text.data() + end || !std::isfinite(v))
        return; // not a row this code wrote: ignored, the run is repeated
      values.push_back(v);
      start = end + 1;
    }
    if (values.empty() || values[0] < 0.0 || values[0] != std::floor(values[0]))
      return;
    const auto k = static_cast<std::size_t>(values[0]);
    if (k >= rigs.size() || values.size() != 2 + 2 * (1 + rigs[k].shear_stresses.size()))
      return;
    rows_[k] = std::vector<double>(values.begin() + 1, values.end());
  }

  std::filesystem::path path_;
  std::map<std::size_t, std::vector<double>> rows_;
  std::ofstream out_;
  std::mutex mutex_;
};

} // namespace

std::vector<double> flow_function_strength_ratio(const std::vector<FlowFunctionPoint>& points) {
  std::vector<std::pair<double, double>> lab; // (σ_1, σ_c) of the test, by σ_1
  lab.reserve(points.size());
  for (const FlowFunctionPoint& p : points)
    lab.emplace_back(p.lab.sigma_1, p.lab.sigma_c);
  std::sort(lab.begin(), lab.end());
  std::vector<double> ratio(points.size(), std::numeric_limits<double>::quiet_NaN());
  if (lab.size() < 2)
    return ratio;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double s1 = points[i].dem_sigma_1;
    // The segment holding σ_1, or the end segment it lies beyond.
    std::size_t k = 1;
    while (k + 1 < lab.size() && s1 > lab[k].first)
      ++k;
    const auto [x0, y0] = lab[k - 1];
    const auto [x1, y1] = lab[k];
    if (!(x1 > x0))
      continue;
    const double test_sigma_c = y0 + (y1 - y0) * (s1 - x0) / (x1 - x0);
    if (test_sigma_c > 0.0)
      ratio[i] = points[i].dem_sigma_c / test_sigma_c;
  }
  return ratio;
}

void check_flow_function(const BulkStage& stage, const std::vector<design::ShearTest>& levels,
                         std::size_t packings, const std::string& key) {
  std::vector<FlowFunctionPoint> points;
  flow_function_rigs(stage, stage.materials.particle_particle, levels, packings, key, points, 0.0);
}

std::vector<FlowFunctionPoint>
flow_function(const BulkStage& stage, const dem::Interaction& calibrated,
              const std::vector<design::ShearTest>& levels, std::size_t packings,
              const std::string& key, const std::function<void()>& after_run,
              const std::filesystem::path& cache_file, double particle_density) {
  // Every rig is set up and checked before the first runs.
  std::vector<FlowFunctionPoint> points;
  const std::vector<dem::rigs::ShearCellSetup> rigs =
      flow_function_rigs(stage, calibrated, levels, packings, key, points, particle_density);
  // Runs are independent: a pool of threads takes them in turn; the results land by index, so
  // they do not depend on the thread count.
  FlowFunctionCache cache(cache_file, rigs);
  // A packing's DEM locus can fall with stress, which the fit refuses: the DEM's, not the case's
  // fault, so the packing is left out and named instead of stopping the calibration.
  std::vector<std::optional<ShearCellFit>> fits(rigs.size());
  std::vector<std::string> refusals(rigs.size());
  const auto fit_run = [&](std::size_t k, const dem::rigs::ShearCellResult& run) {
    try {
      fits[k] = fit_shear_cell(run, fmt::format("{}.levels[{}]", key, k / packings));
    } catch (const InputError& e) {
      refusals[k] = fmt::format("packing {}: {}", k % packings, e.detail());
    }
  };
  std::vector<std::size_t> to_run;
  for (std::size_t k = 0; k < rigs.size(); ++k) {
    if (const std::vector<double>* row = cache.find(k))
      fit_run(k, result_of(*row));
    else
      to_run.push_back(k);
  }
  std::atomic<std::size_t> next{0};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  const auto work = [&] {
    for (std::size_t n = next++; n < to_run.size(); n = next++) {
      const std::size_t k = to_run[n];
      try {
        const dem::rigs::ShearCellResult run = dem::rigs::run_shear_cell(rigs[k]);
        cache.store(k, result_row(run));
        fit_run(k, run);
        if (after_run)
          after_run();
      } catch (...) {
        const std::lock_guard<std::mutex> lock(failure_mutex);
        if (!failure)
          failure = std::current_exception();
      }
    }
  };
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const std::size_t workers =
      std::min<std::size_t>(to_run.size(), stage.threads == 0 ? cores : stage.threads);
  std::vector<std::thread> pool;
  for (std::size_t w = 1; w < workers; ++w)
    pool.emplace_back(work);
  work();
  for (std::thread& t : pool)
    t.join();
  if (failure)
    std::rethrow_exception(failure);
  for (std::size_t i = 0; i < points.size(); ++i) {
    FlowFunctionPoint& p = points[i];
    p.dem.clear();
    for (std::size_t r = 0; r < packings; ++r) {
      if (const auto& f = fits[i * packings + r])
        p.dem.push_back(*f);
      else
        p.refused.push_back(refusals[i * packings + r]);
    }
    if (p.dem.empty())
      throw NoSolution(fmt::format(
          "the flow function at {}.levels[{}]: the DEM shear cell's yield locus could not be "
          "fitted in any of its {} packing(s) ({})",
          key, i, packings, p.refused.front()));
    double sum_1 = 0.0, sum_c = 0.0;
    for (const ShearCellFit& f : p.dem) {
      sum_1 += f.sigma_1;
      sum_c += f.sigma_c;
    }
    const auto n = static_cast<double>(p.dem.size());
    p.dem_sigma_1 = sum_1 / n;
    p.dem_sigma_c = sum_c / n;
    double squares = 0.0;
    for (const ShearCellFit& f : p.dem)
      squares += (f.sigma_c - p.dem_sigma_c) * (f.sigma_c - p.dem_sigma_c);
    p.dem_sigma_c_spread = p.dem.size() > 1 ? std::sqrt(squares / (n - 1.0)) : 0.0;
  }
  return points;
}

} // namespace chute::calibration
