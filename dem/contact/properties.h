#pragma once
// The physical properties a case file gives, before mixing: per species (particles and wall
// liners), per species pair, and global liquid and option settings. Contact laws mix them into
// their own per-pair parameters once at set-up (contact/params.h). Names follow the seed
// nomenclature; the LIGGGHTS property each maps to is given for the export
// (docs/dem/output-and-export.md §6.2).

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace chute::dem {

/// One species: an ore particle class or a wall material (liner, belt).
struct Material {
  std::string name;
  double youngs_modulus = 0.0; ///< E [Pa] (youngsModulus)
  double poisson_ratio = 0.0;  ///< ν [-] (poissonsRatio)
  double density = 0.0;        ///< ρ [kg/m³]; walls: 0 (not used)
  double contact_angle = 0.0;  ///< liquid contact angle θ [rad] (contactAngle, in degrees there)
  double liquid_content = 0.0; ///< initial surface liquid s of inserted particles, volume fraction
  bool is_wall = false;
};

/// Properties of one species pair (symmetric).
struct Interaction {
  double restitution = 0.5;             ///< e [-] (coefficientRestitution), 0.05 < e <= 1
  double friction = 0.5;                ///< μ [-] (coefficientFriction)
  double rolling_friction = 0.0;        ///< μ_r [-] (coefficientRollingFriction)
  double cohesion_energy_density = 0.0; ///< k: Ω_CED (pairs) or Ω_AED (walls) [J/m³]
  // EEPA (docs/dem/contact-laws.md §3.7)
  double unloading_stiffness_ratio = 1.0; ///< k_2/k_1 >= 1 (UnloadingStiffness)
  double pull_off_force = 0.0;            ///< f_o [N], negative = attractive (pullOffForce)
  double surface_energy = 0.0;            ///< Δγ [J/m²] (surfaceEnergy)
};

/// Global liquid-bridge (Easo) settings (docs/dem/contact-laws.md §3.5).
struct LiquidBridge {
  double surface_tension = 0.072;     ///< γ [N/m]
  double viscosity = 1.0e-3;          ///< μ_f [Pa s]
  double min_separation_ratio = 1.01; ///< λ_min [-]
  double max_separation_ratio = 1.1;  ///< λ_max [-]
};

/// EEPA exponents (global in LIGGGHTS).
struct EepaExponents {
  double overlap = 1.5;  ///< n (overlapExponent)
  double adhesion = 1.5; ///< x (adhesionExponent)
};

/// Switches that mirror LIGGGHTS' model options (docs/dem/contact-laws.md §2).
struct ContactOptions {
  bool limit_force = false;       ///< clip F_n >= 0 (no tensile damping); EEPA: on in LIGGGHTS
  bool tangential_damping = true; ///< dashpot on the tangential spring
  bool tangential_reduce = false; ///< cohesion enters the Coulomb limit
};

/// Everything a contact law is mixed from. interactions is n x n, row-major over species.
struct ContactProperties {
  std::vector<Material> species;
  std::vector<Interaction> interactions;
  LiquidBridge liquid;
  EepaExponents eepa;
  ContactOptions options;

  std::size_t species_count() const { return species.size(); }
  const Interaction& interaction(std::size_t a, std::size_t b) const {
    return interactions[a * species.size() + b];
  }
  Interaction& interaction(std::size_t a, std::size_t b) {
    return interactions[a * species.size() + b];
  }
};

} // namespace chute::dem

namespace chute::dem {

/// The contact law a case chooses (docs/dem/contact-laws.md §4): one normal model, one cohesion
/// term (or the SJKR + Easo sum the research used), one rolling-resistance model. The tangential
/// model is always Mindlin with history and a Coulomb limit.
///
/// A slot's model is named by its case-file word, the `word` trait of its header: the registry
/// matches a spec to a law by these words (dem/contact/law_table.h), so a new model needs no
/// enumerator here. The named constants are for code that tests for one production model
/// (`spec.normal == NormalModel::eepa`); registry.cpp checks at compile time that each one is the
/// word of a model in the production lists.
struct NormalModel {
  std::string_view word;
  friend constexpr bool operator==(const NormalModel&, const NormalModel&) = default;
  static const NormalModel hertz, eepa;
};
inline constexpr NormalModel NormalModel::hertz{"hertz"};
inline constexpr NormalModel NormalModel::eepa{"eepa"};

struct CohesionModel {
  std::string_view word;
  friend constexpr bool operator==(const CohesionModel&, const CohesionModel&) = default;
  static const CohesionModel none, sjkr, sjkr2, easo, sjkr_easo, dmt, sjkr_dmt;
};
inline constexpr CohesionModel CohesionModel::none{"none"};
inline constexpr CohesionModel CohesionModel::sjkr{"sjkr"};
inline constexpr CohesionModel CohesionModel::sjkr2{"sjkr2"};
inline constexpr CohesionModel CohesionModel::easo{"easo"};
inline constexpr CohesionModel CohesionModel::sjkr_easo{"sjkr+easo"};
inline constexpr CohesionModel CohesionModel::dmt{"dmt"};
inline constexpr CohesionModel CohesionModel::sjkr_dmt{"sjkr+dmt"};

struct RollingModel {
  std::string_view word;
  friend constexpr bool operator==(const RollingModel&, const RollingModel&) = default;
  static const RollingModel none, cdt, epsd2;
};
inline constexpr RollingModel RollingModel::none{"none"};
inline constexpr RollingModel RollingModel::cdt{"cdt"};
inline constexpr RollingModel RollingModel::epsd2{"epsd2"};

struct ContactModelSpec {
  NormalModel normal = NormalModel::hertz;
  CohesionModel cohesion = CohesionModel::none;
  RollingModel rolling = RollingModel::none;
};

} // namespace chute::dem
