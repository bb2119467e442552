#include "dem/rigs/rig_common.h"

#include "core/errors.h"
#include "dem/contact/checks.h"
#include "dem/contact/registry.h"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <span>

namespace chute::dem::rigs {

namespace {

void fail(double value, const std::string& key, const char* unit, const std::string& expected) {
  throw InputError(key, fmt::format("= {:g}{}{} is out of range (expected {})", value,
                                    *unit != '\0' ? " " : "", unit, expected));
}

void validate_material(const Material& m, const std::string& key, bool wall) {
  require_positive(m.youngs_modulus, key + ".youngs_modulus", "Pa");
  require_in_range(m.poisson_ratio, 0.0, 0.5, key + ".poisson_ratio", "");
  if (!wall)
    require_positive(m.density, key + ".density", "kg/m^3");
}

void validate_interaction(const Interaction& in, const std::string& key) {
  if (!(in.restitution > 0.05 && in.restitution <= 1.0))
    fail(in.restitution, key + ".restitution", "", "0.05 < e <= 1");
  require_non_negative(in.friction, key + ".friction", "");
  require_non_negative(in.rolling_friction, key + ".rolling_friction", "");
  require_non_negative(in.cohesion_energy_density, key + ".cohesion_energy_density", "J/m^3");
}

} // namespace

void require_positive(double value, const std::string& key, const char* unit) {
  if (!(std::isfinite(value) && value > 0.0))
    fail(value, key, unit, "> 0");
}

void require_non_negative(double value, const std::string& key, const char* unit) {
  if (!(std::isfinite(value) && value >= 0.0))
    fail(value, key, unit, ">= 0");
}

void require_in_range(double value, double lo, double hi, const std::string& key,
                      const char* unit) {
  if (!(std::isfinite(value) && value >= lo && value <= hi))
    fail(value, key, unit, fmt::format("{:g} to {:g}", lo, hi));
}

void RigMaterials::validate(const std::string& key) const {
  validate_material(particle, key + ".particle", false);
  validate_material(wall, key + ".wall", true);
  validate_interaction(particle_particle, key + ".particle_particle");
  validate_interaction(particle_wall, key + ".particle_wall");
  if (moves_liquid(model)) {
    require_in_range(particle.liquid_content, 0.0, 1.0, key + ".particle.liquid_content", "");
    contact_checks::contact_angle(particle.contact_angle, key + ".particle.contact_angle");
    require_non_negative(liquid.surface_tension, key + ".liquid.surface_tension", "N/m");
    require_non_negative(liquid.viscosity, key + ".liquid.viscosity", "Pa s");
  }
}

RigMaterials materials_of(const SimulationSetup& s, std::size_t particle, std::size_t wall) {
  const ContactProperties& p = s.properties;
  CHUTE_REQUIRE(particle < p.species.size() && wall < p.species.size(),
                "materials_of: species index out of range");
  RigMaterials m;
  m.particle = p.species[particle];
  m.wall = p.species[wall];
  m.wall.is_wall = true;
  m.particle_particle = p.interaction(particle, particle);
  m.particle_wall = p.interaction(particle, wall);
  m.model = s.model;
  m.liquid = p.liquid;
  m.eepa = p.eepa;
  m.options = p.options;
  return m;
}

ContactProperties RigMaterials::properties() const {
  ContactProperties p;
  Material part = particle;
  part.is_wall = false;
  if (part.name.empty())
    part.name = "particle";
  Material liner = wall;
  liner.is_wall = true;
  liner.density = 0.0;
  if (liner.name.empty())
    liner.name = "wall";
  p.species = {part, liner};
  // Row-major 2 x 2; the wall-wall entry is never used.
  p.interactions = {particle_particle, particle_wall, particle_wall, particle_wall};
  p.liquid = liquid;
  p.eepa = eepa;
  p.options = options;
  return p;
}

geometry::TriMesh flat_coupon(double half, int n, const std::string& part) {
  geometry::TriMesh m;
  m.part = part;
  m.liner = "wall";
  const double h = 2.0 * half / n;
  const auto vid = [n](int i, int k) { return static_cast<std::uint32_t>(i * (n + 1) + k); };
  for (int i = 0; i <= n; ++i)
    for (int k = 0; k <= n; ++k)
      m.vertices.push_back({-half + i * h, 0.0, -half + k * h});
  const auto on_border = [n](int i, int k) { return i == 0 || k == 0 || i == n || k == n; };
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < n; ++k) {
      // Counter-clockwise seen from +y: (x, z) -> (x, z+h) -> (x+h, z) has normal +y.
      const std::array<std::array<int, 2>, 3> t1{{{i, k}, {i, k + 1}, {i + 1, k}}};
      const std::array<std::array<int, 2>, 3> t2{{{i + 1, k}, {i, k + 1}, {i + 1, k + 1}}};
      for (const auto& t : {t1, t2}) {
        m.triangles.push_back(
            {vid(t[0][0], t[0][1]), vid(t[1][0], t[1][1]), vid(t[2][0], t[2][1])});
        m.normals.push_back({0.0, 1.0, 0.0});
        geometry::TriangleFlags f{{false, false, false}, {false, false, false}};
        for (std::size_t e = 0; e < 3; ++e) {
          const auto& a = t[e];
          const auto& b = t[(e + 1) % 3];
          // An edge lies on the border when both ends lie on the same border line.
          f.edge[e] = (a[0] == b[0] && (a[0] == 0 || a[0] == n)) ||
                      (a[1] == b[1] && (a[1] == 0 || a[1] == n));
          f.corner[e] = on_border(a[0], a[1]);
        }
        m.flags.push_back(f);
      }
    }
  return m;
}

Vec3 tilted_gravity(double g, double angle) {
  return {g * std::sin(angle), -g * std::cos(angle), 0.0};
}

void require_particle_count(std::uint64_t count, const std::string& key) {
  if (count < 1 || count > 100000)
    throw InputError(key, fmt::format("= {} is out of range (expected 1 to 100000)", count));
}

LineFit fit_line(std::span<const double> x, std::span<const double> y) {
  LineFit f;
  f.n = x.size();
  double sx = 0.0, sy = 0.0, sxx = 0.0, sxy = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sx += x[i];
    sy += y[i];
    sxx += x[i] * x[i];
    sxy += x[i] * y[i];
  }
  const auto n = static_cast<double>(f.n);
  const double det = n * sxx - sx * sx;
  if (f.n < 2 || !(det > 0.0))
    return f;
  f.slope = (n * sxy - sx * sy) / det;
  const double intercept = (sy - f.slope * sx) / n;
  double ss_res = 0.0, ss_tot = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double e = y[i] - (intercept + f.slope * x[i]);
    ss_res += e * e;
    ss_tot += (y[i] - sy / n) * (y[i] - sy / n);
  }
  f.r2 = ss_tot > 0.0 ? 1.0 - ss_res / ss_tot : 0.0;
  return f;
}

} // namespace chute::dem::rigs
