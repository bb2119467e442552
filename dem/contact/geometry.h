#pragma once
// What a contact law sees of one contact (particle-particle or particle-wall), computed once per
// pair by the pair or wall routine, and what it returns. Conventions: docs/dem/contact-laws.md §0 —
// the normal n points from the partner j (or the wall) towards particle i; delta_n > 0 means the
// surfaces overlap; forces are those on i.

#include "dem/vec3.h"

namespace chute::dem {

struct ContactGeometry {
  Vec3 n;                ///< unit normal, from j (or the wall's contact point) towards i
  double delta_n = 0.0;  ///< overlap δ_n = R_i + R_j − r (wall: R_i − d); negative is a gap D
  double r = 0.0;        ///< centre distance r (wall: centre-to-contact-point distance d) [m]
  double R_i = 0.0;      ///< radius of i [m]
  double R_j = 0.0;      ///< radius of j; 0 for a wall [m]
  double R_star = 0.0;   ///< R* = R_i R_j/(R_i + R_j); wall: R_i [m]
  double m_i = 0.0;      ///< mass of i [kg]
  double m_j = 0.0;      ///< mass of j; 0 for a wall [kg]
  double m_star = 0.0;   ///< m* = m_i m_j/(m_i + m_j); wall: m_i [kg]
  double c_i = 0.0;      ///< lever arm of i: R_i − δ_n/2, walls too (as LIGGGHTS) [m]
  double c_j = 0.0;      ///< lever arm of j: R_j − δ_n/2; 0 for a wall [m]
  double v_n = 0.0;      ///< (v_i − v_j)·n, negative while approaching [m/s]
  Vec3 v_t;              ///< tangential slip velocity of i's surface over j's at the contact [m/s]
  Vec3 omega_rel;        ///< ω_i − ω_j (wall: ω_i) [rad/s]
  double liquid_i = 0.0; ///< surface liquid content s_i (volume fraction) [-]
  double liquid_j = 0.0; ///< s_j; 0 for a (dry) wall [-]
  double dt = 0.0;       ///< time step Δt [s]
  bool is_wall = false;

  bool touching() const { return delta_n > 0.0; }
};

/// The outcome of one contact evaluation. Torques follow docs/dem/contact-laws.md §3.2 (tangential)
/// and §3.3 (rolling); liquid moves only when a bridge ruptures (§3.5) and is a volume [m³].
struct ContactForce {
  Vec3 force;               ///< on i; j receives −force [N]
  Vec3 torque_i;            ///< on i [N m]
  Vec3 torque_j;            ///< on j [N m]
  double liquid_to_i = 0.0; ///< liquid volume gained by i at a rupture this step [m³]
  double liquid_to_j = 0.0; ///< liquid volume gained by j [m³]
  bool active = false; ///< the contact carries state to keep (touching, or a bridge still intact)
};

} // namespace chute::dem
