// The chute command line. The only place that catches: InputError -> 2, NoSolution -> 3, anything
// else -> 1 (docs/errors.md).

#include "app/commands/commands.h"
#include "core/errors.h"
#include "core/partial_files.h"
#include "dem/parallel/communicator.h"
#include "geometry/tri_mesh.h"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <string_view>
#include <thread>
#include <unistd.h>
#include <vector>

// Written at build time by cmake/ChuteRevision.cmake (the project version and `git describe`).
namespace chute::build_info {
extern const char* const version;
extern const char* const revision;
} // namespace chute::build_info

namespace {

void add_common(CLI::App& sub, chute::app::CommonOptions& o) {
  sub.add_option("CASE", o.case_file, "YAML case file")->required();
  sub.add_flag("--json", o.json, "print the result as JSON on stdout instead of the table");
  sub.add_option("-o,--output", o.output_dir, "write the report files into this folder");
}

/// True when a launcher (mpirun / mpiexec of Open MPI, MPICH or a PMIx-based one) started us.
bool launched_by_mpi() {
  constexpr std::array<const char*, 3> variables = {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE",
                                                    "PMIX_RANK"};
  return std::ranges::any_of(variables, [](const char* v) { return std::getenv(v) != nullptr; });
}

/// `chute verify --np N`: runs this same command again under `mpirun -np N` (without --np), so
/// a user needs no MPI command line. Returns only if mpirun cannot be started.
int relaunch_under_mpirun(int ranks, int argc, char** argv) {
  std::vector<std::string> args{"mpirun", "-np", std::to_string(ranks)};
  if (static_cast<unsigned>(ranks) > std::max(1U, std::thread::hardware_concurrency()))
    args.emplace_back("--oversubscribe"); // more ranks than cores: Open MPI refuses otherwise
  // This executable's own path (argv[0] may be a bare name found on the PATH).
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  args.push_back(ec ? std::string(argv[0]) : self.string());
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    if (a == "--np") {
      ++k; // and its value
      continue;
    }
    if (a.rfind("--np=", 0) == 0)
      continue;
    args.push_back(a);
  }
  if (geteuid() == 0) {
    // Containers and CI run as root; Open MPI wants this stated.
    setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 0);
    setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 0);
  }
  std::vector<char*> c_args;
  c_args.reserve(args.size() + 1);
  for (auto& a : args)
    c_args.push_back(a.data());
  c_args.push_back(nullptr);
  std::fflush(nullptr);
  execvp("mpirun", c_args.data());
  std::cerr << "error: --np " << ranks << " needs mpirun (Open MPI, Debian package openmpi-bin) "
            << "on the PATH: " << std::strerror(errno) << "\n";
  return 2;
}

/// Edit distance with adjacent transpositions (optimal string alignment): "desing" is one edit from
/// "design", the typo a hand makes most often.
std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i)
    d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j)
    d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i)
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t substitution = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + substitution});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[a.size()][b.size()];
}

/// The subcommand of `parent` a mistyped `word` most likely meant: the only one it is a prefix of,
/// else the nearest within a third of its length (at least one edit); empty when none is close.
std::string closest_subcommand(const CLI::App& parent, const std::string& word) {
  std::vector<std::string> names;
  for (const CLI::App* sub : parent.get_subcommands({}))
    names.push_back(sub->get_name());
  const auto prefixed = std::count_if(names.begin(), names.end(), [&](const std::string& name) {
    return name.rfind(word, 0) == 0;
  });
  if (!word.empty() && prefixed == 1)
    return *std::find_if(names.begin(), names.end(),
                         [&](const std::string& name) { return name.rfind(word, 0) == 0; });
  std::string best;
  std::size_t best_distance = std::max<std::size_t>(1, word.size() / 3) + 1;
  for (const auto& name : names)
    if (const std::size_t distance = edit_distance(word, name); distance < best_distance) {
      best = name;
      best_distance = distance;
    }
  return best;
}

/// Follows the command words in `words` down from `cli` (`export liggghts`); the first word that
/// names no subcommand where one is required is reported as unknown (exit 2). Options (words
/// starting with '-') are skipped; words after the innermost command are its arguments.
/// Returns the innermost command named, or nullptr after printing the error.
CLI::App* find_command(CLI::App& cli, const std::vector<std::string>& words) {
  CLI::App* current = &cli;
  for (const auto& word : words) {
    if (word.empty() || word.front() == '-')
      continue;
    if (current->get_subcommands({}).empty())
      break;
    CLI::App* next = nullptr;
    for (CLI::App* sub : current->get_subcommands({}))
      if (sub->get_name() == word)
        next = sub;
    if (next == nullptr) {
      const std::string help =
          current == &cli ? std::string("chute help") : "chute help " + current->get_name();
      const std::string guess = closest_subcommand(*current, word);
      std::cerr << "error: unknown command '" << word << "'";
      if (!guess.empty())
        std::cerr << "; did you mean '" << guess << "'?";
      else
        std::cerr << "; '" << help << "' lists the commands";
      std::cerr << "\n";
      return nullptr;
    }
    current = next;
  }
  return current;
}

