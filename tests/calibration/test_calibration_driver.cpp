// The calibration driver (docs/calibration.md §5): the whole chain on closed-form rigs with a
// known parameter set (recovered within tolerance and confirmed), bad plans refused before any
// rig runs, and the cache file that lets an interrupted calibration resume.

#include "calibration/calibration.h"

#include "core/errors.h"

#include <doctest/doctest.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>

using namespace chute::calibration;

namespace {

constexpr double deg = 180.0 / std::numbers::pi;

/// Three closed-form "rigs" of three parameters (μ_pw, μ_r, CED on a log scale), mildly
/// non-quadratic like real ones: a slip angle atan(μ_pw + 0.2 μ_r) in degrees, a repose angle
/// 20 + 25 μ_r + 0.1 ln(CED/1000)² + 5 μ_pw... and a retained mass 0.5 + 0.4 ln(CED/1000) −
/// 0.3 μ_pw. `count` counts the evaluations.
RigSet closed_form_rigs(std::size_t& count) {
  RigSet rigs;
  rigs.responses = {"slip_angle", "repose_angle", "retained_mass"};
  rigs.identity = "closed forms v1";
  rigs.evaluate = [&count](const std::vector<double>& p, std::size_t) {
    ++count;
    const double mu_pw = p[0], mu_r = p[1], l = std::log(p[2] / 1000.0);
    return std::vector<double>{std::atan(mu_pw + 0.2 * mu_r) * deg,
                               20.0 + 25.0 * mu_r + 0.1 * l * l + 5.0 * mu_pw,
                               0.5 + 0.4 * l - 0.3 * mu_pw};
  };
  return rigs;
}

std::vector<double> known_set() {
  return {0.35, 0.25, 5000.0};
}

CalibrationPlan three_parameter_plan(const RigSet& rigs) {
  std::size_t unused = 0;
  const RigSet probe = closed_form_rigs(unused);
  const std::vector<double> t = probe.evaluate(known_set(), 0);
  CalibrationPlan plan;
  plan.parameters = {
      {"mu_pw", "interactions[ore,liner].friction", 0.2, 0.5, false},
      {"mu_r", "interactions[ore,ore].rolling_friction", 0.05, 0.5, false},
      {"ced", "interactions[ore,ore].cohesion_energy_density", 500.0, 50000.0, true}};
  // Tolerances as a laboratory would state them: 0.5 deg on angles, 2 % of the retained mass.
  plan.targets = {{"wall slip", rigs.responses[0], t[0], 0.5, 1.0},
                  {"repose", rigs.responses[1], t[1], 0.5, 1.0},
                  {"retained", rigs.responses[2], t[2], 0.02 * t[2], 1.0}};
  plan.design.samples = 40; // Latin hypercube, 4 x the 10 terms
  plan.design.seed = 3;
  return plan;
}

std::filesystem::path fresh_file(const std::string& name) {
  std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("chute_calibration_test_" + name + ".csv");
  std::filesystem::remove(path);
  return path;
}

} // namespace

TEST_CASE("calibration: synthetic targets from a known set are recovered and confirmed") {
  std::size_t count = 0;
  const RigSet rigs = closed_form_rigs(count);
  const CalibrationPlan plan = three_parameter_plan(rigs);
  const CalibrationResult r = calibrate(plan, rigs);
  CHECK(count == 41); // 40 design points and one confirmation
  CHECK(r.evaluations_run == 41);
  REQUIRE(r.experiments.size() == 40);
  REQUIRE(r.surfaces.size() == 3);
  for (const SurfaceFit& s : r.surfaces) {
    CAPTURE(s.response);
    CHECK(s.r_squared > 0.999);
    REQUIRE(s.loo_rmse.has_value());
  }
  // Recovery: the surfaces' error (atan and ln² are not quadratic) moves the solution by little:
  // within 0.01 on the frictions and 5 % on the CED (0.02 ln units against a 4.6 wide box).
  INFO(r.summary);
  CHECK(std::abs(r.inverse.parameters[0] - 0.35) < 0.01);
  CHECK(std::abs(r.inverse.parameters[1] - 0.25) < 0.01);
  CHECK(std::abs(r.inverse.parameters[2] / 5000.0 - 1.0) < 0.05);
  CHECK(r.all_met);
  CHECK(r.summary.find("all 3 targets met") != std::string::npos);
  REQUIRE(r.targets.size() == 3);
  for (const ConfirmedTarget& t : r.targets) {
    CAPTURE(t.name);
    CHECK(t.status == TargetStatus::met);
    CHECK(std::abs(t.achieved - t.measured) <= t.tolerance);
    CHECK(t.achieved_spread == 0.0); // one confirmation
  }
}

