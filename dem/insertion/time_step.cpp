#include "dem/insertion/time_step.h"

#include "core/errors.h"
#include "dem/contact/normal/eepa.h"
#include "dem/insertion/size_distribution.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

namespace chute::dem {
namespace {

/// (15/16)^{2/5} · 2 ∫_0^1 dx / √(1 − x^{5/2}) = (15/16)^{2/5} · 2√π Γ(7/5)/Γ(9/10).
constexpr double hertz_time_constant = 2.8682656991953;

struct SizedSpecies {
  std::uint32_t species;
  double radius;
};

std::string material_key(const Material& m, std::size_t index) {
  return m.name.empty() ? fmt::format("dem.species[{}]", index)
                        : fmt::format("dem.species[{}]", m.name);
}

void check_material(const Material& m, std::size_t index, bool needs_density) {
  const std::string key = material_key(m, index);
  if (!(std::isfinite(m.youngs_modulus) && m.youngs_modulus > 0.0))
    throw InputError(
        key + ".youngs_modulus",
        fmt::format("= {:.6g} Pa is out of range (expected finite and > 0 Pa)", m.youngs_modulus));
  if (!(std::isfinite(m.poisson_ratio) && m.poisson_ratio > -1.0 && m.poisson_ratio < 0.5))
    throw InputError(
        key + ".poisson_ratio",
        fmt::format("= {:.6g} is out of range (expected -1 < nu < 0.5)", m.poisson_ratio));
  if (needs_density && !(std::isfinite(m.density) && m.density > 0.0))
    throw InputError(
        key + ".density",
        fmt::format("= {:.6g} kg/m^3 is out of range (expected finite and > 0 kg/m^3)", m.density));
}

std::uint32_t checked_species(std::uint32_t s, std::size_t count, const std::string& key) {
  if (s >= count)
    throw InputError(key,
                     fmt::format("= {} is out of range (expected a species index < {})", s, count));
  return s;
}

double effective_modulus(const Material& a, const Material& b) {
  return 1.0 / ((1.0 - a.poisson_ratio * a.poisson_ratio) / a.youngs_modulus +
                (1.0 - b.poisson_ratio * b.poisson_ratio) / b.youngs_modulus);
}

} // namespace

double rayleigh_time(double R, double density, double E, double nu) {
  CHUTE_REQUIRE(R > 0.0 && density > 0.0 && E > 0.0 && nu > -1.0 && nu < 0.5,
                "Rayleigh time of a valid sphere");
  const double G = E / (2.0 * (1.0 + nu));
  return std::numbers::pi * R * std::sqrt(density / G) / (0.1631 * nu + 0.8766);
}

double hertz_contact_time(double m_star, double R_star, double E_star, double v) {
  CHUTE_REQUIRE(m_star > 0.0 && R_star > 0.0 && E_star > 0.0 && v > 0.0,
                "Hertz contact time of a valid contact");
  return hertz_time_constant * std::pow(m_star * m_star / (R_star * E_star * E_star * v), 0.2);
}

double expected_max_speed(const SimulationSetup& s) {
  // The fastest source of speed: an insertion, or a wall's surface (a belt, a turning pulley, a
  // moving mesh) at its farthest vertex from the axis.
  double source = 0.0;
  for (const auto& pk : s.packs)
    source = std::max(source, norm(pk.velocity));
  for (const auto& st : s.streams)
    source = std::max(source, norm(st.velocity));
  const auto reach = [](const auto& mesh, const std::array<double, 3>& axis_point) {
    double r = 0.0;
    for (const auto& p : mesh.vertices)
      r = std::max(r, std::hypot(p[0] - axis_point[0], p[1] - axis_point[1], p[2] - axis_point[2]));
    return r;
  };
  for (const auto& m : s.meshes) {
    if (m.mesh.surface_velocity) {
      const auto& sv = *m.mesh.surface_velocity;
      source = std::max(source, std::hypot(sv.linear[0], sv.linear[1], sv.linear[2]) +
                                    std::hypot(sv.angular[0], sv.angular[1], sv.angular[2]) *
                                        reach(m.mesh, sv.axis_point));
    }
    if (m.motion) {
      const std::array<double, 3> centre{m.motion->centre.x, m.motion->centre.y,
                                         m.motion->centre.z};
      source = std::max(source, norm(m.motion->velocity) +
                                    norm(m.motion->angular_velocity) * reach(m.mesh, centre));
    }
  }
  // Energy: no particle falls farther than the domain's extent along gravity, so none moves
  // faster than its source speed plus that fall, sqrt(v^2 + 2 g h).
  const double g = norm(s.gravity);
  const Vec3 span = s.domain.hi - s.domain.lo;
  const double drop = g > 0.0 ? (std::abs(span.x * s.gravity.x) + std::abs(span.y * s.gravity.y) +
                                 std::abs(span.z * s.gravity.z)) /
                                    g
                              : 0.0;
  return std::sqrt(source * source + 2.0 * g * drop);
}

TimeStepReport choose_time_step(const SimulationSetup& setup, double expected_max_speed) {
  CHUTE_REQUIRE(std::isfinite(expected_max_speed) && expected_max_speed > 0.0,
                "expected speed finite and > 0");
  if (!(std::isfinite(setup.time_step) && setup.time_step >= 0.0))
    throw InputError("dem.time_step",
                     fmt::format("= {:.6g} s is out of range (expected finite and >= 0 s, 0 = "
                                 "from the Rayleigh time)",
                                 setup.time_step));
  if (!(setup.rayleigh_fraction > 0.0 && setup.rayleigh_fraction <= max_fraction_of_rayleigh))
    throw InputError("dem.rayleigh_fraction",
                     fmt::format("= {:.6g} is out of range (expected 0 < fraction <= {:.2g})",
                                 setup.rayleigh_fraction, max_fraction_of_rayleigh));
  if (!(std::isfinite(setup.skin) && setup.skin >= 0.0))
    throw InputError("dem.skin", fmt::format("= {:.6g} m is out of range (expected finite and >= "
                                             "0 m, 0 = 0.2 of the smallest diameter)",
                                             setup.skin));

  const std::vector<Material>& materials = setup.properties.species;
  const std::size_t n_species = materials.size();

  // Every (species, radius) class that is inserted, and every wall species.
  std::vector<SizedSpecies> classes;
  const auto add_insertion = [&](std::uint32_t species, const std::vector<SizeClass>& sizes,
                                 const std::string& key) {
    const std::uint32_t s = checked_species(species, n_species, key + ".species");
    if (materials[s].is_wall)
      throw InputError(key + ".species",
                       fmt::format("= {} names the wall material '{}' (expected a particle "
                                   "species)",
                                   s, materials[s].name));
    check_material(materials[s], s, true);
    const SizeSampler sampler(sizes, key + ".sizes");
    for (std::size_t k = 0; k < sampler.class_count(); ++k)
      classes.push_back({s, sampler.radius(k)});
  };
  for (std::size_t i = 0; i < setup.packs.size(); ++i)
    add_insertion(setup.packs[i].species, setup.packs[i].sizes, fmt::format("dem.insert[{}]", i));
  for (std::size_t i = 0; i < setup.streams.size(); ++i)
    add_insertion(setup.streams[i].species, setup.streams[i].sizes,
                  fmt::format("dem.streams[{}]", i));
  if (classes.empty())
    throw InputError("dem.insert", "and dem.streams are both empty (expected at least one "
                                   "insertion; the time step is sized from the particles)");

  std::vector<std::uint32_t> walls;
  const auto add_wall = [&](std::uint32_t species, const std::string& key) {
    const std::uint32_t s = checked_species(species, n_species, key);
    check_material(materials[s], s, false);
    if (std::find(walls.begin(), walls.end(), s) == walls.end())
      walls.push_back(s);
  };
  for (std::size_t i = 0; i < setup.planes.size(); ++i)
    add_wall(setup.planes[i].species, fmt::format("dem.planes[{}].species", i));
  for (std::size_t i = 0; i < setup.meshes.size(); ++i)
    add_wall(setup.meshes[i].species, fmt::format("dem.meshes[{}].species", i));

  TimeStepReport report;
  const double v = expected_max_speed;
  report.rayleigh_time = std::numeric_limits<double>::infinity();
  report.hertz_time = std::numeric_limits<double>::infinity();
  report.damping_time = std::numeric_limits<double>::infinity();
  const bool eepa = setup.model.normal == NormalModel::eepa;
  const auto damping = [&](std::uint32_t a, std::uint32_t b, double m_star, double R_star) {
    if (eepa)
      report.damping_time =
          std::min(report.damping_time,
                   Eepa::damping_time(Eepa::mix(setup.properties, a, b), m_star, R_star));
  };
  double smallest_radius = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < classes.size(); ++i) {
    const Material& a = materials[classes[i].species];
    const double Ra = classes[i].radius;
    const double ma = a.density * sphere_volume(Ra);
    smallest_radius = std::min(smallest_radius, Ra);
    report.rayleigh_time = std::min(
        report.rayleigh_time, rayleigh_time(Ra, a.density, a.youngs_modulus, a.poisson_ratio));
    for (std::size_t j = i; j < classes.size(); ++j) {
      const Material& b = materials[classes[j].species];
      const double Rb = classes[j].radius;
      const double mb = b.density * sphere_volume(Rb);
      report.hertz_time =
          std::min(report.hertz_time, hertz_contact_time(ma * mb / (ma + mb), Ra * Rb / (Ra + Rb),
                                                         effective_modulus(a, b), v));
      damping(classes[i].species, classes[j].species, ma * mb / (ma + mb), Ra * Rb / (Ra + Rb));
    }
    for (const std::uint32_t w : walls) {
      report.hertz_time = std::min(
          report.hertz_time, hertz_contact_time(ma, Ra, effective_modulus(a, materials[w]), v));
      damping(classes[i].species, w, ma, Ra);
    }
  }

