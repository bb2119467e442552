#pragma once
// The force pass for one contact law, a template on the law so that the per-contact call is
// inlined (no virtual call and no allocation per contact). The law is chosen once per pass by a
// std::visit in simulation.cpp.

#include "dem/contact/geometry.h"
#include "dem/contact/registry.h"
#include "dem/neighbour/pair_list.h"
#include "dem/particles.h"
#include "dem/wall/wall_contacts.h"
#include "dem/wall/wall_set.h"

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <numbers>
#include <vector>

// The pair pass is built twice, for baseline x86-64 and with AVX2, and the loader picks the clone
// the machine runs (GCC's target_clones, an ifunc), so the binary still runs on any x86-64. The
// AVX2 clone is not given FMA: a fused multiply-add rounds once where the baseline rounds twice,
// so with it the bits would depend on the machine. Without it both clones do the same IEEE
// operations in the same order and give the same bits everywhere; what the clone gains is the
// three-operand VEX forms (fewer register copies and spills) and, in the batched pass, 4 contacts
// per 256-bit operation instead of 2; see bench/HISTORY.md.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define CHUTE_DEM_PAIR_CLONES __attribute__((target_clones("default", "avx2")))
#else
#define CHUTE_DEM_PAIR_CLONES
#endif

namespace chute::dem {

/// Kinematics of a pair at centre distance r along d = x_i − x_j from the two particles' values
/// (docs/dem/contact-laws.md §0, §3.2); v_rel = v_i − v_j.
CHUTE_DEM_HOT ContactGeometry pair_geometry(const Vec3& d, double r, double R_i, double R_j,
                                            double m_i, double m_j, const Vec3& v_rel,
                                            const Vec3& w_i, const Vec3& w_j, double liquid_i,
                                            double liquid_j, double dt) {
  ContactGeometry g;
  g.n = d * (1.0 / r);
  g.r = r;
  g.R_i = R_i;
  g.R_j = R_j;
  g.delta_n = R_i + R_j - r;
  g.m_i = m_i;
  g.m_j = m_j;
  // R* and m* from one division (the pair loop's divisions are a visible share of its time).
  const double R_sum = R_i + R_j;
  const double m_sum = m_i + m_j;
  const double inv = 1.0 / (R_sum * m_sum);
  g.R_star = R_i * R_j * m_sum * inv;
  g.m_star = m_i * m_j * R_sum * inv;
  g.c_i = R_i - 0.5 * g.delta_n;
  g.c_j = R_j - 0.5 * g.delta_n;
  g.v_n = dot(v_rel, g.n);
  // Slip of i's contact point over j's: the centre velocities' tangential part minus the
  // surface speeds (c_i ω_i + c_j ω_j) × n.
  g.v_t = v_rel - g.v_n * g.n - cross(g.c_i * w_i + g.c_j * w_j, g.n);
  g.omega_rel = w_i - w_j;
  g.liquid_i = liquid_i;
  g.liquid_j = liquid_j;
  g.dt = dt;
  return g;
}

/// The same for the pair (i, j) of the store.
CHUTE_DEM_HOT ContactGeometry pair_geometry(const ParticleStore& p, std::size_t i, std::size_t j,
                                            const Vec3& d, double r, double dt) {
  return pair_geometry(d, r, p.radius[i], p.radius[j], p.mass[i], p.mass[j],
                       p.velocity[i] - p.velocity[j], p.angular_velocity[i], p.angular_velocity[j],
                       p.liquid[i], p.liquid[j], dt);
}

/// Liquid volume ΔV gained by particle i as a rate of its content s: ds/dt = ΔV / (V_i Δt).
inline double liquid_rate(double volume, double R, double dt) {
  return volume / ((4.0 / 3.0) * std::numbers::pi * R * R * R * dt);
}

/// Contact k ends: its history is zeroed and it is no longer active.
template <std::size_t history_size> void end_contact(PairList& list, std::size_t k) {
  double* history = list.history(k);
  for (std::size_t h = 0; h < history_size; ++h)
    history[h] = 0.0;
  list.set_active(k, false);
}

/// Contacts of the batched pair pass, gathered into structure-of-arrays lanes so that the law runs
/// on several of them at once (SIMD). Lanes past `size` hold an earlier batch's values or zeros:
/// the law runs on every lane, and their results (NaN for the zeros) are never read. Every contact
/// of a batch has the same species pair, so the parameters are one set (a bool per lane would make
/// the vectoriser count bytes).
template <class Law> struct PairBatch {
  static constexpr std::size_t lanes = 16;
  std::size_t size = 0;
  std::array<std::uint32_t, lanes> k{}, i{}, j{};
  std::array<double, lanes> dx{}, dy{}, dz{}, r2{}, R_i{}, R_j{}, m_i{}, m_j{}, s_i{}, s_j{};
  std::array<double, lanes> vx{}, vy{}, vz{}, wix{}, wiy{}, wiz{}, wjx{}, wjy{}, wjz{};
  const typename Law::Params* params = nullptr;
  // Each slot's history apart, a slot's values of one contact together (see evaluate_touching).
  std::array<double, lanes * Law::Normal::history_size> h_n{};
  std::array<double, lanes * Mindlin::history_size> h_t{};
  std::array<double, lanes * Law::Cohesion::history_size> h_c{};
  std::array<double, lanes * Law::Rolling::history_size> h_r{};
  std::array<double, lanes> fx{}, fy{}, fz{}, tix{}, tiy{}, tiz{}, tjx{}, tjy{}, tjz{};
  std::array<double, lanes> delta_n{}; ///< touching while > 0

  /// Lane l takes a contact's history from the list's layout (Law's offsets) ...
  CHUTE_DEM_HOT void load_history(std::size_t l, const double* h) {
    copy_in(h_n, l, h + Law::normal_offset);
    copy_in(h_t, l, h + Law::tangential_offset);
    copy_in(h_c, l, h + Law::cohesion_offset);
    copy_in(h_r, l, h + Law::rolling_offset);
  }
  /// ... and gives it back, or zeros for a contact that ended.
  CHUTE_DEM_HOT void store_history(std::size_t l, double* h, bool keep) const {
    copy_out(h_n, l, h + Law::normal_offset, keep);
    copy_out(h_t, l, h + Law::tangential_offset, keep);
    copy_out(h_c, l, h + Law::cohesion_offset, keep);
    copy_out(h_r, l, h + Law::rolling_offset, keep);
  }

private:
  template <std::size_t size>
  CHUTE_DEM_HOT static void copy_in(std::array<double, size>& a, std::size_t l, const double* h) {
    constexpr std::size_t n = size / lanes;
    for (std::size_t c = 0; c < n; ++c)
      a[l * n + c] = h[c];
  }
  template <std::size_t size>
  CHUTE_DEM_HOT static void copy_out(const std::array<double, size>& a, std::size_t l, double* h,
                                     bool keep) {
    constexpr std::size_t n = size / lanes;
    for (std::size_t c = 0; c < n; ++c)
      h[c] = keep ? a[l * n + c] : 0.0;
  }
};

/// The law on every lane of a batch: each lane does the scalar pass's operations in the same
/// order, so the results are its bits.
template <class Law> CHUTE_DEM_HOT void evaluate_batch(PairBatch<Law>& b, double dt) {
  const typename Law::Params& params = *b.params;
#pragma GCC ivdep
  for (std::size_t l = 0; l < PairBatch<Law>::lanes; ++l) {
    const double r = std::sqrt(b.r2[l]);
    const ContactGeometry g =
        pair_geometry(Vec3{b.dx[l], b.dy[l], b.dz[l]}, r, b.R_i[l], b.R_j[l], b.m_i[l], b.m_j[l],
                      Vec3{b.vx[l], b.vy[l], b.vz[l]}, Vec3{b.wix[l], b.wiy[l], b.wiz[l]},
                      Vec3{b.wjx[l], b.wjy[l], b.wjz[l]}, b.s_i[l], b.s_j[l], dt);
    const ContactForce c = Law::evaluate_touching(
        params, g, b.h_n.data() + l * Law::Normal::history_size,
        b.h_t.data() + l * Mindlin::history_size, b.h_c.data() + l * Law::Cohesion::history_size,
        b.h_r.data() + l * Law::Rolling::history_size);
    b.fx[l] = c.force.x;
    b.fy[l] = c.force.y;
    b.fz[l] = c.force.z;
    b.tix[l] = c.torque_i.x;
    b.tiy[l] = c.torque_i.y;
    b.tiz[l] = c.torque_i.z;
    b.tjx[l] = c.torque_j.x;
    b.tjy[l] = c.torque_j.y;
    b.tjz[l] = c.torque_j.z;
    b.delta_n[l] = g.delta_n;
  }
}

/// Evaluates a batch and adds its forces in list order, as the scalar pass would.
template <class Law>
CHUTE_DEM_HOT std::size_t flush_batch(PairBatch<Law>& b, ParticleStore& p, PairList& list,
                                      double dt) {
  if (b.size == 0)
    return 0;
  for (std::size_t l = 0; l < b.size; ++l) {
    const std::size_t i = b.i[l];
    const std::size_t j = b.j[l];
    b.R_i[l] = p.radius[i];
    b.R_j[l] = p.radius[j];
    b.m_i[l] = p.mass[i];
    b.m_j[l] = p.mass[j];
    b.s_i[l] = p.liquid[i];
    b.s_j[l] = p.liquid[j];
    const Vec3 v_rel = p.velocity[i] - p.velocity[j];
    b.vx[l] = v_rel.x;
    b.vy[l] = v_rel.y;
    b.vz[l] = v_rel.z;
    const Vec3& w_i = p.angular_velocity[i];
    const Vec3& w_j = p.angular_velocity[j];
    b.wix[l] = w_i.x;
    b.wiy[l] = w_i.y;
    b.wiz[l] = w_i.z;
    b.wjx[l] = w_j.x;
    b.wjy[l] = w_j.y;
    b.wjz[l] = w_j.z;
    b.load_history(l, list.history(b.k[l]));
  }
  evaluate_batch(b, dt);
  std::size_t touching = 0;
  const std::size_t n_local = p.n_local;
  for (std::size_t l = 0; l < b.size; ++l) {
    const std::size_t k = b.k[l];
    // A lane that does not touch (r rounded to R_i + R_j) ends its contact, as evaluate().
    const bool on = b.delta_n[l] > 0.0;
    list.set_active(k, on);
    b.store_history(l, list.history(k), on);
    if (!on)
      continue;
    ++touching;
    const std::size_t i = b.i[l];
    const std::size_t j = b.j[l];
    const Vec3 force{b.fx[l], b.fy[l], b.fz[l]};
    if (i < n_local) {
      p.force[i] += force;
      p.torque[i] += Vec3{b.tix[l], b.tiy[l], b.tiz[l]};
    }
    if (j < n_local) {
      p.force[j] -= force;
      p.torque[j] += Vec3{b.tjx[l], b.tjy[l], b.tjz[l]};
    }
  }
  b.size = 0;
  return touching;
}

/// add_pair_forces() for a law whose slots are all branch_free: the distance test per pair, the
/// law on batches of the pairs in range.
template <class Law>
CHUTE_DEM_PAIR_CLONES std::size_t
add_pair_forces_batched(ParticleStore& p, PairList& list, const PairTable<Law>& table,
                        double contact_distance_factor, double dt) {
  std::size_t touching = 0;
  const std::size_t n_pairs = list.size();
  PairBatch<Law> b;
  // The arrays' addresses in registers: through the vectors, every pair would reload them (the
  // batch's stores might alias them, as far as the compiler can tell). Nothing here resizes them.
  const std::uint32_t* const first = list.firsts().data();
  const std::uint32_t* const second = list.seconds().data();
  const Vec3* const x = p.position.data();
  const double* const radius = p.radius.data();
  const std::uint32_t* const species = p.species.data();
  const typename Law::Params* const params_00 = &table(0, 0);
  const std::size_t n_species = table.species_count();
  for (std::size_t k = 0; k < n_pairs; ++k) {
    const std::size_t i = first[k];
    const std::size_t j = second[k];
    const Vec3 d = x[i] - x[j];
    const double r2 = norm2(d);
    const double reach = contact_distance_factor * (radius[i] + radius[j]);
    // About 40 % of the listed pairs are in reach, at random: a branch on it would mispredict
    // often, so every pair is written to the next lane and only a pair in reach keeps it. The
    // branches left are rare (a contact that just ended, a new species pair, a full batch).
    const bool in_reach = r2 < reach * reach;
    if (!in_reach & list.is_active(k))
      end_contact<Law::history_size>(list, k); // beyond any interaction
    const typename Law::Params* params = params_00 + species[i] * n_species + species[j];
    if (in_reach & (params != b.params)) {
      touching += flush_batch(b, p, list, dt);
      b.params = params;
    }
    const std::size_t l = b.size;
    b.k[l] = static_cast<std::uint32_t>(k);
    b.i[l] = static_cast<std::uint32_t>(i);
    b.j[l] = static_cast<std::uint32_t>(j);
    b.dx[l] = d.x;
    b.dy[l] = d.y;
    b.dz[l] = d.z;
    b.r2[l] = r2;
    b.size = l + (in_reach ? 1U : 0U);
    if (b.size == PairBatch<Law>::lanes)
      touching += flush_batch(b, p, list, dt);
  }
  touching += flush_batch(b, p, list, dt);
  return touching;
}

/// add_pair_forces() one pair at a time, for any law.
template <class Law>
CHUTE_DEM_PAIR_CLONES std::size_t
add_pair_forces_scalar(ParticleStore& p, PairList& list, const PairTable<Law>& table,
                       double contact_distance_factor, double dt) {
  std::size_t touching = 0;
  const std::size_t n_local = p.n_local;
  const std::size_t n_pairs = list.size();
  for (std::size_t k = 0; k < n_pairs; ++k) {
    const std::size_t i = list.first(k);
    const std::size_t j = list.second(k);
    const Vec3 d = p.position[i] - p.position[j];
    const double r2 = norm2(d);
    const double reach = contact_distance_factor * (p.radius[i] + p.radius[j]);
    double* history = list.history(k);
    if (r2 >= reach * reach) {
      if (list.is_active(k))
        end_contact<Law::history_size>(list, k); // beyond any interaction
      continue;
    }
    const double r = std::sqrt(r2);
    const ContactGeometry g = pair_geometry(p, i, j, d, r, dt);
    const ContactForce c = Law::evaluate(table(p.species[i], p.species[j]), g, history);
    list.set_active(k, c.active);
    // A bridge that ruptures this step returns active = false with the liquid it hands back.
    if (c.liquid_to_i != 0.0 && i < n_local)
      p.liquid_flux[i] += liquid_rate(c.liquid_to_i, p.radius[i], dt);
    if (c.liquid_to_j != 0.0 && j < n_local)
      p.liquid_flux[j] += liquid_rate(c.liquid_to_j, p.radius[j], dt);
    if (!c.active)
      continue;
    touching += g.touching() ? 1U : 0U;
    if (i < n_local) {
      p.force[i] += c.force;
      p.torque[i] += c.torque_i;
    }
    if (j < n_local) {
      p.force[j] -= c.force;
      p.torque[j] += c.torque_j;
    }
  }
  return touching;
}

/// Adds every pair force to the owned particles (a pair with a ghost updates only its owned side).
/// Both passes give the same bits (tests/dem/test_force_pass.cpp).
template <class Law>
std::size_t add_pair_forces(ParticleStore& p, PairList& list, const PairTable<Law>& table,
                            double contact_distance_factor, double dt) {
  if constexpr (Law::batched)
    return add_pair_forces_batched(p, list, table, contact_distance_factor, dt);
  else
    return add_pair_forces_scalar(p, list, table, contact_distance_factor, dt);
}

/// Adds every wall force to the owned particles.
/// Time integrals of the contact forces each wall triangle takes, for impact pressure and shear
/// on liners (docs/dem/solver.md): per triangle (whole-mesh number, WallSet::global_triangle:
/// 16 bytes per triangle, so a rank holding part of the mesh still adds into the same arrays as
/// every other) the normal impulse (positive
/// pressing the liner, negative where adhesion pulls it) and the shear impulse magnitude [N s],
/// and Archard's sliding work, the pressing normal force times the slip distance summed over the
/// contacts, sum max(F_n, 0) |v_t| dt [J] (EDEM's per-contact Archard sum).
struct WallLoadAccumulator {
  std::vector<double> normal;
  std::vector<double> shear;
  std::vector<double> sliding_work;
};

template <class Law>
std::size_t add_wall_forces(ParticleStore& p, WallContacts& contacts, const WallSet& walls,
                            const PairTable<Law>& table, double contact_distance_factor, double dt,
                            WallLoadAccumulator* loads = nullptr) {
  std::size_t touching = 0;
  contacts.for_each_hit(p, walls, dt, contact_distance_factor,
                        [&](std::size_t i, const ContactGeometry& g, std::uint32_t wall_species,
                            double* history, const WallHit& hit) {
                          const ContactForce c =
                              Law::evaluate(table(p.species[i], wall_species), g, history);
                          if (c.liquid_to_i != 0.0)
                            p.liquid_flux[i] += liquid_rate(c.liquid_to_i, p.radius[i], dt);
                          if (c.active) {
                            touching += g.touching() ? 1U : 0U;
                            p.force[i] += c.force;
                            p.torque[i] += c.torque_i;
                            if (loads != nullptr && hit.feature != WallFeature::plane) {
                              // The liner takes -F; its normal points along n towards the particle.
                              const double f_n = dot(c.force, g.n);
                              const std::uint32_t t = walls.global_triangle(hit.index);
                              loads->normal[t] += f_n * dt;
                              loads->shear[t] += norm(c.force - f_n * g.n) * dt;
                              loads->sliding_work[t] += std::max(f_n, 0.0) * norm(g.v_t) * dt;
                            }
                          }
                          return c.active;
                        });
  return touching;
}

} // namespace chute::dem