TEST_CASE("calibration: an unreachable target is reported plainly") {
  std::size_t count = 0;
  const RigSet rigs = closed_form_rigs(count);
  CalibrationPlan plan = three_parameter_plan(rigs);
  plan.targets[0].measured = 40.0; // atan(0.5 + 0.2 × 0.5) = 30.96 deg at most
  const CalibrationResult r = calibrate(plan, rigs);
  CHECK_FALSE(r.all_met);
  CHECK(r.targets[0].status == TargetStatus::out_of_reach);
  CHECK(r.summary.find("no parameter set in the box meets every target") != std::string::npos);
  CHECK(r.summary.find("wall slip out of reach") != std::string::npos);
  CHECK(r.summary.find("interactions[ore,liner].friction) = 0.5, its upper bound") !=
        std::string::npos);
}

TEST_CASE("calibration: bad plans are refused before any rig runs") {
  std::size_t count = 0;
  const RigSet rigs = closed_form_rigs(count);
  const auto refused = [&](const CalibrationPlan& plan, const std::string& key) {
    CAPTURE(key);
    try {
      calibrate(plan, rigs);
      FAIL("expected an InputError");
    } catch (const chute::InputError& e) {
      CHECK(e.key() == key);
    }
    CHECK(count == 0);
  };
  const CalibrationPlan good = three_parameter_plan(rigs);
  CalibrationPlan bad = good;
  bad.parameters[0].lower = 0.6; // above its upper bound 0.5
  refused(bad, "calibration.parameters[0].upper");
  bad = good;
  bad.parameters[2].lower = 0.0; // log scale
  refused(bad, "calibration.parameters[2].lower");
  bad = good;
  bad.parameters[1].upper = std::nan("");
  refused(bad, "calibration.parameters[1].upper");
  bad = good;
  bad.parameters[1].key = bad.parameters[0].key;
  refused(bad, "calibration.parameters[1].key");
  bad = good;
  bad.targets[1].tolerance = 0.0;
  refused(bad, "calibration.targets[1].tolerance");
  bad = good;
  bad.targets[0].response = "angle_of_slip";
  refused(bad, "calibration.targets[0].response");
  bad = good;
  bad.targets[2].weight = -1.0;
  refused(bad, "calibration.targets[2].weight");
  bad = good;
  for (Target& t : bad.targets)
    t.weight = 0.0;
  refused(bad, "calibration.targets");
  bad = good;
  bad.design.samples = 9; // 10 terms
  refused(bad, "calibration.design.samples");
  bad = good;
  bad.confirmations = 0;
  refused(bad, "calibration.confirmations");
  bad = good;
  bad.inverse.grid_levels = 1000; // 10^9 grid points in three parameters
  refused(bad, "calibration.inverse.grid_levels");
  bad = good;
  bad.inverse.starts = 0;
  refused(bad, "calibration.inverse.starts");
  bad = good;
  bad.parameters.clear();
  refused(bad, "calibration.parameters");
  // The error names the parameter's case-file key too.
  bad = good;
  bad.parameters[0].lower = 0.6;
  CHECK_THROWS_WITH_AS(calibrate(bad, rigs), doctest::Contains("interactions[ore,liner].friction"),
                       chute::InputError);
}

TEST_CASE("calibration: the cache file resumes an interrupted calibration") {
  const std::filesystem::path file = fresh_file("resume");
  std::size_t count = 0;
  RigSet rigs = closed_form_rigs(count);
  CalibrationPlan plan = three_parameter_plan(rigs);
  plan.cache_file = file;

  // Interrupted after 15 evaluations (a rig that throws, as a killed run stops).
  RigSet failing = rigs;
  std::size_t calls = 0;
  failing.evaluate = [&](const std::vector<double>& p, std::size_t replicate) {
    if (++calls > 15)
      throw std::runtime_error("interrupted");
    return rigs.evaluate(p, replicate);
  };
  CHECK_THROWS_AS(calibrate(plan, failing), std::runtime_error);
  CHECK(count == 15);

  // A write cut short leaves a stub line without its end: it is dropped.
  { std::ofstream(file, std::ios::app) << "0.3,0.2"; }

  count = 0;
  const CalibrationResult resumed = calibrate(plan, rigs);
  CHECK(count == 40 - 15 + 1); // the rest of the design and the confirmation
  CHECK(resumed.evaluations_cached == 15);
  CHECK(resumed.all_met);

  count = 0;
  const CalibrationResult again = calibrate(plan, rigs);
  CHECK(count == 0); // every point, the confirmation included, comes from the file
  CHECK(again.evaluations_run == 0);
  CHECK(again.evaluations_cached == 41);
  CHECK(again.inverse.parameters == resumed.inverse.parameters);

  // The file: the magic line, the columns, one line per evaluation.
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  CHECK(line == "# chute calibration cache v1");
  std::getline(in, line);
  CHECK(line == "# rigs: closed forms v1");
  std::getline(in, line);
  CHECK(line == "mu_pw,mu_r,ced,replicate,slip_angle,repose_angle,retained_mass");
  std::size_t rows = 0;
  while (std::getline(in, line))
    ++rows;
  CHECK(rows == 41);

  // A cache written for other parameters is refused before any rig runs.
  CalibrationPlan other = plan;
  other.parameters[0].name = "friction";
  count = 0;
  try {
    calibrate(other, rigs);
    FAIL("expected an InputError");
  } catch (const chute::InputError& e) {
    CHECK(e.key() == "calibration.cache_file");
    CHECK(std::string(e.what()).find("other parameters or responses") != std::string::npos);
  }
  CHECK(count == 0);

  // So is one written by other rigs (a changed set-up must not reuse stale runs).
  RigSet changed = rigs;
  changed.identity = "closed forms v2";
  try {
    calibrate(plan, changed);
    FAIL("expected an InputError");
  } catch (const chute::InputError& e) {
    CHECK(e.key() == "calibration.cache_file");
    CHECK(std::string(e.what()).find("other rigs") != std::string::npos);
  }
  CHECK(count == 0);
  std::filesystem::remove(file);
}

