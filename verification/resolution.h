#pragma once
// The DEM particle size against the stream (docs/verification.md "Resolution", issue 22 item 1):
// at least N particle diameters across the design's stream where its thickness is judged (the
// spoon lip), N = 10 by default; the size the rule asks for, capped by a particle count the run
// can afford, with the count estimated from the ore held up in the domain at steady flow.

#include "design/head_chute/head_chute.h"
#include "geometry/tri_mesh.h"

namespace chute::verification {

/// The ore in the domain at steady flow: the inflow times the time it spends there, on the feed
/// belt, from the discharge to the spoon lip, and on the receiving belt to the domain's end
/// [DER estimate].
struct HoldUp {
  double feed_time = 0.0;      ///< feed belt length / belt speed [s]
  double chute_time = 0.0;     ///< discharge to the spoon lip [s]
  double receiving_time = 0.0; ///< spoon lip to the domain's end along the receiving belt [s]
  double mass = 0.0;           ///< mdot x (the three times) [kg]
};

/// The hold-up of the verification's domain for the design `d` meshed as `chute` (its receiving
/// belt's far end, the domain 0.5 m beyond it), with `feed_belt_length` of feed belt.
HoldUp estimate_hold_up(const design::HeadChuteDesign& d, const design::HeadChuteInput& in,
                        const geometry::MeshAssembly& chute, double feed_belt_length);

/// Spheres of `diameter` and solid `density` that make up `mass`: 6 M / (rho pi d^3) [-].
double particle_count(double mass, double density, double diameter);

/// The resolution rule applied.
struct Resolution {
  double stream_thickness = 0.0; ///< the design's at the spoon lip [m]
  double particles_across = 0.0; ///< N, the rule's minimum [-]
  double rule_diameter = 0.0;    ///< stream_thickness / N [m]
  double rule_particles = 0.0;   ///< in the domain at the rule's diameter [-]
  double cap_diameter = 0.0;     ///< the diameter that gives max_particles [m]
  double diameter = 0.0;         ///< chosen: the larger of the two [m]
  double particles = 0.0;        ///< in the domain at the chosen diameter [-]
  double achieved_across = 0.0;  ///< stream_thickness / diameter [-]
  bool capped = false;           ///< the cap, not the rule, set the diameter
};

/// d = max(h / N, d_cap) with d_cap = (6 M / (pi rho N_max))^(1/3): the rule's diameter unless
/// that puts more than `max_particles` of the hold-up `mass` in the domain. Throws InputError
/// (verify.particles_across, verify.max_particles) for values out of range.
Resolution resolve_particle_size(double stream_thickness, double particles_across, double mass,
                                 double density, double max_particles);

} // namespace chute::verification
