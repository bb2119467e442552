// Chung & Ooi (2011), Granular Matter 13:643-656: the eight DEM benchmarks with their analytic
// answers (docs/dem/solver.md, Verification), run through the whole solver (Simulation: pair list,
// walls, law, velocity Verlet).

#include "verification_setup.h"

#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

namespace {

using namespace chute::dem;
using namespace chute::dem::verification;

constexpr double pi = std::numbers::pi;

const Elastic glass{4.8e10, 0.20, 2800.0};
const Elastic limestone{2.0e10, 0.25, 2500.0};
const Elastic al_alloy{7.0e10, 0.30, 2699.0};
const Elastic mg_alloy{4.0e10, 0.35, 1800.0};
const Elastic al_oxide{3.8e11, 0.23, 4000.0};
const Elastic cast_iron{1.0e11, 0.25, 7000.0};

Interaction with_friction(double e, double mu) {
  Interaction in;
  in.restitution = e;
  in.friction = mu;
  return in;
}
Interaction frictionless(double e) {
  return with_friction(e, 0.0);
}

struct ImpactRecord {
  double delta_max = 0.0;
  double force_max = 0.0;
  double contact_time = 0.0;
};

/// Steps until a contact that has started has ended; overlap(sim) gives the current overlap.
template <class Overlap, class Force>
ImpactRecord record_impact(Simulation& sim, Overlap overlap, Force force, int max_steps) {
  ImpactRecord r;
  bool started = false;
  for (int k = 0; k < max_steps; ++k) {
    sim.step();
    const double d = overlap(sim);
    if (d > 0.0) {
      started = true;
      r.contact_time += sim.time_step();
      r.delta_max = std::max(r.delta_max, d);
      r.force_max = std::max(r.force_max, force(sim));
    } else if (started) {
      return r;
    }
  }
  FAIL("the contact did not end within the step budget");
  return r;
}

/// record_impact for particles 0 and 1, touching when their centres are closer than `reach` (the
/// sum of their radii); the force is particle 0's.
ImpactRecord record_pair_impact(Simulation& sim, double reach, int max_steps) {
  const auto overlap = [reach](const Simulation& q) {
    return reach - norm(q.particles().position[0] - q.particles().position[1]);
  };
  const auto force = [](const Simulation& q) { return norm(q.particles().force[0]); };
  return record_impact(sim, overlap, force, max_steps);
}

// Test 1: elastic normal impact of two identical spheres at 10 m/s each.
void two_sphere_impact(const Elastic& m, double delta_um, double force_kN, double time_us) {
  const double R = 0.010;
  const double v = 10.0;
  SimulationSetup s = make_setup({particle_material("sphere", m)}, frictionless(1.0), 2e-8);
  Simulation sim(s);
  sim.add_particle(0, R, {-R - 1e-5, 0, 0}, {v, 0, 0});
  sim.add_particle(0, R, {R + 1e-5, 0, 0}, {-v, 0, 0});
  const ImpactRecord r = record_pair_impact(sim, 2.0 * R, 100000);
  const double m_i = sphere_mass(m.rho, R);
  const HertzImpact h =
      hertz_impact(0.5 * m_i, 0.5 * R, effective_modulus(m.E, m.nu, m.E, m.nu), 2.0 * v);
  // The analytic values, and the published ones (to their printed digits).
  CHECK(r.delta_max == doctest::Approx(h.delta_max).epsilon(2e-3));
  CHECK(r.force_max == doctest::Approx(h.force_max).epsilon(3e-3));
  CHECK(r.contact_time == doctest::Approx(h.contact_time).epsilon(5e-3));
  CHECK(1e6 * r.delta_max == doctest::Approx(delta_um).epsilon(5e-3));
  CHECK(1e-3 * r.force_max == doctest::Approx(force_kN).epsilon(5e-3));
  CHECK(1e6 * r.contact_time == doctest::Approx(time_us).epsilon(1e-2));
  // e = 1: the spheres rebound with their impact speeds.
  sim.step();
  CHECK(sim.particles().velocity[0].x == doctest::Approx(-v).epsilon(1e-4));
  CHECK(sim.particles().velocity[1].x == doctest::Approx(v).epsilon(1e-4));
}

/// A sphere dropped on a plane of a 1000x stiffer wall species (the rigid plane of the paper).
struct PlaneImpact {
  Simulation sim;
  double R;
};
PlaneImpact plane_impact(const Elastic& m, double R, const Vec3& v, const Vec3& w,
                         const Interaction& in, double dt, bool limit_force = false) {
  SimulationSetup s = make_setup(
      {particle_material("sphere", m), wall_material("rigid", 1000.0 * m.E, m.nu)}, in, dt);
  s.properties.options.limit_force = limit_force;
  s.planes.push_back(floor_plane(1));
  Simulation sim(s);
  sim.add_particle(0, R, {0.0, R * (1.0 + 1e-4), 0.0}, v, w);
  return {std::move(sim), R};
}

ImpactRecord run_plane_impact(PlaneImpact& pi_) {
  const double R = pi_.R;
  const auto overlap = [R](const Simulation& q) { return R - q.particles().position[0].y; };
  const auto force = [](const Simulation& q) { return std::abs(q.particles().force[0].y); };
  return record_impact(pi_.sim, overlap, force, 2000000);
}

void sphere_plane_impact(const Elastic& m, double R, double v, double delta_um, double force_N,
                         double time_us, double dt) {
  PlaneImpact p = plane_impact(m, R, {0, -v, 0}, {}, frictionless(1.0), dt);
  const ImpactRecord r = run_plane_impact(p);
  const double E_star = effective_modulus(m.E, m.nu, 1000.0 * m.E, m.nu);
  const HertzImpact h = hertz_impact(sphere_mass(m.rho, R), R, E_star, v);
  CHECK(r.delta_max == doctest::Approx(h.delta_max).epsilon(2e-3));
  CHECK(r.force_max == doctest::Approx(h.force_max).epsilon(3e-3));
  CHECK(r.contact_time == doctest::Approx(h.contact_time).epsilon(5e-3));
  // The paper's rigid plane (E* = E/(1 - nu^2)) is within 0.2 % of the 1000x stiffer wall.
  CHECK(1e6 * r.delta_max == doctest::Approx(delta_um).epsilon(6e-3));
  CHECK(force_N * 1e-3 == doctest::Approx(1e-3 * r.force_max).epsilon(6e-3));
  CHECK(1e6 * r.contact_time == doctest::Approx(time_us).epsilon(1e-2));
}

} // namespace

