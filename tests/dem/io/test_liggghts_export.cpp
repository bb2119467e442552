// The LIGGGHTS export is checked on the script's content (CI has no LIGGGHTS): command names and
// order from the LIGGGHTS 3.8 docs and docs/dem/output-and-export.md §6.1-6.2, values against the
// setup, geometry against closed forms.
#include "tests/dem/io/io_test_support.h"

#include "core/errors.h"
#include "dem/contact/registry.h"
#include "dem/io/liggghts_export.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>
#include <sstream>

using namespace chute::dem;
using namespace chute::testing;
namespace fs = std::filesystem;

namespace {

constexpr double deg = std::numbers::pi / 180.0;

using Tokens = std::vector<std::string>;

/// The script's commands: comments dropped, "&" continuations joined, split into words.
std::vector<Tokens> commands(const fs::path& script) {
  std::istringstream in(read_file(script));
  std::vector<Tokens> out;
  std::string line;
  std::string pending;
  while (std::getline(in, line)) {
    if (const std::size_t hash = line.find('#'); hash != std::string::npos)
      line.erase(hash);
    const std::size_t amp = line.find_last_not_of(" \t");
    if (amp != std::string::npos && line[amp] == '&') {
      pending += line.substr(0, amp) + " ";
      continue;
    }
    line.insert(0, pending);
    pending.clear();
    std::istringstream words(line);
    Tokens t;
    for (std::string w; words >> w;)
      t.push_back(w);
    if (!t.empty())
      out.push_back(t);
  }
  return out;
}

/// Commands whose first word is `first` (and, for fixes, whose style is `style`).
std::vector<Tokens> find(const std::vector<Tokens>& cmds, const std::string& first,
                         const std::string& style = {}) {
  std::vector<Tokens> out;
  for (const Tokens& t : cmds)
    if (t[0] == first && (style.empty() || (t.size() > 3 && t[3] == style)))
      out.push_back(t);
  return out;
}

/// The values of "fix <id> all property/global <name> <style> ..." as numbers.
std::vector<double> property(const std::vector<Tokens>& cmds, const std::string& name,
                             std::string* style = nullptr) {
  for (const Tokens& t : find(cmds, "fix", "property/global"))
    if (t[4] == name) {
      if (style)
        *style = t[5];
      std::vector<double> v;
      for (std::size_t k = 6; k < t.size(); ++k)
        v.push_back(std::stod(t[k]));
      return v;
    }
  return {};
}

/// The words after `key` in `t` (the next `n` of them).
Tokens after(const Tokens& t, const std::string& key, std::size_t n) {
  const auto it = std::find(t.begin(), t.end(), key);
  REQUIRE(it != t.end());
  REQUIRE(static_cast<std::size_t>(t.end() - it) > n);
  return {it + 1, it + 1 + static_cast<std::ptrdiff_t>(n)};
}

double value_after(const Tokens& t, const std::string& key) {
  return std::stod(after(t, key, 1)[0]);
}

Tokens words(const std::string& s) {
  std::istringstream in(s);
  Tokens t;
  for (std::string w; in >> w;)
    t.push_back(w);
  return t;
}

bool is_prime(std::uint64_t n) {
  if (n < 2)
    return false;
  for (std::uint64_t d = 2; d * d <= n; ++d)
    if (n % d == 0)
      return false;
  return true;
}

Material material(const std::string& name, double E, double nu, double rho, double theta,
                  bool wall) {
  Material m;
  m.name = name;
  m.youngs_modulus = E;
  m.poisson_ratio = nu;
  m.density = rho;
  m.contact_angle = theta;
  m.liquid_content = wall ? 0.0 : 0.05;
  m.is_wall = wall;
  return m;
}

/// ore and fines (particles) and a ceramic liner (wall); pair values a symmetric function of the
/// two type indices so each table entry is traceable.
SimulationSetup base_setup() {
  SimulationSetup s;
  ContactProperties& p = s.properties;
  p.species = {material("ore", 5e6, 0.3, 4000, 30 * deg, false),
               material("fines", 2e7, 0.25, 3000, 10 * deg, false),
               material("ceramic", 3e8, 0.22, 0, 60 * deg, true)};
  p.interactions.resize(9);
  for (std::size_t a = 0; a < 3; ++a)
    for (std::size_t b = 0; b < 3; ++b) {
      const auto sum = static_cast<double>(a + b);
      const auto prod = static_cast<double>(a * b);
      Interaction& x = p.interaction(a, b);
      x.restitution = 0.2 + 0.1 * sum;
      x.friction = 0.3 + 0.05 * sum + 0.01 * prod;
      x.rolling_friction = 0.1 + 0.02 * sum;
      x.cohesion_energy_density = 1000.0 * (1.0 + sum + prod);
      x.unloading_stiffness_ratio = 2.0 + sum;
      x.pull_off_force = -1e-3 * (1.0 + sum);
      x.surface_energy = 0.5 + sum;
    }
  s.domain = {{0, 0, 0}, {1, 1, 1}};
  s.time_step = 1e-5;
  s.end_time = 0.5;
  PackInsertion pk;
  pk.species = 0;
  pk.sizes = {{0.005, 0.7}, {0.0025, 0.3}};
  pk.region = {{0.1, 0.2, 0.3}, {0.9, 0.8, 0.7}};
  pk.count = 500;
  pk.velocity = {0.0, -0.5, 0.25};
  s.packs.push_back(pk);
  s.planes.push_back({"floor", 2, {0.0, 0.0, 0.0}, {0.0, 1.0, 0.0}});
  return s;
}

struct Exported {
  LiggghtsExport result;
  std::vector<Tokens> cmds;
};

Exported export_case(const SimulationSetup& s, const std::string& name) {
  const fs::path dir = scratch_dir(name);
  Exported e{write_liggghts_case(s, dir), {}};
  e.cmds = commands(e.result.script);
  return e;
}

/// Expected LIGGGHTS model words, written from the LIGGGHTS docs (pair_gran, gran_cohesion_*,
/// gran_rolling_friction_*) and docs/dem/output-and-export.md §6.2, independently of the exporter.
Tokens expected_model(NormalModel normal, CohesionModel cohesion, RollingModel rolling, bool wall) {
  Tokens t = {"model", normal == NormalModel::hertz ? "hertz" : "edinburgh", "tangential",
              "history"};
  if (cohesion == CohesionModel::sjkr || cohesion == CohesionModel::sjkr_easo) // nearest model
    t.insert(t.end(), {"cohesion", "sjkr"});
  if (cohesion == CohesionModel::sjkr2)
    t.insert(t.end(), {"cohesion", "sjkr2"});
  if (cohesion == CohesionModel::easo &&
      !wall) // pair gran only (gran_cohesion_easo_capillary_viscous)
    t.insert(t.end(), {"cohesion", "easo/capillary/viscous"});
  if (rolling == RollingModel::cdt)
    t.insert(t.end(), {"rolling_friction", "cdt"});
  if (rolling == RollingModel::epsd2)
    t.insert(t.end(), {"rolling_friction", "epsd2"});
  return t;
}

} // namespace

