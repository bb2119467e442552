#pragma once
// Coarse graining (docs/calibration.md §6): contact parameters calibrated with spheres of one size
// carried over to parcels s times larger, so the bulk responds as it did at the calibrated size.
// Two published scaling rules: keep the cohesive stress (adhesive force ∝ s², the default) or keep
// the Bond number (adhesive force ∝ s³). E, ν, ρ, e, μ and μ_r are dimensionless or intensive and
// are kept under both.

#include "dem/contact/properties.h"

#include <string>
#include <vector>

namespace chute::dem {

enum class CoarseGrainRule {
  /// Adhesive force ∝ s²: the force per contact area, hence the bulk's cohesive and adhesive
  /// strength, stays the same (Thakur et al. 2016).
  cohesive_stress,
  /// Adhesive force ∝ s³: the ratio of adhesion to a particle's weight stays the same.
  bond_number,
};

const char* name_of(CoarseGrainRule rule);
/// "cohesive_stress" or "bond_number"; InputError naming `key` otherwise.
CoarseGrainRule parse_coarse_grain_rule(const std::string& text, const std::string& key);

/// The exponent n of the scaling factor s^n each property takes under `rule`:
/// SJKR and SJKR2 cohesion energy density k (the pull-off force ∝ k³ R² / E²): 0 and 1/3;
/// EEPA pull-off force f_o: 2 and 3; EEPA surface energy Δγ (JKR pull-off ∝ Δγ R): 1 and 2;
/// the liquid bridge's surface tension γ (capillary force ∝ γ R): 1 and 2.
struct CoarseGrainExponents {
  double cohesion_energy_density = 0.0;
  double pull_off_force = 0.0;
  double surface_energy = 0.0;
  double surface_tension = 0.0;
};
CoarseGrainExponents coarse_grain_exponents(CoarseGrainRule rule);

/// `calibrated` with every particle pair and particle-wall pair scaled from spheres of diameter
/// d_cal to parcels of diameter d = s d_cal, s = d / d_cal > 0 (s < 1 refines). Returns the
/// caveats that apply to `model` (the liquid bridge's viscous term and wet restitution depend on
/// the Stokes number, which no rule keeps), one sentence each, in `caveats` when given.
ContactProperties coarse_grained(const ContactProperties& calibrated, const ContactModelSpec& model,
                                 double s, CoarseGrainRule rule,
                                 std::vector<std::string>* caveats = nullptr);

} // namespace chute::dem
