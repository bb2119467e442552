#pragma once
// The outflow blockage criterion (docs/verification.md "Blockage"): from some time to the end of
// the run, over every window of 0.5 s the outflow stays below half the inflow while the hold-up
// grows by more than a quarter of what came in, once the first ore has left (or, without any
// outflow, after 3 s).

#include "verification/verification.h"

#include <optional>
#include <vector>

namespace chute::verification {

inline constexpr double blockage_window = 0.5;                // [s]
inline constexpr double blockage_onset_without_outflow = 3.0; // [s]
inline constexpr double blocked_outflow_fraction = 0.5;       // of the inflow [-]
inline constexpr double blocked_growth_fraction = 0.25;       // of the inflow over a window [-]

/// The earliest sample time from which every full window of the history to its last sample
/// meets the criterion at inflow rate `inflow_rate` [kg/s]; none when no such time exists. A
/// start with no full window left before the last sample is never a blockage (nothing measured).
std::optional<double> outflow_blockage_onset(const std::vector<TimeSample>& history,
                                             double inflow_rate);

} // namespace chute::verification
