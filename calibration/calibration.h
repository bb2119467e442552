#pragma once
// The calibration driver (docs/calibration.md §5): run every rig at every point of the design of
// experiments (the calibration matrix), fit a response surface to each response, solve the
// inverse for the measured targets, confirm the solution by running the rigs there, and report
// each target against the value the rigs achieved.

#include "calibration/design_of_experiments.h"
#include "calibration/inverse.h"
#include "calibration/parameters.h"
#include "calibration/response_surface.h"

#include <Eigen/Core>

#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace chute::calibration {

/// The rigs as one function: the parameter values (physical, in the plan's order) and a replicate
/// number (0 in the design; 0, 1, ... in the confirmations, for a rig to vary its packing seed)
/// to one value per response, in `responses`' order. Tests pass closed forms; real use wraps DEM
/// rig runs (dem/rigs/). Must return finite values or throw.
struct RigSet {
  std::vector<std::string> responses;
  std::function<std::vector<double>(const std::vector<double>& parameters, std::size_t replicate)>
      evaluate;
  /// Optional, cheap, no simulation: throws InputError when the rigs would refuse a parameter
  /// point (a friction above the solver's range). calibrate() calls it at every corner of the
  /// box and every design point before the first evaluation, so a box the rigs cannot run is
  /// refused before any rig runs.
  std::function<void(const std::vector<double>& parameters)> check;
  /// What else fixes the responses (the rigs' set-ups: sizes, materials not calibrated, tilt
  /// steps, seeds), one line of text. The cache file records it and refuses to resume for other
  /// rigs, so a changed set-up never reuses stale runs.
  std::string identity;
};

struct CalibrationPlan {
  std::vector<Parameter> parameters;
  std::vector<Target> targets;
  DesignPlan design;
  InverseOptions inverse;
  /// Runs per design point, replicates 0 .. design_replicates − 1 (1 to 100): a DEM rig's
  /// packing scatter then enters the fit as repeated points and is measured (replicate_scatter).
  std::size_t design_replicates = 1;
  /// Rig runs at the solution, replicates 0 .. confirmations − 1 (1 to 100); the achieved value
  /// is their mean.
  std::size_t confirmations = 1;
  /// Threads the rig runs share (0: one per core). A run's result does not depend on it; the
  /// rig set's evaluate must then be safe to call concurrently (each DEM rig run owns its
  /// Simulation).
  unsigned threads = 1;
  /// Append-only CSV of every evaluation, re-read on start so an interrupted calibration resumes
  /// without re-running a point (empty: in memory only).
  std::filesystem::path cache_file;

  /// Everything, before any rig runs: InputError naming calibration.parameters[i].<field>,
  /// calibration.targets[i].<field>, calibration.design.<field>, calibration.confirmations,
  /// calibration.inverse.<field>, calibration.design_replicates, calibration.responses (empty or
  /// repeated names).
  void validate(const std::vector<std::string>& responses) const;
};

/// One rig evaluation: a row of the calibration matrix.
struct Evaluation {
  std::vector<double> parameters;
  std::size_t replicate = 0;
  std::vector<double> responses;
};

/// A target against the confirmation runs at the solution.
struct ConfirmedTarget {
  std::string name;
  double measured = 0.0;
  double tolerance = 0.0;
  double predicted = 0.0;       ///< by the surface
  double achieved = 0.0;        ///< mean of the confirmation runs
  double achieved_spread = 0.0; ///< their sample standard deviation (0 for one run)
  /// out of reach from the surface's range (inverse); else met when |achieved − measured| <= s.
  TargetStatus status = TargetStatus::not_met;
  std::string note;
};

struct CalibrationResult {
  Eigen::MatrixXd design; ///< the points, physical values (rows)
  /// The calibration matrix: one row per design point and replicate (point-major).
  std::vector<Evaluation> experiments;
  std::vector<SurfaceFit> surfaces; ///< one per response, in RigSet::responses' order
  /// Per response: the rigs' pooled scatter between replicates at the same point,
  /// √(Σ_i Σ_r (y_ir − ȳ_i)² / (n (R − 1))) (0 with one replicate).
  std::vector<double> replicate_scatter;
  InverseResult inverse;
  std::vector<Evaluation> confirmations;
  std::vector<ConfirmedTarget> targets;
  bool all_met = false;
  /// Plain words: "all targets met", or which targets are not met or out of reach and why.
  std::string summary;
  /// Fit quality that undermines the inverse, one sentence each: a target's surface whose
  /// leave-one-out RMS error exceeds the target's tolerance (or cannot be estimated: as many
  /// points as terms), or whose R² is below min_r_squared; a rig whose replicate scatter
  /// exceeds a target's tolerance (no set can be confirmed reliably).
  std::vector<std::string> warnings;
  std::size_t evaluations_run = 0;    ///< rig evaluations run by this call
  std::size_t evaluations_cached = 0; ///< answered from the cache (memory or file)
};

/// Below this R² a surface explains too little of its response's variation over the design to
/// be inverted with confidence (Myers & Montgomery: check the fit before optimising on it).
inline constexpr double min_r_squared = 0.9;

/// Validates the plan, then runs the design, fits, solves and confirms (docs/calibration.md §5).
/// A corrupt cache file (written for other parameters, responses or rigs, a malformed line
/// before the last) is an InputError naming calibration.cache_file; a truncated last line (an
/// interrupted write) is dropped.
CalibrationResult calibrate(const CalibrationPlan& plan, const RigSet& rigs);

/// Everything calibrate() checks before its first rig run, without running one: the plan, and the
/// rigs' check at every corner of the box and every design point. A caller with several stages
/// checks them all this way before the first stage runs.
void check_plan(const CalibrationPlan& plan, const RigSet& rigs);

/// calibrate() and, while a target is missed, up to `refinements` designs in narrowed boxes
/// (docs/calibration.md §7, sequential response surfaces).
struct RefinedCalibration {
  CalibrationResult result;                        ///< of the last design
  std::vector<Parameter> boxes;                    ///< the last design's boxes
  std::vector<std::vector<Parameter>> first_boxes; ///< the designs' boxes before it, first first
};

/// Sequential response surfaces (Myers, Montgomery & Anderson-Cook ch. 5-6): a quadratic over a
/// wide box is a coarse map; where it misses a target of positive weight, the next design runs in a
/// box a quarter of the previous width per side, centred on the previous solution and kept inside
/// the first box, `first`'s (0 to 3 refinements).
RefinedCalibration calibrate_refined(const CalibrationPlan& first, const RigSet& rigs,
                                     std::size_t refinements);

} // namespace chute::calibration
