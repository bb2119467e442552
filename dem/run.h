#pragma once
// Runs a Simulation to its end time with the output a user watches: a progress line, particle
// snapshots (.vtu + .pvd) and walls (.vtp) for ParaView, and a CSV time series.

#include "dem/simulation.h"

#include <filesystem>
#include <functional>
#include <ostream>
#include <span>
#include <string>
#include <vector>

namespace chute::dem {

struct RunSummary {
  Diagnostics final;
  double wall_seconds = 0.0;
  double steps_per_second = 0.0;
  double particle_steps_per_second = 0.0;
  std::vector<std::filesystem::path> files; ///< written, relative to the output folder
  /// Empty when the run reached its end time; otherwise why it stopped early (the error's
  /// message, or the signal), and `final` is the state when it stopped.
  std::string stopped_because;
  int stop_signal = 0; ///< the deferred signal that stopped it (core/partial_files.h), or 0
  bool completed() const { return stopped_because.empty(); }
};

/// Something that samples the run as it goes (a probe), every `interval` of simulated time.
struct RunObserver {
  double interval = 0.0;
  std::function<void(const Simulation&)> sample;
};

/// Steps `sim` to setup().end_time. With a non-empty `out_dir` writes series.csv, walls.vtp and,
/// every output.vtk_interval, particles/particles_<n>.vtu listed in particles.pvd. Progress lines
/// go to `progress` (if not null) every output.progress_interval seconds of wall-clock time.
/// Parallel runs: collective; rank 0 writes every file (the .vtu from the particles gathered to
/// it) and the other ranks should pass a null `progress`; the summary holds global totals.
///
/// With output.checkpoint_interval > 0 (and an output folder) it writes `checkpoint_file(out_dir)`
/// every interval of simulated time and at the end. `resumed` is the caller state
/// Simulation::restart returned for such a checkpoint: the run then continues the cadence of the
/// interrupted one, keeping its series.csv rows and .pvd entries up to the restart time.
///
/// A run that dies keeps its outputs whole (docs/dem/output-and-export.md "A run that stops
/// early"): series.csv holds complete rows only, the .pvd lists the snapshots written. When a
/// step, a writer or the observer throws, `*so_far` (if given) is filled with the run up to
/// there (stopped_because = the error's message) and the exception propagates. When a signal
/// deferred by core/partial_files.h's DeferSignals arrives, the run stops after the step under
/// way, writes a last series row and (with checkpoints) a checkpoint there, and returns with
/// stop_signal set: the caller writes its summary and calls end_by_signal.
RunSummary run_with_output(Simulation& sim, const std::filesystem::path& out_dir,
                           std::ostream* progress, const RunObserver& observer = {},
                           std::span<const double> resumed = {}, RunSummary* so_far = nullptr);

/// One line on how a parallel run shared its work: ranks, load imbalance, decompositions and the
/// wall triangles the fullest rank held (docs/dem/parallel.md §5, §6).
std::string decomposition_summary(const Diagnostics& final, int ranks);

/// The steps from t = 0 to setup().end_time (dem/step_count.h): InputError under the end-time
/// key (or dem.time_step when a given step is the fault) for more than max_run_steps or none.
/// run_with_output checks it before it writes anything.
std::uint64_t planned_steps(const Simulation& sim);

/// Where run_with_output keeps the checkpoint of a run writing to `out_dir`.
std::filesystem::path checkpoint_file(const std::filesystem::path& out_dir);

} // namespace chute::dem
