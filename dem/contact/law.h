#pragma once
// A contact law composed at compile time from a normal model, Mindlin tangential friction, a
// cohesion term and a rolling-resistance model (docs/dem/contact-laws.md §1). evaluate() calls the
// slots in a fixed order: normal → cohesion → tangential → rolling (docs/dem/contact-laws.md §0),
// and applies the project's reset rule: a contact that is neither touching nor held by a live
// liquid bridge returns ContactForce{} (active = false) with its whole history zeroed. A rupture
// step is the one exception: it also returns the liquid moved (liquid_to_i/j), still with active =
// false.
//
// History layout (history_size doubles, zero for a new contact):
//   [normal | tangential ξ (3) | cohesion | rolling]

#include "dem/contact/cohesion/none.h"
#include "dem/contact/geometry.h"
#include "dem/contact/properties.h"
#include "dem/contact/rolling/rolling.h"
#include "dem/contact/slots.h"
#include "dem/contact/tangential/mindlin.h"

#include <array>
#include <cstddef>
#include <cstdint>

namespace chute::dem {

namespace detail {
/// "hertz + mindlin + sjkr + epsd2": the empty slots' names are left out.
template <class N, class C, class R> struct LawName {
  static constexpr std::array<char, 80> text = [] {
    std::array<char, 80> out{};
    std::size_t k = 0;
    auto put = [&](const char* s) {
      for (std::size_t i = 0; s[i] != '\0'; ++i)
        out[k++] = s[i];
    };
    put(N::name);
    put(" + ");
    put(Mindlin::name);
    if (C::name[0] != '\0') {
      put(" + ");
      put(C::name);
    }
    if (R::name[0] != '\0') {
      put(" + ");
      put(R::name);
    }
    return out;
  }();
};

inline void zero(double* h, std::size_t n) {
  for (std::size_t k = 0; k < n; ++k)
    h[k] = 0.0;
}
} // namespace detail

template <NormalSlot N, CohesionSlot C = NoCohesion, RollingSlot R = NoRolling> struct ContactLaw {
  using Normal = N;
  using Cohesion = C;
  using Rolling = R;

  struct Params {
    typename N::Params normal;
    typename Mindlin::Params tangential;
    typename C::Params cohesion;
    typename R::Params rolling;
  };

  static constexpr std::size_t normal_offset = 0;
  static constexpr std::size_t tangential_offset = N::history_size;
  static constexpr std::size_t cohesion_offset = tangential_offset + Mindlin::history_size;
  static constexpr std::size_t rolling_offset = cohesion_offset + C::history_size;
  static constexpr std::size_t history_size = rolling_offset + R::history_size;
  static constexpr const char* name = detail::LawName<N, C, R>::text.data();
  /// Touching contacts only exert forces and every slot is branch_free (slots.h): the pair pass
  /// may evaluate the law on batches of contacts (dem/force_pass.h).
  static constexpr bool batched =
      !C::has_range && branch_free<N>() && branch_free<C>() && branch_free<R>();

  /// The model choice this law implements, named by the slots' case-file words.
  static constexpr ContactModelSpec spec() {
    return {NormalModel{N::word}, CohesionModel{C::word}, RollingModel{R::word}};
  }

  /// Mixed parameters of one species pair; species_j may be a wall material. Throws InputError.
  static Params mix(const ContactProperties& props, std::uint32_t species_i,
                    std::uint32_t species_j) {
    return {N::mix(props, species_i, species_j), Mindlin::mix(props, species_i, species_j),
            C::mix(props, species_i, species_j), R::mix(props, species_i, species_j)};
  }

  /// f_c: pairs are listed while r <= f_c (R_i + R_j) + skin (1 for contact-only laws).
  static double contact_distance_factor(const ContactProperties& props) {
    return C::contact_distance_factor(props);
  }

  CHUTE_DEM_HOT static ContactForce evaluate(const Params& p, const ContactGeometry& g,
                                             double* history) {
    if (!g.touching()) {
      ContactForce out;
      if constexpr (C::has_range) {
        double* h_n = history + normal_offset;
        double* h_t = history + tangential_offset;
        double* h_c = history + cohesion_offset;
        double* h_r = history + rolling_offset;
        const CohesionResult c = C::separated(p.cohesion, g, h_c);
        // LIGGGHTS' surfacesClose: normal, tangential and rolling history restart.
        detail::zero(h_n, N::history_size);
        detail::zero(h_t, Mindlin::history_size);
        detail::zero(h_r, R::history_size);
        if (!c.active) {
          detail::zero(h_c, C::history_size);
          out.liquid_to_i = c.liquid_to_i;
          out.liquid_to_j = c.liquid_to_j;
          return out;
        }
        // Separated bridge: lever arms are the full radii.
        const Vec3 nxf = cross(g.n, c.tangential);
        out.force = c.normal * g.n + c.tangential;
        out.torque_i = -g.R_i * nxf;
        out.torque_j = -g.R_j * nxf;
        out.active = true;
        return out;
      } else {
        detail::zero(history, history_size);
        return out;
      }
    }

    return evaluate_touching(p, g, history + normal_offset, history + tangential_offset,
                             history + cohesion_offset, history + rolling_offset);
  }

  /// evaluate() for a touching contact (g.delta_n > 0), each slot's history by its own pointer
  /// (the batched pass keeps each slot's in its own array: a group of 3 doubles per contact
  /// vectorises, the 6 of Mindlin + EPSD2 together do not). When every slot is branch_free this
  /// has no branch, and the batched pair pass runs it on several contacts at once.
  CHUTE_DEM_HOT static ContactForce evaluate_touching(const Params& p, const ContactGeometry& g,
                                                      double* h_n, double* h_t, double* h_c,
                                                      double* h_r) {
    ContactForce out;
    const NormalResult nr = N::force(p.normal, g, h_n);
    const CohesionResult c = C::touching(p.cohesion, g, h_c);
    const double coulomb = choose(p.tangential.reduce, nr.force + c.normal, nr.force);
    const Vec3 f_t = Mindlin::force(p.tangential, g, nr, coulomb, h_t);
    const Vec3 m_r = R::torque(p.rolling, g, nr, coulomb, h_r);

    const Vec3 shear = f_t + c.tangential;
    const Vec3 nxf = cross(g.n, shear);
    out.force = (nr.force + c.normal) * g.n + shear;
    out.torque_i = -g.c_i * nxf - m_r;
    out.torque_j = -g.c_j * nxf + m_r;
    out.active = true;
    return out;
  }

  /// Undamped impact duration of the normal model (docs/dem/contact-laws.md §3.1) for the time-step
  /// check.
  static double collision_time(const Params& p, double m_star, double R_star, double v_impact) {
    return N::collision_time(p.normal, m_star, R_star, v_impact);
  }
};

} // namespace chute::dem
