#include "app/case_file.h"
#include "app/commands/commands.h"
#include "app/commands/output.h"
#include "app/report/quantity_table.h"
#include "core/errors.h"
#include "core/partial_files.h"
#include "dem/io/liggghts_export.h"
#include "dem/parallel/communicator.h"
#include "dem/run.h"
#include "dem/simulation.h"

#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace chute::app {
namespace {

const dem::SimulationSetup& dem_setup(const CaseFile& c) {
  if (!c.dem)
    throw InputError("dem", "is missing (chute simulate runs the case's dem section)");
  if (!(c.dem->end_time > 0.0))
    throw InputError("dem.end_time", "is missing (the simulated time, e.g. 1 s)");
  const dem::Box& b = c.dem->domain;
  if (b.lo == dem::Vec3{} && b.hi == dem::Vec3{})
    throw InputError("dem.domain", "is missing (min and max corners of the simulated box; "
                                   "particles leaving it count as mass out)");
  return *c.dem;
}

Report run_report(const dem::Simulation& sim, const dem::RunSummary& run) {
  using units::Dimension;
  const dem::Diagnostics& d = run.final;
  Table setup("setup", "DEM set-up",
              {Column("contact_law", "contact law"),
               Column("time_step", "dt", Dimension::time, "s", Provenance::standard),
               Column("rayleigh_time", "t_R", Dimension::time, "s", Provenance::standard),
               Column("steps", "steps", std::nullopt, "", Provenance::standard, 9)});
  setup.add_row({sim.contact_law_name(), sim.time_step(),
                 sim.rayleigh_time() > 0.0 ? Cell(sim.rayleigh_time()) : Cell(std::monostate{}),
                 static_cast<double>(d.step)});
  Table end(
      "final", run.completed() ? "State at the end time" : "State when the run stopped",
      {Column("time", "t", Dimension::time, "s", Provenance::standard),
       Column("particles", "particles", std::nullopt, "", Provenance::standard, 9),
       Column("mass_in_domain", "mass in domain", Dimension::mass, "kg", Provenance::standard),
       Column("mass_inserted", "inserted", Dimension::mass, "kg", Provenance::standard),
       Column("mass_out", "out", Dimension::mass, "kg", Provenance::standard),
       // Translational and rotational apart, as series.csv has them.
       Column("kinetic_energy", "E_kin", Dimension::energy, "J", Provenance::standard),
       Column("rotational_energy", "E_rot", Dimension::energy, "J", Provenance::standard),
       Column("pair_contacts", "pair contacts", std::nullopt, "", Provenance::standard, 9),
       Column("wall_contacts", "wall contacts", std::nullopt, "", Provenance::standard, 9)});
  end.add_row({d.time, static_cast<double>(d.particles), d.mass_in_domain, d.mass_inserted,
               d.mass_out, d.kinetic_energy, d.rotational_energy,
               static_cast<double>(d.pair_contacts), static_cast<double>(d.wall_contacts)});
  Table speed("performance", "Performance (this machine)",
              {Column("wall_time", "wall time", Dimension::time, "s", Provenance::standard),
               Column("steps_per_second", "steps/s", std::nullopt, "", Provenance::standard),
               Column("particle_steps_per_second", "particle-steps/s", std::nullopt, "",
                      Provenance::standard)});
  speed.add_row({run.wall_seconds, run.steps_per_second, run.particle_steps_per_second});
  Report rep;
  rep.tables = {setup, end, speed};
  if (!run.completed())
    // First, so that nobody reads the state below as the end time's.
    rep.warnings.push_back(fmt::format(
        "the run stopped early: {}; the state below is at t = {:.6g} s, not the end time {:.6g} "
        "s, and series.csv holds the rows written up to then",
        run.stopped_because, d.time, sim.setup().end_time));
  for (const auto& w : sim.warnings())
    rep.warnings.push_back(w);
  return rep;
}

/// The summary of a run that stopped early (a failure, or a signal), written like a finished
/// run's but saying so. A summary that cannot be written itself does not hide the run's own
/// error: it is reported on one line and the caller goes on with that error.
void emit_stopped_run(const dem::Simulation& sim, const dem::RunSummary& run,
                      const CommonOptions& options, const CaseFile& c) noexcept {
  try {
    emit(run_report(sim, run), "simulate", options,
         {{"command", "simulate"},
          {"case_file", options.case_file},
          {"case_name", c.name},
          {"completed", false},
          {"stopped_because", run.stopped_because}});
  } catch (const std::exception& e) {
    std::cerr << "warning: the stopped run's summary could not be written: " << e.what() << '\n';
  }
}

} // namespace

