#pragma once
// One function per CLI subcommand. Each reads the case through app/case_file, runs its module and
// writes the report; it returns the process exit code and lets errors propagate to main.

#include "app/yaml_reader.h"

#include <string>

namespace chute::app {

struct CommonOptions {
  std::string case_file;
  std::string output_dir; ///< empty: print only
  bool json = false;      ///< machine-readable result on stdout instead of the table
  std::string version;    ///< `chute --version`, printed in the HTML reports
};

/// `chute init KIND [-o FILE] [--force] [--library DIR]`.
struct InitOptions {
  std::string kind;    ///< design, liner-angle, material, simulate or verify
  std::string output;  ///< the case file to write; empty: stdout
  bool force = false;  ///< overwrite an existing file
  std::string library; ///< the example library; empty: found (share/chute/library, the sources)
};

/// Writes a commented starting case for `chute KIND` that runs as written (docs/case-file.md).
int run_init(const InitOptions& options);
int run_material(const CommonOptions& options, SourceMap& source);
int run_liner_angle(const CommonOptions& options, SourceMap& source);
int run_design(const CommonOptions& options, SourceMap& source);
int run_trajectory(const CommonOptions& options, SourceMap& source);
/// `chute mesh`; a non-empty `edge_length` ("50 mm") overrides mesh.target_edge_length.
int run_mesh(const CommonOptions& options, const std::string& edge_length, SourceMap& source);
/// `chute simulate`; a non-empty `restart` continues the run from that checkpoint file.
int run_simulate(const CommonOptions& options, const std::string& restart, SourceMap& source);
/// `chute calibrate`: the DEM ore's particle-wall values from the case's wall and residual-mass
/// tests; writes the calibrated materials file (exit 3 when a target is not met).
int run_calibrate(const CommonOptions& options, SourceMap& source);
int run_export_liggghts(const CommonOptions& options, SourceMap& source);
/// `chute verify`: design, mesh, DEM and the comparison; `quick` uses verify.quick_end_time. A
/// non-empty `liggghts_dir` writes the verification's DEM set-up as a LIGGGHTS input there
/// instead of running it (the peer benchmark of bench/verify_vs_liggghts.sh).
int run_verify(const CommonOptions& options, bool quick, const std::string& liggghts_dir,
               SourceMap& source);

} // namespace chute::app
