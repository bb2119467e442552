#include "dem/run.h"

#include "core/errors.h"
#include "core/output_folder.h"
#include "core/partial_files.h"
#include "dem/io/paraview_script.h"
#include "dem/io/time_series.h"
#include "dem/io/vtk.h"
#include "dem/parallel/communicator.h"
#include "dem/step_count.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <optional>

namespace chute::dem {
namespace {

std::vector<Column> series_columns() {
  return {{"time", "s"},
          {"particles", "-"},
          {"mass_in_domain", "kg"},
          {"mass_inserted", "kg"},
          {"mass_out", "kg"},
          {"kinetic_energy", "J"},
          {"rotational_energy", "J"},
          {"potential_energy", "J"},
          {"liquid_volume", "m^3"},
          {"pair_contacts", "-"},
          {"wall_contacts", "-"},
          {"max_speed", "m/s"}};
}

std::array<double, 12> series_row(const Diagnostics& d) {
  return {d.time,
          static_cast<double>(d.particles),
          d.mass_in_domain,
          d.mass_inserted,
          d.mass_out,
          d.kinetic_energy,
          d.rotational_energy,
          d.potential_energy,
          d.liquid_volume,
          static_cast<double>(d.pair_contacts),
          static_cast<double>(d.wall_contacts),
          d.max_speed};
}

std::string duration(double seconds) {
  if (seconds < 120.0)
    return fmt::format("{:.0f} s", seconds);
  if (seconds < 7200.0)
    return fmt::format("{:.0f} min", seconds / 60.0);
  return fmt::format("{:.1f} h", seconds / 3600.0);
}

} // namespace

std::string decomposition_summary(const Diagnostics& final, int ranks) {
  return fmt::format("dem: {} ranks, load imbalance {:.3g} at the last list build, {} "
                     "decompositions; wall triangles held per rank at most {} of {}",
                     ranks, final.load_imbalance, final.rebalances, final.max_wall_triangles,
                     final.wall_triangles);
}

std::uint64_t planned_steps(const Simulation& sim) {
  const SimulationSetup& s = sim.setup();
  return run_step_count(s.end_time, sim.time_step(), s.end_time_key, s.time_step > 0.0,
                        sim.rayleigh_time() > 0.0 ? s.rayleigh_fraction * sim.rayleigh_time()
                                                  : 0.0);
}

std::filesystem::path checkpoint_file(const std::filesystem::path& out_dir) {
  return out_dir / "checkpoint.bin";
}

RunSummary run_with_output(Simulation& sim, const std::filesystem::path& out_dir,
                           std::ostream* progress, const RunObserver& observer,
                           std::span<const double> resumed, RunSummary* so_far) {
  using clock = std::chrono::steady_clock;
  const SimulationSetup& setup = sim.setup();
  const double end = setup.end_time;
  const double dt = sim.time_step();
  (void)planned_steps(sim); // more than max_run_steps, or none: refused before any output
  RunSummary summary;

  std::optional<TimeSeriesCsv> series;
  std::optional<PvdSeries> pvd;
  const bool root = sim.is_root();
  const bool write_series = !out_dir.empty();
  const bool write_vtk = !out_dir.empty() && setup.output.vtk_interval > 0.0;
  const bool write_checkpoints = !out_dir.empty() && setup.output.checkpoint_interval > 0.0;
  // The output cadence, saved with every checkpoint so a restart picks it up.
  enum Cadence : std::size_t { series_at, vtk_at, sample_at, checkpoint_at, snapshots, count };
  std::array<double, Cadence::count> cadence{};
  const bool resuming = !resumed.empty();
  if (resuming) {
    // Written by run_with_output itself, so anything else is a forged or foreign checkpoint.
    if (resumed.size() != cadence.size())
      throw InputError("--restart", fmt::format("the checkpoint's run cadence has {} values (this "
                                                "chute writes {})",
                                                resumed.size(), cadence.size()));
    constexpr double latest_output_time = 1e30; // beyond any run's end (at most 1e9 steps) [s]
    for (const double c : resumed)
      if (!(c >= 0.0 && c <= latest_output_time))
        throw InputError("--restart", fmt::format("the checkpoint's run cadence holds {} "
                                                  "(expected times and a snapshot count >= 0)",
                                                  c));
    if (resumed[snapshots] != std::floor(resumed[snapshots]) || resumed[snapshots] > 1e9)
      throw InputError("--restart",
                       fmt::format("the checkpoint's snapshot count = {} (expected a whole "
                                   "number up to 1e9)",
                                   resumed[snapshots]));
    std::copy(resumed.begin(), resumed.end(), cadence.begin());
  }
  // Rows and snapshots up to the restart time are the interrupted run's.
  const double keep_until = sim.time() + 0.5 * dt;
  if (!out_dir.empty() && root) {
    create_output_folder(out_dir / "particles", "-o", "the particle snapshot folder");
    if (resuming)
      series.emplace(out_dir / "series.csv", series_columns(), keep_until);
    else
      series.emplace(out_dir / "series.csv", series_columns());
    summary.files.emplace_back("series.csv");
    if (!setup.meshes.empty()) {
      write_walls_vtp(out_dir / "walls.vtp", setup.meshes);
      summary.files.emplace_back("walls.vtp");
    }
    if (setup.output.vtk_interval > 0.0) {
      if (resuming)
        pvd.emplace(out_dir / "particles.pvd", keep_until);
      else
        pvd.emplace(out_dir / "particles.pvd");
      summary.files.emplace_back("particles.pvd");
    }
    // A 3-D look without writing code: the ParaView script finds the files beside it.
    if (!setup.meshes.empty() || setup.output.vtk_interval > 0.0)
      summary.files.push_back(write_paraview_script(out_dir));
  }
  const double series_every =
      setup.output.series_interval > 0.0 ? setup.output.series_interval : 100.0 * dt;
  double& next_series = cadence[series_at];
  double& next_vtk = cadence[vtk_at];
  double& next_sample = cadence[sample_at];
  double& next_checkpoint = cadence[checkpoint_at];
  auto snapshot = static_cast<std::size_t>(cadence[snapshots]);
  if (write_checkpoints && root)
    summary.files.emplace_back("checkpoint.bin");
  const auto checkpoint = [&] {
    cadence[snapshots] = static_cast<double>(snapshot);
    sim.write_checkpoint(checkpoint_file(out_dir), cadence); // collective
  };

  std::optional<Diagnostics> last_row; // the state of the last series row
  const auto write_due = [&] {
    const double t = sim.time();
    if (observer.sample && observer.interval > 0.0 && t + 0.5 * dt >= next_sample) {
      observer.sample(sim);
      next_sample += observer.interval;
    }
    if (write_series && t + 0.5 * dt >= next_series) {
      last_row = sim.diagnostics(); // collective in a parallel run
      if (series)
        series->row(series_row(*last_row));
      next_series += series_every;
    }
    if (write_vtk && t + 0.5 * dt >= next_vtk) {
      const std::filesystem::path file =
          std::filesystem::path("particles") / fmt::format("particles_{:05d}.vtu", snapshot++);
      if (sim.communicator() == nullptr) {
        write_particles_vtu(out_dir / file, sim.particles(), t);
      } else {
        const ParticleStore all = sim.gather_particles(); // collective
        if (root)
          write_particles_vtu(out_dir / file, all, t);
      }
      if (pvd)
        pvd->add(t, file);
      next_vtk += setup.output.vtk_interval;
    }
    if (write_checkpoints && t + 0.5 * dt >= next_checkpoint) {
      next_checkpoint += setup.output.checkpoint_interval;
      if (t > 0.0) // the case file itself is the checkpoint of t = 0
        checkpoint();
    }
  };

  const auto start = clock::now();
  auto last_report = start;
  const std::uint64_t first_step = sim.steps();
  double particle_steps = 0.0;
  // The rates and the snapshots written, also for a run that stops early.
  const auto account = [&] {
    summary.wall_seconds = std::chrono::duration<double>(clock::now() - start).count();
    const auto steps = static_cast<double>(sim.steps() - first_step);
    if (summary.wall_seconds > 0.0) {
      summary.steps_per_second = steps / summary.wall_seconds;
      summary.particle_steps_per_second = particle_steps / summary.wall_seconds;
    }
    if (write_vtk)
      for (std::size_t k = resuming ? static_cast<std::size_t>(resumed[snapshots]) : 0;
           k < snapshot; ++k)
        summary.files.push_back(std::filesystem::path("particles") /
                                fmt::format("particles_{:05d}.vtu", k));
  };
  // A deferred signal (core/partial_files.h), agreed by every rank so that all stop at one step.
  const auto signalled = [&] {
    const int local = chute::stop_signal();
    if (sim.communicator() == nullptr)
      return local;
    return static_cast<int>(sim.communicator()->max(static_cast<std::uint64_t>(local)));
  };
  try {
    write_due();
    while (sim.time() + 0.5 * dt < end) {
      sim.step();
      particle_steps += static_cast<double>(sim.particle_count());
      write_due();
      if (const int sig = signalled(); sig != 0) {
        // The step under way is complete and its outputs written; the series keeps its cadence
        // (an extra row would make a restart's series differ from an uninterrupted run's).
        summary.stop_signal = sig;
        summary.stopped_because =
            fmt::format("stopped by {} at t = {:.6g} s of {:.6g} s (step {})",
                        chute::signal_name(sig), sim.time(), end, sim.steps());
        break;
      }
      const auto now = clock::now();
      if (progress != nullptr && std::chrono::duration<double>(now - last_report).count() >=
                                     setup.output.progress_interval) {
        last_report = now;
        const double elapsed = std::chrono::duration<double>(now - start).count();
        const double rate = static_cast<double>(sim.steps() - first_step) / elapsed;
        const double left = (end - sim.time()) / dt / rate;
        *progress << fmt::format("dem: t = {:.4g} / {:.4g} s ({:.0f} %), step {}, {:.3g} steps/s, "
                                 "{} particles, {:.3g} particle-steps/s, about {} left\n",
                                 sim.time(), end, 100.0 * sim.time() / end, sim.steps(), rate,
                                 sim.particle_count(), particle_steps / elapsed, duration(left));
        progress->flush();
      }
    }
    if (write_checkpoints)
      checkpoint(); // the end state (or the stop's), to extend or resume the run later
  } catch (const std::exception& e) {
    if (so_far != nullptr) {
      account();
      summary.stopped_because = e.what();
      // The state at the failure where it can be read without the other ranks (which may not
      // reach a collective call again); otherwise the last series row's.
      if (sim.communicator() == nullptr) {
        try {
          summary.final = sim.diagnostics();
        } catch (const std::exception&) {
          summary.final = last_row.value_or(Diagnostics{});
        }
      } else {
        summary.final = last_row.value_or(Diagnostics{});
      }
      *so_far = std::move(summary);
    }
    throw;
  }
  summary.final = sim.diagnostics();
  account();
  return summary;
}

} // namespace chute::dem
