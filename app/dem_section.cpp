#include "app/dem_section.h"

#include "core/errors.h"
#include "dem/contact/registry.h"
#include "dem/physical_ranges.h"
#include "geometry/mesh_io.h"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <map>
#include <numbers>
#include <string_view>

namespace chute::app {
namespace {

using units::Dimension;

/// A vector read with its unit, each within the DEM's physical ranges (dem/physical_ranges.h):
/// beyond them a position or speed is a slip, and would overflow the set-up's geometry (a pack
/// region of 1e300 m crashed the placement grid).
dem::Vec3 vec3(const YamlNode& node, Dimension dimension) {
  const auto v = node.quantity3(dimension);
  const dem::Vec3 x{v[0], v[1], v[2]};
  if (dimension == Dimension::length) {
    for (const double c : v)
      if (!(std::abs(c) <= dem::ranges::max_coordinate))
        throw InputError(node.path(),
                         fmt::format("= ({:.6g}, {:.6g}, {:.6g}) m is out of range (expected every "
                                     "coordinate within +-{:.0e} m)",
                                     x.x, x.y, x.z, dem::ranges::max_coordinate));
  } else if (dimension == Dimension::velocity) {
    if (!(dem::norm(x) <= dem::ranges::max_wall_speed))
      throw InputError(node.path(), fmt::format("= ({:.6g}, {:.6g}, {:.6g}) m/s is out of range "
                                                "(expected a speed <= {:.3g} m/s)",
                                                x.x, x.y, x.z, dem::ranges::max_wall_speed));
  } else if (dimension == Dimension::angular_velocity) {
    if (!(dem::norm(x) <= dem::ranges::max_angular_velocity))
      throw InputError(node.path(), fmt::format("= ({:.6g}, {:.6g}, {:.6g}) rad/s is out of range "
                                                "(expected a rate <= {:.3g} rad/s)",
                                                x.x, x.y, x.z, dem::ranges::max_angular_velocity));
  }
  return x;
}

/// A direction: three plain numbers, normalised.
dem::Vec3 direction(const YamlNode& node) {
  const auto v = node.numbers3();
  const dem::Vec3 d{v[0], v[1], v[2]};
  const double n = dem::norm(d);
  if (!(n > 0.0))
    throw InputError(node.path(), "is the zero vector; a direction needs a length");
  return d / n;
}

dem::Box box(const YamlNode& node) {
  node.allow_only({"min", "max"});
  return {vec3(node.required("min"), Dimension::length),
          vec3(node.required("max"), Dimension::length)};
}

/// `periodic: [z]`: the domain's periodic axes, each named once (docs/dem/periodic.md).
std::array<bool, 3> periodic_axes(const YamlNode& node) {
  std::array<bool, 3> axes{false, false, false};
  for (const auto& item : node.items(1)) {
    const std::string a = item.choice({"x", "y", "z"});
    const auto k = static_cast<std::size_t>(a[0] - 'x');
    if (axes[k])
      throw InputError(item.path(), fmt::format("= {} is given twice; name each periodic axis "
                                                "once (x, y or z)",
                                                a));
    axes[k] = true;
  }
  return axes;
}

double fraction(const YamlNode& node, const char* key, double fallback) {
  const auto v = node.optional_quantity(key, Dimension::fraction);
  return v ? *v : fallback;
}

bool flag(const YamlNode& node, const char* key, bool fallback) {
  if (const auto v = node.optional(key))
    return v->choice({"true", "false"}) == "true";
  return fallback;
}

class SpeciesNames {
public:
  void add(const std::string& name, const std::string& key) {
    if (!index_.emplace(name, index_.size()).second)
      throw InputError(key,
                       fmt::format("= '{}' is given twice; species names must be unique", name));
    names_ += (names_.empty() ? "" : ", ") + name;
  }
  std::uint32_t find(const YamlNode& node) const {
    const std::string name = node.text();
    const auto it = index_.find(name);
    if (it == index_.end())
      throw InputError(node.path(),
                       fmt::format("= '{}' is not a species of dem.species ({})", name, names_));
    return static_cast<std::uint32_t>(it->second);
  }

private:
  std::map<std::string, std::size_t> index_;
  std::string names_;
};

std::vector<dem::SizeClass> sizes(const YamlNode& node) {
  std::vector<dem::SizeClass> out;
  for (const auto& item : node.items(1)) {
    item.allow_only({"radius", "diameter", "mass_fraction"});
    dem::SizeClass c;
    if (item.has("radius") && item.has("diameter"))
      throw InputError(item.path(), "gives both radius and diameter; give one");
    if (const auto d = item.optional_quantity("diameter", Dimension::length)) {
      c.radius = 0.5 * *d;
      c.given_as_diameter = true;
    } else
      c.radius = item.required("radius").quantity(Dimension::length);
    c.mass_fraction = fraction(item, "mass_fraction", 1.0);
    out.push_back(c);
  }
  return out;
}

dem::Material material(const YamlNode& node) {
  node.allow_only({"name", "wall", "youngs_modulus", "poisson_ratio", "density", "contact_angle",
                   "liquid_content"});
  dem::Material m;
  m.name = node.required("name").text();
  node.alias(fmt::format("dem.species[{}]", m.name)); // the key errors by name use
  m.is_wall = flag(node, "wall", false);
  m.youngs_modulus = node.required("youngs_modulus").quantity(Dimension::stress);
  m.poisson_ratio = node.required("poisson_ratio").quantity(Dimension::fraction);
  if (m.is_wall) {
    if (node.has("density"))
      throw InputError(node.path() + ".density", "is given for a wall material; walls are rigid "
                                                 "and need no density");
  } else {
    m.density = node.required("density").quantity(Dimension::density);
  }
  if (const auto a = node.optional_quantity("contact_angle", Dimension::angle))
    m.contact_angle = *a;
  m.liquid_content = fraction(node, "liquid_content", 0.0);
  return m;
}

void contact_section(const YamlNode& node, dem::SimulationSetup& s) {
  node.allow_only(
      {"normal", "cohesion", "rolling", "limit_force", "tangential_damping", "tangential_reduce"});
  const auto word = [&](const char* key, const char* fallback) {
    const auto v = node.optional(key);
    return v ? v->text() : std::string(fallback);
  };
  s.model = dem::parse_contact_model(word("normal", "hertz"), word("cohesion", "none"),
                                     word("rolling", "none"), node.path());
  s.properties.options.limit_force =
      flag(node, "limit_force", s.model.normal == dem::NormalModel::eepa);
  s.properties.options.tangential_damping = flag(node, "tangential_damping", true);
  s.properties.options.tangential_reduce = flag(node, "tangential_reduce", false);
}

void interactions(const YamlNode& node, const SpeciesNames& names, dem::SimulationSetup& s) {
  const std::size_t n = s.properties.species.size();
  s.properties.interactions.assign(n * n, dem::Interaction{});
  std::vector<bool> given(n * n, false);
  for (const auto& item : node.items(1)) {
    item.allow_only({"between", "restitution", "friction", "rolling_friction",
                     "cohesion_energy_density", "unloading_stiffness_ratio", "pull_off_force",
                     "surface_energy"});
    const auto pair = item.required("between").items();
    if (pair.size() != 2)
      throw InputError(
          item.path() + ".between",
          fmt::format("has {} name(s); expected two species, e.g. [ore, steel]", pair.size()));
    const std::uint32_t a = names.find(pair[0]);
    const std::uint32_t b = names.find(pair[1]);
    if (s.properties.species[a].is_wall && s.properties.species[b].is_wall)
      throw InputError(item.path() + ".between", "names two wall materials; walls never touch "
                                                 "each other in the DEM");
    if (given[a * n + b])
      throw InputError(item.path() + ".between",
                       fmt::format("[{}, {}] is given twice", s.properties.species[a].name,
                                   s.properties.species[b].name));
    // Errors keyed by the pair's names (either order) point at this item's lines.
    item.alias(fmt::format("dem.interactions[{},{}]", s.properties.species[a].name,
                           s.properties.species[b].name));
    item.alias(fmt::format("dem.interactions[{},{}]", s.properties.species[b].name,
                           s.properties.species[a].name));
    dem::Interaction in;
    in.restitution = item.required("restitution").quantity(Dimension::fraction);
    in.friction = item.required("friction").quantity(Dimension::fraction);
    in.rolling_friction = fraction(item, "rolling_friction", 0.0);
    if (const auto k = item.optional_quantity("cohesion_energy_density", Dimension::stress))
      in.cohesion_energy_density = *k;
    in.unloading_stiffness_ratio = fraction(item, "unloading_stiffness_ratio", 1.0);
    if (const auto f = item.optional_quantity("pull_off_force", Dimension::force))
      in.pull_off_force = *f;
    if (const auto g = item.optional_quantity("surface_energy", Dimension::surface_energy))
      in.surface_energy = *g;
    s.properties.interaction(a, b) = in;
    s.properties.interaction(b, a) = in;
    given[a * n + b] = given[b * n + a] = true;
  }
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = a; b < n; ++b) {
      const bool walls = s.properties.species[a].is_wall && s.properties.species[b].is_wall;
      if (!walls && !given[a * n + b])
        throw InputError(node.path(),
                         fmt::format("has no entry between [{}, {}]; every pair of "
                                     "species that can touch needs one",
                                     s.properties.species[a].name, s.properties.species[b].name));
    }
}

void walls(const YamlNode& node, const SpeciesNames& names, const std::string& case_file,
           dem::SimulationSetup& s) {
  node.allow_only({"box", "planes", "meshes"});
  const auto wall_species = [&](const YamlNode& n) {
    const std::uint32_t k = names.find(n);
    if (!s.properties.species[k].is_wall)
      throw InputError(n.path(), fmt::format("= '{}' is a particle species; a wall needs a wall "
                                             "material (wall: true)",
                                             s.properties.species[k].name));
    return k;
  };
  if (const auto b = node.optional("box")) {
    b->allow_only({"min", "max", "species"});
    const dem::Box bx{vec3(b->required("min"), Dimension::length),
                      vec3(b->required("max"), Dimension::length)};
    const std::uint32_t sp = wall_species(b->required("species"));
    const std::array<const char*, 6> names6 = {"box_x_min", "box_x_max", "box_y_min",
                                               "box_y_max", "box_z_min", "box_z_max"};
    const std::array<dem::Vec3, 6> normals = {
        {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}}};
    const std::array<dem::Vec3, 6> points = {bx.lo, bx.hi, bx.lo, bx.hi, bx.lo, bx.hi};
    for (std::size_t k = 0; k < 6; ++k)
      s.planes.push_back({names6[k], sp, points[k], normals[k]});
  }
  if (const auto list = node.optional("planes"))
    for (const auto& item : list->items(1)) {
      item.allow_only({"name", "species", "point", "normal"});
      dem::PlaneWall p;
      p.name = item.optional("name") ? item.required("name").text() : item.path();
      p.species = wall_species(item.required("species"));
      p.point = vec3(item.required("point"), Dimension::length);
      p.normal = direction(item.required("normal"));
      s.planes.push_back(p);
    }
  if (const auto list = node.optional("meshes")) {
    for (const auto& item : list->items(1)) {
      item.allow_only({"file", "part", "species", "belt_velocity", "rotation", "motion"});
      // Relative to the file the item was written in (the case file or one it includes).
      const std::filesystem::path base =
          std::filesystem::path(item.source_file().empty() ? case_file : item.source_file())
              .parent_path();
      const std::filesystem::path f(item.required("file").text());
      geometry::ImportOptions io;
      io.part = item.optional("part") ? item.required("part").text() : f.stem().string();
      const std::uint32_t sp = wall_species(item.required("species"));
      io.liner = s.properties.species[sp].name;
      const std::filesystem::path file = f.is_absolute() ? f : base / f;
      if (!std::filesystem::is_regular_file(file))
        throw InputError(item.path() + ".file", fmt::format("= '{}' does not exist (looked for {})",
                                                            f.string(), file.string()));
      dem::MeshWall w{geometry::import_mesh(file, io).mesh, sp};
      if (const auto v = item.optional("belt_velocity")) {
        const dem::Vec3 u = vec3(*v, Dimension::velocity);
        w.mesh.surface_velocity = geometry::SurfaceVelocity{{u.x, u.y, u.z}, {0, 0, 0}, {0, 0, 0}};
      }
      if (const auto r = item.optional("rotation")) {
        r->allow_only({"axis_point", "axis", "angular_velocity"});
        const dem::Vec3 p = vec3(r->required("axis_point"), Dimension::length);
        const dem::Vec3 axis = direction(r->required("axis"));
        const YamlNode rate = r->required("angular_velocity");
        const double w_rate = rate.quantity(Dimension::angular_velocity);
        if (!(std::abs(w_rate) <= dem::ranges::max_angular_velocity))
          throw InputError(rate.path(),
                           fmt::format("= {:.6g} rad/s is out of range (expected |rate| <= {:.3g} "
                                       "rad/s)",
                                       w_rate, dem::ranges::max_angular_velocity));
        geometry::SurfaceVelocity sv =
            w.mesh.surface_velocity.value_or(geometry::SurfaceVelocity{});
        sv.angular = {w_rate * axis.x, w_rate * axis.y, w_rate * axis.z};
        sv.axis_point = {p.x, p.y, p.z};
        w.mesh.surface_velocity = sv;
      }
      if (const auto m = item.optional("motion")) {
        m->allow_only({"velocity", "angular_velocity", "centre"});
        dem::MeshMotion motion;
        if (const auto v = m->optional("velocity"))
          motion.velocity = vec3(*v, Dimension::velocity);
        if (const auto a = m->optional("angular_velocity"))
          motion.angular_velocity = vec3(*a, Dimension::angular_velocity);
        if (const auto c = m->optional("centre"))
          motion.centre = vec3(*c, Dimension::length);
        w.motion = motion;
      }
      s.meshes.push_back(std::move(w));
    }
  }
}

} // namespace

