#include "dem/io/liggghts_export.h"

#include "core/errors.h"
#include "core/output_folder.h"
#include "dem/contact/checks.h"
#include "dem/contact/registry.h"
#include "dem/io/output_file.h"
#include "dem/io/stl.h"
#include "dem/step_count.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <set>
#include <string_view>

namespace chute::dem {

namespace {

namespace cc = contact_checks;
namespace fs = std::filesystem;

/// Shortest decimal that reads back to the same double.
std::string num(double v) {
  return fmt::format("{}", v);
}

std::string vec(const Vec3& v) {
  return fmt::format("{} {} {}", v.x, v.y, v.z);
}

// The LIGGGHTS models whose property tables the export writes (the models' `liggghts` traits name
// what a chute model becomes; which tables a LIGGGHTS model reads is LIGGGHTS' and lives here).
constexpr std::string_view liggghts_eepa = "edinburgh";
constexpr std::string_view liggghts_easo = "easo/capillary/viscous";

/// The LIGGGHTS cohesion model reads cohesionEnergyDensity.
bool reads_cohesion_energy_density(const LawLiggghtsKeywords& k) {
  return k.cohesion.pair == "sjkr" || k.cohesion.pair == "sjkr2";
}

/// The smallest prime > n (trial division; n stays below a few million here).
std::uint64_t next_prime(std::uint64_t n) {
  for (std::uint64_t c = n + 1;; ++c) {
    bool prime = c >= 2;
    for (std::uint64_t d = 2; d * d <= c && prime; ++d)
      prime = c % d != 0;
    if (prime)
      return c;
  }
}

/// Distinct primes > 10000 derived from the case seed (LIGGGHTS asks for prime seeds > 10000).
class PrimeSeeds {
public:
  explicit PrimeSeeds(std::uint64_t seed) : last_(10000 + seed % 1000000) {}
  std::uint64_t next() { return last_ = next_prime(last_); }

private:
  std::uint64_t last_;
};

/// A LIGGGHTS identifier (fix/region ID, file stem): letters, digits and underscores.
std::string identifier(std::string_view s, std::string_view fallback) {
  std::string out;
  for (const char c : s)
    out += (std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_') ? c : '_';
  return out.empty() ? std::string(fallback) : out;
}

/// Makes `name` unique among `taken` by appending _2, _3, ...
std::string unique(std::string name, std::set<std::string>& taken) {
  std::string candidate = name;
  for (int k = 2; taken.contains(candidate); ++k)
    candidate = fmt::format("{}_{}", name, k);
  taken.insert(candidate);
  return candidate;
}

bool inside(const Box& b, const Vec3& x, double tol) {
  return x.x >= b.lo.x - tol && x.x <= b.hi.x + tol && x.y >= b.lo.y - tol && x.y <= b.hi.y + tol &&
         x.z >= b.lo.z - tol && x.z <= b.hi.z + tol;
}

void require_finite(const Vec3& v, const std::string& key, const char* unit) {
  if (!(std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z)))
    throw InputError(key, fmt::format("= ({}, {}, {}) {} is not finite", v.x, v.y, v.z, unit));
}

void check_sizes(const std::vector<SizeClass>& sizes, const std::string& key) {
  if (sizes.empty())
    throw InputError(key, "is empty; give at least one size class");
  double sum = 0.0;
  for (std::size_t c = 0; c < sizes.size(); ++c) {
    if (sizes[c].given_as_diameter)
      cc::require_positive(2.0 * sizes[c].radius, fmt::format("{}[{}].diameter", key, c), "m");
    else
      cc::require_positive(sizes[c].radius, fmt::format("{}[{}].radius", key, c), "m");
    cc::require_positive(sizes[c].mass_fraction, fmt::format("{}[{}].mass_fraction", key, c), "");
    sum += sizes[c].mass_fraction;
  }
  if (!(std::abs(sum - 1.0) <= 1e-6))
    throw InputError(key, fmt::format("mass fractions sum to {:.6g} (expected 1)", sum));
}

/// Rayleigh time of a sphere (docs/dem/insertion-and-time-step.md §4): π R √(ρ/G) / (0.1631 ν +
/// 0.8766).
double rayleigh_time(const Material& m, double R) {
  const double G = m.youngs_modulus / (2.0 * (1.0 + m.poisson_ratio));
  return std::numbers::pi * R * std::sqrt(m.density / G) / (0.1631 * m.poisson_ratio + 0.8766);
}

/// A species inserted as particles: in range and a particle material (its density is the law
/// check's).
void check_particle_species(const ContactProperties& p, std::uint32_t s, const std::string& key) {
  if (s >= p.species_count())
    throw InputError(key,
                     fmt::format("= {} is not a species (the setup has {})", s, p.species_count()));
  if (p.species[s].is_wall)
    throw InputError(key, fmt::format("= '{}' is a wall material; insert a particle species",
                                      cc::species_name(p, s)));
}

void check_wall_species(const ContactProperties& p, std::uint32_t s, const std::string& key) {
  if (s >= p.species_count())
    throw InputError(key,
                     fmt::format("= {} is not a species (the setup has {})", s, p.species_count()));
}

/// The contact law and its properties: the solver's own check (dem/contact/registry.h), one
/// source of truth for the supported laws and their parameters, so an exported case is one chute
/// runs. What LIGGGHTS cannot express of a supported law is not an error: export_models() warns.
void check_law(const SimulationSetup& s) {
  validate(s.properties, s.model);
}

/// The domain, gravity, times, skin and output intervals of the script.
void check_run_settings(const SimulationSetup& s) {
  const Box& d = s.domain;
  require_finite(d.lo, "dem.domain.min", "m");
  require_finite(d.hi, "dem.domain.max", "m");
  if (!(d.hi.x > d.lo.x && d.hi.y > d.lo.y && d.hi.z > d.lo.z))
    throw InputError("dem.domain", fmt::format("max ({}) m must exceed min ({}) m along every axis",
                                               vec(d.hi), vec(d.lo)));
  require_finite(s.gravity, "dem.gravity", "m/s^2");
  cc::require_positive(s.end_time, "dem.end_time", "s");
  cc::require_non_negative(s.time_step, "dem.time_step", "s");
  cc::require_non_negative(s.skin, "dem.skin", "m");
  if (s.time_step == 0.0 && !(s.rayleigh_fraction > 0.0 && s.rayleigh_fraction <= 0.3))
    cc::out_of_range("dem.rayleigh_fraction", cc::with_unit(s.rayleigh_fraction, ""),
                     "0 < f <= 0.3");
  cc::require_non_negative(s.output.vtk_interval, "dem.output.vtk_interval", "s");
  cc::require_non_negative(s.output.series_interval, "dem.output.series_interval", "s");
}

/// Packs and streams: a particle species each, size classes, regions, rates and times.
void check_insertions(const SimulationSetup& s) {
  const ContactProperties& p = s.properties;
  for (std::size_t k = 0; k < s.packs.size(); ++k) {
    const PackInsertion& pk = s.packs[k];
    const std::string key = fmt::format("dem.insert[{}]", k);
    check_particle_species(p, pk.species, key + ".species");
    check_sizes(pk.sizes, key + ".sizes");
    require_finite(pk.region.lo, key + ".region.min", "m");
    require_finite(pk.region.hi, key + ".region.max", "m");
    if (!(pk.region.hi.x > pk.region.lo.x && pk.region.hi.y > pk.region.lo.y &&
          pk.region.hi.z > pk.region.lo.z))
      throw InputError(key + ".region", fmt::format("max ({}) m must exceed min ({}) m along "
                                                    "every axis",
                                                    vec(pk.region.hi), vec(pk.region.lo)));
    if (pk.count == 0)
      throw InputError(key + ".count", "= 0 is out of range (expected >= 1)");
    require_finite(pk.velocity, key + ".velocity", "m/s");
  }
  for (std::size_t k = 0; k < s.streams.size(); ++k) {
    const StreamInsertion& st = s.streams[k];
    const std::string key = fmt::format("dem.streams[{}]", k);
    check_particle_species(p, st.species, key + ".species");
    check_sizes(st.sizes, key + ".sizes");
    require_finite(st.centre, key + ".centre", "m");
    require_finite(st.half_u, key + ".half_u", "m");
    require_finite(st.half_v, key + ".half_v", "m");
    require_finite(st.velocity, key + ".velocity", "m/s");
    const Vec3 face_normal = cross(st.half_u, st.half_v);
    if (!(norm(face_normal) > 0.0))
      throw InputError(key + ".half_v", "is parallel to half_u (or one is zero); the insertion "
                                        "rectangle has no area");
    if (!(std::abs(dot(st.velocity, face_normal / norm(face_normal))) > 1e-9 * norm(st.velocity)) ||
        !(norm(st.velocity) > 0.0))
      throw InputError(
          key + ".velocity",
          fmt::format("= ({}) m/s does not cross the insertion rectangle", vec(st.velocity)));
    cc::require_positive(st.mass_flow_rate, key + ".mass_flow_rate", "kg/s");
    cc::require_non_negative(st.start_time, key + ".start_time", "s");
    if (!(st.end_time > st.start_time))
      throw InputError(key + ".end_time",
                       fmt::format("= {} s is out of range (expected > start_time = {} s)",
                                   st.end_time, st.start_time));
  }
}

/// Plane and mesh walls: a species each, finite geometry.
void check_walls(const SimulationSetup& s) {
  const ContactProperties& p = s.properties;
  for (std::size_t k = 0; k < s.planes.size(); ++k) {
    const PlaneWall& w = s.planes[k];
    const std::string key = fmt::format("dem.walls.planes[{}]", k);
    check_wall_species(p, w.species, key + ".species");
    require_finite(w.point, key + ".point", "m");
    require_finite(w.normal, key + ".normal", "");
    if (!(norm(w.normal) > 0.0))
      throw InputError(key + ".normal", "is the zero vector; a plane needs a normal");
  }
  for (std::size_t k = 0; k < s.meshes.size(); ++k) {
    const MeshWall& w = s.meshes[k];
    const std::string key = fmt::format("dem.walls.meshes[{}]", k);
    check_wall_species(p, w.species, key + ".species");
    for (const auto& t : w.mesh.triangles)
      CHUTE_REQUIRE(t[0] < w.mesh.vertices.size() && t[1] < w.mesh.vertices.size() &&
                        t[2] < w.mesh.vertices.size(),
                    "triangle corners index the mesh's vertices");
  }
}

/// Everything LIGGGHTS reads, checked before any file is written: the law as the solver checks
/// it, then the setup the script is written from.
void check_setup(const SimulationSetup& s) {
  check_law(s);
  check_run_settings(s);
  check_insertions(s);
  check_walls(s);
}

/// "fix <id> all property/global <name> peratomtype v1 ... vN"
std::string per_type(const std::string& id, const std::string& name,
                     const std::vector<double>& values) {
  std::string line = fmt::format("fix {} all property/global {} peratomtype", id, name);
  for (const double v : values)
    fmt::format_to(std::back_inserter(line), " {}", v);
  return line + "\n";
}

/// "fix <id> all property/global <name> peratomtypepair N" and the N x N table, one row a line.
std::string per_pair(const std::string& id, const std::string& name, const ContactProperties& p,
                     const std::function<double(const Interaction&)>& field) {
  const std::size_t n = p.species_count();
  std::string text =
      fmt::format("fix {} all property/global {} peratomtypepair {} &\n", id, name, n);
  const Interaction neutral{};
  for (std::size_t a = 0; a < n; ++a) {
    text += "   ";
    for (std::size_t b = 0; b < n; ++b) {
      const bool walls = p.species[a].is_wall && p.species[b].is_wall;
      fmt::format_to(std::back_inserter(text), " {}", field(walls ? neutral : p.interaction(a, b)));
    }
    text += a + 1 < n ? " &\n" : "\n";
  }
  return text;
}

std::string scalar(const std::string& id, const std::string& name, const std::string& value) {
  return fmt::format("fix {} all property/global {} scalar {}\n", id, name, value);
}

/// The plane {x : n·(x − point) = 0} clipped to the box, as a convex polygon fanned into
/// triangles with normal n, pulled a hair inside the box so LIGGGHTS sees every node in it.
geometry::TriMesh clipped_plane(const PlaneWall& w, const Box& box, const std::string& part) {
  const Vec3 n = w.normal / norm(w.normal);
  const std::array<Vec3, 8> c = {{{box.lo.x, box.lo.y, box.lo.z},
                                  {box.hi.x, box.lo.y, box.lo.z},
                                  {box.lo.x, box.hi.y, box.lo.z},
                                  {box.hi.x, box.hi.y, box.lo.z},
                                  {box.lo.x, box.lo.y, box.hi.z},
                                  {box.hi.x, box.lo.y, box.hi.z},
                                  {box.lo.x, box.hi.y, box.hi.z},
                                  {box.hi.x, box.hi.y, box.hi.z}}};
  using Edge = std::array<std::size_t, 2>;
  const std::array<Edge, 12> edges = {Edge{0, 1}, {2, 3}, {4, 5}, {6, 7}, {0, 2}, {1, 3},
                                      {4, 6},     {5, 7}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
  const double diag = norm(box.hi - box.lo);
  std::vector<Vec3> pts;
  const auto add = [&](const Vec3& q) {
    for (const Vec3& o : pts)
      if (norm(o - q) <= 1e-12 * diag)
        return;
    pts.push_back(q);
  };
  for (const auto& e : edges) {
    const Vec3& a = c[e[0]];
    const Vec3& b = c[e[1]];
    const double da = dot(n, a - w.point);
    const double db = dot(n, b - w.point);
    if (da == 0.0)
      add(a);
    if (db == 0.0)
      add(b);
    if ((da < 0.0 && db > 0.0) || (da > 0.0 && db < 0.0))
      add(a + (b - a) * (da / (da - db)));
  }
  geometry::TriMesh m;
  m.part = part;
  if (pts.size() < 3)
    return m;
  Vec3 centre;
  for (const Vec3& q : pts)
    centre += q;
  centre = centre / static_cast<double>(pts.size());
  // An in-plane basis (e1, e2) with e1 x e2 = n: sorting by angle gives a counter-clockwise
  // polygon seen from the normal.
  const Vec3 helper = std::abs(n.x) < 0.9 ? Vec3{1.0, 0.0, 0.0} : Vec3{0.0, 1.0, 0.0};
  const Vec3 e1 = cross(helper, n) / norm(cross(helper, n));
  const Vec3 e2 = cross(n, e1);
  std::sort(pts.begin(), pts.end(), [&](const Vec3& a, const Vec3& b) {
    return std::atan2(dot(a - centre, e2), dot(a - centre, e1)) <
           std::atan2(dot(b - centre, e2), dot(b - centre, e1));
  });
  constexpr double shrink = 1.0 - 1e-7;
  for (const Vec3& q : pts) {
    const Vec3 r = centre + (q - centre) * shrink;
    m.vertices.push_back({r.x, r.y, r.z});
  }
  for (std::uint32_t k = 1; k + 1 < pts.size(); ++k) {
    m.triangles.push_back({0, k, k + 1});
    m.normals.push_back({n.x, n.y, n.z});
  }
  m.flags.resize(m.triangles.size());
  return m;
}

/// The insertion rectangle of a stream as two triangles, normal half_u x half_v.
geometry::TriMesh insertion_face(const StreamInsertion& st, const std::string& part) {
  geometry::TriMesh m;
  m.part = part;
  const std::array<Vec3, 4> corners = {
      st.centre - st.half_u - st.half_v, st.centre + st.half_u - st.half_v,
      st.centre + st.half_u + st.half_v, st.centre - st.half_u + st.half_v};
  for (const Vec3& q : corners)
    m.vertices.push_back({q.x, q.y, q.z});
  const Vec3 n = cross(st.half_u, st.half_v) / norm(cross(st.half_u, st.half_v));
  m.triangles = {{0, 1, 2}, {0, 2, 3}};
  m.normals = {{n.x, n.y, n.z}, {n.x, n.y, n.z}};
  m.flags.resize(2);
  return m;
}

double max_radius(const std::vector<SizeClass>& sizes) {
  double r = 0.0;
  for (const SizeClass& c : sizes)
    r = std::max(r, c.radius);
  return r;
}

/// Steps in `interval` seconds, at least 1.
std::uint64_t steps_in(double interval, double dt) {
  // Clamped before the cast: an interval longer than any allowed run is "never" either way.
  const double ratio = std::round(interval / dt);
  const double n = ratio <= 4.0 * max_run_steps ? ratio : 4.0 * max_run_steps;
  return std::max<std::uint64_t>(1, static_cast<std::uint64_t>(n));
}

/// Atom type of a species: LIGGGHTS numbers types from 1.
std::uint32_t atom_type(std::uint32_t species) {
  return species + 1;
}

/// What the blocks of one export share, so that each block is a function of its own: the setup,
/// the folder, the IDs and mesh file stems already taken (IDs are global to a LIGGGHTS script) and
/// the result being filled (the files written, the warnings in the order they arise).
struct ExportContext {
  const SimulationSetup& s;
  const fs::path& dir;
  LiggghtsExport& out;
  /// Points this close outside dem.domain count as inside (rounding of the case file's numbers).
  double tol;
  std::set<std::string> taken_ids{"domain", "walls", "integr", "gravi", "dmp", "ts"};
  std::set<std::string> taken_files;

  ExportContext(const SimulationSetup& setup, const fs::path& folder, LiggghtsExport& result)
      : s(setup), dir(folder), out(result), tol(1e-9 * norm(setup.domain.hi - setup.domain.lo)) {}

  void warn(std::string w) { out.warnings.push_back(std::move(w)); }

  /// Writes `m` as dir/meshes/<stem>.stl under a stem not taken yet; returns the path the script
  /// reads (relative to dir).
  std::string write_mesh(const geometry::TriMesh& m, const std::string& wanted) {
    const std::string stem = unique(wanted, taken_files);
    const fs::path rel = fs::path("meshes") / (stem + ".stl");
    write_stl_ascii(dir / rel, m, stem);
    out.files.push_back(dir / rel);
    return rel.generic_string();
  }
};

/// The time step of the script, where it comes from, the neighbour skin and the run length.
struct RunTiming {
  double time_step = 0.0;     ///< [s]
  std::string time_step_note; ///< the comment above `timestep`
  double skin = 0.0;          ///< [m]
  std::uint64_t steps = 0;
};

/// The time step (given, or a fraction of the finest particles' Rayleigh time), the skin and the
/// step count, under the same step-count limit as a chute run.
RunTiming run_timing(ExportContext& ctx) {
  const SimulationSetup& s = ctx.s;
  const ContactProperties& p = s.properties;
  double smallest_radius = std::numeric_limits<double>::infinity();
  double rayleigh = std::numeric_limits<double>::infinity();
  const auto visit_sizes = [&](std::uint32_t species, const std::vector<SizeClass>& sizes) {
    for (const SizeClass& c : sizes) {
      smallest_radius = std::min(smallest_radius, c.radius);
      rayleigh = std::min(rayleigh, rayleigh_time(p.species[species], c.radius));
    }
  };
  for (const PackInsertion& pk : s.packs)
    visit_sizes(pk.species, pk.sizes);
  for (const StreamInsertion& st : s.streams)
    visit_sizes(st.species, st.sizes);
  const bool inserts = !s.packs.empty() || !s.streams.empty();
  if (!inserts)
    ctx.warn("the case inserts no particles; the LIGGGHTS run has nothing to move");

  RunTiming timing;
  timing.time_step = s.time_step;
  timing.time_step_note = "dem.time_step";
  if (!(timing.time_step > 0.0)) {
    if (!inserts)
      throw InputError("dem.time_step", "is needed when the case inserts no particles (no "
                                        "rayleigh time to derive it from)");
    timing.time_step = s.rayleigh_fraction * rayleigh;
    timing.time_step_note = fmt::format("{} x the Rayleigh time {:.6g} s of the finest particles "
                                        "(docs/dem/output-and-export.md §6.3)",
                                        s.rayleigh_fraction, rayleigh);
  }
  timing.skin = s.skin > 0.0 ? s.skin : (inserts ? 0.4 * smallest_radius : 1e-3);
  // The same step-count limit as a chute run (no `run 0`, no wrapped count), then LIGGGHTS's
  // own count: it stops on the step that reaches end_time.
  (void)run_step_count(s.end_time, timing.time_step, s.end_time_key, s.time_step > 0.0,
                       std::isfinite(rayleigh) ? s.rayleigh_fraction * rayleigh : 0.0);
  timing.steps = static_cast<std::uint64_t>(std::ceil(s.end_time / timing.time_step - 1e-9));
  return timing;
}

/// The LIGGGHTS models of the particle pairs and of the walls.
struct ExportModels {
  LiggghtsModel pair;
  LiggghtsModel wall;
};

/// The export-only check: what LIGGGHTS cannot express of the chosen law, one warning for each
/// model's note (its `liggghts` trait): a pair note always, a wall note when the case has walls.
void warn_what_liggghts_cannot_express(ExportContext& ctx) {
  const SimulationSetup& s = ctx.s;
  const LawLiggghtsKeywords k = liggghts_keywords(s.model);
  const bool has_walls = !s.meshes.empty() || !s.planes.empty();
  for (const LiggghtsKeyword& slot : {k.normal, k.tangential, k.cohesion, k.rolling}) {
    if (!slot.pair_note.empty())
      ctx.warn(std::string(slot.pair_note));
    if (!slot.wall_note.empty() && has_walls)
      ctx.warn(std::string(slot.wall_note));
  }
}

/// Both models, with a warning for each part of the chute model LIGGGHTS cannot express.
ExportModels export_models(ExportContext& ctx) {
  const SimulationSetup& s = ctx.s;
  ExportModels models{liggghts_model(s.model, s.properties.options, false),
                      liggghts_model(s.model, s.properties.options, true)};
  warn_what_liggghts_cannot_express(ctx);
  return models;
}

/// The arguments of fix mesh/surface that move a mesh's surface (a belt, a pulley): "" for none.
std::string surface_motion(ExportContext& ctx, const geometry::TriMesh& mesh) {
  if (!mesh.surface_velocity)
    return {};
  const auto& sv = *mesh.surface_velocity;
  const Vec3 lin{sv.linear[0], sv.linear[1], sv.linear[2]};
  const Vec3 ang{sv.angular[0], sv.angular[1], sv.angular[2]};
  const Vec3 axis{sv.axis_point[0], sv.axis_point[1], sv.axis_point[2]};
  const double wn = norm(ang);
  if (wn == 0.0)
    return norm(lin) > 0.0 ? " surface_vel " + vec(lin) : std::string();
  // v = v0 + ω x (x − a). The part of v0 normal to ω is a shift of the axis:
  // v0⊥ = ω x (a − a') with a' = a + (ω x v0)/|ω|² (derived here); a part along ω is a
  // screw motion, which LIGGGHTS cannot combine with a rotation.
  const Vec3 along = ang * (dot(lin, ang) / (wn * wn));
  const Vec3 shifted = axis + cross(ang, lin) / (wn * wn);
  if (norm(along) > 1e-9 * std::max(norm(lin), 1e-300))
    ctx.warn(fmt::format("mesh '{}': the surface velocity along the rotation axis ({}) m/s "
                         "cannot be combined with a rotation in LIGGGHTS; it is left out",
                         mesh.part, vec(along)));
  return fmt::format(" surface_ang_vel origin {} axis {} omega {}", vec(shifted), vec(ang / wn),
                     num(wn));
}

/// The wall commands as they are gathered: LIGGGHTS takes all meshes in one fix wall/gran, so the
/// mesh/surface fixes and their IDs are collected before it, the primitives after.
struct WallCommands {
  std::string mesh_surfaces;
  std::vector<std::string> mesh_ids;
  std::string primitives;
};

/// One fix mesh/surface (and its STL) per mesh wall.
void add_mesh_walls(ExportContext& ctx, WallCommands& walls) {
  const SimulationSetup& s = ctx.s;
  for (std::size_t k = 0; k < s.meshes.size(); ++k) {
    const MeshWall& w = s.meshes[k];
    const std::string id =
        unique("mesh_" + identifier(w.mesh.part, fmt::format("{}", k)), ctx.taken_ids);
    const std::string file = ctx.write_mesh(w.mesh, id.substr(5));
    for (const auto& v : w.mesh.vertices)
      if (!inside(s.domain, {v[0], v[1], v[2]}, ctx.tol)) {
        ctx.warn(fmt::format("mesh '{}' reaches outside dem.domain; LIGGGHTS warns about nodes "
                             "outside the box and loses particles there",
                             w.mesh.part));
        break;
      }
    const std::string motion = surface_motion(ctx, w.mesh);
    walls.mesh_surfaces += fmt::format("fix {} all mesh/surface file {} type {}{}\n", id, file,
                                       atom_type(w.species), motion);
    walls.mesh_ids.push_back(id);
  }
}

/// A plane normal to an axis is a LIGGGHTS primitive; any other plane becomes a mesh, its patch
/// inside dem.domain.
void add_plane_walls(ExportContext& ctx, const LiggghtsModel& wall, WallCommands& walls) {
  const SimulationSetup& s = ctx.s;
  for (std::size_t k = 0; k < s.planes.size(); ++k) {
    const PlaneWall& w = s.planes[k];
    const Vec3 nrm = w.normal / norm(w.normal);
    const std::string stem = identifier(w.name, fmt::format("{}", k));
    constexpr double axis_tol = 1e-12;
    const char* style = nullptr;
    double pos = 0.0;
    if (std::abs(nrm.x) >= 1.0 - axis_tol) {
      style = "xplane";
      pos = w.point.x;
    } else if (std::abs(nrm.y) >= 1.0 - axis_tol) {
      style = "yplane";
      pos = w.point.y;
    } else if (std::abs(nrm.z) >= 1.0 - axis_tol) {
      style = "zplane";
      pos = w.point.z;
    }
    if (style != nullptr) {
      const std::string id = unique("plane_" + stem, ctx.taken_ids);
      walls.primitives +=
          fmt::format("fix {} all wall/gran {} primitive type {} {} {} {}\n", id, wall.models,
                      atom_type(w.species), style, num(pos), wall.keywords);
      continue;
    }
    const std::string id = unique("mesh_plane_" + stem, ctx.taken_ids);
    const geometry::TriMesh patch = clipped_plane(w, s.domain, id.substr(5));
    if (patch.empty()) {
      ctx.warn(fmt::format("plane '{}' does not cut dem.domain; it is left out", w.name));
      continue;
    }
    const std::string file = ctx.write_mesh(patch, id.substr(5));
    walls.mesh_surfaces +=
        fmt::format("fix {} all mesh/surface file {} type {}\n", id, file, atom_type(w.species));
    walls.mesh_ids.push_back(id);
  }
}

/// The walls block: the mesh surfaces, the one wall/gran over all meshes, the primitives.
std::string wall_block(ExportContext& ctx, const LiggghtsModel& wall) {
  WallCommands walls;
  add_mesh_walls(ctx, walls);
  add_plane_walls(ctx, wall, walls);
  std::string text = walls.mesh_surfaces;
  if (!walls.mesh_ids.empty()) {
    std::string list;
    for (const std::string& id : walls.mesh_ids)
      fmt::format_to(std::back_inserter(list), " {}", id);
    text += fmt::format("fix walls all wall/gran {} mesh n_meshes {} meshes{} {}\n", wall.models,
                        walls.mesh_ids.size(), list, wall.keywords);
  }
  return text + walls.primitives;
}

/// The commands of a size distribution and the ID of its fix particledistribution/discrete.
struct SizeDistribution {
  std::string commands;
  std::string id;
};

/// One particle template per size class and the mass-weighted distribution over them, which an
/// insertion fix names.
SizeDistribution size_distribution(ExportContext& ctx, PrimeSeeds& seeds, const std::string& tag,
                                   std::uint32_t species, const std::vector<SizeClass>& sizes) {
  const Material& m = ctx.s.properties.species[species];
  SizeDistribution d;
  std::string list;
  for (std::size_t c = 0; c < sizes.size(); ++c) {
    const double R = sizes[c].radius;
    const double volume = 4.0 / 3.0 * std::numbers::pi * R * R * R;
    // LIGGGHTS rejects particles below 1e-12 m³ unless told a smaller volume_limit.
    const std::string limit =
        volume < 1e-12 ? fmt::format(" volume_limit {}", num(0.1 * volume)) : "";
    const std::string id = unique(fmt::format("pts_{}_{}", tag, c), ctx.taken_ids);
    d.commands += fmt::format("fix {} all particletemplate/sphere {} atom_type {} density constant "
                              "{} radius constant {}{}\n",
                              id, seeds.next(), atom_type(species), num(m.density), num(R), limit);
    list += fmt::format(" {} {}", id, num(sizes[c].mass_fraction));
  }
  d.id = unique("pdd_" + tag, ctx.taken_ids);
  // Weights are mass fractions (fix particledistribution/discrete is mass-based).
  d.commands += fmt::format("fix {} all particledistribution/discrete {} {}{}\n", d.id,
                            seeds.next(), sizes.size(), list);
  return d;
}

/// dem.insert[k]: a region filled once by fix insert/pack.
std::string pack_insertion(ExportContext& ctx, PrimeSeeds& seeds, std::size_t k) {
  const SimulationSetup& s = ctx.s;
  const PackInsertion& pk = s.packs[k];
  const std::string tag = fmt::format("pack{}", k);
  const SizeDistribution dist = size_distribution(ctx, seeds, tag, pk.species, pk.sizes);
  const std::string region = unique("region_" + tag, ctx.taken_ids);
  if (!inside(s.domain, pk.region.lo, ctx.tol) || !inside(s.domain, pk.region.hi, ctx.tol))
    ctx.warn(fmt::format("dem.insert[{}].region reaches outside dem.domain", k));
  std::string text = fmt::format("# dem.insert[{}]: {} particles of {}\n", k, pk.count,
                                 cc::species_name(s.properties, pk.species));
  text += dist.commands;
  text += fmt::format("region {} block {} {} {} {} {} {} units box\n", region, num(pk.region.lo.x),
                      num(pk.region.hi.x), num(pk.region.lo.y), num(pk.region.hi.y),
                      num(pk.region.lo.z), num(pk.region.hi.z));
  text += fmt::format("fix ins_{} all insert/pack seed {} distributiontemplate {} "
                      "maxattempt 1000 insert_every once overlapcheck yes all_in yes &\n"
                      "    vel constant {} region {} particles_in_region {} "
                      "ntry_mc 100000\n",
                      tag, seeds.next(), dist.id, vec(pk.velocity), region, pk.count);
  return text;
}

/// dem.streams[k]: a mass flow through a planar face by fix insert/stream; "" (and a warning) for
/// a stream that starts after the run ends.
std::string stream_insertion(ExportContext& ctx, PrimeSeeds& seeds, std::size_t k, double dt) {
  const SimulationSetup& s = ctx.s;
  const StreamInsertion& st = s.streams[k];
  const std::string key = fmt::format("dem.streams[{}]", k);
  const double t_end = std::min(st.end_time, s.end_time);
  if (!(t_end > st.start_time)) {
    ctx.warn(
        fmt::format("{} starts at {} s, after dem.end_time; it is left out", key, st.start_time));
    return {};
  }
  const std::string tag = fmt::format("stream{}", k);
  const SizeDistribution dist = size_distribution(ctx, seeds, tag, st.species, st.sizes);
  const std::string face = unique("face_" + tag, ctx.taken_ids);
  const std::string file = ctx.write_mesh(insertion_face(st, face), face);
  const Vec3 n = cross(st.half_u, st.half_v) / norm(cross(st.half_u, st.half_v));
  const double v_n = std::abs(dot(st.velocity, n));
  const double area = 4.0 * norm(cross(st.half_u, st.half_v));
  const double rho = s.properties.species[st.species].density;
  // The volume fraction of the inserted stream is ṁ/(ρ v_n A) whatever the extrusion length;
  // above ~0.3 random insertion without overlap falls short (derived here).
  const double fill = st.mass_flow_rate / (rho * v_n * area);
  if (st.packing == StreamPacking::lattice)
    ctx.warn(fmt::format("{}: a packed (lattice) stream is exported as fix insert/stream, which "
                         "places its spheres at random",
                         key));
  if (fill > 0.3)
    ctx.warn(fmt::format("{}: the stream fills {:.2f} of its insertion volume (m/(rho v_n A)); "
                         "LIGGGHTS' random insertion falls short above about 0.3",
                         key, fill));
  const double extrude = 10.0 * max_radius(st.sizes);
  // LIGGGHTS extrudes the face along its normal, upstream of the velocity.
  const Vec3 back = n * (dot(st.velocity, n) > 0.0 ? extrude : -extrude);
  for (const Vec3& corner : {st.centre - st.half_u - st.half_v, st.centre + st.half_u + st.half_v,
                             st.centre + st.half_u - st.half_v, st.centre - st.half_u + st.half_v})
    if (!inside(s.domain, corner, ctx.tol) || !inside(s.domain, corner - back, ctx.tol)) {
      ctx.warn(fmt::format("{}: the insertion volume (the rectangle extruded {} m against the "
                           "velocity) reaches outside dem.domain",
                           key, num(extrude)));
      break;
    }
  const double mass = st.mass_flow_rate * (t_end - st.start_time);
  const std::uint64_t start_step = steps_in(st.start_time, dt);
  std::string text =
      fmt::format("# {}: {} kg/s of {} from {} s to {} s\n", key, num(st.mass_flow_rate),
                  cc::species_name(s.properties, st.species), num(st.start_time), num(t_end));
  text += dist.commands;
  text += fmt::format("fix {} all mesh/surface/planar file {} type {}\n", face, file,
                      atom_type(st.species));
  text +=
      fmt::format("fix ins_{} all insert/stream seed {} distributiontemplate {} maxattempt 1000 &\n"
                  "    massrate {} mass {} vel constant {} overlapcheck yes all_in yes{} &\n"
                  "    insertion_face {} extrude_length {}\n",
                  tag, seeds.next(), dist.id, num(st.mass_flow_rate), num(mass), vec(st.velocity),
                  st.start_time > 0.0 ? fmt::format(" start {}", start_step) : std::string(), face,
                  num(extrude));
  return text;
}

/// The insertion block: the packs, then the streams, drawing their seeds from one sequence.
std::string insertion_block(ExportContext& ctx, double dt) {
  PrimeSeeds seeds(ctx.s.seed);
  std::string text;
  for (std::size_t k = 0; k < ctx.s.packs.size(); ++k)
    text += pack_insertion(ctx, seeds, k);
  for (std::size_t k = 0; k < ctx.s.streams.size(); ++k)
    text += stream_insertion(ctx, seeds, k, dt);
  return text;
}

/// Hertz-Mindlin's tables (E, ν per type; e, μ per type pair) and those of rolling friction and
/// SJKR where the model reads them.
std::string contact_tables(const SimulationSetup& s) {
  const ContactProperties& p = s.properties;
  std::vector<double> E;
  std::vector<double> nu;
  for (const Material& m : p.species) {
    E.push_back(m.youngs_modulus);
    nu.push_back(m.poisson_ratio);
  }
  std::string text = per_type("m_E", "youngsModulus", E);
  text += per_type("m_nu", "poissonsRatio", nu);
  text += per_pair("m_e", "coefficientRestitution", p,
                   [](const Interaction& x) { return x.restitution; });
  text +=
      per_pair("m_mu", "coefficientFriction", p, [](const Interaction& x) { return x.friction; });
  const LawLiggghtsKeywords k = liggghts_keywords(s.model);
  if (!k.rolling.pair.empty()) // every LIGGGHTS rolling_friction model reads it
    text += per_pair("m_mur", "coefficientRollingFriction", p,
                     [](const Interaction& x) { return x.rolling_friction; });
  if (reads_cohesion_energy_density(k))
    text += per_pair("m_ced", "cohesionEnergyDensity", p,
                     [](const Interaction& x) { return x.cohesion_energy_density; });
  return text;
}

/// The Easo liquid bridge's properties; commented out where the pair style is not Easo (SJKR +
/// Easo exported as SJKR), so a switch by hand finds them.
std::string easo_tables(ExportContext& ctx, bool written) {
  const SimulationSetup& s = ctx.s;
  const ContactProperties& p = s.properties;
  // LIGGGHTS has one initial liquid content: the first inserted species' (packs, then streams).
  double s0 = -1.0;
  for (const auto& sp : s.packs)
    if (s0 < 0.0)
      s0 = p.species[sp.species].liquid_content;
  for (const auto& st : s.streams)
    if (s0 < 0.0)
      s0 = p.species[st.species].liquid_content;
  s0 = std::max(s0, 0.0);
  for (const Material& m : p.species)
    if (!m.is_wall && m.liquid_content != s0) {
      ctx.warn(fmt::format("LIGGGHTS has one initial surface liquid content for all particles; "
                           "the export uses {} (species '{}' has {})",
                           num(s0), m.name, num(m.liquid_content)));
      break;
    }
  std::vector<double> theta;
  for (const Material& m : p.species)
    theta.push_back(m.contact_angle * 180.0 / std::numbers::pi);
  std::string easo;
  easo += per_type("m_theta", "contactAngle", theta);
  easo += scalar("m_gamma", "surfaceTension", num(p.liquid.surface_tension));
  easo += scalar("m_visc", "fluidViscosity", num(p.liquid.viscosity));
  easo += scalar("m_lmin", "minSeparationDistanceRatio", num(p.liquid.min_separation_ratio));
  easo += scalar("m_lmax", "maxSeparationDistanceRatio", num(p.liquid.max_separation_ratio));
  // A volume fraction of the solid volume: LIGGGHTS' code reads it so, its doc says percent
  // (docs/dem/output-and-export.md §6.2).
  easo += scalar("m_s0", "surfaceLiquidContentInitial", num(s0));
  if (written)
    return "# Easo liquid bridge (docs/dem/output-and-export.md §6.2), contact angles in "
           "degrees\n" +
           easo;
  std::string text = "# Easo liquid bridge (docs/dem/output-and-export.md §6.2): not used by the "
                     "SJKR export above; "
                     "kept for\n# a switch to cohesion easo/capillary/viscous by hand.\n";
  for (std::size_t a = 0, b = 0; a < easo.size(); a = b + 1) {
    b = easo.find('\n', a);
    text += "# " + easo.substr(a, b - a + 1);
  }
  return text;
}

/// EEPA's tables (LIGGGHTS model edinburgh).
std::string eepa_tables(const SimulationSetup& s) {
  const ContactProperties& p = s.properties;
  std::string text =
      "# EEPA (LIGGGHTS model edinburgh, docs/dem/contact-laws.md §3.7); fixKc off, so the "
      "adhesion stiffness\n# table is not read but must exist\n";
  text += per_pair("m_k2k1", "UnloadingStiffness", p,
                   [](const Interaction& x) { return x.unloading_stiffness_ratio; });
  text +=
      per_pair("m_kadh", "coefficientAdhesionStiffness", p, [](const Interaction&) { return 0.0; });
  text +=
      per_pair("m_fo", "pullOffForce", p, [](const Interaction& x) { return x.pull_off_force; });
  text += per_pair("m_dgamma", "surfaceEnergy", p,
                   [](const Interaction& x) { return x.surface_energy; });
  text += scalar("m_n", "overlapExponent", num(p.eepa.overlap));
  text += scalar("m_x", "adhesionExponent", num(p.eepa.adhesion));
  return text;
}

/// The materials block: every property/global the model reads, and the liquid bridge's as
/// comments where the chute law moves liquid but the LIGGGHTS one does not.
std::string material_block(ExportContext& ctx) {
  const LawLiggghtsKeywords k = liggghts_keywords(ctx.s.model);
  std::string text = contact_tables(ctx.s);
  const bool easo = k.cohesion.pair == liggghts_easo;
  if (easo || moves_liquid(ctx.s.model))
    text += easo_tables(ctx, easo);
  if (k.normal.pair == liggghts_eepa)
    text += eepa_tables(ctx.s);
  return text;
}

/// The script's head: what it is, the atom types, the warnings, then units, box and neighbour
/// settings.
std::string script_head(const ExportContext& ctx, double skin) {
  const SimulationSetup& s = ctx.s;
  const ContactProperties& p = s.properties;
  const std::size_t n_types = p.species_count();
  std::string t = "# LIGGGHTS-PUBLIC 3.8 input written by chute (chute export liggghts).\n"
                  "# Run in this folder: liggghts -in in.chute\n"
                  "# Mapping and limits: docs/dem/output-and-export.md. Units: SI.\n#\n"
                  "# atom types (chute species):\n";
  for (std::uint32_t a = 0; a < n_types; ++a) {
    const Material& m = p.species[a];
    t += m.is_wall
             ? fmt::format("#   {} = {} (wall material)\n", atom_type(a), cc::species_name(p, a))
             : fmt::format("#   {} = {} (particles, density {} kg/m^3)\n", atom_type(a),
                           cc::species_name(p, a), num(m.density));
  }
  for (const std::string& w : ctx.out.warnings)
    t += "# WARNING: " + w + "\n";
  t += "\n"
       "units           si\n"
       "atom_style      granular\n"
       "atom_modify     map array\n" +
       fmt::format("boundary        {} {} {}\n", s.periodic[0] ? "p" : "f",
                   s.periodic[1] ? "p" : "f", s.periodic[2] ? "p" : "f") +
       "newton          off\n"
       "communicate     single vel yes\n";
  // LIGGGHTS refuses Young's moduli outside [5e6, 1e9] Pa unless told to accept them.
  const auto any_modulus = [&](const auto& test) {
    return std::any_of(p.species.begin(), p.species.end(),
                       [&](const Material& m) { return test(m.youngs_modulus); });
  };
  if (any_modulus([](double E) { return E < 5e6; }))
    t += "soft_particles  yes  # a Young's modulus below LIGGGHTS' 5e6 Pa check\n";
  if (any_modulus([](double E) { return E > 1e9; }))
    t += "hard_particles  yes  # a Young's modulus above LIGGGHTS' 1e9 Pa check\n";
  t += fmt::format("\nregion          domain block {} {} {} {} {} {} units box\n"
                   "create_box      {} domain\n\n",
                   num(s.domain.lo.x), num(s.domain.hi.x), num(s.domain.lo.y), num(s.domain.hi.y),
                   num(s.domain.lo.z), num(s.domain.hi.z), n_types);
  t += fmt::format("neighbor        {} bin\nneigh_modify    delay 0\n\n", num(skin));
  return t;
}

/// The pair style, the time step and gravity.
std::string force_field_block(const SimulationSetup& s, const LiggghtsModel& pair,
                              const RunTiming& timing) {
  std::string t = fmt::format("\npair_style      gran {} {}\npair_coeff      * *\n\n", pair.models,
                              pair.keywords);
  t += fmt::format("# time step: {}\ntimestep        {}\n", timing.time_step_note,
                   num(timing.time_step));
  const double g = norm(s.gravity);
  if (g > 0.0)
    t +=
        fmt::format("fix             gravi all gravity {} vector {}\n", num(g), vec(s.gravity / g));
  else
    t += "# no gravity\n";
  return t;
}

/// The script's tail: the integrator, thermo output, particle dumps and the run.
std::string run_block(const SimulationSetup& s, const RunTiming& timing) {
  const double dt = timing.time_step;
  std::string t = "\nfix             integr all nve/sphere\n\n";
  const std::uint64_t thermo =
      s.output.series_interval > 0.0 ? steps_in(s.output.series_interval, dt) : 100;
  t += fmt::format("compute         rke all erotate/sphere\n"
                   "thermo_style    custom step atoms ke c_rke cpu\n"
                   "thermo          {}\n"
                   "# particles leaving the domain are lost (chute counts them as mass out)\n"
                   "thermo_modify   lost ignore norm no\n",
                   thermo);
  if (s.output.vtk_interval > 0.0)
    t += fmt::format("dump            dmp all custom {} post/dump*.liggghts id type x y z vx vy vz "
                     "fx fy fz omegax omegay omegaz radius\n",
                     steps_in(s.output.vtk_interval, dt));
  else
    t += "# no particle dumps (dem.output.vtk_interval = 0)\n";
  t += fmt::format("\n# dem.end_time = {} s\nrun             {}\n", num(s.end_time), timing.steps);
  return t;
}

} // namespace

LiggghtsModel liggghts_model(const ContactModelSpec& spec, const ContactOptions& options,
                             bool wall) {
  const LawLiggghtsKeywords k = liggghts_keywords(spec);
  const auto word = [wall](const LiggghtsKeyword& slot) { return wall ? slot.wall : slot.pair; };
  LiggghtsModel m;
  m.models = fmt::format("model {} tangential {}", word(k.normal), word(k.tangential));
  const bool cohesion = !word(k.cohesion).empty();
  if (cohesion)
    m.models += fmt::format(" cohesion {}", word(k.cohesion));
  if (!word(k.rolling).empty())
    m.models += fmt::format(" rolling_friction {}", word(k.rolling));
  for (const LiggghtsKeyword& slot : {k.normal, k.tangential, k.cohesion, k.rolling})
    m.exact = m.exact && slot.pair_note.empty();
  m.keywords =
      fmt::format("limitForce {} tangential_damping {}", options.limit_force ? "on" : "off",
                  options.tangential_damping ? "on" : "off");
  if (cohesion)
    m.keywords += fmt::format(" tangential_reduce {}", options.tangential_reduce ? "on" : "off");
  return m;
}

LiggghtsExport write_liggghts_case(const SimulationSetup& s, const fs::path& dir) {
  check_setup(s);
  LiggghtsExport out;
  ExportContext ctx(s, dir, out);
  // The blocks are built in this order, not the script's, so that the warnings (written at the
  // script's head) and the IDs keep their order.
  const RunTiming timing = run_timing(ctx);
  out.time_step = timing.time_step;
  out.steps = timing.steps;

  create_output_folder(dir / "meshes", "output", "the export folder");
  if (s.output.vtk_interval > 0.0)
    create_output_folder(dir / "post", "output", "the export folder");
  out.script = dir / "in.chute";
  out.files.push_back(out.script);

  const ExportModels models = export_models(ctx);
  const std::string walls = wall_block(ctx, models.wall);
  const std::string insertion = insertion_block(ctx, timing.time_step);
  const std::string materials = material_block(ctx);

  std::string t = script_head(ctx, timing.skin);
  t += "# materials: per type, then per type pair (rows and columns in type order)\n";
  t += materials;
  t += force_field_block(s, models.pair, timing);
  if (!walls.empty())
    t += "\n# walls: the same contact model as the particle pairs\n" + walls;
  if (!insertion.empty())
    t += "\n# insertion (particledistribution weights are mass fractions)\n" + insertion;
  t += run_block(s, timing);

  io_detail::OutputFile f(out.script);
  f.write(t);
  f.commit();
  return out;
}

} // namespace chute::dem
