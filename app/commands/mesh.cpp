#include "app/case_file.h"
#include "app/commands/commands.h"
#include "app/commands/design_input.h"
#include "app/commands/output.h"
#include "app/report/quantity_table.h"
#include "core/errors.h"
#include "core/output_folder.h"
#include "design/rock_box/rock_box_design.h"
#include "geometry/head_chute_mesh.h"
#include "geometry/mesh_io.h"
#include "geometry/mesh_query.h"
#include "geometry/rock_box_mesh.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

namespace chute::app {
namespace {

Table parts_table(const geometry::MeshReport& mesh_report, const std::string& title,
                  const std::string& id = "mesh") {
  Table parts(
      id, title,
      {Column("part", "part"), Column("liner", "liner"),
       Column("triangles", "triangles", std::nullopt, "", Provenance::standard, 6),
       Column("area", "area", units::Dimension::area, "m^2", Provenance::standard),
       Column("edge_min", "edge min", units::Dimension::length, "mm", Provenance::standard),
       Column("edge_mean", "edge mean", units::Dimension::length, "mm", Provenance::standard),
       Column("edge_max", "edge max", units::Dimension::length, "mm", Provenance::standard),
       Column("active_edges", "active edges", std::nullopt, "", Provenance::standard, 6)});
  for (const auto& p : mesh_report.parts)
    parts.add_row({p.part, p.liner, static_cast<double>(p.triangles), p.area, p.edge_min,
                   p.edge_mean, p.edge_max, static_cast<double>(p.active_edges)});
  return parts;
}

// The file name of a part, as geometry::write_parts names it: letters, digits, '_' and '-'.
std::string part_file_name(const std::string& part) {
  std::string name = part.empty() ? "part" : part;
  for (char& ch : name)
    if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-'))
      ch = '_';
  return name;
}

// One sub-folder per format (stl/, vtp/, off/), each with every part and the assembly; every file
// through `files`, so each is whole or absent. Returns the number of files written.
std::size_t write_all(const std::filesystem::path& dir, const geometry::MeshAssembly& assembly,
                      OutputFiles& files) {
  std::size_t written = 0;
  for (const auto format :
       {geometry::MeshFormat::stl_binary, geometry::MeshFormat::vtp, geometry::MeshFormat::off}) {
    const std::string ext = geometry::extension(format);
    const std::filesystem::path sub = dir / ext.substr(1);
    create_output_folder(sub, "-o", "the mesh folder");
    for (const geometry::TriMesh& part : assembly.parts)
      files.write(sub / (part_file_name(part.part) + ext), [&](const std::filesystem::path& tmp) {
        geometry::write_mesh(tmp, part, format);
      });
    files.write(sub / ("assembly" + ext), [&](const std::filesystem::path& tmp) {
      geometry::write_assembly(tmp, assembly, format);
    });
    written += assembly.parts.size() + 1;
  }
  return written;
}

// A user's own chute: imported, repaired where CGAL can, checked, split into liner regions
// (geometry/liner_regions.h, via case_file.h), reported and written back out.
int run_mesh_import(const CaseFile& c, const CommonOptions& options) {
  geometry::MeshAssembly assembly;
  std::vector<std::string> warnings;
  Table regions("liner_regions", "Liner regions of the imported meshes (first match wins)",
                {Column("import", "import"), Column("region", "region"), Column("liner", "liner"),
                 Column("triangles", "triangles", std::nullopt, "", Provenance::standard, 6),
                 Column("area", "area", units::Dimension::area, "m^2", Provenance::standard)});
  for (const auto& im : c.mesh->imports) {
    geometry::ImportOptions io;
    io.part = im.part;
    io.liner = im.liner;
    io.require_closed = im.closed;
    geometry::ImportedMesh m = geometry::import_mesh(im.file, io);
    for (const auto& r : m.repairs)
      warnings.push_back(im.part + ": " + r);
    if (im.regions.empty()) {
      assembly.parts.push_back(std::move(m.mesh));
      continue;
    }
    geometry::RegionSplit split = geometry::split_by_regions(m.mesh, im.regions, io.flat_angle);
    for (std::size_t j = 0; j < im.regions.size(); ++j) {
      const auto& r = im.regions[j];
      regions.add_row({im.part, r.name, r.liner, static_cast<double>(split.region_triangles[j]),
                       split.region_area[j]});
      if (split.region_triangles[j] == 0)
        warnings.push_back(fmt::format("{}: region '{}' got no triangle (check its box and normal "
                                       "against the mesh's coordinates, in m)",
                                       im.part, r.name));
    }
    // The triangles no region claimed stay in the import's own part (the last one, if any).
    regions.add_row({im.part, std::string("(rest)"), im.liner,
                     static_cast<double>(split.unclaimed_triangles),
                     split.unclaimed_triangles > 0 ? geometry::area(split.parts.back()) : 0.0});
    for (auto& part : split.parts)
      assembly.parts.push_back(std::move(part));
  }
  Report rep;
  rep.tables = {parts_table(geometry::report(assembly), "Imported meshes")};
  if (!regions.rows.empty())
    rep.tables.push_back(regions);
  rep.warnings = warnings;
  OutputFiles files;
  emit(rep, "mesh", options,
       {{"command", "mesh"}, {"case_file", options.case_file}, {"case_name", c.name}}, &files);
  const std::size_t written = write_all(options.output_dir, assembly, files);
  if (!options.json)
    std::cout << fmt::format("wrote {} mesh file(s) (STL, VTP, OFF) under {}\n", written,
                             options.output_dir);
  return 0;
}

} // namespace

int run_mesh(const CommonOptions& options, const std::string& edge_length, SourceMap& source) {
  if (options.output_dir.empty())
    throw InputError("-o", "is missing; chute mesh writes its meshes into a folder (-o DIR)");
  // --edge-length overrides mesh.target_edge_length; the same range applies.
  std::optional<double> edge;
  if (!edge_length.empty()) {
    edge = units::parse(edge_length, units::Dimension::length, "--edge-length");
    if (!(*edge >= 1e-3 && *edge <= 1.0))
      throw InputError("--edge-length",
                       fmt::format("= {:.4g} m is out of range (expected 1 mm ... 1 m)", *edge));
  }
  const CaseFile c = read_case_file(options.case_file, source);
  if (c.mesh && !c.mesh->imports.empty()) {
    if (edge)
      throw InputError("--edge-length",
                       "applies to a designed chute; an imported mesh (mesh.import) "
                       "keeps its own triangles");
    return run_mesh_import(c, options);
  }
  if (!c.design)
    throw InputError(c.mesh ? "mesh.import" : "design",
                     "is missing; chute mesh meshes the chute the design section designs, or the "
                     "files mesh.import names");
  require_material(c);
  const DesignContext ctx = design_context(c);
  const design::HeadChuteDesign d = design::design_head_chute(ctx.input);
  require_built_chute(d, "mesh");

  // Triangles about ten particle sizes long (20-100 mm): a sphere on a liner spans few triangles
  // and the DEM's wall bins stay small; set mesh.target_edge_length for finer meshes.
  geometry::HeadChuteMeshOptions mo;
  double d50 = 0.0;
  for (const auto& ore : c.material.ores)
    if (ore.name == ctx.ore && ore.d50)
      d50 = *ore.d50;
  mo.target_edge_length = edge ? *edge
                          : c.mesh && c.mesh->target_edge_length
                              ? *c.mesh->target_edge_length
                              : std::clamp(10.0 * d50, 0.02, 0.1);
  if (c.conveyor && !c.conveyor->belt_liner.empty())
    mo.belt_liner = c.conveyor->belt_liner;
  // Meshing takes seconds to minutes (finer edges): a line per part as it is done.
  const auto start = std::chrono::steady_clock::now();
  std::size_t parts_done = 0;
  mo.on_part = [&](const geometry::TriMesh& part) {
    ++parts_done;
    std::cerr << fmt::format(
        "mesh: {} ({} triangles), part {}, {:.1f} s\n", part.part, part.size(), parts_done,
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  };
  const geometry::MeshAssembly assembly = geometry::mesh_head_chute(d, ctx.input, mo);
  const geometry::MeshReport mesh_report = geometry::report(assembly);

  // Clearance between the predicted stream envelopes and the chute liners (not the belts, which
  // the stream leaves from and lands on).
  geometry::MeshAssembly liners;
  for (const auto& part : assembly.parts)
    if (part.part == d.deflector_part() || part.part == "side_wall_left" ||
        part.part == "side_wall_right")
      liners.parts.push_back(part);
  const geometry::MeshDistance distance(liners);
  // The stream's free flight up to the hood (or impact plate), across the burden width.
  std::vector<geometry::Vec3> stream_points;
  const double half = 0.5 * d.discharge.burden.b_w;
  for (const auto* t : {&d.envelopes.lower, &d.envelopes.centroid, &d.envelopes.upper})
    if (*t)
      for (const auto& st : (*t)->stations) {
        if (st.x >= d.deflector_entry().x)
          break;
        for (int k = 0; k <= 4; ++k)
          stream_points.push_back({st.x, st.y, -half + half * k / 2.0});
      }
  if (stream_points.empty())
    throw NoSolution("the stream does not reach the hood: no envelope to check the clearance of");
  const auto clearance = distance.min_clearance(stream_points);

  // The rock-box alternative (with design.rock_box), when the stream lands in the box.
  std::optional<geometry::MeshAssembly> rock_box;
  std::vector<std::string> warnings;
  if (c.design && c.design->rock_box) {
    if (!d.envelopes.centroid)
      throw NoSolution("the stream has no centroid trajectory: no rock box to design");
    const design::RockBoxDesign box = design::design_rock_box(ctx.rock_box, *d.envelopes.centroid);
    if (!box.sized) {
      warnings.push_back("rock box: " + box.reason + "; no rock-box mesh written");
    } else if (box.recommendation == design::RockBoxRecommendation::trajectory_misses_static_zone) {
      warnings.emplace_back("rock box: the stream does not land on the static zone of any box "
                            "searched (trajectory_misses_static_zone); no rock-box mesh written");
    } else {
      geometry::RockBoxMeshOptions ro;
      ro.mesh = mo;
      rock_box = geometry::mesh_rock_box(box, ctx.rock_box, ctx.input, ro);
      if (box.verdict != design::RockBoxVerdict::suitable)
        warnings.push_back(fmt::format("rock box: meshed, but the design says {} (see chute "
                                       "design)",
                                       box.reason));
    }
  }

  const Table parts =
      parts_table(mesh_report, fmt::format("Meshes of the head chute (target edge {:.0f} mm)",
                                           1e3 * mo.target_edge_length));
  Table clear(
      "clearance",
      "Clearance between the stream envelopes (free flight up to the hood) and the liners",
      {Column("distance", "min clearance", units::Dimension::length, "mm", Provenance::standard),
       Column("x", "at x", units::Dimension::length, "m", Provenance::standard),
       Column("y", "y", units::Dimension::length, "m", Provenance::standard),
       Column("z", "z", units::Dimension::length, "m", Provenance::standard),
       Column("part", "nearest part")});
  clear.add_row({clearance.distance, clearance.point[0], clearance.point[1], clearance.point[2],
                 liners.parts.at(clearance.closest.part).part});

  Report rep;
  rep.tables = {parts, clear};
  if (rock_box)
    rep.tables.push_back(parts_table(
        geometry::report(*rock_box),
        fmt::format("Meshes of the rock-box alternative, under rock_box/ (target edge {:.0f} mm)",
                    1e3 * mo.target_edge_length),
        "rock_box_mesh"));
  rep.warnings = warnings;
  OutputFiles files;
  emit(rep, "mesh", options,
       {{"command", "mesh"},
        {"case_file", options.case_file},
        {"case_name", c.name},
        {"design_status", design::name_of(d.status)}},
       &files);
  std::size_t written = write_all(options.output_dir, assembly, files);
  if (rock_box)
    written += write_all(std::filesystem::path(options.output_dir) / "rock_box", *rock_box, files);
  if (!options.json)
    std::cout << fmt::format("wrote {} mesh file(s) (STL, VTP, OFF) under {}\n", written,
                             options.output_dir);
  return 0;
}

} // namespace chute::app
