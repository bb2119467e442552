// A DEM run's limits are checked before it starts, and a run that dies mid-way still leaves its
// outputs whole (issue 17 items 3 and 9; docs/dem/mesh-walls.md "cost limit",
// docs/dem/output-and-export.md).

#include "tests/verification/verification_setup.h"

#include "core/errors.h"
#include "core/partial_files.h"
#include "dem/run.h"
#include "dem/simulation.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>
#include <vector>

namespace {

using namespace chute::dem;

/// A 2 m plate of 8 x 8 squares (0.25 m, 128 triangles) at y = 0, and optionally one 2 km
/// triangle 1 m below it in the same part.
chute::geometry::TriMesh plate_with(bool huge_triangle) {
  chute::geometry::TriMesh m = verification::meshed_plate(1.0, 8);
  if (huge_triangle) {
    const auto base = static_cast<std::uint32_t>(m.vertices.size());
    m.vertices.push_back({-1.0, -1.0, -1.0});
    m.vertices.push_back({-1.0, -1.0, 1999.0});
    m.vertices.push_back({1999.0, -1.0, -1.0});
    m.triangles.push_back({base, base + 1, base + 2});
    m.flags.clear(); // WallSet::build derives them
  }
  return m;
}

/// 20 spheres of 5 mm settling on the plate.
SimulationSetup pack_on_plate(bool huge_triangle) {
  using namespace chute::dem::verification;
  Interaction in;
  in.restitution = 0.3;
  in.friction = 0.5;
  SimulationSetup s = make_setup(
      {particle_material("ore", {5.0e6, 0.25, 2500.0}), wall_material("steel", 2.0e8, 0.3)}, in,
      0.0, 0.01);
  s.gravity = {0.0, -9.81, 0.0};
  s.domain = {{-1.1, -0.1, -1.1}, {1.1, 0.5, 1.1}};
  s.skin = 0.0;
  s.packs.push_back({0, {{0.005, 1.0}}, {{-0.05, 0.01, -0.05}, {0.05, 0.06, 0.05}}, 20, {}});
  s.meshes.emplace_back(plate_with(huge_triangle), 1);
  return s;
}

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  // One folder per process (a Release and a sanitizer run may overlap), removed at exit.
  struct Folder {
    fs::path dir = fs::temp_directory_path() / ("chute_test_run_" + std::to_string(::getpid()));
    Folder() { fs::create_directories(dir); }
    Folder(const Folder&) = delete;
    Folder& operator=(const Folder&) = delete;
    ~Folder() {
      std::error_code ignored;
      fs::remove_all(dir, ignored);
    }
  };
  static const Folder folder;
  fs::path p = folder.dir / name;
  fs::remove_all(p);
  return p;
}

/// series.csv read back: every line complete (a newline at its end) with 12 numeric fields
/// after the header; the rows' times.
std::vector<double> series_times(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream all;
  all << in.rdbuf();
  const std::string text = all.str();
  REQUIRE(!text.empty());
  CHECK(text.back() == '\n');
  std::istringstream lines(text);
  std::string line;
  REQUIRE(std::getline(lines, line));
  CHECK(line.rfind("time [s],particles [-]", 0) == 0);
  std::vector<double> times;
  while (std::getline(lines, line)) {
    std::istringstream fields(line);
    std::string field;
    int n = 0;
    while (std::getline(fields, field, ',')) {
      std::size_t used = 0;
      CHECK_NOTHROW((void)std::stod(field, &used));
      CHECK(used == field.size());
      if (n == 0)
        times.push_back(std::stod(field));
      ++n;
    }
    CHECK_MESSAGE(n == 12, line);
  }
  return times;
}

} // namespace