TEST_SUITE("dem.io.liggghts") {
  TEST_CASE("pair style and walls carry the LIGGGHTS model of every chute model spec") {
    for (const NormalModel normal : {NormalModel::hertz, NormalModel::eepa})
      for (const CohesionModel cohesion :
           {CohesionModel::none, CohesionModel::sjkr, CohesionModel::sjkr2, CohesionModel::easo,
            CohesionModel::sjkr_easo})
        for (const RollingModel rolling :
             {RollingModel::none, RollingModel::cdt, RollingModel::epsd2}) {
          SimulationSetup s = base_setup();
          s.model = {normal, cohesion, rolling};
          CAPTURE(describe(s.model));
          if (normal == NormalModel::eepa && cohesion != CohesionModel::none) {
            // Not a chute law: the export refuses it as the solver does, with the same error.
            std::string solver;
            try {
              validate(s.properties, s.model);
            } catch (const chute::InputError& err) {
              solver = err.what();
            }
            const fs::path dir = scratch_dir("unsupported");
            try {
              write_liggghts_case(s, dir / "case");
              FAIL("expected an InputError");
            } catch (const chute::InputError& err) {
              CHECK(err.key() == "dem.contact");
              CHECK(std::string(err.what()) == solver);
            }
            CHECK_FALSE(fs::exists(dir / "case" / "in.chute"));
            continue;
          }
          const Exported e = export_case(s, "models");
          const auto pair = find(e.cmds, "pair_style");
          REQUIRE(pair.size() == 1);
          Tokens want = {"pair_style", "gran"};
          const Tokens model = expected_model(normal, cohesion, rolling, false);
          want.insert(want.end(), model.begin(), model.end());
          want.insert(want.end(), {"limitForce", "off", "tangential_damping", "on"});
          if (cohesion != CohesionModel::none)
            want.insert(want.end(), {"tangential_reduce", "off"});
          CHECK(pair[0] == want);
          CHECK(find(e.cmds, "pair_coeff").at(0) == Tokens{"pair_coeff", "*", "*"});

          // The floor (normal +y) is a primitive yplane with the wall model, keywords last.
          const auto walls = find(e.cmds, "fix", "wall/gran");
          REQUIRE(walls.size() == 1);
          Tokens wall_want = {"fix", walls[0][1], "all", "wall/gran"};
          const Tokens wmodel = expected_model(normal, cohesion, rolling, true);
          wall_want.insert(wall_want.end(), wmodel.begin(), wmodel.end());
          wall_want.insert(wall_want.end(), {"primitive", "type", "3", "yplane", "0", "limitForce",
                                             "off", "tangential_damping", "on"});
          if (cohesion != CohesionModel::none && cohesion != CohesionModel::easo)
            wall_want.insert(wall_want.end(), {"tangential_reduce", "off"});
          CHECK(walls[0] == wall_want);

          // Inexact exports say so, in the result and in the script.
          const bool inexact = cohesion == CohesionModel::sjkr_easo;
          const bool dry_walls = cohesion == CohesionModel::easo;
          CHECK(e.result.warnings.size() == (inexact ? 1u : 0u) + (dry_walls ? 1u : 0u));
          if (inexact) {
            CHECK(e.result.warnings[0].find("SJKR") != std::string::npos);
            CHECK(read_file(e.result.script).find("# WARNING: cohesion SJKR + Easo") !=
                  std::string::npos);
          }
        }
  }

  TEST_CASE("model options map to the LIGGGHTS keywords") {
    ContactOptions o;
    o.limit_force = true;
    o.tangential_damping = false;
    o.tangential_reduce = true;
    const auto m =
        liggghts_model({NormalModel::hertz, CohesionModel::sjkr2, RollingModel::none}, o, false);
    CHECK(words(m.keywords) ==
          Tokens{"limitForce", "on", "tangential_damping", "off", "tangential_reduce", "on"});
    CHECK(m.exact);
    CHECK_FALSE(
        liggghts_model({NormalModel::hertz, CohesionModel::sjkr_easo, RollingModel::none}, o, true)
            .exact);
  }

  TEST_CASE("per-type and per-type-pair tables have one entry per type (pair) with the setup's "
            "values") {
    SimulationSetup s = base_setup();
    s.model = {NormalModel::hertz, CohesionModel::sjkr, RollingModel::epsd2};
    const Exported e = export_case(s, "tables");
    const ContactProperties& p = s.properties;
    CHECK(find(e.cmds, "create_box").at(0) == Tokens{"create_box", "3", "domain"});

    std::string style;
    CHECK(property(e.cmds, "youngsModulus", &style) == std::vector<double>{5e6, 2e7, 3e8});
    CHECK(style == "peratomtype");
    CHECK(property(e.cmds, "poissonsRatio") == std::vector<double>{0.3, 0.25, 0.22});

    const auto check_pairs = [&](const std::string& name, double Interaction::*field) {
      CAPTURE(name);
      std::string st;
      const std::vector<double> v = property(e.cmds, name, &st);
      CHECK(st == "peratomtypepair");
      REQUIRE(v.size() == 1 + 9);
      CHECK(v[0] == 3.0); // the number of types
      for (std::size_t a = 0; a < 3; ++a)
        for (std::size_t b = 0; b < 3; ++b)
          if (!(p.species[a].is_wall && p.species[b].is_wall))
            CHECK(v[1 + 3 * a + b] == p.interaction(a, b).*field);
    };
    check_pairs("coefficientRestitution", &Interaction::restitution);
    check_pairs("coefficientFriction", &Interaction::friction);
    check_pairs("coefficientRollingFriction", &Interaction::rolling_friction);
    check_pairs("cohesionEnergyDensity", &Interaction::cohesion_energy_density);
    // ceramic-ceramic never touches; LIGGGHTS still needs a valid e there.
    const double e_ww = property(e.cmds, "coefficientRestitution")[1 + 8];
    CHECK((e_ww > 0.05 && e_ww <= 1.0));
    // Neither Easo nor EEPA tables for this model.
    CHECK(property(e.cmds, "contactAngle").empty());
    CHECK(property(e.cmds, "UnloadingStiffness").empty());
    // E within LIGGGHTS' 5e6 ... 1e9 Pa check: no override.
    CHECK(find(e.cmds, "hard_particles").empty());
    CHECK(find(e.cmds, "soft_particles").empty());
  }

  TEST_CASE("periodic axes export as LIGGGHTS' p boundary (docs/dem/periodic.md)") {
    SimulationSetup s = base_setup();
    s.periodic = {true, false, true};
    const Exported e = export_case(s, "periodic");
    CHECK(std::find(e.cmds.begin(), e.cmds.end(), words("boundary p f p")) != e.cmds.end());
  }

  TEST_CASE("no rolling or cohesion table when the model does not read it") {
    SimulationSetup s = base_setup();
    s.model = {NormalModel::hertz, CohesionModel::none, RollingModel::none};
    const Exported e = export_case(s, "no_tables");
    CHECK(property(e.cmds, "coefficientRollingFriction").empty());
    CHECK(property(e.cmds, "cohesionEnergyDensity").empty());
    CHECK(property(e.cmds, "coefficientFriction").size() == 10);
  }

  TEST_CASE("Easo properties: contact angle per type in degrees, liquid scalars") {
    SimulationSetup s = base_setup();
    s.model = {NormalModel::hertz, CohesionModel::easo, RollingModel::none};
    s.properties.liquid = {0.07, 2e-3, 1.02, 1.15};
    const Exported e = export_case(s, "easo");
    const std::vector<double> theta = property(e.cmds, "contactAngle");
    REQUIRE(theta.size() == 3);
    CHECK(theta[0] == doctest::Approx(30.0).epsilon(1e-12));
    CHECK(theta[1] == doctest::Approx(10.0).epsilon(1e-12));
    CHECK(theta[2] == doctest::Approx(60.0).epsilon(1e-12));
    std::string style;
    CHECK(property(e.cmds, "surfaceTension", &style) == std::vector<double>{0.07});
    CHECK(style == "scalar");
    CHECK(property(e.cmds, "fluidViscosity") == std::vector<double>{2e-3});
    CHECK(property(e.cmds, "minSeparationDistanceRatio") == std::vector<double>{1.02});
    CHECK(property(e.cmds, "maxSeparationDistanceRatio") == std::vector<double>{1.15});
    // A volume fraction (docs/models.md §6 project decision), the ore's 0.05.
    CHECK(property(e.cmds, "surfaceLiquidContentInitial") == std::vector<double>{0.05});
    CHECK(property(e.cmds, "cohesionEnergyDensity").empty());
  }

  TEST_CASE("SJKR + Easo exports SJKR and keeps the Easo inputs as comments") {
    SimulationSetup s = base_setup();
    s.model = {NormalModel::hertz, CohesionModel::sjkr_easo, RollingModel::none};
    const Exported e = export_case(s, "sjkr_easo");
    CHECK(property(e.cmds, "cohesionEnergyDensity").size() == 10);
    CHECK(property(e.cmds, "contactAngle").empty()); // commented out
    CHECK(read_file(e.result.script).find("# fix m_theta all property/global contactAngle") !=
          std::string::npos);
  }

  TEST_CASE("EEPA properties (model edinburgh)") {
    SimulationSetup s = base_setup();
    s.model = {NormalModel::eepa, CohesionModel::none, RollingModel::none};
    s.properties.eepa = {1.5, 1.25};
    const Exported e = export_case(s, "eepa");
    const ContactProperties& p = s.properties;
    const auto k2k1 = property(e.cmds, "UnloadingStiffness");
    const auto fo = property(e.cmds, "pullOffForce");
    const auto dg = property(e.cmds, "surfaceEnergy");
    const auto kadh = property(e.cmds, "coefficientAdhesionStiffness");
    REQUIRE(k2k1.size() == 10);
    REQUIRE(fo.size() == 10);
    REQUIRE(dg.size() == 10);
    REQUIRE(kadh.size() == 10); // must exist even with fixKc off
    for (std::size_t a = 0; a < 2; ++a)
      for (std::size_t b = 0; b < 3; ++b) {
        CHECK(k2k1[1 + 3 * a + b] == p.interaction(a, b).unloading_stiffness_ratio);
        CHECK(fo[1 + 3 * a + b] == p.interaction(a, b).pull_off_force);
        CHECK(dg[1 + 3 * a + b] == p.interaction(a, b).surface_energy);
        CHECK(kadh[1 + 3 * a + b] == 0.0);
      }
    CHECK(property(e.cmds, "overlapExponent") == std::vector<double>{1.5});
    CHECK(property(e.cmds, "adhesionExponent") == std::vector<double>{1.25});
  }

  TEST_CASE("Young's moduli outside LIGGGHTS' check switch on hard/soft particles") {
    SimulationSetup s = base_setup();
    s.properties.species[2].youngs_modulus = 3e11; // alumina liner
    s.properties.species[1].youngs_modulus = 1e6;  // very soft calibration particle
    const Exported e = export_case(s, "hard");
    CHECK(find(e.cmds, "hard_particles").at(0) == Tokens{"hard_particles", "yes"});
    CHECK(find(e.cmds, "soft_particles").at(0) == Tokens{"soft_particles", "yes"});
  }

  TEST_CASE("one mesh/surface per wall, one wall/gran for all, STLs that read back") {
    SimulationSetup s = base_setup();
    s.planes.clear();
    MeshWall belt;
    belt.species = 2;
    belt.mesh.part = "belt";
    belt.mesh.vertices = {{0.1, 0.1, 0.1}, {0.9, 0.1, 0.1}, {0.9, 0.1, 0.9}, {0.1, 0.1, 0.9}};
    belt.mesh.triangles = {{0, 2, 1}, {0, 3, 2}};
    belt.mesh.normals = {{0, 1, 0}, {0, 1, 0}};
    belt.mesh.surface_velocity = chute::geometry::SurfaceVelocity{{2.0, 0.0, 0.0}, {}, {}};
    MeshWall pulley = belt;
    pulley.mesh.part = "head pulley"; // a space: not allowed in a LIGGGHTS ID or file name
    pulley.mesh.surface_velocity =
        chute::geometry::SurfaceVelocity{{0.0, 1.0, 0.0}, {0.0, 0.0, 5.0}, {0.5, 0.5, 0.5}};
    s.meshes = {belt, pulley};
    s.planes.push_back({"back", 2, {0.0, 0.4, 0.0}, {0.0, -1.0, 0.0}});
    s.planes.push_back({"diagonal", 2, {0.5, 0.5, 0.0}, {1.0, 1.0, 0.0}});
    const Exported e = export_case(s, "meshes");
    const fs::path dir = e.result.script.parent_path();

    const auto meshes = find(e.cmds, "fix", "mesh/surface");
    REQUIRE(meshes.size() == 3); // two meshes and the tilted plane's patch
    const auto walls = find(e.cmds, "fix", "wall/gran");
    REQUIRE(walls.size() == 2); // one for all meshes, one primitive
    const Tokens list = after(walls[0], "n_meshes", 5);
    CHECK(list[0] == "3");
    CHECK(list[1] == "meshes");
    CHECK(Tokens(list.begin() + 2, list.end()) == Tokens{meshes[0][1], meshes[1][1], meshes[2][1]});
    // The axis-aligned plane is a primitive; its side does not matter to LIGGGHTS.
    CHECK(after(walls[1], "primitive", 4) == Tokens{"type", "3", "yplane", "0.4"});

    for (std::size_t k = 0; k < 2; ++k) {
      CAPTURE(k);
      CHECK(after(meshes[k], "type", 1)[0] == "3");
      const fs::path stl = dir / after(meshes[k], "file", 1)[0];
      CHECK(stl.filename().string().find(' ') == std::string::npos);
      const auto facets = read_ascii_stl(stl);
      REQUIRE(facets.size() == 2);
      for (std::size_t t = 0; t < 2; ++t) {
        CHECK(facets[t].normal == std::array<double, 3>{0, 1, 0});
        for (std::size_t c = 0; c < 3; ++c)
          CHECK(facets[t].corner[c] == belt.mesh.vertices[belt.mesh.triangles[t][c]]);
      }
    }
    // The belt moves as a conveyor surface.
    CHECK(after(meshes[0], "surface_vel", 3) == Tokens{"2", "0", "0"});
    // The pulley: v(x) = v0 + w x (x - a) with v0 normal to w is a rotation about a shifted axis
    // a' = a + (w x v0)/|w|^2 = (0.5 - 0.2, 0.5, 0.5); check that the exported motion gives the
    // same velocity at a corner of the mesh.
    const Tokens origin = after(meshes[1], "origin", 3);
    const Tokens axis = after(meshes[1], "axis", 3);
    const double omega = value_after(meshes[1], "omega");
    const Vec3 o{std::stod(origin[0]), std::stod(origin[1]), std::stod(origin[2])};
    const Vec3 w = Vec3{std::stod(axis[0]), std::stod(axis[1]), std::stod(axis[2])} * omega;
    const Vec3 x{0.9, 0.1, 0.9};
    const Vec3 want = Vec3{0.0, 1.0, 0.0} + cross(Vec3{0, 0, 5}, x - Vec3{0.5, 0.5, 0.5});
    const Vec3 got = cross(w, x - o);
    CHECK(norm(got - want) < 1e-12);

    // The tilted plane x + y = 1 clipped to the unit box is a sqrt(2) x 1 rectangle.
    const auto patch = read_ascii_stl(dir / after(meshes[2], "file", 1)[0]);
    REQUIRE(patch.size() == 2);
    double area = 0.0;
    for (const auto& f : patch) {
      CHECK(f.normal[0] == doctest::Approx(std::sqrt(0.5)));
      CHECK(f.normal[1] == doctest::Approx(std::sqrt(0.5)));
      CHECK(f.normal[2] == doctest::Approx(0.0));
      const Vec3 a{f.corner[0][0], f.corner[0][1], f.corner[0][2]};
      const Vec3 b{f.corner[1][0], f.corner[1][1], f.corner[1][2]};
      const Vec3 c{f.corner[2][0], f.corner[2][1], f.corner[2][2]};
      const Vec3 n = cross(b - a, c - a);
      CHECK(dot(n, Vec3{1, 1, 0}) > 0.0); // corner order agrees with the normal
      area += 0.5 * norm(n);
      for (const Vec3& q : {a, b, c}) {
        CHECK(std::abs(q.x + q.y - 1.0) < 1e-12);                  // on the plane
        CHECK((q.x > 0.0 && q.x < 1.0 && q.z > 0.0 && q.z < 1.0)); // inside the domain
      }
    }
    // Pulled 1e-7 (relative) inside the box, so the area is short by about 2e-7.
    CHECK(area == doctest::Approx(std::sqrt(2.0)).epsilon(1e-6));
    // The script and all three STLs are listed.
    CHECK(e.result.files.size() == 4);
  }

  TEST_CASE("insertion: particle templates, mass-fraction distribution, insert/pack, "
            "insert/stream") {
    SimulationSetup s = base_setup();
    s.time_step = 1e-4;
    s.end_time = 1.0;
    StreamInsertion st;
    st.species = 1;
    st.sizes = {{0.004, 1.0}};
    st.centre = {0.5, 0.9, 0.5};
    st.half_u = {0.1, 0.0, 0.0};
    st.half_v = {0.0, 0.0, 0.05};
    st.mass_flow_rate = 3.0;
    st.velocity = {0.5, -2.0, 0.0};
    st.start_time = 0.01;
    st.end_time = 0.11;
    s.streams.push_back(st);
    const Exported e = export_case(s, "insertion");
    const fs::path dir = e.result.script.parent_path();

    const auto templates = find(e.cmds, "fix", "particletemplate/sphere");
    REQUIRE(templates.size() == 3);
    CHECK(after(templates[0], "atom_type", 1)[0] == "1");
    CHECK(after(templates[0], "density", 2) == Tokens{"constant", "4000"});
    CHECK(value_after(templates[0], "constant") == 4000.0);
    CHECK(after(templates[0], "radius", 2) == Tokens{"constant", "0.005"});
    CHECK(after(templates[1], "radius", 2) == Tokens{"constant", "0.0025"});
    CHECK(after(templates[2], "atom_type", 1)[0] == "2");
    const auto dists = find(e.cmds, "fix", "particledistribution/discrete");
    REQUIRE(dists.size() == 2);
    // seed, count, then (template, mass fraction) pairs
    CHECK(Tokens(dists[0].begin() + 5, dists[0].end()) ==
          Tokens{"2", templates[0][1], "0.7", templates[1][1], "0.3"});

    std::set<std::uint64_t> seeds;
    for (const Tokens& t : templates)
      seeds.insert(std::stoull(t[4]));
    for (const Tokens& t : dists)
      seeds.insert(std::stoull(t[4]));
    for (const std::uint64_t seed : seeds) {
      CAPTURE(seed);
      CHECK(is_prime(seed)); // LIGGGHTS asks for primes > 10000
      CHECK(seed > 10000);
    }
    CHECK(seeds.size() == 5);

    const auto pack = find(e.cmds, "fix", "insert/pack");
    REQUIRE(pack.size() == 1);
    CHECK(after(pack[0], "distributiontemplate", 1)[0] == dists[0][1]);
    CHECK(after(pack[0], "particles_in_region", 1)[0] == "500");
    CHECK(after(pack[0], "insert_every", 1)[0] == "once");
    CHECK(after(pack[0], "vel", 4) == Tokens{"constant", "0", "-0.5", "0.25"});
    const std::string region = after(pack[0], "region", 1)[0];
    const auto regions = find(e.cmds, "region");
    const auto r = std::find_if(regions.begin(), regions.end(),
                                [&](const Tokens& t) { return t[1] == region; });
    REQUIRE(r != regions.end());
    CHECK(Tokens(r->begin() + 2, r->end()) ==
          Tokens{"block", "0.1", "0.9", "0.2", "0.8", "0.3", "0.7", "units", "box"});

    const auto stream = find(e.cmds, "fix", "insert/stream");
    REQUIRE(stream.size() == 1);
    CHECK(after(stream[0], "distributiontemplate", 1)[0] == dists[1][1]);
    CHECK(value_after(stream[0], "massrate") == 3.0);
    CHECK(value_after(stream[0], "mass") == doctest::Approx(3.0 * 0.1).epsilon(1e-12));
    CHECK(after(stream[0], "vel", 4) == Tokens{"constant", "0.5", "-2", "0"});
    CHECK(value_after(stream[0], "start") == 100.0); // 0.01 s / 1e-4 s
    CHECK(value_after(stream[0], "extrude_length") > 2 * 0.004);
    const std::string face = after(stream[0], "insertion_face", 1)[0];
    const auto planar = find(e.cmds, "fix", "mesh/surface/planar");
    REQUIRE(planar.size() == 1);
    CHECK(planar[0][1] == face);
    const auto facets = read_ascii_stl(dir / after(planar[0], "file", 1)[0]);
    REQUIRE(facets.size() == 2);
    double area = 0.0;
    for (const auto& f : facets) {
      // normal of half_u x half_v = (0.1,0,0) x (0,0,0.05) -> -y
      CHECK(f.normal == std::array<double, 3>{0, -1, 0});
      const Vec3 a{f.corner[0][0], f.corner[0][1], f.corner[0][2]};
      const Vec3 b{f.corner[1][0], f.corner[1][1], f.corner[1][2]};
      const Vec3 c{f.corner[2][0], f.corner[2][1], f.corner[2][2]};
      area += 0.5 * norm(cross(b - a, c - a));
    }
    CHECK(area == doctest::Approx(4.0 * 0.1 * 0.05).epsilon(1e-12));
    // Insertion comes after the walls and before the integrator.
    const std::string text = read_file(e.result.script);
    CHECK(text.find("wall/gran") < text.find("insert/pack"));
    CHECK(text.find("insert/stream") < text.find("nve/sphere"));
  }

  TEST_CASE("time step, skin, gravity, output and run length") {
    SimulationSetup s = base_setup();
    s.output.vtk_interval = 0.01;
    s.output.series_interval = 0.002;
    const Exported e = export_case(s, "timing");
    CHECK(find(e.cmds, "timestep").at(0) == Tokens{"timestep", "1e-05"});
    CHECK(find(e.cmds, "run").at(0) == Tokens{"run", "50000"}); // 0.5 s / 1e-5 s
    CHECK(e.result.steps == 50000);
    // Skin 0.2 of the smallest diameter (setup.h): 0.2 x 5 mm.
    const Tokens neighbor = find(e.cmds, "neighbor").at(0);
    CHECK(std::stod(neighbor[1]) == doctest::Approx(0.001).epsilon(1e-12));
    CHECK(neighbor[2] == "bin");
    const Tokens gravity = find(e.cmds, "fix", "gravity").at(0);
    CHECK(std::stod(gravity[4]) == doctest::Approx(9.81));
    CHECK(after(gravity, "vector", 3) == Tokens{"0", "-1", "0"});
    const Tokens dump = find(e.cmds, "dump").at(0);
    CHECK(dump[3] == "custom");
    CHECK(dump[4] == "1000"); // 0.01 s / 1e-5 s
    CHECK(std::find(dump.begin(), dump.end(), "radius") != dump.end());
    CHECK(fs::is_directory(e.result.script.parent_path() / "post"));
    CHECK(find(e.cmds, "thermo").at(0) == Tokens{"thermo", "200"});
    for (const char* fixed : {"units si", "atom_style granular", "atom_modify map array",
                              "boundary f f f", "newton off", "communicate single vel yes"}) {
      const Tokens want = words(fixed);
      CHECK(std::find(e.cmds.begin(), e.cmds.end(), want) != e.cmds.end());
    }
  }

  TEST_CASE("without a time step: 0.2 of the Rayleigh time (383 us for the reference ore)") {
    SimulationSetup s = base_setup();
    // docs/dem/insertion-and-time-step.md §4: R = 2.5 mm, rho = 4000, nu = 0.25, E = 5e6 -> t_R =
    // 383 us.
    s.properties.species[0].poisson_ratio = 0.25;
    s.packs[0].sizes = {{0.0025, 1.0}};
    s.time_step = 0.0;
    s.rayleigh_fraction = 0.2;
    s.end_time = 0.01;
    const Exported e = export_case(s, "rayleigh");
    CHECK(e.result.time_step / 0.2 == doctest::Approx(383e-6).epsilon(1.5e-3));
    CHECK(std::stod(find(e.cmds, "timestep").at(0)[1]) == e.result.time_step);
    CHECK(e.result.steps == static_cast<std::uint64_t>(std::ceil(0.01 / e.result.time_step)));
  }

  TEST_CASE("bad setups are InputErrors keyed by the field, and nothing is written") {
    const auto expect = [](const SimulationSetup& s, const std::string& key) {
      CAPTURE(key);
      const fs::path dir = scratch_dir("bad");
      try {
        write_liggghts_case(s, dir / "case");
        FAIL("expected an InputError");
      } catch (const chute::InputError& err) {
        CHECK(err.key() == key);
        CHECK_FALSE(err.detail().empty());
      }
      CHECK_FALSE(fs::exists(dir / "case" / "in.chute"));
    };
    {
      SimulationSetup s = base_setup();
      s.properties.species.clear();
      s.properties.interactions.clear();
      expect(s, "dem.species");
    }
    {
      SimulationSetup s = base_setup();
      s.packs[0].species = 2; // the ceramic liner
      expect(s, "dem.insert[0].species");
    }
    {
      SimulationSetup s = base_setup();
      StreamInsertion st;
      st.species = 2;
      st.sizes = {{0.004, 1.0}};
      st.half_u = {0.1, 0, 0};
      st.half_v = {0, 0, 0.1};
      st.mass_flow_rate = 1.0;
      st.velocity = {0, -1, 0};
      s.streams.push_back(st);
      expect(s, "dem.streams[0].species");
    }
    {
      SimulationSetup s = base_setup();
      s.properties.interaction(0, 2).restitution = 1.3;
      s.properties.interaction(2, 0).restitution = 1.3;
      expect(s, "dem.interactions[ore,ceramic].restitution");
    }
    {
      SimulationSetup s = base_setup();
      s.packs[0].sizes = {{0.005, 0.5}, {0.004, 0.4}};
      expect(s, "dem.insert[0].sizes");
    }
    {
      SimulationSetup s = base_setup();
      s.properties.species[1].youngs_modulus = -1.0;
      expect(s, "dem.species[fines].youngs_modulus");
    }
  }
}