TEST_CASE("Chung & Ooi test 1: elastic impact of two glass or limestone spheres") {
  two_sphere_impact(glass, 274.0, 10.70, 40.3);
  two_sphere_impact(limestone, 368.0, 7.11, 54.2);
}

TEST_CASE("Chung & Ooi test 2: elastic impact of a sphere on a rigid plane (Al and Mg alloy)") {
  sphere_plane_impact(al_alloy, 0.10, 0.2, 49.7, 11370.0, 732.0, 5e-7);
  sphere_plane_impact(mg_alloy, 0.10, 0.2, 52.1, 7230.0, 767.0, 5e-7);
}

TEST_CASE("Chung & Ooi test 3: normal impact on a plane returns the input restitution") {
  // The elastic values first (Al oxide and cast iron), then e_out = e_in with the tensile end
  // force allowed (limit_force off, the documented default; docs/dem/contact-laws.md §2).
  sphere_plane_impact(al_oxide, 0.0025, 3.9, 8.09, 615.0, 6.10, 2e-9);
  sphere_plane_impact(cast_iron, 0.0025, 3.9, 17.2, 507.0, 12.97, 5e-9);
  for (const double e : {0.2, 0.4, 0.6, 0.8, 0.98}) {
    CAPTURE(e);
    for (const Elastic& m : {al_oxide, cast_iron}) {
      PlaneImpact p = plane_impact(m, 0.0025, {0, -3.9, 0}, {}, frictionless(e), 5e-9);
      run_plane_impact(p);
      CHECK(p.sim.particles().velocity[0].y / 3.9 == doctest::Approx(e).epsilon(2e-3));
    }
  }
}

