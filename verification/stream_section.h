#pragma once
// The stream measured across a station (docs/verification.md "Stream probes"): every particle in
// a slab across the stream, not only those touching a wall, binned by their distance from the
// surface (a coarse-grained density profile, Weinhart et al. 2012). The stream is the layer from
// the surface up to where the profile falls below half its peak; above it, ore falling onto the
// stream is not counted. Mass-weighted mean velocity, the mass flux through the station, and the
// stream's thickness twice: from the flux (h = mdot / (rho_b V w)) and from the profile's edge.

#include "dem/particles.h"

#include <cstddef>
#include <optional>
#include <vector>

namespace chute::verification {

/// A station across the stream in the x-y plane: the surface point it starts from, the stream's
/// direction there (a unit vector) and the slab counted about it.
struct StreamStation {
  double x = 0.0, y = 0.0;   ///< surface point (the spoon lip, a point on the belt) [m]
  double tx = 1.0, ty = 0.0; ///< unit tangent, the stream's direction of travel
  double half_length = 0.1;  ///< slab |s| <= half_length along the tangent [m]
  double max_depth = 0.6;    ///< particles with normal distance n in [-R, max_depth] [m]
  double half_width = 1.0;   ///< |z| <= half_width [m]
  double rest_speed = 0.1;   ///< slower particles are not the stream [m/s]
  double bin_width = 0.02;   ///< of the depth profile (one particle diameter) [m]
  /// The surface's curvature upstream of the slab's end (its downstream edge, along = +L): a
  /// concave arc of radius 1 / curvature (the spoon's R_2), its centre on the normal side of the
  /// end, over the last `curved_length` before the end measured along the end's tangent. There
  /// a particle's depth is its distance from the arc, and its velocity is turned back by the
  /// angle between the arc's tangent beside it and the end's, so that a stream following the
  /// surface reads the end's direction (docs/verification.md "Stream probes") [1/m].
  double curvature = 0.0;
  double curved_length = 0.0; ///< [m]
  /// Only the stream as it lands: particles clear of the surface by a radius of daylight (centre
  /// more than 2 R above it: a coarse pack's top spheres stand up to a radius proud of its mean
  /// depth, and ore turned by the pile it lands on sits within one) and moving towards it, all of
  /// them averaged (no layer edge: a falling sheet has no ore on top of it) and weighted by their
  /// flux towards the surface, m (-v . n): a slab's mass weighting would count each particle by
  /// its time in the slab, favouring the slow fallers. For the receiving belt, where ore that has
  /// landed is soon dragged to the belt's speed, which says nothing of the stream's.
  bool arriving_only = false;
  /// With arriving_only: also clear of a burden already on the belt, its top this high [m].
  double clear_height = 0.0;
  /// Normal (towards the stream) = the tangent turned +90 deg: (-ty, tx).
  double nx() const { return -ty; }
  double ny() const { return tx; }
};

/// One sample of a station: sums over the particles in its slab.
struct StreamSample {
  std::size_t count = 0;
  double mass = 0.0;       ///< sum m [kg]
  double momentum_x = 0.0; ///< sum m v_x [kg m/s]
  double momentum_y = 0.0; ///< sum m v_y [kg m/s]
  double mass_flow = 0.0;  ///< sum m (v . t) / (2 half_length) [kg/s]
  double width = 0.0;      ///< z extent of the particles (max z - min z + 2 R_mean) [m]
  /// With arriving_only: sum m (-v . n) and sum m (-v . n) v_x, v_y [kg m/s, kg m^2/s^2].
  double arrival_flux = 0.0, arrival_momentum_x = 0.0, arrival_momentum_y = 0.0;
  /// With arriving_only, the same flux along the slab: per bin j of particles at a distance
  /// in [j w_b, (j + 1) w_b) from the slab's upstream edge (s + L), sum m (-v . n) and
  /// sum m (-v . n) (v . t).
  std::vector<double> arrival_bin_flux, arrival_bin_flux_along;
  /// The depth profile: per bin k of centres with n in [k w_b, (k + 1) w_b) (n < 0 in bin 0),
  /// sum m, sum m v_x, sum m v_y and sum m (v . t).
  std::vector<double> bin_mass, bin_momentum_x, bin_momentum_y, bin_flux;
  /// The same bins' moments in the position s along the slab (from its centre, in [-L, L]):
  /// sum m s, sum m s^2, sum m s v_x, sum m s v_y, for the velocity at the slab's end.
  std::vector<double> bin_s, bin_s2, bin_s_momentum_x, bin_s_momentum_y;
};

/// Sums the particles of `p` (owned ones, 0..n_local) that lie in the station's slab and move
/// faster than its rest speed in its direction (v . t > 0).
StreamSample measure_stream(const StreamStation& station, const dem::ParticleStore& p);

/// A station's samples averaged over a window.
struct StreamAverage {
  std::size_t samples = 0; ///< with particles in the slab
  double speed = 0.0;      ///< |sum m v| / sum m over the layer of all samples [m/s]
  double direction = 0.0;  ///< atan2(-V_y, V_x): below horizontal [rad]
  double along = 0.0;      ///< V . t [m/s]
  /// The layer's velocity at the slab's downstream end (s = +L): the mass-weighted least-squares
  /// line V(s) = V_mean + b (s - s_mean), b = cov_m(s, V) / var_m(s), evaluated there. A stream
  /// that speeds up or slows along the slab reads its state at the end (the spoon's lip), not
  /// the slab's middle; a uniform one reads the same as the mean.
  double end_speed = 0.0, end_direction = 0.0; ///< [m/s], [rad]
  /// With arriving_only: sum m (-v . n) v / sum m (-v . n): the landing stream's velocity as
  /// its flux carries it onto the surface.
  double arrival_speed = 0.0, arrival_direction = 0.0, arrival_along = 0.0; ///< [m/s], [rad], [m/s]
  /// With arriving_only: the arriving stream by distance from the slab's upstream edge (for the
  /// receiving belt, from the lip), one entry per bin of the profile's width that any flux
  /// crossed: where the ore lands and at what speed along the surface it arrives there.
  struct ArrivalBin {
    double from = 0.0, to = 0.0; ///< distance from the upstream edge [m]
    double flux_share = 0.0;     ///< of the window's arriving flux [-]
    double along = 0.0;          ///< flux-weighted V . t [m/s]
  };
  std::vector<ArrivalBin> arrival_profile;
  double mass_flow = 0.0; ///< in the stream layer, mean over the samples (empty ones: 0) [kg/s]
  double width = 0.0;     ///< mean over the samples with particles [m]
  /// The stream layer's edge: the first bin above the profile's peak holding less than half the
  /// peak's mass (of the window's summed profile) [m].
  double envelope = 0.0;
  double layer_share = 0.0; ///< of the slab's mass inside the layer [-]
  /// mdot / (rho_b (V . t) w): the thickness a stream of bulk density rho_b needs to carry the
  /// measured flux at the measured speed and width [m].
  double flux_thickness = 0.0;
};

/// Averages `samples` (all of the window, empty ones included) over the stream layer of their
/// summed depth profile; nothing when no sample holds particles. `bulk_density`: rho_b of the
/// stream [kg/m^3]; `width`: the stream width to use, or nothing for the measured one.
std::optional<StreamAverage> average_stream(const StreamStation& station,
                                            const std::vector<StreamSample>& samples,
                                            double bulk_density,
                                            std::optional<double> width = std::nullopt);

} // namespace chute::verification
