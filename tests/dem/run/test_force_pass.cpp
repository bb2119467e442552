// The batched pair pass (dem/force_pass.h) gives the scalar pass's bits: forces, torques, contact
// history, active flags and the touching count, for every law it takes, with every model switch,
// two species (the batch changes parameters), ghosts (forces kept to the owned side) and contacts
// that start, last and end over the passes (docs/dem/solver.md "Force pass").

#include "dem/contact/cohesion/easo.h"
#include "dem/contact/cohesion/sjkr.h"
#include "dem/contact/law.h"
#include "dem/contact/normal/eepa.h"
#include "dem/contact/normal/hertz.h"
#include "dem/contact/rolling/rolling.h"
#include "dem/force_pass.h"
#include "dem/neighbour/pair_list.h"
#include "dem/particles.h"

#include <doctest/doctest.h>

#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numbers>
#include <random>
#include <vector>

namespace {

using namespace chute::dem;

static_assert(ContactLaw<Hertz>::batched);
static_assert(ContactLaw<Hertz, Sjkr, Epsd2>::batched);
static_assert(ContactLaw<Hertz, Sjkr2, Cdt>::batched);
static_assert(!ContactLaw<Hertz, Easo>::batched, "a bridge acts across a gap: scalar pass");
static_assert(!ContactLaw<Eepa>::batched, "EEPA branches on its loading history: scalar pass");

ContactProperties two_species(const ContactOptions& options) {
  ContactProperties props;
  Material a;
  a.name = "ore";
  a.youngs_modulus = 5e6;
  a.poisson_ratio = 0.3;
  a.density = 2500.0;
  Material b = a;
  b.name = "fines";
  b.youngs_modulus = 2e7;
  b.density = 3200.0;
  props.species = {a, b};
  Interaction in;
  in.restitution = 0.3;
  in.friction = 0.5;
  in.rolling_friction = 0.2;
  in.cohesion_energy_density = 8e4;
  props.interactions.assign(4, in);
  props.interactions[1].friction = 0.7; // ore-fines
  props.interactions[2].friction = 0.7;
  props.interactions[3].cohesion_energy_density = 2e5;
  props.options = options;
  return props;
}

// 300 owned spheres and 40 ghosts packed into a box so that about half the listed pairs overlap,
// with random velocities and spins.
ParticleStore random_pack(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  ParticleStore p;
  const double box = 0.05;
  auto make = [&](std::size_t k, bool ghost) {
    const double R = 0.002 + 0.001 * u(rng);
    const std::uint32_t species = u(rng) < 0.3 ? 1U : 0U;
    const double m = (species == 1 ? 3200.0 : 2500.0) * 4.0 / 3.0 * std::numbers::pi * R * R * R;
    const Vec3 x{box * u(rng), box * u(rng), box * u(rng)};
    const Vec3 v{u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5};
    const Vec3 w{50.0 * (u(rng) - 0.5), 50.0 * (u(rng) - 0.5), 50.0 * (u(rng) - 0.5)};
    if (ghost)
      p.add_ghost(k, species, R, m, x, v, w, 0.0);
    else
      p.add_local(k, species, R, m, x, v, w);
  };
  for (std::size_t k = 0; k < 300; ++k)
    make(k, false);
  for (std::size_t k = 300; k < 340; ++k)
    make(k, true);
  return p;
}

bool same_bits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

bool same_bits(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  if (a.size() != b.size())
    return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!same_bits(a[i].x, b[i].x) || !same_bits(a[i].y, b[i].y) || !same_bits(a[i].z, b[i].z))
      return false;
  return true;
}

template <class Law> void check_same_bits(const ContactOptions& options) {
  const ContactProperties props = two_species(options);
  const PairTable<Law> table(props);
  std::mt19937_64 rng(7);
  ParticleStore batched = random_pack(rng);
  const double dt = 2e-6;
  PairList batched_list(Law::history_size);
  batched_list.build(batched, 1.0, 0.002);
  ParticleStore scalar = batched;
  PairList scalar_list = batched_list;
  std::size_t touching_seen = 0;
  std::size_t ended = 0;
  for (int pass = 0; pass < 12; ++pass) {
    CAPTURE(pass);
    for (ParticleStore* s : {&batched, &scalar})
      for (std::size_t i = 0; i < s->size(); ++i) {
        s->force[i] = {};
        s->torque[i] = {};
        // Spheres move apart and together by up to 0.25 mm a pass: contacts start and end.
        s->position[i] +=
            (2.5e-4 * std::cos(0.7 * (static_cast<double>(pass) + static_cast<double>(i)))) *
            Vec3{s->velocity[i].x, s->velocity[i].z, s->velocity[i].y};
      }
    const std::size_t active_before = scalar_list.active_count();
    const std::size_t n_b = add_pair_forces_batched(batched, batched_list, table, 1.0, dt);
    const std::size_t n_s = add_pair_forces_scalar(scalar, scalar_list, table, 1.0, dt);
    CHECK(n_b == n_s);
    CHECK(same_bits(batched.force, scalar.force));
    CHECK(same_bits(batched.torque, scalar.torque));
    REQUIRE(batched_list.size() == scalar_list.size());
    bool same_history = true, same_active = true;
    for (std::size_t k = 0; k < scalar_list.size(); ++k) {
      same_active = same_active && batched_list.is_active(k) == scalar_list.is_active(k);
      for (std::size_t h = 0; h < Law::history_size; ++h)
        same_history =
            same_history && same_bits(batched_list.history(k)[h], scalar_list.history(k)[h]);
    }
    CHECK(same_active);
    CHECK(same_history);
    touching_seen += n_s;
    ended += active_before > scalar_list.active_count() ? 1U : 0U;
    // The ghost side gets no force.
    for (std::size_t i = scalar.n_local; i < scalar.size(); ++i)
      CHECK(batched.force[i] == Vec3{});
  }
  // The case is not trivial: many contacts, some ending.
  CHECK(touching_seen > 12U * 100U);
  CHECK(ended > 0U);
}

} // namespace

TEST_CASE_TEMPLATE("force pass: the batched pair pass gives the scalar pass's bits", Law,
                   ContactLaw<Hertz>, ContactLaw<Hertz, NoCohesion, Epsd2>,
                   ContactLaw<Hertz, Sjkr, Epsd2>, ContactLaw<Hertz, Sjkr2, Cdt>,
                   ContactLaw<Hertz, Sjkr, NoRolling>) {
  SUBCASE("default switches") {
    check_same_bits<Law>(ContactOptions{});
  }
  SUBCASE("limit_force, no tangential damping, tangential_reduce") {
    check_same_bits<Law>(ContactOptions{true, false, true});
  }
}
