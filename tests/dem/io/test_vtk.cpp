#include "tests/dem/io/io_test_support.h"

#include "core/errors.h"
#include "dem/io/vtk.h"

#include <doctest/doctest.h>

#include <array>
#include <bit>
#include <cmath>
#include <numbers>

using namespace chute::dem;
using namespace chute::testing;
namespace fs = std::filesystem;

namespace {

/// Five owned particles with distinct values in every field, then two ghosts.
ParticleStore sample_store() {
  ParticleStore p;
  for (std::uint32_t i = 0; i < 5; ++i) {
    const auto k = static_cast<double>(i);
    p.add_local(1000 + 7 * i, i % 3, 0.001 * (k + 1.0), 1e-3 * (k + 1.0),
                {0.1 * k, -0.25 * k, std::numbers::pi * k}, {k, 2.0 * k, -k},
                {-3.0 * k, 0.5, k * k}, 0.01 * k);
    p.force[i] = {k + 0.125, -k, 1e-9 * k};
  }
  p.add_ghost(99999, 1, 0.5, 1.0, {9.0, 9.0, 9.0}, {}, {}, 0.0);
  p.add_ghost(99998, 2, 0.5, 1.0, {8.0, 8.0, 8.0}, {}, {}, 0.0);
  return p;
}

std::vector<double> flatten(const std::vector<Vec3>& v, std::size_t n) {
  std::vector<double> out;
  for (std::size_t i = 0; i < n; ++i) {
    out.push_back(v[i].x);
    out.push_back(v[i].y);
    out.push_back(v[i].z);
  }
  return out;
}

} // namespace

