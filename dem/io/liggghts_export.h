#pragma once
// Export of a DEM run setup to a LIGGGHTS-PUBLIC 3.8 case (docs/dem/output-and-export.md): the
// input script dir/in.chute and the STL files it reads (dir/meshes/). Property and model names
// follow docs/dem/output-and-export.md §6.2 (Hertz-Mindlin, SJKR, walls, Easo, and
// EEPA = LIGGGHTS `model edinburgh`). What LIGGGHTS cannot express is written as the nearest
// equivalent with a comment in the script and returned as a warning.

#include "dem/contact/properties.h"
#include "dem/setup.h"

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace chute::dem {

/// The model part and the keyword part of a LIGGGHTS granular contact model. A pair style is
/// "gran <models> <keywords>"; a wall is "wall/gran <models> <wall args> <keywords>" (LIGGGHTS
/// 3.8 reads the keywords of a wall only after its mesh/primitive arguments).
struct LiggghtsModel {
  std::string models;   ///< "model hertz tangential history cohesion sjkr rolling_friction epsd2"
  std::string keywords; ///< "limitForce off tangential_damping on tangential_reduce off"
  bool exact = true;    ///< false if the chute model has no LIGGGHTS equivalent (SJKR + Easo)
};

/// The LIGGGHTS model for particle pairs (wall = false) or for walls (wall = true). Easo acts
/// between particles only in LIGGGHTS, so a wall model leaves it out; SJKR + Easo has no LIGGGHTS
/// equivalent (one cohesion model per style) and becomes SJKR, with exact = false.
LiggghtsModel liggghts_model(const ContactModelSpec& spec, const ContactOptions& options,
                             bool wall);

struct LiggghtsExport {
  std::filesystem::path script;             ///< dir/in.chute
  std::vector<std::filesystem::path> files; ///< every file written, the script first
  std::vector<std::string> warnings;        ///< also written as "# WARNING:" lines in the script
  double time_step = 0.0;                   ///< Δt in the script [s]
  std::uint64_t steps = 0;                  ///< the run length in steps
};

/// Writes dir/in.chute and dir/meshes/*.stl (ASCII) for `setup`, and creates dir/post/ for the
/// dumps. Species k becomes atom type k + 1 (particles and wall materials alike). Throws
/// InputError for a setup LIGGGHTS cannot run (no species, a wall material inserted as
/// particles, out-of-range properties, ...), keyed by the case-file field.
LiggghtsExport write_liggghts_case(const SimulationSetup& setup, const std::filesystem::path& dir);

} // namespace chute::dem
