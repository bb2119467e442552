#pragma once
// Judging a built head chute under another input (docs/models.md §4.8c): the geometry a design
// chose is held fixed and the stream of another throughput, belt speed or ore is flown onto it,
// run over it and landed, with the design's own constraints. For the propagation of property and
// operating uncertainty through a chute that has been designed (issue 19).

#include "design/head_chute/head_chute.h"

namespace chute::design {

/// A built head chute (hood or impact plate, spoon, lead-in: the geometry of `built`) judged
/// under `in` (another throughput, belt speed, ore properties): the stream flown from the
/// pulley to where it meets the deflector, the CVODE flows on hood and spoon, the fall, the
/// lip and landing, the spoon build-up and the surface adhesion (§4.8b); the same constraints
/// as the design, their margins from this evaluation.
///
/// Held fixed from `built`: hood (or plate), its extension, spoon, lead-in. Recomputed under `in`:
/// the discharge, the upper boundary (and, for a plate, the centroid) flown onto the deflector,
/// the entry point, impingement and glancing loss there, every flow, the fall, the lip, the
/// landing and the §4.8b bond depths. The constraints carry the design's names, units and order
/// (`active` is false: no search); where the stream misses the deflector (passes over its
/// upstream end or below it) or the fall misses the spoon, a failed constraint "stream meets the
/// hood" (or "... impact plate"), "stream falls onto the spoon" leads the list with the miss
/// distance. `status` as the design's: no_discharge, constrained or designed. `candidates` is 0.
///
/// Throws InputError for `in` the design would refuse (validate) and when `in` and `built`
/// disagree on the deflector (impact-plate limits for a hood, or none for a plate). Thread-safe:
/// nothing shared between calls.
HeadChuteDesign evaluate_head_chute(const HeadChuteInput& in, const HeadChuteDesign& built);

/// The built chute judged with its stream run without side-wall friction: evaluate_head_chute
/// with the side-wall to base pressure ratio K_v = 0 (docs/models.md, the chute-flow model's
/// side-wall term), the rest of `in` as given. What the middle of a wide stream sees, far from
/// the side walls: the design to set beside a DEM slice periodic across the chute width
/// (docs/verification.md "Periodic slice"). A stream narrower than the chute (not confined) has
/// no side-wall friction anyway and comes out as evaluate_head_chute(in, built).
HeadChuteDesign without_side_wall_friction(const HeadChuteInput& in, const HeadChuteDesign& built);

/// The built chute judged as a DEM slice periodic across the chute width runs it
/// (docs/verification.md "Periodic slice"): without side-wall friction, and from the burden the
/// slice carries, a rectangle as wide as the stream on the chute surfaces (b_s) with the whole
/// mass flow, i.e. the slice's uniform depth ṁ / (ρ_b V_b b_s), instead of the troughed
/// section's crest and centroid. The discharge, the free flight and the deflector's entry then
/// start from the slice's own burden; b_s, and so every thickness and pressure on the chute, is
/// unchanged.
HeadChuteDesign as_periodic_slice(const HeadChuteInput& in, const HeadChuteDesign& built);

} // namespace chute::design