/// The command line's work; main() adds the last catch.
int run(int argc, char** argv) {
  // A run stopped by SIGTERM, SIGINT or SIGHUP leaves no half-written output
  // (core/partial_files.h).
  chute::remove_partial_files_on_signals();
  CLI::App cli{"chute: transfer-chute design for wet and sticky bulk materials", "chute"};
  cli.require_subcommand(1);
  const std::string version = fmt::format("chute {} (revision {})", chute::build_info::version,
                                          chute::build_info::revision);
  cli.set_version_flag("--version", version,
                       "print the version and the git revision it was built from, and exit");
  cli.footer("'chute help COMMAND' (or 'chute COMMAND --help') shows a command's options.\n"
             "Exit codes: 0 success, 2 bad input, 3 no physical solution, 1 internal error.");
  chute::app::CommonOptions options;
  options.version = version;
  chute::app::InitOptions init_options;
  auto* init = cli.add_subcommand("init", "write a commented starting case for KIND that runs as "
                                          "written: chute init design -o case.yaml");
  init->add_option("KIND", init_options.kind,
                   "the command the case is for: design, liner-angle, material, simulate or verify")
      ->required()
      ->check(CLI::IsMember({"design", "liner-angle", "material", "simulate", "verify"}));
  init->add_option("-o,--output", init_options.output,
                   "write the case into this file (refused if it exists) instead of stdout");
  init->add_flag("--force", init_options.force, "overwrite the -o file if it exists");
  init->add_option("--library", init_options.library,
                   "the example library the case includes ores and liners from (default: "
                   "share/chute/library of the installation, or the source tree's "
                   "examples/library; also CHUTE_LIBRARY)");
  auto* material = cli.add_subcommand(
      "material", "characterise ores and liners from Jenike shear and wall-yield data");
  add_common(*material, options);
  auto* liner_angle = cli.add_subcommand(
      "liner-angle", "critical liner angles, bond depth, self-cleaning verdicts and carry-back");
  add_common(*liner_angle, options);
  auto* design = cli.add_subcommand(
      "design", "design a head chute (hood and spoon) from conveyor to receiving belt");
  add_common(*design, options);
  auto* trajectory =
      cli.add_subcommand("trajectory", "discharge at the head pulley and the stream trajectory");
  add_common(*trajectory, options);
  auto* mesh = cli.add_subcommand(
      "mesh", "triangle meshes of the designed (or an imported) chute for DEM and CAD: -o DIR");
  add_common(*mesh, options);
  std::string edge_length;
  mesh->add_option("--edge-length", edge_length,
                   "target triangle edge length with its unit (\"50 mm\"), 1 mm to 1 m; overrides "
                   "mesh.target_edge_length");
  auto* simulate = cli.add_subcommand(
      "simulate", "run the case's dem section: DEM of the stream, VTK and CSV output with -o DIR");
  add_common(*simulate, options);
  std::string restart;
  auto* restart_option =
      simulate->add_option("--restart", restart,
                           "continue from a checkpoint (DIR/checkpoint.bin of an earlier run; "
                           "dem.output.checkpoint_interval writes them)");
  bool quick = false;
  auto* verify = cli.add_subcommand(
      "verify", "design, mesh and DEM of the head chute: prediction against simulation, verdicts");
  add_common(*verify, options);
  verify->add_flag("--quick", quick, "a short run (verify.quick_end_time) for a first look");
  std::string verify_liggghts;
  verify->add_option("--export-liggghts", verify_liggghts,
                     "write the verification's DEM set-up as a LIGGGHTS 3.8 input into this folder "
                     "instead of running it");
  int ranks = 0;
  verify->add_option("--np", ranks, "run the DEM on N MPI ranks (re-launches under mpirun -np N)")
      ->check(CLI::Range(1, 4096));
  auto* calibrate = cli.add_subcommand(
      "calibrate", "calibrate the DEM ore against the case's wall and residual-mass tests: rigs, "
                   "response surfaces, a materials file for dem (-o DIR)");
  add_common(*calibrate, options);
  auto* export_cmd = cli.add_subcommand("export", "write the case in another tool's format");
  export_cmd->require_subcommand(1);
  auto* export_liggghts =
      export_cmd->add_subcommand("liggghts", "the dem section as a LIGGGHTS 3.8 input and STLs");
  add_common(*export_liggghts, options);
  // `chute help [COMMAND...]` is answered before parsing (CLI11 would take a command word after
  // `help` as the next subcommand); it is declared here so the overview lists it.
  cli.add_subcommand("help", "this overview, or with COMMAND that command's options");

  const std::vector<std::string> words(argv + 1, argv + argc);
  if (words.empty()) {
    std::cerr << cli.help() << "error: a command is required\n";
    return 2;
  }
  if (words.front() == "help") {
    CLI::App* command = find_command(cli, {words.begin() + 1, words.end()});
    if (command == nullptr)
      return 2;
    // The usage line names the whole command ("Usage: chute export liggghts ..."), as `--help`.
    std::string parents;
    for (const CLI::App* up = command->get_parent(); up != nullptr; up = up->get_parent()) {
      if (!parents.empty())
        parents.insert(0, " ");
      parents.insert(0, up->get_name());
    }
    std::cout << command->help(parents);
    return 0;
  }
  if (find_command(cli, words) == nullptr)
    return 2;

  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return cli.exit(e) == 0 ? 0 : 2;
  }

  if (verify->parsed() && ranks > 0 && !launched_by_mpi())
    return relaunch_under_mpirun(ranks, argc, argv);
  // MPI for `chute simulate` and `chute verify` under mpirun (docs/dem/parallel.md §6); a plain
  // run stays serial and never touches MPI.
  std::optional<chute::dem::parallel::MpiEnvironment> mpi;
  if ((simulate->parsed() || verify->parsed()) && launched_by_mpi())
    mpi.emplace(argc, argv);

  chute::app::SourceMap source;
  try {
    if (init->parsed())
      return chute::app::run_init(init_options);
    if (material->parsed())
      return chute::app::run_material(options, source);
    if (liner_angle->parsed())
      return chute::app::run_liner_angle(options, source);
    if (design->parsed())
      return chute::app::run_design(options, source);
    if (trajectory->parsed())
      return chute::app::run_trajectory(options, source);
    if (mesh->parsed())
      return chute::app::run_mesh(options, edge_length, source);
    if (simulate->parsed()) {
      // CLI11 hands over "" both for `--restart ""` and for no --restart: its count tells.
      if (restart_option->count() > 0 && restart.empty())
        throw chute::InputError("--restart", "= '' is empty; give the checkpoint file to continue "
                                             "from (DIR/checkpoint.bin of an earlier run), or "
                                             "leave --restart out to start afresh");
      return chute::app::run_simulate(options, restart, source);
    }
    if (verify->parsed())
      return chute::app::run_verify(options, quick, verify_liggghts, source);
    if (calibrate->parsed())
      return chute::app::run_calibrate(options, source);
    if (export_liggghts->parsed())
      return chute::app::run_export_liggghts(options, source);
    return 2;
  } catch (const chute::InputError& e) {
    // Collective: under MPI every rank throws the same error (Communicator::collective); one
    // prints it.
    if (mpi && chute::dem::parallel::Communicator::world().rank() != 0)
      return 2;
    std::string message = source.locate(e.key(), e.what());
    if (!e.related_key().empty()) {
      const auto at = source.location_of(e.related_key());
      if (at.line > 0)
        message +=
            fmt::format(" [{} is at {}:{}]", e.related_key(), source.file_name(at.file), at.line);
    }
    std::cerr << "error: " << message << "\n";
    return 2;
  } catch (const chute::geometry::InvalidMesh& e) {
    // A mesh the user supplied (or a design) that fails a check: fixable input, not a crash.
    std::cerr << "error: invalid mesh: " << e.what() << "\n";
    return 2;
  } catch (const chute::NoSolution& e) {
    if (mpi && chute::dem::parallel::Communicator::world().rank() != 0)
      return 3; // collective, as an InputError
    std::cerr << "no solution: " << e.what() << "\n";
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "internal error: " << e.what() << "\n";
    return 1;
  }
}

} // namespace

int main(int argc, char** argv) {
  // Anything run() lets through (its own set-up, MPI's start, a catch clause's formatting) is an
  // internal error too: exit code 1, not std::terminate.
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "internal error: " << e.what() << "\n";
  } catch (...) {
    std::cerr << "internal error: an exception of unknown type\n";
  }
  return 1;
}
