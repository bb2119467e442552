#pragma once
// Mohr-circle constructions on a yield locus [STD] (docs/models.md §1.3): the unconfined
// yield strength sigma_c, the major consolidation circle through the pre-shear point (sigma_1,
// sigma_2, tangency point) and the effective angle of internal friction delta.

#include "design/material/yield_locus.h"

#include <optional>
#include <string>
#include <vector>

namespace chute::design {

struct MohrCircle {
  double centre = 0.0; ///< sigma_ave [Pa]
  double radius = 0.0; ///< r_P [Pa]
  double sigma_1() const { return centre + radius; }
  double sigma_2() const { return centre - radius; }
  /// Stresses on the plane whose normal is at `alpha` [rad] to the major principal direction.
  StressPoint on_plane(double alpha) const;
};

/// The circle with centre on the sigma axis tangent to `locus` at sigma_T.
MohrCircle tangent_circle(const YieldLocus& locus, double sigma_T);

struct UnconfinedStrength {
  double sigma_c = 0.0; ///< unconfined yield strength [Pa]
  double sigma_T = 0.0; ///< tangency point on the locus [Pa]
};

/// The circle through the origin tangent to the locus; sigma_c = 2 * centre. Linear loci use the
/// closed form 2 b cos(phi_t) / (1 - sin(phi_t)); Warren Spring loci a bracketed root search.
UnconfinedStrength unconfined_yield_strength(const YieldLocus& locus);

struct ConsolidationCircle {
  enum class Status {
    tangent,     ///< the circle through P tangent to the locus, as Jenike's construction wants
    end_point,   ///< P lies above the locus: circle tangent at P's end point (data-quality warning)
    no_tangency, ///< no tangency on the locus' domain (P far below a Warren Spring locus)
  };
  Status status = Status::tangent;
  MohrCircle circle;
  double sigma_T = 0.0, tau_T = 0.0; ///< tangency point [Pa]
  /// Effective angle of internal friction; empty when sigma_2 <= 0 (no EYL through the origin).
  std::optional<double> delta;
  std::vector<std::string> warnings;
};

/// Major consolidation circle through the pre-shear point `pre_shear`, tangent to the locus.
ConsolidationCircle major_consolidation_circle(const YieldLocus& locus, StressPoint pre_shear);

} // namespace chute::design
