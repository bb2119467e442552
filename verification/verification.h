#pragma once
// `chute verify`: the designed head chute, meshed, run through the DEM with the plant's inflow
// (ore loaded onto the feed belt at the design throughput and belt speed), and the simulation
// compared with the design's predictions (docs/verification.md). Probes sample the simulation as
// it runs; evaluate() turns the samples into the comparison and a verdict per chute part.

#include "verification/agreement.h"
#include "verification/falling_stream.h"
#include "verification/stream_section.h"
#include "verification/verify_settings.h"

#include "dem/setup.h"
#include "dem/simulation.h"
#include "design/head_chute/head_chute.h"
#include "geometry/head_chute_mesh.h"
#include "geometry/tri_mesh.h"

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace chute::verification {

/// The DEM run for a design: the case's dem materials and contact law, the chute's meshes as
/// walls (each part's liner is a wall species of that name), a stream onto the feed belt at the
/// design throughput, and a domain around it all. With settings.slice_width w: a slice periodic
/// along z, z in [-w/2, w/2], without the side walls and skirts, its stream over the slice width
/// at the design's throughput per unit width of its stream, mdot w / b_s. `dem`: the case's DEM
/// set-up (materials, law, gravity); `settings`: the verify section.
dem::SimulationSetup verification_setup(const dem::SimulationSetup& dem,
                                        const VerifySettings& settings,
                                        const design::HeadChuteDesign& d,
                                        const design::HeadChuteInput& in,
                                        const geometry::MeshAssembly& chute, double end_time);

/// A packed inflow's solid fraction (docs/verification.md "The inflow"): the design's bulk
/// density over the DEM particle density, ρ_b / ρ_p with ρ_b = ṁ / (A_b V_b) from the design's
/// burden section, at most max_inflow_solid_fraction.
double inflow_solid_fraction(const design::HeadChuteDesign& d, const design::HeadChuteInput& in,
                             double rho_p);
/// A packed inflow's height h across a burden `width` wide: ṁ / (φ ρ_p V_b w), raised until the
/// lattice layers of `sizes` carry ṁ in it (dem::densest_lattice_fraction) [m].
double packed_inflow_height(double mdot, double phi, double rho_p, double V_b, double width,
                            const std::vector<dem::SizeClass>& sizes);
/// A random pack of equal spheres poured under gravity settles at a solid fraction of about
/// 0.58-0.62 (random loose to poured packing; Scott 1960, Onoda & Liniger 1990); a packed inflow
/// denser than that would be a crystal, not the ore's bulk.
constexpr double max_inflow_solid_fraction = 0.6;

/// A periodic slice (VerifySettings::slice_width, docs/verification.md "Periodic slice") is at
/// least this many of the largest DEM particle's diameters wide: the DEM's periodic boundary needs
/// two neighbour cut-offs (about 3 diameters), and a slice a few particles wide would impose its
/// period on the stream's structure [DER; periodic chute flows: GDR MiDi 2004, Silbert et al.
/// 2001 use 10 d and more].
constexpr double min_slice_diameters = 5.0;
/// Below this many diameters the report warns that the slice may be too narrow.
constexpr double advised_slice_diameters = 10.0;

/// The chute parts a slice leaves out: the side walls and the skirts.
bool is_side_part(const std::string& part);

/// InputError naming verify.slice_width unless min_slice_diameters d_max <= w <= chute width.
void check_slice_width(double w, const VerifySettings& settings, double chute_width);

/// The factor from a slice's mass flows to the full stream's: b_s / w (the design's stream width
/// on hood and spoon over the slice width); 1 without a slice.
double slice_flow_scale(const VerifySettings& settings, const design::HeadChuteDesign& d);

/// The comparison of the along-belt landing speed is named this.
inline constexpr const char* landing_speed_quantity = "speed along the receiving belt at landing";

/// One quantity the design predicts and the simulation measures.
struct Comparison {
  std::string quantity; ///< "exit speed at the spoon lip", ...
  std::string unit;     ///< display unit of both values
  std::optional<double> predicted;
  std::optional<double> simulated;
  std::string note;
};

/// Build-up on one liner part over the run.
struct PartVerdict {
  std::string part;
  double retained_mass = 0.0; ///< at the end [kg]
  double thickness = 0.0;     ///< deposit thickness at the end [m]
  double growth_rate = 0.0;   ///< of the retained mass over the averaging window [kg/s]
  double growth_error = 0.0;  ///< its standard error (least squares) [kg/s]
  std::string verdict;        ///< self-cleaning, coats, builds up, blocks
};

/// One sample of the run. The masses from `delivered` on are a partition of the inserted mass by
/// particle class (docs/verification.md "Mass balance"): inserted = delivered + sum retained +
/// in_stream + spilled + carried_back, to round-off.
struct TimeSample {
  double t = 0.0;
  double mass_inserted = 0.0, mass_out = 0.0, mass_in_domain = 0.0;
  std::vector<double> retained; ///< per liner part: touching it and at rest [kg]
  /// Chute fill level: bulk volume of the ore at rest inside the chute's section over the chute's
  /// volume (side-wall outline area x width) [-].
  double fill = 0.0;
  /// Mass flow past the spoon lip in this sample: the lip station's sum m (v . t) / slab length
  /// over every moving particle of its slab [kg/s].
  double lip_mass_flow = 0.0;
  double delivered = 0.0;    ///< left the domain without having escaped or been carried back [kg]
  double in_stream = 0.0;    ///< in the domain and in no other class (moving, on the belts) [kg]
  double spilled = 0.0;      ///< escaped the envelope: still in the domain or left since [kg]
  double carried_back = 0.0; ///< taken under the pulley: still in the domain or left since [kg]
  /// inserted - (delivered + retained + in_stream + spilled + carried_back) [kg]
  double balance_residual() const;
};

/// Ore that left the chute's envelope at one place, over the whole run.
struct Spill {
  std::string place; ///< "over the hood", "outside the side walls", ...
  double mass = 0.0; ///< [kg]
  std::size_t particles = 0;
  double first_time = 0.0; ///< first seen outside [s]
};

struct VerificationResult {
  std::vector<Comparison> comparisons;
  std::vector<PartVerdict> parts;
  std::vector<TimeSample> history;
  bool blocked = false;
  std::optional<double> blockage_time; ///< [s]
  std::string blockage_cause;          ///< "outflow" or "fill level"
  double peak_fill = 0.0;              ///< largest fill level sampled [-]
  /// The part with most retained mass when it blocked; empty when no liner part holds ore at rest
  /// (the hold-up is then in the moving stream).
  std::string blockage_place;
  double blockage_place_mass = 0.0; ///< retained on it at the end [kg]
  double inflow_rate = 0.0;         ///< into the DEM: the design's, or a slice's share [kg/s]
  double outflow_rate = 0.0;        ///< over the averaging window, of the DEM [kg/s]
  /// A periodic slice's width [m], and the factor b_s / w from its mass flows to the full
  /// stream's (the comparisons' simulated mass flows are scaled by it; 1 without a slice).
  std::optional<double> slice_width;
  double slice_flow_scale = 1.0;
  std::vector<Spill> spills; ///< places with escaped ore, most mass first
  /// Steady state (steady_state.h): reached by every series, from `steady_from`; the averages are
  /// over [window_start, end] (the steady window, or the second half when not reached).
  bool steady = false;
  double steady_from = 0.0, window_start = 0.0; ///< [s]
  std::string steady_note;                      ///< which series, and why not steady
  /// Stream envelope: per station x, the simulated 5 % / mean / 95 % heights of particles in free
  /// flight and the predicted lower / centroid / upper heights.
  struct Station {
    double x = 0.0;
    std::optional<double> sim_low, sim_mean, sim_high;
    std::optional<double> lower, centroid, upper;
  };
  std::vector<Station> stations;
  /// The ore arriving on the receiving belt by distance past the lip (stream_section.h), over
  /// the averaging window: the design keeps one along-belt speed over the whole fall.
  std::vector<StreamAverage::ArrivalBin> landing_profile;
  double design_landing_distance = 0.0; ///< past the lip, where the design's stream lands [m]
  /// The falling stream between the deflector and the spoon's lead-in (falling_stream.h), over
  /// the averaging window; nothing when the fall leaves no band or no ore was tracked across it.
  std::optional<FallingStream> falling_stream;
  /// The particles of the last sample in the x-y plane with their speed, for the side view (all
  /// of them up to snapshot_limit, every k-th beyond).
  struct Particle {
    double x = 0.0, y = 0.0; ///< centre [m]
    double radius = 0.0;     ///< [m]
    double speed = 0.0;      ///< [m/s]
  };
  std::vector<Particle> snapshot;
  /// Each prediction against the DEM with its band and judgement, and the headline
  /// (agreement.h); judged only over the steady window.
  AgreementSummary agreement;
  /// Particles across the design's stream at the lip: exit_thickness / the verification's mean
  /// particle diameter (resolution.h) [-].
  double particles_across_lip = 0.0;
  /// The same for the DEM's stream: its thickness from the flux at the lip / the mean diameter;
  /// nothing when the lip station saw no stream [-].
  std::optional<double> dem_particles_across_lip;
};

/// The comparison whose quantity starts with `prefix` ("exit speed at the spoon lip"), or null.
const Comparison* find_comparison(const VerificationResult& r, std::string_view prefix);

/// The arriving stream slowing over the landing footprint (docs/verification.md "Where the
/// landing speed is lost"): the ore arriving in the footprint's first bin past the lip against
/// the whole footprint's flux-weighted along-belt speed, and the design's, which its fall keeps.
struct LandingSlowdown {
  double near_to = 0.0;                 ///< the first bin ends this far past the lip [m]
  double near_along = 0.0;              ///< the ore arriving there [m/s]
  double footprint_along = 0.0;         ///< the whole footprint's [m/s]
  double design_along = 0.0;            ///< the design's along-belt landing speed [m/s]
  double design_landing_distance = 0.0; ///< the design's landing point past the lip [m]
};

/// The slowdown when the footprint shows one: at least two bins, the landing speed compared, and
/// the first bin faster than the footprint by at least `threshold` of the design's speed;
/// otherwise nothing (the fall keeps the along-belt speed, as the design's does).
std::optional<LandingSlowdown> landing_slowdown(const VerificationResult& r,
                                                double threshold = 0.02);

/// The liner loads and the slip for the wear indicator are integrated from this time: the second
/// half of the run (the steady window is found only after it) [s].
double liner_loads_from(double end_time);

/// The side view keeps at most this many particles (an SVG of 20 000 dots is about 1.5 MB).
constexpr std::size_t snapshot_limit = 20000;

class VerificationProbes {
public:
  /// `mesh`: the options `chute` was meshed with (for the chute's section, the fill level's
  /// volume and the envelope); `settings`: rest speed and blockage fill fraction.
  VerificationProbes(const design::HeadChuteDesign& d, const design::HeadChuteInput& in,
                     const geometry::MeshAssembly& chute,
                     const geometry::HeadChuteMeshOptions& mesh, const VerifySettings& settings,
                     double end_time);
  ~VerificationProbes();
  VerificationProbes(const VerificationProbes&) = delete;
  VerificationProbes& operator=(const VerificationProbes&) = delete;

  void sample(const dem::Simulation& sim);
  VerificationResult evaluate(std::optional<double> predicted_carry_back) const;
  /// Per wall triangle of the run (the chute's parts in order, triangles in part order; a slice
  /// leaves out the side walls and skirts, as verification_setup does): the mean slip speed of
  /// the particles touching it, over the samples from liner_loads_from() [m/s].
  std::vector<double> slip_speeds() const;

private:
  struct State;
  std::unique_ptr<State> state_;
};

} // namespace chute::verification