TEST_SUITE("dem.io.vtk") {
  TEST_CASE("vtu holds exactly the owned particles, bit for bit, in a well-formed file") {
    REQUIRE(std::endian::native == std::endian::little); // the reader below decodes in place
    const ParticleStore p = sample_store();
    const fs::path file = scratch_dir("vtu") / "snap.vtu";
    write_particles_vtu(file, p, 0.125);
    CHECK_FALSE(fs::exists(file.string() + ".part")); // renamed onto the final name

    const VtkFile vtk(read_file(file));
    CHECK(tags_balanced(vtk.header + "</VTKFile>"));
    const auto vtkfile = elements(vtk.header, "VTKFile");
    REQUIRE(vtkfile.size() == 1);
    CHECK(attribute(vtkfile[0], "type") == "UnstructuredGrid");
    CHECK(attribute(vtkfile[0], "header_type") == "UInt64");
    CHECK(attribute(vtkfile[0], "byte_order") == "LittleEndian");
    const auto piece = elements(vtk.header, "Piece");
    REQUIRE(piece.size() == 1);
    CHECK(attribute(piece[0], "NumberOfPoints") == "5"); // ghosts are left out
    CHECK(attribute(piece[0], "NumberOfCells") == "5");

    // The time as field data, read back exactly.
    const std::size_t t = vtk.header.find("Name=\"TimeValue\"");
    REQUIRE(t != std::string::npos);
    const std::size_t value = vtk.header.find('>', t) + 1;
    CHECK(std::stod(vtk.header.substr(value)) == 0.125);

    CHECK(attribute(vtk.arrays.at("id"), "type") == "UInt64");
    CHECK(attribute(vtk.arrays.at("species"), "type") == "UInt32");
    CHECK(attribute(vtk.arrays.at("velocity"), "NumberOfComponents") == "3");
    const std::vector<std::uint64_t> ids(p.id.begin(), p.id.begin() + 5);
    CHECK(vtk.block<std::uint64_t>("id") == ids);
    const std::vector<std::uint32_t> species(p.species.begin(), p.species.begin() + 5);
    CHECK(vtk.block<std::uint32_t>("species") == species);
    CHECK(vtk.block<double>("position") == flatten(p.position, 5));
    CHECK(vtk.block<double>("velocity") == flatten(p.velocity, 5));
    CHECK(vtk.block<double>("angular_velocity") == flatten(p.angular_velocity, 5));
    CHECK(vtk.block<double>("force") == flatten(p.force, 5));
    CHECK(vtk.block<double>("radius") ==
          std::vector<double>(p.radius.begin(), p.radius.begin() + 5));
    CHECK(vtk.block<double>("liquid") ==
          std::vector<double>(p.liquid.begin(), p.liquid.begin() + 5));
    // One VTK_VERTEX (type 1) cell per point.
    CHECK(vtk.block<std::int64_t>("connectivity") == std::vector<std::int64_t>{0, 1, 2, 3, 4});
    CHECK(vtk.block<std::int64_t>("offsets") == std::vector<std::int64_t>{1, 2, 3, 4, 5});
    CHECK(vtk.block<std::uint8_t>("types") == std::vector<std::uint8_t>(5, 1));
    // The blocks tile the appended section: the last one ends where the closing tags begin.
    const auto types_tag = vtk.arrays.at("types");
    const std::size_t end = std::stoull(attribute(types_tag, "offset")) + 8 + 5;
    CHECK(vtk.appended.substr(end).find("</AppendedData>") < 8);
  }

  TEST_CASE("vtu of an empty store has zero points and empty blocks") {
    const fs::path file = scratch_dir("vtu_empty") / "empty.vtu";
    write_particles_vtu(file, ParticleStore{}, 0.0);
    const VtkFile vtk(read_file(file));
    CHECK(attribute(elements(vtk.header, "Piece")[0], "NumberOfPoints") == "0");
    CHECK(vtk.block<double>("position").empty());
    CHECK(vtk.block<std::uint64_t>("id").empty());
  }

  TEST_CASE("a vtu into a missing folder is an InputError on the output") {
    const fs::path file = scratch_dir("vtu_missing") / "no_such_folder" / "snap.vtu";
    try {
      write_particles_vtu(file, sample_store(), 0.0);
      FAIL("expected an InputError");
    } catch (const chute::InputError& e) {
      CHECK(e.key() == "output");
      CHECK(std::string(e.what()).find("snap.vtu") != std::string::npos);
    }
  }

  TEST_CASE("pvd lists every snapshot with its time and stays valid after each add") {
    const fs::path dir = scratch_dir("pvd");
    PvdSeries pvd(dir / "particles.pvd");
    {
      const std::string text = read_file(dir / "particles.pvd");
      CHECK(tags_balanced(text)); // valid before the first snapshot
      CHECK(elements(text, "DataSet").empty());
    }
    const std::array<double, 3> times = {0.0, 0.001, 1.0 / 3.0};
    for (std::size_t k = 0; k < 3; ++k) {
      pvd.add(times[k], fs::path("particles") / ("p_" + std::to_string(k) + ".vtu"));
      const std::string text = read_file(dir / "particles.pvd");
      CHECK(tags_balanced(text));
      CHECK(attribute(elements(text, "VTKFile")[0], "type") == "Collection");
      const auto sets = elements(text, "DataSet");
      REQUIRE(sets.size() == k + 1);
      for (std::size_t j = 0; j <= k; ++j) {
        CHECK(std::stod(attribute(sets[j], "timestep")) == times[j]); // 17 digits: exact
        CHECK(attribute(sets[j], "file") == "particles/p_" + std::to_string(j) + ".vtu");
      }
    }
    // An absolute path inside the folder is stored relative to the .pvd, as ParaView reads it.
    pvd.add(2.0, fs::absolute(dir / "particles" / "last.vtu"));
    const auto sets = elements(read_file(dir / "particles.pvd"), "DataSet");
    CHECK(attribute(sets.back(), "file") == "particles/last.vtu");
    CHECK(pvd.size() == 4);
  }

  TEST_CASE("vtp walls: every triangle with its part index, species and normal") {
    MeshWall a;
    a.species = 3;
    a.mesh.part = "hood";
    a.mesh.vertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    a.mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
    a.mesh.normals = {{0, 0, 1}, {0, 0, 1}};
    MeshWall b;
    b.species = 4;
    b.mesh.part = "spoon";
    b.mesh.vertices = {{0, 0, 2}, {0, 1, 2}, {1, 0, 2}};
    b.mesh.triangles = {{0, 1, 2}}; // no stored normal: (b - a) x (c - a) = -z
    const fs::path file = scratch_dir("vtp") / "walls.vtp";
    write_walls_vtp(file, {a, b});

    const VtkFile vtk(read_file(file));
    CHECK(tags_balanced(vtk.header + "</VTKFile>"));
    const auto piece = elements(vtk.header, "Piece");
    REQUIRE(piece.size() == 1);
    CHECK(attribute(piece[0], "NumberOfPoints") == "7");
    CHECK(attribute(piece[0], "NumberOfPolys") == "3");
    CHECK(vtk.header.find("1: spoon") != std::string::npos); // the part legend
    const std::vector<double> points = vtk.block<double>("position");
    REQUIRE(points.size() == 21);
    CHECK(points[3 * 4 + 2] == 2.0); // first vertex of the second part
    // The second part's corners are shifted by the first part's 4 vertices.
    CHECK(vtk.block<std::int64_t>("connectivity") ==
          std::vector<std::int64_t>{0, 1, 2, 0, 2, 3, 4, 5, 6});
    CHECK(vtk.block<std::int64_t>("offsets") == std::vector<std::int64_t>{3, 6, 9});
    CHECK(vtk.block<std::int32_t>("part") == std::vector<std::int32_t>{0, 0, 1});
    CHECK(vtk.block<std::uint32_t>("species") == std::vector<std::uint32_t>{3, 3, 4});
    CHECK(vtk.block<double>("normal") == std::vector<double>{0, 0, 1, 0, 0, 1, 0, 0, -1});
  }
}