TEST_SUITE("dem run") {
  TEST_CASE("a wall grid that would exhaust memory is refused before the run, not at its first "
            "step") {
    // Issue 17 item 3: the 2 km triangle among 0.25 m ones was refused by the first list build,
    // after run_with_output had opened series.csv. The Simulation now estimates the grid for the
    // reaches its spheres can have (f_c R + skin, R = 5 mm: cells of half the median triangle,
    // 0.125 m; (A / c²)(2 g / c + 1) with A = 2e6 m², g ~ 0.13 m: ~4e8 > 3e7 entries).
    CHECK_NOTHROW(Simulation(pack_on_plate(false)));
    try {
      const Simulation sim(pack_on_plate(true));
      FAIL("a Simulation with a 2 km wall triangle was set up");
    } catch (const chute::InputError& e) {
      CHECK(e.key() == "dem.walls");
      const std::string m = e.what();
      CHECK_MESSAGE(m.find("(cell, triangle) entries") != std::string::npos, m);
      CHECK_MESSAGE(m.find("at most 3e+07 entries") != std::string::npos, m);
      CHECK_MESSAGE(m.find("2828") != std::string::npos, m); // the longest edge, 2000 √2 m
    }
  }

  TEST_CASE("a run that dies mid-way keeps whole outputs and says why and where it stopped") {
    // Issue 17 item 9: the observer (a probe, sampled every 0.5 ms) throws at its sample at
    // 5 ms (the step nearest 5 ms, t within dt/2 of it). Rows every 1 ms from t = 0: the
    // observer runs before the row of the same step, so the rows at 0 .. 4 ms are written and
    // the 5 ms one is not; the exception leaves run_with_output, and the summary so far says the
    // error and holds the state at the failure.
    SimulationSetup s = pack_on_plate(false);
    s.end_time = 0.02;
    s.output.series_interval = 0.001;
    Simulation sim(s);
    const double dt = sim.time_step();
    const fs::path out = scratch("dies");
    RunObserver probe;
    probe.interval = 0.0005;
    probe.sample = [](const Simulation& running) {
      if (running.time() > 0.0047)
        throw std::runtime_error("probe failed at 5 ms");
    };
    RunSummary so_far;
    CHECK_THROWS_WITH(run_with_output(sim, out, nullptr, probe, {}, &so_far),
                      "probe failed at 5 ms");
    CHECK_FALSE(so_far.completed());
    CHECK(so_far.stopped_because == "probe failed at 5 ms");
    CHECK(so_far.stop_signal == 0);
    CHECK(so_far.final.time == doctest::Approx(sim.time()));
    CHECK(std::abs(so_far.final.time - 0.005) <= 0.5 * dt + 1e-12);
    CHECK(so_far.final.particles == 20);
    CHECK(std::find(so_far.files.begin(), so_far.files.end(), fs::path("series.csv")) !=
          so_far.files.end());
    const std::vector<double> t = series_times(out / "series.csv");
    REQUIRE(t.size() == 5);
    CHECK(t.front() == 0.0);
    CHECK(std::abs(t.back() - 0.004) <= 0.5 * dt + 1e-12);
    // A run that finishes says so.
    Simulation whole(s);
    const RunSummary done = run_with_output(whole, scratch("whole"), nullptr);
    CHECK(done.completed());
    CHECK(done.final.time == doctest::Approx(0.02).epsilon(1e-3));
  }

  TEST_CASE("SIGTERM stops a run after the step under way: series whole, summary says why, "
            "checkpoint at the stop") {
    // A forked child runs 20 spheres for 1000 s (far more than the test waits) with rows every
    // 1 ms of simulated time and deferred signals; the parent sends SIGTERM once three rows are
    // there. The child's run must return with stop_signal = SIGTERM; it writes what the summary
    // says and ends by the signal, as chute simulate does.
    const fs::path out = scratch("sigterm");
    const fs::path said = out.parent_path() / "sigterm_summary.txt";
    const auto long_run = [] {
      SimulationSetup s = pack_on_plate(false);
      s.end_time = 1000.0;
      s.output.series_interval = 0.001;
      s.output.checkpoint_interval = 1000.0; // none before the stop's
      return s;
    };
    const pid_t child = ::fork();
    REQUIRE(child >= 0);
    if (child == 0) {
      int code = 3;
      try {
        Simulation sim(long_run());
        const chute::DeferSignals defer;
        const RunSummary r = run_with_output(sim, out, nullptr);
        std::ofstream(said) << r.stop_signal << '\n' << r.stopped_because << '\n';
        if (r.stop_signal != 0)
          chute::end_by_signal(r.stop_signal);
        code = 4; // finished: the parent waited too long
      } catch (...) {
        code = 5;
      }
      std::_Exit(code);
    }
    const auto started = std::chrono::steady_clock::now();
    const auto rows = [&] {
      std::ifstream in(out / "series.csv");
      std::string line;
      int n = 0;
      while (std::getline(in, line))
        ++n;
      return n - 1;
    };
    while (rows() < 3 && std::chrono::steady_clock::now() - started < std::chrono::seconds(60))
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    CHECK(rows() >= 3);
    REQUIRE(::kill(child, SIGTERM) == 0);
    int status = 0;
    REQUIRE(::waitpid(child, &status, 0) == child);
    REQUIRE_MESSAGE(WIFSIGNALED(status), "exit code " << WEXITSTATUS(status));
    CHECK(WTERMSIG(status) == SIGTERM);
    std::ifstream summary(said);
    int sig = 0;
    std::string because;
    summary >> sig;
    summary.ignore();
    std::getline(summary, because);
    CHECK(sig == SIGTERM);
    CHECK_MESSAGE(because.rfind("stopped by SIGTERM at t = ", 0) == 0, because);
    CHECK_MESSAGE(because.find("of 1000 s") != std::string::npos, because);
    const std::vector<double> t = series_times(out / "series.csv");
    CHECK(t.size() >= 3);
    // The stop's checkpoint, from which the run can be resumed.
    CHECK(fs::file_size(checkpoint_file(out)) > 0);
    std::vector<double> resumed;
    const Simulation again = Simulation::restart(long_run(), checkpoint_file(out), &resumed);
    CHECK(again.time() >= t.back() * (1.0 - 1e-9)); // the row is written to 10 digits
    CHECK(resumed.size() == 5);
  }
}