/// `chute simulate`, serial (comm null) or on every rank of `comm`: input errors are collective
/// (every rank throws the same one, so each exits 2 with the same message), an error during the
/// run aborts the job naming the rank, and only rank 0 prints and writes files.
int run_simulate_on(const CommonOptions& options, const std::string& restart, SourceMap& source,
                    const dem::parallel::Communicator* comm) {
  std::optional<CaseFile> read;
  const auto read_case = [&] { read.emplace(read_case_file(options.case_file, source)); };
  const auto make_folder = [&] {
    if (options.output_dir.empty() || (comm != nullptr && comm->rank() != 0))
      return;
    make_output_folder(options.output_dir);
  };
  std::unique_ptr<dem::Simulation> made;
  std::vector<double> resumed; // the interrupted run's output cadence
  if (comm == nullptr) {
    read_case();
    made = restart.empty() ? std::make_unique<dem::Simulation>(dem_setup(*read))
                           : std::make_unique<dem::Simulation>(
                                 dem::Simulation::restart(dem_setup(*read), restart, &resumed));
    make_folder();
  } else {
    comm->collective(read_case);
    const dem::SimulationSetup* setup = nullptr;
    comm->collective([&] { setup = &dem_setup(*read); });
    // Collective errors inside.
    made = restart.empty() ? std::make_unique<dem::Simulation>(*setup, *comm)
                           : std::make_unique<dem::Simulation>(
                                 dem::Simulation::restart(*setup, *comm, restart, &resumed));
    comm->collective(make_folder);
  }
  const CaseFile& c = *read;
  dem::Simulation& sim = *made;
  const bool root = sim.is_root();
  if (root && !restart.empty())
    std::cerr << fmt::format("dem: restarted from {} at t = {:.6g} s, step {}\n", restart,
                             sim.time(), sim.steps());
  if (root)
    std::cerr << fmt::format("dem: {} particles, {}, dt = {:.4g} s, end time {:.4g} s ({} steps)\n",
                             sim.particle_count(), sim.contact_law_name(), sim.time_step(),
                             sim.setup().end_time, dem::planned_steps(sim));
  // SIGTERM, SIGINT and SIGHUP stop the run after the step under way instead of killing it, so
  // that it closes its series and writes a summary saying where it stopped; a second signal
  // kills at once (core/partial_files.h).
  const chute::DeferSignals stop_cleanly;
  dem::RunSummary run;
  if (comm == nullptr) {
    // A run that dies (an error in a step or a writer) still writes its summary, then fails.
    dem::RunSummary so_far;
    try {
      run = dem::run_with_output(sim, options.output_dir, &std::cerr, {}, resumed, &so_far);
    } catch (const std::exception&) {
      if (!so_far.completed())
        emit_stopped_run(sim, so_far, options, c);
      throw;
    }
  } else {
    // An error on one rank aborts the job (the other ranks may wait in a collective call).
    comm->abort_on_error([&] {
      run = dem::run_with_output(sim, options.output_dir, root ? &std::cerr : nullptr, {}, resumed);
    });
  }
  if (root && comm != nullptr)
    std::cerr << dem::decomposition_summary(run.final, comm->size()) << '\n';
  if (!run.completed()) {
    if (root) {
      std::cerr << "dem: " << run.stopped_because << "; writing the summary\n";
      emit_stopped_run(sim, run, options, c);
    }
    chute::end_by_signal(run.stop_signal); // the status a shell reports for the signal
  }
  if (!root)
    return 0;
  Report rep = run_report(sim, run);
  emit(rep, "simulate", options,
       {{"command", "simulate"},
        {"case_file", options.case_file},
        {"case_name", c.name},
        {"completed", true}});
  return 0;
}

int run_simulate(const CommonOptions& options, const std::string& restart, SourceMap& source) {
  if (!dem::parallel::MpiEnvironment::running())
    return run_simulate_on(options, restart, source, nullptr);
  const dem::parallel::Communicator world = dem::parallel::Communicator::world();
  return run_simulate_on(options, restart, source, &world);
}

int run_export_liggghts(const CommonOptions& options, SourceMap& source) {
  if (options.output_dir.empty())
    throw InputError("-o", "is missing; chute export liggghts writes its files into a folder");
  const CaseFile c = read_case_file(options.case_file, source);
  // The same checks as a run, so an exported case is one chute would accept.
  const dem::Simulation checked(dem_setup(c));
  // The solver's own time step (the Rayleigh and Hertz bounds), so both tools step alike.
  dem::SimulationSetup setup = *c.dem;
  setup.time_step = checked.time_step();
  const dem::LiggghtsExport exported = dem::write_liggghts_case(setup, options.output_dir);
  for (const auto& w : exported.warnings)
    std::cerr << "warning: " << w << "\n";
  std::cout << fmt::format("wrote the LIGGGHTS 3.8 input {}/in.chute and its meshes\n",
                           options.output_dir);
  return 0;
}

} // namespace chute::app