TEST_CASE("Chung & Ooi test 4: oblique impact of an Al oxide sphere at constant speed") {
  // Rigid-body limit for gross sliding (tan θ > 3.5 μ (1 + e)): e_t = 1 − μ(1+e)/tan θ and
  // ω' = 2.5 μ (1+e) V_n / R; the small-angle values are the Hertz-Mindlin reference run.
  const double R = 0.0025;
  const double V = 3.9;
  const double mu = 0.092;
  const double e = 0.98;
  const Interaction in = with_friction(e, mu);
  struct Case {
    double theta_deg, e_t;
  };
  for (const Case c : {Case{5, 0.950}, Case{10, 0.701}, Case{20, 0.622}, Case{30, 0.685},
                       Case{35, -1.0}, Case{45, -1.0}, Case{60, -1.0}, Case{80, -1.0}}) {
    CAPTURE(c.theta_deg);
    const double th = c.theta_deg * pi / 180.0;
    const double Vn = V * std::cos(th);
    const double Vt = V * std::sin(th);
    PlaneImpact p = plane_impact(al_oxide, R, {Vt, -Vn, 0}, {}, in, 2e-9);
    run_plane_impact(p);
    const auto& q = p.sim.particles();
    const double e_t = q.velocity[0].x / Vt;
    if (c.e_t > 0.0) {
      CHECK(e_t == doctest::Approx(c.e_t).epsilon(2e-2));
    } else {
      CHECK(e_t == doctest::Approx(1.0 - mu * (1.0 + e) / std::tan(th)).epsilon(3e-3));
      CHECK(std::abs(q.angular_velocity[0].z) ==
            doctest::Approx(2.5 * mu * (1.0 + e) * Vn / R).epsilon(3e-3));
    }
  }
}

TEST_CASE("Chung & Ooi test 5: oblique impact, gross sliding gives Psi_2 = Psi_1 - 7") {
  const Elastic steel{2.08e11, 0.30, 7850.0};
  const double R = 1e-5;
  const double Vn = 5.0;
  const double mu = 0.3;
  const Interaction in = with_friction(1.0, mu);
  for (const double psi1 : {8.0, 10.0, 14.0}) {
    CAPTURE(psi1);
    PlaneImpact p = plane_impact(steel, R, {psi1 * mu * Vn, -Vn, 0}, {}, in, 2e-10);
    run_plane_impact(p);
    const auto& q = p.sim.particles();
    // Contact-point tangential velocity after impact: v_x + ω_z R (ω × (−R ŷ) = ω_z R x̂).
    const double v_contact = q.velocity[0].x + q.angular_velocity[0].z * R;
    const double psi2 = v_contact / (mu * q.velocity[0].y);
    // Near Ψ_1 = 7 tangential compliance still shows (Maw et al. 1976): an absolute tolerance.
    CHECK(std::abs(psi2 - (psi1 - 7.0)) < 0.05);
    CHECK(R * q.angular_velocity[0].z / (mu * Vn) == doctest::Approx(-5.0).epsilon(5e-3));
  }
}

TEST_CASE("Chung & Ooi test 6: spinning sphere on a plane, sliding regime beta = X - 1") {
  const Elastic al{7.0e10, 0.33, 2700.0};
  const double R = 0.1;
  const double Vn = 0.2;
  const double mu = 0.4;
  const double e = 0.5;
  const Interaction in = with_friction(e, mu);
  // The rigid-body relations need a friction impulse of μ (1+e) m V_n, i.e. friction μ F_n with
  // F_n >= 0 all through the contact. With the tensile end force allowed (limit_force off) the
  // Coulomb limit μ|F_n| keeps acting while the dashpot pulls, and β comes out lower (about
  // -0.18 instead of -0.3 at tan θ = 3). So this test clips F_n and uses the restitution it
  // realises, e_r = V_n'/V_n.
  for (const double tan_theta : {3.0, 5.0, 10.0}) {
    CAPTURE(tan_theta);
    const double Vst = Vn * tan_theta;
    PlaneImpact p = plane_impact(al, R, {0, -Vn, 0}, {0, 0, Vst / R}, in, 1e-6, true);
    run_plane_impact(p);
    const auto& q = p.sim.particles();
    const double e_r = q.velocity[0].y / Vn;
    // Gross sliding all through the contact: the friction impulse is μ times the normal one.
    CHECK(-q.velocity[0].x / (q.velocity[0].y + Vn) == doctest::Approx(mu).epsilon(1e-3));
    CHECK(e_r > e); // clipping the tensile force raises the realised restitution
    const double X = 3.5 * mu * (1.0 + e_r) * Vn / Vst;
    const double after = q.velocity[0].x + q.angular_velocity[0].z * R;
    CHECK(-after / Vst == doctest::Approx(X - 1.0).epsilon(1e-2));
    // Recoil angle: tan = (tan θ − 3.5 μ (1+e)) / e in terms of the contact-point velocity.
    CHECK(after / q.velocity[0].y ==
          doctest::Approx((tan_theta - 3.5 * mu * (1.0 + e_r)) / e_r).epsilon(1e-2));
  }
}

