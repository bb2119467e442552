#include "tests/dem/insertion/helpers.h"

#include "dem/insertion/size_distribution.h"
#include "dem/insertion/time_step.h"

#include <doctest/doctest.h>

#include <cmath>
#include <string>
#include <vector>

using namespace chute::dem;
using chute::dem::testing::contains;
using chute::dem::testing::error_key;
using chute::dem::testing::input_error;

namespace {

/// |value − quoted| within half a unit of the quoted value's last digit (`half_unit`).
void check_quoted(double value, double quoted, double half_unit) {
  CAPTURE(value);
  CAPTURE(quoted);
  CHECK(std::abs(value - quoted) <= half_unit);
}

struct Mat {
  double E, nu, rho;
};

// Chung & Ooi 2011 test materials (docs/dem/solver.md, Verification).
constexpr Mat glass{4.8e10, 0.20, 2800}, limestone{2.0e10, 0.25, 2500};
constexpr Mat al_alloy{7.0e10, 0.30, 2699}, mg_alloy{4.0e10, 0.35, 1800};
constexpr Mat al_oxide{3.8e11, 0.23, 4000}, cast_iron{1.0e11, 0.25, 7000};
constexpr Mat al_alloy4{7.0e10, 0.33, 2700}, steel{2.08e11, 0.30, 7850};
constexpr Mat polyethylene{1.0e9, 0.40, 1400}, nylon{2.5e9, 0.40, 1000};
constexpr Mat copper{1.2e11, 0.35, 8900};

double mass(const Mat& m, double R) {
  return m.rho * sphere_volume(R);
}
/// E' = E / (1 − ν²): the effective modulus against a rigid plane; two equal spheres have E'/2.
double plane_modulus(const Mat& m) {
  return m.E / (1.0 - m.nu * m.nu);
}

Material material(const std::string& name, const Mat& m, bool wall = false) {
  Material out;
  out.name = name;
  out.youngs_modulus = m.E;
  out.poisson_ratio = m.nu;
  out.density = wall ? 0.0 : m.rho;
  out.is_wall = wall;
  return out;
}

/// A run with one particle species and a pack of the given radii (equal mass fractions).
SimulationSetup one_species(const Mat& m, const std::vector<double>& radii) {
  SimulationSetup s;
  s.properties.species = {material("ore", m)};
  s.properties.interactions.resize(1);
  PackInsertion p;
  for (const double R : radii)
    p.sizes.push_back({R, 1.0 / static_cast<double>(radii.size())});
  p.count = 10;
  s.packs.push_back(p);
  return s;
}

} // namespace