std::optional<CalibratedMaterials> read_dem_calibration(const YamlNode& dem_node) {
  const auto materials = dem_node.optional("materials");
  if (!materials)
    return std::nullopt;
  const auto c = materials->optional("calibration");
  if (!c)
    return std::nullopt;
  c->allow_only({"provenance", "case", "ore", "moisture_content", "particle_diameter",
                 "coarse_graining", "all_targets_met", "targets"});
  CalibratedMaterials m;
  c->required("provenance").choice({"calibrated"});
  m.file = c->source_file();
  if (const auto v = c->optional("case"))
    m.source_case = v->text();
  m.ore = c->required("ore").text();
  if (const auto v = c->optional_quantity("moisture_content", Dimension::fraction)) {
    // A wet-basis mass fraction, as the ore samples' (design/material/characterisation.cpp).
    if (!(*v >= 0.0 && *v < 1.0))
      throw InputError(
          c->path() + ".moisture_content",
          fmt::format("= {:.6g} % is out of range (expected 0 % to below 100 %)", 100.0 * *v));
    m.moisture_content = *v;
  }
  m.particle_diameter = c->required("particle_diameter").quantity(Dimension::length);
  if (!(m.particle_diameter >= 2.0 * dem::ranges::min_radius &&
        m.particle_diameter <= 2.0 * dem::ranges::max_radius))
    throw InputError(c->path() + ".particle_diameter",
                     fmt::format("= {:.6g} mm is out of range (expected {:g} to {:g} mm)",
                                 1e3 * m.particle_diameter, 2e3 * dem::ranges::min_radius,
                                 2e3 * dem::ranges::max_radius));
  if (const auto r = c->optional("coarse_graining"))
    m.rule = dem::parse_coarse_grain_rule(r->choice({"cohesive_stress", "bond_number"}), r->path());
  m.all_targets_met = flag(*c, "all_targets_met", false);
  if (const auto t = c->optional("targets"))
    for (const auto& item : t->items()) {
      item.allow_only({"name", "measured", "achieved", "tolerance", "status"});
      // Kept as written for the report, but checked as the quantities chute calibrate wrote, by
      // the unit of the measured value: an angle (wall friction, the shear cell's secant
      // angles), a bulk density (the shear cell's), a plain number (the draw-down's Beverloo
      // coefficient, written "-") or a retained mass per area.
      const std::string name = item.required("name").text();
      const std::string measured = item.required("measured").text();
      const auto ends_with = [&measured](std::string_view unit) {
        return measured.size() >= unit.size() &&
               measured.compare(measured.size() - unit.size(), unit.size(), unit) == 0;
      };
      const Dimension d = ends_with("deg") || ends_with("rad") ? Dimension::angle
                          : ends_with("kg/m^3")                ? Dimension::density
                          : ends_with(" -")                    ? Dimension::fraction
                                                               : Dimension::areal_density;
      // 90 deg; 20 t/m^3, denser than any ore; a Beverloo coefficient of 10 (published 0.5 to
      // 1.1); 1 t/m^2 of ore on a plate.
      const double upper = d == Dimension::angle      ? 0.5 * std::numbers::pi
                           : d == Dimension::density  ? 2e4
                           : d == Dimension::fraction ? 10.0
                                                      : 1e3;
      const double display = d == Dimension::angle ? 180.0 / std::numbers::pi : 1.0;
      const char* unit = d == Dimension::angle      ? "deg"
                         : d == Dimension::density  ? "kg/m^3"
                         : d == Dimension::fraction ? "-"
                                                    : "kg/m^2";
      for (const char* key : {"measured", "achieved", "tolerance"}) {
        const double v = item.required(key).quantity(d);
        const bool positive = std::string_view(key) == "tolerance";
        if (!((positive ? v > 0.0 : v >= 0.0) && v <= upper))
          throw InputError(item.path() + "." + key,
                           fmt::format("= {:.6g} {} is out of range (expected {} to {:g} {})",
                                       v * display, unit, positive ? "> 0" : "0", upper * display,
                                       unit));
      }
      item.required("status").choice({"met", "not met", "out of reach"});
      m.targets.push_back({name, item.required("measured").text(), item.required("achieved").text(),
                           item.required("tolerance").text(), item.required("status").text()});
    }
  return m;
}