TEST_CASE("Chung & Ooi test 7: identical spheres with mirror spins keep their spin") {
  const Elastic copper{1.2e11, 0.35, 8900.0};
  const double R = 0.1;
  const double v = 0.2;
  const Interaction in = with_friction(0.5, 0.4);
  for (const Elastic& m : {al_alloy, copper})
    for (const double w : {0.2, 2.0, 10.0, 22.0}) {
      CAPTURE(w);
      SimulationSetup s = make_setup({particle_material("sphere", m)}, in, 4e-7);
      Simulation sim(s);
      // Spins +ω and −ω about the same axis z: the contact surfaces co-move, so no slip.
      sim.add_particle(0, R, {-R - 1e-6, 0, 0}, {v, 0, 0}, {0, 0, w});
      sim.add_particle(0, R, {R + 1e-6, 0, 0}, {-v, 0, 0}, {0, 0, -w});
      record_pair_impact(sim, 2.0 * R, 1000000);
      const auto& q = sim.particles();
      CHECK(q.angular_velocity[0].z == doctest::Approx(w).epsilon(1e-9));
      CHECK(q.angular_velocity[1].z == doctest::Approx(-w).epsilon(1e-9));
      CHECK(std::abs(q.velocity[0].y) < 1e-12);
      CHECK(q.velocity[0].x == doctest::Approx(-0.1).epsilon(2e-3));
      CHECK(q.velocity[1].x == doctest::Approx(0.1).epsilon(2e-3));
    }
}

TEST_CASE("Chung & Ooi test 8: spinning sphere on a large, heavy, stiff sphere (sliding regime)") {
  // Sphere 2 (R = 0.5 m) is 1000x denser and stiffer, so it acts as the immovable partner of
  // test 6: β = X − 1 with X = 3.5 μ (1+e) V_n / V_st.
  const Elastic nylon{2.5e9, 0.40, 1000.0};
  const Elastic nylon_heavy{2.5e12, 0.40, 1.0e6};
  const double R1 = 0.1;
  const double R2 = 0.5;
  const double Vn = 0.2;
  const double mu = 0.4;
  const double e = 0.5;
  const Interaction in = with_friction(e, mu);
  for (const double tan_theta : {4.0, 8.0}) {
    CAPTURE(tan_theta);
    const double Vst = Vn * tan_theta;
    SimulationSetup s = make_setup(
        {particle_material("small", nylon), particle_material("large", nylon_heavy)}, in, 1e-6);
    s.properties.options.limit_force = true; // as test 6
    Simulation sim(s);
    sim.add_particle(0, R1, {0, R2 + R1 + 1e-6, 0}, {0, -Vn, 0}, {0, 0, Vst / R1});
    sim.add_particle(1, R2, {0, 0, 0});
    record_pair_impact(sim, R1 + R2, 1000000);
    const auto& q = sim.particles();
    const double e_r = (q.velocity[0].y - q.velocity[1].y) / Vn;
    const double X = 3.5 * mu * (1.0 + e_r) * Vn / Vst;
    const double after = q.velocity[0].x + q.angular_velocity[0].z * R1;
    CHECK(-after / Vst == doctest::Approx(X - 1.0).epsilon(2e-2));
  }
}