TEST_SUITE("dem.insertion.time_step") {

  TEST_CASE("Rayleigh times of the Chung & Ooi materials") {
    check_quoted(rayleigh_time(0.01, glass.rho, glass.E, glass.nu), 12.9e-6, 0.05e-6);
    check_quoted(rayleigh_time(0.01, limestone.rho, limestone.E, limestone.nu), 19.1e-6, 0.05e-6);
    // "Al alloy (R = 0.1) 108 µs" is the ν = 0.33 alloy of tests 4 and 6-8 at R = 0.1 m.
    check_quoted(rayleigh_time(0.1, al_alloy4.rho, al_alloy4.E, al_alloy4.nu), 108e-6, 0.5e-6);
    check_quoted(rayleigh_time(0.1, mg_alloy.rho, mg_alloy.E, mg_alloy.nu), 117e-6, 0.5e-6);
    check_quoted(rayleigh_time(2.5e-3, al_oxide.rho, al_oxide.E, al_oxide.nu), 1.38e-6, 0.005e-6);
    check_quoted(rayleigh_time(2.5e-3, cast_iron.rho, cast_iron.E, cast_iron.nu), 3.58e-6,
                 0.005e-6);
    check_quoted(rayleigh_time(2.5e-3, al_alloy4.rho, al_alloy4.E, al_alloy4.nu), 2.70e-6,
                 0.005e-6);
    check_quoted(rayleigh_time(1e-5, steel.rho, steel.E, steel.nu), 10.6e-9, 0.05e-9);
    check_quoted(rayleigh_time(1e-5, polyethylene.rho, polyethylene.E, polyethylene.nu), 66e-9,
                 0.5e-9);
    check_quoted(rayleigh_time(0.1, nylon.rho, nylon.E, nylon.nu), 353e-6, 0.5e-6);
    check_quoted(rayleigh_time(0.1, copper.rho, copper.E, copper.nu), 151e-6, 0.5e-6);
  }

  TEST_CASE("Rayleigh times of the iron-ore examples") {
    // R = 2.5 mm, ρ = 4000 kg/m³, ν = 0.25.
    check_quoted(rayleigh_time(2.5e-3, 4000, 5e6, 0.25), 383e-6, 0.5e-6);
    check_quoted(rayleigh_time(2.5e-3, 4000, 5e7, 0.25), 121e-6, 0.5e-6);
    check_quoted(rayleigh_time(2.5e-3, 4000, 1e8, 0.25), 86e-6, 0.5e-6);
  }

  TEST_CASE("Hertz contact times of Chung & Ooi tests 1-3") {
    // Test 1: two equal spheres R = 10 mm at v0 = 20 m/s: m* = m/2, R* = R/2, E* = E'/2.
    const double R1 = 0.01;
    check_quoted(hertz_contact_time(mass(glass, R1) / 2, R1 / 2, plane_modulus(glass) / 2, 20.0),
                 40.3e-6, 0.05e-6);
    check_quoted(
        hertz_contact_time(mass(limestone, R1) / 2, R1 / 2, plane_modulus(limestone) / 2, 20.0),
        54.2e-6, 0.05e-6);
    // Test 2: R = 0.1 m on a rigid plane at 0.2 m/s: m* = m, R* = R, E* = E'.
    check_quoted(hertz_contact_time(mass(al_alloy, 0.1), 0.1, plane_modulus(al_alloy), 0.2),
                 0.732e-3, 0.0005e-3);
    check_quoted(hertz_contact_time(mass(mg_alloy, 0.1), 0.1, plane_modulus(mg_alloy), 0.2),
                 0.767e-3, 0.0005e-3);
    // Test 3: R = 2.5 mm on a rigid plane at 3.9 m/s.
    check_quoted(hertz_contact_time(mass(al_oxide, 2.5e-3), 2.5e-3, plane_modulus(al_oxide), 3.9),
                 6.10e-6, 0.005e-6);
    check_quoted(hertz_contact_time(mass(cast_iron, 2.5e-3), 2.5e-3, plane_modulus(cast_iron), 3.9),
                 12.97e-6, 0.005e-6);
  }

  TEST_CASE("Hertz contact times of the iron-ore examples") {
    // Equal spheres R = 2.5 mm, ρ = 4000, ν = 0.25 at 5 m/s relative speed.
    const Mat soft{5e6, 0.25, 4000}, mid{5e7, 0.25, 4000}, stiff{1e8, 0.25, 4000};
    const double R = 2.5e-3;
    const auto pair = [&](const Mat& m) {
      return hertz_contact_time(mass(m, R) / 2, R / 2, plane_modulus(m) / 2, 5.0);
    };
    check_quoted(pair(soft), 595e-6, 0.5e-6);
    check_quoted(pair(mid), 237e-6, 0.5e-6);
    check_quoted(pair(stiff), 180e-6, 0.5e-6);
  }

  TEST_CASE("the Hertz time constant matches a numerical impact") {
    // RK4 for m* δ'' = −(4/3) E* √R* δ^{3/2} from δ = 0, δ' = v until δ returns to 0.
    const double m = 0.0117, R = 5e-3, E = 2.5e10, v = 20.0;
    const double k = 4.0 / 3.0 * E * std::sqrt(R) / m;
    const auto acc = [&](double d) { return d > 0.0 ? -k * std::pow(d, 1.5) : 0.0; };
    const double t_ref = hertz_contact_time(m, R, E, v);
    const double h = t_ref / 200000.0;
    double d = 0.0, u = v, t = 0.0;
    while (true) {
      const double k1d = u, k1u = acc(d);
      const double k2d = u + 0.5 * h * k1u, k2u = acc(d + 0.5 * h * k1d);
      const double k3d = u + 0.5 * h * k2u, k3u = acc(d + 0.5 * h * k2d);
      const double k4d = u + h * k3u, k4u = acc(d + h * k3d);
      const double d_new = d + h / 6.0 * (k1d + 2 * k2d + 2 * k3d + k4d);
      const double u_new = u + h / 6.0 * (k1u + 2 * k2u + 2 * k3u + k4u);
      if (d_new <= 0.0 && t > 0.0) {
        t += h * d / (d - d_new); // linear interpolation of the zero crossing
        break;
      }
      d = d_new;
      u = u_new;
      t += h;
    }
    CHECK(t == doctest::Approx(t_ref).epsilon(1e-6));
  }

  TEST_CASE("automatic step: 0.2 of the Rayleigh time, Hertz time of the smallest pair") {
    // Glass, R = 10 and 20 mm; the 10 mm class sets both times. Chung & Ooi test 1 at 20 m/s.
    const auto setup = one_species(glass, {0.01, 0.02});
    const TimeStepReport r = choose_time_step(setup, 20.0);
    check_quoted(r.rayleigh_time, 12.9e-6, 0.05e-6);
    check_quoted(r.hertz_time, 40.3e-6, 0.05e-6);
    CHECK(r.time_step == doctest::Approx(0.2 * r.rayleigh_time).epsilon(1e-14));
    CHECK(r.fraction_of_rayleigh == doctest::Approx(0.2).epsilon(1e-14));
    // Default skin 0.2 of the smallest diameter = 4 mm.
    CHECK(r.skin_steps == doctest::Approx(4e-3 / (20.0 * r.time_step)).epsilon(1e-14));
    CHECK(r.warnings.empty());
  }

  TEST_CASE("walls are checked: a stiff wall gives the rigid-plane contact time") {
    // Al alloy R = 0.1 m at 0.2 m/s (Chung & Ooi test 2): against a wall 1000x stiffer the
    // contact lasts 0.732 ms (E* within 0.1 % of the rigid value, t ∝ E*^-2/5: 0.04 %).
    auto setup = one_species(al_alloy, {0.1});
    const TimeStepReport pairs_only = choose_time_step(setup, 0.2);
    setup.properties.species.push_back(
        material("liner", {1000.0 * al_alloy.E, al_alloy.nu, 0.0}, true));
    setup.properties.interactions.resize(4);
    PlaneWall floor;
    floor.species = 1;
    floor.normal = {0.0, 1.0, 0.0};
    setup.planes.push_back(floor);
    const TimeStepReport with_wall = choose_time_step(setup, 0.2);
    check_quoted(with_wall.hertz_time, 0.732e-3, 0.0005e-3);
    // An equal pair at the same speed has m*²/(R* E*²) twice the rigid-plane value: 2^(1/5).
    const double rigid = hertz_contact_time(mass(al_alloy, 0.1), 0.1, plane_modulus(al_alloy), 0.2);
    CHECK(pairs_only.hertz_time == doctest::Approx(std::pow(2.0, 0.2) * rigid).epsilon(1e-12));
  }

  TEST_CASE("the automatic step drops to a tenth of the Hertz time when that is shorter") {
    // Iron ore E = 5e6 (docs/dem/insertion-and-time-step.md §4): 0.2 t_R = 76.6 µs but t_H / 10
    // = 59.5 µs at 5 m/s.
    const auto setup = one_species({5e6, 0.25, 4000}, {2.5e-3});
    const TimeStepReport r = choose_time_step(setup, 5.0);
    check_quoted(r.rayleigh_time, 383e-6, 0.5e-6);
    check_quoted(r.hertz_time, 595e-6, 0.5e-6);
    CHECK(r.time_step == doctest::Approx(0.1 * r.hertz_time).epsilon(1e-14));
    CHECK(r.fraction_of_rayleigh < 0.2);
    // Warnings: the Hertz bound, and the default 1 mm skin is crossed in 3.4 steps at 5 m/s.
    REQUIRE(r.warnings.size() == 2);
    CHECK(contains(r.warnings[0], "Hertz"));
    CHECK(contains(r.warnings[1], "skin"));
  }

  TEST_CASE("a given time step is checked against 0.3 t_R and t_H / 10") {
    auto setup = one_species(glass, {0.01});
    setup.time_step = 3.5e-6; // 0.27 t_R, below t_H / 10 = 4.03 µs at 20 m/s
    const TimeStepReport ok = choose_time_step(setup, 20.0);
    CHECK(ok.time_step == 3.5e-6);
    CHECK(ok.fraction_of_rayleigh == doctest::Approx(3.5e-6 / ok.rayleigh_time).epsilon(1e-14));

    setup.time_step = 4.0e-6; // 0.31 t_R
    auto e = input_error([&] { choose_time_step(setup, 20.0); });
    REQUIRE(e);
    CHECK(e->key() == "dem.time_step");
    CHECK(contains(e->detail(), "Rayleigh time"));
    CHECK(contains(e->detail(), "allowed <="));

    // At 100 m/s t_H = 40.3 µs · 5^(-1/5) = 29.2 µs, so 3.5 µs > t_H / 10.
    setup.time_step = 3.5e-6;
    e = input_error([&] { choose_time_step(setup, 100.0); });
    REQUIRE(e);
    CHECK(e->key() == "dem.time_step");
    CHECK(contains(e->detail(), "Hertz time"));
  }

  TEST_CASE("EEPA: the step resolves the dashpot, 0.2 m*/gamma_n with gamma_n from k_1") {
    // Example 09's LCID spheres: R = 5 mm, E = 100 MPa, ν = 0.3, ρ = 5707 kg/m³, e = 0.3, n = 3/2.
    // By hand: E* = 1e8 / (2 (1 − 0.09)) = 54.945 MPa; R* = 2.5 mm, √R* = 0.05; k_1 = 4/3 E* √R*
    // = 3.6630e6 N/m^1.5; m = 5707 · 4/3 π 0.005³ = 2.98818e-3 kg, m* = 1.49409e-3 kg;
    // ln 0.3 = −1.20397, ln² = 1.44955, ζ = 1.44955 / (1.44955 + π²) = 0.128062;
    // γ_n = √(4 m* k_1 ζ) = √(4 · 1.49409e-3 · 3.6630e6 · 0.128062) = 52.948 N s/m;
    // m*/γ_n = 2.82182e-5 s, the step 0.2 of it = 5.6436e-6 s, below 0.2 t_R = 41.3 µs.
    auto setup = one_species({1e8, 0.3, 5707}, {0.005});
    setup.properties.interactions[0].restitution = 0.3;
    setup.properties.interactions[0].unloading_stiffness_ratio = 5.0;
    setup.model.normal = NormalModel::eepa;
    const TimeStepReport r = choose_time_step(setup, 1.0);
    CHECK(r.damping_time == doctest::Approx(2.82182e-5).epsilon(1e-5));
    CHECK(r.time_step == doctest::Approx(0.2 * r.damping_time).epsilon(1e-14));
    CHECK(r.time_step < 0.2 * r.rayleigh_time);
    REQUIRE_FALSE(r.warnings.empty());
    CHECK(contains(r.warnings[0], "EEPA dashpot"));
    // Hertz's damping follows its tangent stiffness: no such bound.
    setup.model.normal = NormalModel::hertz;
    const TimeStepReport hertz = choose_time_step(setup, 1.0);
    CHECK(std::isinf(hertz.damping_time));
    CHECK(hertz.time_step == doctest::Approx(0.2 * hertz.rayleigh_time).epsilon(1e-14));
    // A given step above the bound is refused.
    setup.model.normal = NormalModel::eepa;
    setup.time_step = 1e-5;
    const auto e = input_error([&] { choose_time_step(setup, 1.0); });
    REQUIRE(e);
    CHECK(e->key() == "dem.time_step");
    CHECK(contains(e->detail(), "EEPA dashpot"));
  }

  TEST_CASE("the smallest particle species sets the Rayleigh time") {
    auto setup = one_species(glass, {0.01});
    setup.properties.species.push_back(material("steel", steel));
    setup.properties.interactions.resize(4);
    setup.streams.push_back({});
    setup.streams.back().species = 1;
    setup.streams.back().sizes = {{1e-5, 1.0}};
    const TimeStepReport r = choose_time_step(setup, 1.0);
    check_quoted(r.rayleigh_time, 10.6e-9, 0.05e-9);
  }

  TEST_CASE("the expected largest speed: the fastest source plus the fall along gravity") {
    // An 8 m x 6 m x 1.6 m domain under gravity along -y, a stream fed at 4.5 m/s: no particle
    // gains more than the 6 m fall, sqrt(4.5^2 + 2 g 6) = 11.746 m/s (by hand), not the fall
    // along the domain's diagonal (10.13 m).
    auto setup = one_species(glass, {0.01});
    setup.packs.clear();
    setup.domain.lo = {0.0, -6.0, -0.8};
    setup.domain.hi = {8.0, 0.0, 0.8};
    setup.gravity = {0.0, -9.81, 0.0};
    setup.streams.push_back({});
    setup.streams.back().velocity = {4.5, 0.0, 0.0};
    CHECK(expected_max_speed(setup) == doctest::Approx(11.7460).epsilon(1e-4));
    // A belt whose surface runs faster than the feed is the source: sqrt(36 + 2 g 6) = 12.398.
    MeshWall belt;
    belt.mesh.vertices = {{0.0, -6.0, 0.0}, {8.0, -6.0, 0.0}, {0.0, -6.0, 1.0}};
    belt.mesh.surface_velocity = chute::geometry::SurfaceVelocity{{6.0, 0.0, 0.0}, {}, {}};
    setup.meshes.push_back(belt);
    CHECK(expected_max_speed(setup) == doctest::Approx(12.3985).epsilon(1e-4));
    // A mesh turning at 2 rad/s about the origin, its farthest vertex 10 m away: 20 m/s.
    setup.meshes.back().motion = MeshMotion{{}, {0.0, 0.0, 2.0}, {0.0, 0.0, 0.0}};
    CHECK(expected_max_speed(setup) == doctest::Approx(std::sqrt(400.0 + 2 * 9.81 * 6.0)));
    // Gravity at 45 deg in the x-y plane: the domain's extent along it is (8 + 6) / sqrt 2.
    setup.meshes.clear();
    setup.gravity = {9.81 / std::sqrt(2.0), -9.81 / std::sqrt(2.0), 0.0};
    CHECK(expected_max_speed(setup) ==
          doctest::Approx(std::sqrt(4.5 * 4.5 + 2 * 9.81 * 14.0 / std::sqrt(2.0))));
    // No gravity: the source speed itself.
    setup.gravity = {0.0, 0.0, 0.0};
    CHECK(expected_max_speed(setup) == doctest::Approx(4.5));
  }

  TEST_CASE("a thin skin is a warning") {
    auto setup = one_species(glass, {0.01});
    setup.skin = 1e-5; // 1e-5 / (20 · 2.59e-6) = 0.19 steps
    const TimeStepReport r = choose_time_step(setup, 20.0);
    CHECK(r.skin_steps == doctest::Approx(1e-5 / (20.0 * r.time_step)).epsilon(1e-14));
    REQUIRE(r.warnings.size() == 1);
    CHECK(contains(r.warnings[0], "skin"));
  }

  TEST_CASE("bad time-step settings name the field") {
    const auto good = one_species(glass, {0.01});
    CHECK(error_key([&] { choose_time_step(good, 1.0); }).empty());
    auto s = good;
    s.rayleigh_fraction = 0.5;
    CHECK(error_key([&] { choose_time_step(s, 1.0); }) == "dem.rayleigh_fraction");
    s = good;
    s.time_step = -1e-6;
    CHECK(error_key([&] { choose_time_step(s, 1.0); }) == "dem.time_step");
    s = good;
    s.skin = -1.0;
    CHECK(error_key([&] { choose_time_step(s, 1.0); }) == "dem.skin");
    s = good;
    s.packs[0].species = 3;
    CHECK(error_key([&] { choose_time_step(s, 1.0); }) == "dem.insert[0].species");
    s = good;
    s.properties.species[0].is_wall = true;
    CHECK(error_key([&] { choose_time_step(s, 1.0); }) == "dem.insert[0].species");
    s = good;
    s.properties.species[0].youngs_modulus = 0.0;
    CHECK(error_key([&] { choose_time_step(s, 1.0); }) == "dem.species[ore].youngs_modulus");
    s = good;
    s.planes.push_back({});
    s.planes[0].species = 5;
    CHECK(error_key([&] { choose_time_step(s, 1.0); }) == "dem.planes[0].species");
    s = good;
    s.packs.clear();
    CHECK(error_key([&] { choose_time_step(s, 1.0); }) == "dem.insert");
  }
}
