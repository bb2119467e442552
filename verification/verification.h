#pragma once
// `chute verify`: the designed head chute, meshed, run through the DEM with the plant's inflow
// (ore loaded onto the feed belt at the design throughput and belt speed), and the simulation
// compared with the design's predictions (docs/verification.md). Probes sample the simulation as
// it runs; evaluate() turns the samples into the comparison and a verdict per chute part.

#include "verification/verify_settings.h"

#include "dem/setup.h"
#include "dem/simulation.h"
#include "design/head_chute/head_chute.h"
#include "geometry/tri_mesh.h"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace chute::verification {

/// The DEM run for a design: the case's dem materials and contact law, the chute's meshes as
/// walls (each part's liner is a wall species of that name), a stream onto the feed belt at the
/// design throughput, and a domain around it all. `dem`: the case's DEM set-up (materials, law,
/// gravity); `settings`: the verify section.
dem::SimulationSetup verification_setup(const dem::SimulationSetup& dem,
                                        const VerifySettings& settings,
                                        const design::HeadChuteDesign& d,
                                        const design::HeadChuteInput& in,
                                        const geometry::MeshAssembly& chute, double end_time);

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
  double growth_rate = 0.0;   ///< of the retained mass over the second half [kg/s]
  std::string verdict;        ///< clean, coats, builds up, blocks
};

struct TimeSample {
  double t = 0.0;
  double mass_inserted = 0.0, mass_out = 0.0, mass_in_domain = 0.0;
  std::vector<double> retained; ///< per liner part [kg]
  /// Chute fill level: bulk volume of the ore at rest inside the chute's section over the chute's
  /// volume (side-wall outline area x width) [-].
  double fill = 0.0;
};

struct VerificationResult {
  std::vector<Comparison> comparisons;
  std::vector<PartVerdict> parts;
  std::vector<TimeSample> history;
  bool blocked = false;
  std::optional<double> blockage_time; ///< [s]
  std::string blockage_cause;          ///< "outflow" or "fill level"
  double peak_fill = 0.0;              ///< largest fill level sampled [-]
  std::string blockage_place;          ///< the part with most retained mass when it blocked
  double inflow_rate = 0.0;            ///< set by the design [kg/s]
  double outflow_rate = 0.0;           ///< over the second half [kg/s]
  /// Stream envelope: per station x, the simulated 5 % / mean / 95 % heights of particles in free
  /// flight and the predicted lower / centroid / upper heights.
  struct Station {
    double x = 0.0;
    std::optional<double> sim_low, sim_mean, sim_high;
    std::optional<double> lower, centroid, upper;
  };
  std::vector<Station> stations;
  /// A late snapshot of particle centres in the x-y plane, for the plot.
  std::vector<std::pair<double, double>> snapshot;
};

class VerificationProbes {
public:
  /// `section`: the chute's vertical section (geometry::side_wall_outline) over which the fill
  /// level is measured; `blockage_fill`: the fill level at which the chute counts as blocked.
  VerificationProbes(const design::HeadChuteDesign& d, const design::HeadChuteInput& in,
                     const geometry::MeshAssembly& chute, double rest_speed, double steady_from,
                     double end_time, std::vector<design::Point2> section, double blockage_fill);
  ~VerificationProbes();
  VerificationProbes(const VerificationProbes&) = delete;
  VerificationProbes& operator=(const VerificationProbes&) = delete;

  void sample(const dem::Simulation& sim);
  VerificationResult evaluate(std::optional<double> predicted_carry_back) const;

private:
  struct State;
  std::unique_ptr<State> state_;
};

} // namespace chute::verification