TEST_CASE("calibration: a surface too poor for the target's tolerance is flagged") {
  // y = μ + a deterministic ±0.05 zig-zag (a rig's scatter) against a tolerance of 0.01: the
  // leave-one-out error of the 5-point quadratic is of the zig-zag's size, above the tolerance.
  std::size_t count = 0;
  RigSet rigs;
  rigs.responses = {"y"};
  rigs.evaluate = [&count](const std::vector<double>& p, std::size_t) {
    return std::vector<double>{p[0] + ((count++ % 2 == 0) ? 0.05 : -0.05)};
  };
  CalibrationPlan plan;
  plan.parameters = {{"mu", "k.mu", 0.2, 0.5, false}};
  plan.targets = {{"lab", "y", 0.35, 0.01, 1.0}};
  const CalibrationResult r = calibrate(plan, rigs);
  REQUIRE_FALSE(r.warnings.empty());
  CHECK(r.warnings[0].find("leave-one-out RMS error") != std::string::npos);
  CHECK(r.summary.find("warning: ") != std::string::npos);

  // Three levels for three terms: an exact fit that cannot estimate its own error.
  plan.design.levels = 3;
  const CalibrationResult saturated = calibrate(plan, rigs);
  REQUIRE_FALSE(saturated.warnings.empty());
  CHECK(saturated.warnings[0].find("as many points as terms") != std::string::npos);

  // The closed-form rigs' surfaces predict well within the tolerances: no warning.
  std::size_t n = 0;
  const RigSet good = closed_form_rigs(n);
  CHECK(calibrate(three_parameter_plan(good), good).warnings.empty());
}

TEST_CASE("calibration: replicates per design point measure the rigs' scatter") {
  // y = μ ± 0.01 (+ on replicate 0, − on replicate 1): every point's mean is μ, so the surface is
  // y = μ exactly and the pooled scatter √(Σ (±0.01)² / (n (2 − 1))) = √(2 × 10⁻⁴) = 0.0141.
  std::size_t count = 0;
  RigSet rigs;
  rigs.responses = {"y"};
  rigs.evaluate = [&count](const std::vector<double>& p, std::size_t replicate) {
    ++count;
    return std::vector<double>{p[0] + (replicate == 0 ? 0.01 : -0.01)};
  };
  CalibrationPlan plan;
  plan.parameters = {{"mu", "k.mu", 0.2, 0.5, false}};
  plan.targets = {{"lab", "y", 0.33, 0.05, 1.0}}; // between design points
  plan.design_replicates = 2;
  plan.confirmations = 2;
  const CalibrationResult r = calibrate(plan, rigs);
  CHECK(r.experiments.size() == 10); // 5 points x 2 replicates
  CHECK(count == 12);                // and two confirmations
  REQUIRE(r.replicate_scatter.size() == 1);
  CHECK(r.replicate_scatter[0] == doctest::Approx(std::sqrt(2e-4)));
  CHECK(r.surfaces[0].coefficients(1) == doctest::Approx(0.15)); // coded slope: half the box
  CHECK(r.inverse.parameters[0] == doctest::Approx(0.33).epsilon(1e-6));
  // The confirmations are 0.34 and 0.32: mean 0.33, sample deviation 0.01414.
  CHECK(r.targets[0].achieved == doctest::Approx(0.33).epsilon(1e-6));
  CHECK(r.targets[0].achieved_spread == doctest::Approx(std::sqrt(2e-4)));
  CHECK(r.warnings.empty());

  plan.targets[0].tolerance = 0.01; // below the scatter
  const CalibrationResult tight = calibrate(plan, rigs);
  bool flagged = false;
  for (const std::string& w : tight.warnings)
    flagged = flagged || w.find("scatters by") != std::string::npos;
  CHECK(flagged);

  plan.design_replicates = 0;
  count = 0;
  CHECK_THROWS_WITH_AS(calibrate(plan, rigs), doctest::Contains("calibration.design_replicates"),
                       chute::InputError);
  CHECK(count == 0);
}