  const double rayleigh_limit = max_fraction_of_rayleigh * report.rayleigh_time;
  const double hertz_limit = max_fraction_of_hertz * report.hertz_time;
  const double damping_limit = max_fraction_of_damping * report.damping_time;
  if (setup.time_step > 0.0) {
    report.time_step = setup.time_step;
    // A given step above a bound names the bound, its time and the largest step allowed.
    const auto refuse_above = [&](double limit, double fraction, const std::string& bound,
                                  const char* time_name, double time) {
      if (setup.time_step > limit)
        throw InputError("dem.time_step",
                         fmt::format("= {:.6g} s exceeds {:.2g} of {} ({} {:.6g} s, allowed <= "
                                     "{:.6g} s)",
                                     setup.time_step, fraction, bound, time_name, time, limit));
    };
    refuse_above(rayleigh_limit, max_fraction_of_rayleigh,
                 "the Rayleigh time of the smallest particle", "Rayleigh time",
                 report.rayleigh_time);
    refuse_above(hertz_limit, max_fraction_of_hertz,
                 fmt::format("the shortest Hertz contact time at {:.6g} m/s, walls included", v),
                 "Hertz time", report.hertz_time);
    refuse_above(damping_limit, max_fraction_of_damping,
                 "the shortest EEPA dashpot time m*/gamma_n", "dashpot time", report.damping_time);
  } else {
    report.time_step = setup.rayleigh_fraction * report.rayleigh_time;
    if (report.time_step > hertz_limit) {
      report.warnings.push_back(fmt::format(
          "time step {:.6g} s = {:.2g} of the shortest Hertz contact time at {:.6g} m/s, below "
          "dem.rayleigh_fraction = {:.6g} of the Rayleigh time ({:.6g} s would exceed it)",
          hertz_limit, max_fraction_of_hertz, v, setup.rayleigh_fraction, report.time_step));
      report.time_step = hertz_limit;
    }
    if (report.time_step > damping_limit) {
      report.warnings.push_back(fmt::format(
          "time step {:.6g} s = {:.2g} of the shortest EEPA dashpot time m*/gamma_n ({:.6g} s), "
          "below the Rayleigh and Hertz bounds ({:.6g} s would exceed it)",
          damping_limit, max_fraction_of_damping, report.damping_time, report.time_step));
      report.time_step = damping_limit;
    }
  }
  report.fraction_of_rayleigh = report.time_step / report.rayleigh_time;

  const double skin = setup.skin > 0.0 ? setup.skin : 0.2 * 2.0 * smallest_radius;
  report.skin_steps = skin / (v * report.time_step);
  if (report.skin_steps < min_skin_steps)
    report.warnings.push_back(fmt::format(
        "a particle at {:.6g} m/s crosses the Verlet skin {:.6g} m in {:.3g} steps (fewer than "
        "{:.0f}): the neighbour list will be rebuilt almost every step; raise dem.skin",
        v, skin, report.skin_steps, min_skin_steps));
  return report;
}

} // namespace chute::dem
