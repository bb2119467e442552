#include "verification/resolution.h"

#include "core/errors.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace chute::verification {
namespace {

/// Time along a chute-flow profile, sum ds / v (trapezoids in v) [s]; a speed floor of 0.1 m/s
/// keeps a stall from making it infinite (the estimate is of a flowing stream).
double transit_time(const design::ChuteFlowResult& flow) {
  double t = 0.0;
  const auto& st = flow.stations;
  for (std::size_t k = 1; k < st.size(); ++k)
    t += (st[k].s - st[k - 1].s) / std::max(0.5 * (st[k].v + st[k - 1].v), 0.1);
  return t;
}

/// Flight time of the centroid from its discharge to where it first passes x [s].
double flight_time_to(const design::Trajectory& t, double x) {
  for (const auto& s : t.stations)
    if (s.x >= x)
      return s.t;
  return t.stations.empty() ? 0.0 : t.stations.back().t;
}

} // namespace

HoldUp estimate_hold_up(const design::HeadChuteDesign& d, const design::HeadChuteInput& in,
                        const geometry::MeshAssembly& chute, double feed_belt_length) {
  HoldUp h;
  h.feed_time = feed_belt_length / in.load.V_b;
  // Discharge to the deflector (the centroid's flight), along it, the fall to the spoon and
  // along the spoon: the design's own stream, in its own time.
  if (d.envelopes.centroid)
    h.chute_time += flight_time_to(*d.envelopes.centroid, d.deflector_entry().x);
  h.chute_time += transit_time(d.hood_flow) + transit_time(d.spoon_flow);
  if (!d.fall.stations.empty())
    h.chute_time += d.fall.stations.back().t;
  // On the receiving belt at its speed, from the lip to the domain's end (the belt's far end
  // plus the domain's 0.5 m margin, verification_setup).
  double x_end = d.spoon.x_end;
  if (const geometry::TriMesh* belt = chute.find("receiving_belt"))
    for (const auto& p : belt->vertices)
      x_end = std::max(x_end, p[0]);
  h.receiving_time = (x_end + 0.5 - d.spoon.x_end) / std::max(in.receiving.speed, 0.1);
  h.mass = in.load.mdot * (h.feed_time + h.chute_time + h.receiving_time);
  return h;
}

double particle_count(double mass, double density, double diameter) {
  return 6.0 * mass / (std::numbers::pi * density * diameter * diameter * diameter);
}

Resolution resolve_particle_size(double stream_thickness, double particles_across, double mass,
                                 double density, double max_particles) {
  if (!(particles_across >= 1.0))
    throw InputError("verify.particles_across",
                     fmt::format("= {:g} is out of range (expected >= 1)", particles_across));
  if (!(max_particles >= 1.0))
    throw InputError("verify.max_particles",
                     fmt::format("= {:g} is out of range (expected >= 1)", max_particles));
  CHUTE_REQUIRE(stream_thickness > 0.0 && mass > 0.0 && density > 0.0,
                "a stream, a hold-up and a density to size the particles by");
  Resolution r;
  r.stream_thickness = stream_thickness;
  r.particles_across = particles_across;
  r.rule_diameter = stream_thickness / particles_across;
  r.rule_particles = particle_count(mass, density, r.rule_diameter);
  r.cap_diameter = std::cbrt(6.0 * mass / (std::numbers::pi * density * max_particles));
  r.capped = r.cap_diameter > r.rule_diameter;
  r.diameter = std::max(r.rule_diameter, r.cap_diameter);
  r.particles = particle_count(mass, density, r.diameter);
  r.achieved_across = stream_thickness / r.diameter;
  return r;
}

} // namespace chute::verification