TEST_CASE("calibration: rig runs on several threads give the same result as on one") {
  // The closed-form rigs are safe to call concurrently once their counter is atomic.
  std::atomic<std::size_t> runs{0};
  std::size_t unused = 0;
  RigSet rigs = closed_form_rigs(unused);
  const auto serial_evaluate = rigs.evaluate;
  rigs.evaluate = [&runs, serial_evaluate](const std::vector<double>& p, std::size_t r) {
    ++runs;
    return serial_evaluate(p, r);
  };
  CalibrationPlan plan = three_parameter_plan(rigs);
  plan.confirmations = 3;
  plan.threads = 1;
  const CalibrationResult one = calibrate(plan, rigs);
  plan.threads = 4;
  const CalibrationResult four = calibrate(plan, rigs);
  CHECK(runs.load() == 2 * (40 + 3));
  REQUIRE(one.experiments.size() == four.experiments.size());
  for (std::size_t i = 0; i < one.experiments.size(); ++i) {
    CHECK(one.experiments[i].parameters == four.experiments[i].parameters);
    CHECK(one.experiments[i].responses == four.experiments[i].responses);
  }
  CHECK(one.inverse.parameters == four.inverse.parameters);
  REQUIRE(one.confirmations.size() == 3);
  for (std::size_t r = 0; r < 3; ++r)
    CHECK(one.confirmations[r].replicate == four.confirmations[r].replicate);
  CHECK(four.evaluations_run == 43);
}

TEST_CASE("calibration: refined boxes narrow onto a missed target, a reported one refines none") {
  // y = exp(5 x) over [0, 1] (1 to 148) is far from a quadratic: on 5 points the fit misses
  // the target y = exp(1.5) = 4.482 at x = 0.3 by more than its 0.05. Each refinement halves
  // the box around the last solution, inside the first box, until the target is met.
  std::size_t count = 0;
  RigSet rigs;
  rigs.responses = {"y", "z"};
  rigs.evaluate = [&count](const std::vector<double>& p, std::size_t) {
    ++count;
    return std::vector<double>{std::exp(5.0 * p[0]), 10.0 + p[0]};
  };
  CalibrationPlan plan;
  plan.parameters = {{"x", "k.x", 0.0, 1.0, false}};
  plan.targets = {{"lab y", "y", std::exp(1.5), 0.05, 1.0}};
  const RefinedCalibration r = calibrate_refined(plan, rigs, 3);
  INFO(r.result.summary);
  REQUIRE_FALSE(r.first_boxes.empty());
  CHECK(r.result.all_met);
  CHECK(r.result.inverse.parameters[0] == doctest::Approx(0.3).epsilon(0.01));
  // Each box half the width of the one before it, inside the first.
  double width = 1.0;
  for (const std::vector<Parameter>& box : r.first_boxes) {
    CHECK(box[0].upper - box[0].lower == doctest::Approx(width));
    CHECK(box[0].lower >= 0.0);
    CHECK(box[0].upper <= 1.0);
    width *= 0.5;
  }
  CHECK(r.boxes[0].upper - r.boxes[0].lower == doctest::Approx(width));
  CHECK(count == 6 * (r.first_boxes.size() + 1)); // 5 points and a confirmation per design

  // The fitted target on z = 10 + x (a quadratic fits it exactly: met on the first design) and
  // a weight-0 one out of reach (y is 148 at most): reported, and no narrower box is tried.
  plan.targets = {{"lab z", "z", 10.3, 0.01, 1.0}, {"lab y", "y", 500.0, 1.0, 0.0}};
  count = 0;
  const RefinedCalibration reported = calibrate_refined(plan, rigs, 3);
  CHECK(reported.result.targets[0].status == TargetStatus::met);
  CHECK(reported.result.inverse.parameters[0] == doctest::Approx(0.3).epsilon(1e-6));
  CHECK(reported.result.targets[1].status == TargetStatus::out_of_reach);
  CHECK_FALSE(reported.result.all_met);
  CHECK(reported.first_boxes.empty());
  CHECK(count == 6);
  CHECK_THROWS_WITH_AS(calibrate_refined(plan, rigs, 4),
                       doctest::Contains("calibration.refinements"), chute::InputError);
}