std::vector<dem::SizeClass> read_size_classes(const YamlNode& node) {
  return sizes(node);
}

dem::SimulationSetup read_dem_section(const YamlNode& node, const std::string& case_file) {
  node.allow_only({"end_time", "time_step", "rayleigh_fraction", "skin", "gravity", "seed",
                   "domain", "materials", "contact", "species", "interactions", "liquid_bridge",
                   "eepa", "insert", "streams", "walls", "output"});
  // The materials and the contact law: in the section, or in its `materials` map (a file of
  // their own through {include: FILE}, as chute calibrate writes one), not both.
  const std::optional<YamlNode> materials_map = node.optional("materials");
  if (materials_map) {
    materials_map->allow_only(
        {"calibration", "contact", "species", "interactions", "liquid_bridge", "eepa"});
    for (const char* k : {"contact", "species", "interactions", "liquid_bridge", "eepa"})
      if (node.has(k))
        throw InputError(node.path() + "." + k,
                         "is given together with dem.materials; give the materials in one place");
  }
  const YamlNode& mat = materials_map ? *materials_map : node;
  dem::SimulationSetup s;
  // end_time and domain are required by `chute simulate`; `chute verify` sets both itself.
  if (const auto t = node.optional_quantity("end_time", Dimension::time)) {
    if (!(*t > 0.0))
      throw InputError(node.path() + ".end_time",
                       fmt::format("= {} s is out of range (expected > 0 s)", *t));
    s.end_time = *t;
  }
  if (const auto dt = node.optional_quantity("time_step", Dimension::time))
    s.time_step = *dt;
  s.rayleigh_fraction = fraction(node, "rayleigh_fraction", 0.2);
  if (const auto k = node.optional_quantity("skin", Dimension::length))
    s.skin = *k;
  if (const auto g = node.optional("gravity"))
    s.gravity = vec3(*g, Dimension::acceleration);
  if (const auto seed = node.optional("seed")) {
    const double v = seed->number();
    if (!(v >= 0.0 && v < 9.0e15 && std::floor(v) == v))
      throw InputError(seed->path(), fmt::format("= {} is not a whole number >= 0", v));
    s.seed = static_cast<std::uint64_t>(v);
  }
  if (const auto d = node.optional("domain")) {
    d->allow_only({"min", "max", "periodic"});
    s.domain = {vec3(d->required("min"), Dimension::length),
                vec3(d->required("max"), Dimension::length)};
    if (const auto axes = d->optional("periodic"))
      s.periodic = periodic_axes(*axes);
  }

  SpeciesNames names;
  for (const auto& item : mat.required("species").items(1)) {
    s.properties.species.push_back(material(item));
    names.add(s.properties.species.back().name, item.path() + ".name");
  }
  if (const auto c = mat.optional("contact"))
    contact_section(*c, s);
  interactions(mat.required("interactions"), names, s);
  if (const auto l = mat.optional("liquid_bridge")) {
    l->allow_only({"surface_tension", "viscosity", "min_separation_ratio", "max_separation_ratio"});
    if (const auto v = l->optional_quantity("surface_tension", Dimension::surface_energy))
      s.properties.liquid.surface_tension = *v;
    if (const auto v = l->optional_quantity("viscosity", Dimension::viscosity))
      s.properties.liquid.viscosity = *v;
    s.properties.liquid.min_separation_ratio =
        fraction(*l, "min_separation_ratio", s.properties.liquid.min_separation_ratio);
    s.properties.liquid.max_separation_ratio =
        fraction(*l, "max_separation_ratio", s.properties.liquid.max_separation_ratio);
  }
  if (const auto e = mat.optional("eepa")) {
    e->allow_only({"overlap_exponent", "adhesion_exponent"});
    s.properties.eepa.overlap = fraction(*e, "overlap_exponent", s.properties.eepa.overlap);
    s.properties.eepa.adhesion = fraction(*e, "adhesion_exponent", s.properties.eepa.adhesion);
  }
  const auto particle_species = [&](const YamlNode& n) {
    const std::uint32_t k = names.find(n);
    if (s.properties.species[k].is_wall)
      throw InputError(n.path(), fmt::format("= '{}' is a wall material; insert a particle "
                                             "species",
                                             s.properties.species[k].name));
    return k;
  };
  if (const auto list = node.optional("insert"))
    for (const auto& item : list->items(1)) {
      item.allow_only({"species", "sizes", "region", "count", "velocity"});
      dem::PackInsertion p;
      p.species = particle_species(item.required("species"));
      p.sizes = sizes(item.required("sizes"));
      p.region = box(item.required("region"));
      const double count = item.required("count").number();
      if (!(count >= 1.0 && count <= 1e9 && std::floor(count) == count))
        throw InputError(
            item.path() + ".count",
            fmt::format("= {} is out of range (expected a whole number 1 ... 1e9)", count));
      p.count = static_cast<std::uint64_t>(count);
      if (const auto v = item.optional("velocity"))
        p.velocity = vec3(*v, Dimension::velocity);
      s.packs.push_back(p);
    }
  if (const auto list = node.optional("streams"))
    for (const auto& item : list->items(1)) {
      item.allow_only({"species", "sizes", "centre", "half_u", "half_v", "mass_flow_rate",
                       "velocity", "start_time", "end_time", "packing"});
      dem::StreamInsertion st;
      if (const auto p = item.optional("packing"))
        st.packing = p->choice({"random", "lattice"}) == "lattice" ? dem::StreamPacking::lattice
                                                                   : dem::StreamPacking::random;
      st.species = particle_species(item.required("species"));
      st.sizes = sizes(item.required("sizes"));
      st.centre = vec3(item.required("centre"), Dimension::length);
      st.half_u = vec3(item.required("half_u"), Dimension::length);
      st.half_v = vec3(item.required("half_v"), Dimension::length);
      st.mass_flow_rate = item.required("mass_flow_rate").quantity(Dimension::mass_flow);
      st.velocity = vec3(item.required("velocity"), Dimension::velocity);
      if (const auto t = item.optional_quantity("start_time", Dimension::time))
        st.start_time = *t;
      if (const auto t = item.optional_quantity("end_time", Dimension::time))
        st.end_time = *t;
      s.streams.push_back(st);
    }
  if (const auto w = node.optional("walls"))
    walls(*w, names, case_file, s);
  if (const auto o = node.optional("output")) {
    o->allow_only({"vtk_interval", "series_interval", "progress_interval", "checkpoint_interval"});
    if (const auto v = o->optional_quantity("vtk_interval", Dimension::time)) {
      // A negative interval would silently write no snapshot at all.
      if (!(*v >= 0.0))
        throw InputError("dem.output.vtk_interval",
                         fmt::format("= {} s is out of range (expected >= 0 s; 0 or left out for "
                                     "no particle snapshots)",
                                     *v));
      s.output.vtk_interval = *v;
    }
    // Zero or negative intervals would silently fall back to every 100 steps (series) or print
    // progress at every step.
    if (const auto v = o->optional_quantity("series_interval", Dimension::time)) {
      if (!(*v > 0.0))
        throw InputError("dem.output.series_interval",
                         fmt::format("= {} s is out of range (expected > 0 s; leave it out for a "
                                     "row every 100 steps)",
                                     *v));
      s.output.series_interval = *v;
    }
    if (const auto v = o->optional_quantity("progress_interval", Dimension::time)) {
      if (!(*v > 0.0))
        throw InputError("dem.output.progress_interval",
                         fmt::format("= {} s is out of range (expected > 0 s of wall-clock time; "
                                     "leave it out for 2 s)",
                                     *v));
      s.output.progress_interval = *v;
    }
    if (const auto v = o->optional_quantity("checkpoint_interval", Dimension::time)) {
      if (!(*v > 0.0))
        throw InputError("dem.output.checkpoint_interval",
                         fmt::format("= {} s is out of range (expected > 0 s; leave it out for no "
                                     "checkpoints)",
                                     *v));
      s.output.checkpoint_interval = *v;
    }
  }
  // The materials and interactions are checked as they are read, for every command: `chute
  // design` and `chute trajectory` do not run the DEM, but a case they accept should be one
  // `chute simulate` and `chute verify` accept (a negative restitution passed `design`).
  dem::validate(s.properties, s.model);
  return s;
}

} // namespace chute::app
