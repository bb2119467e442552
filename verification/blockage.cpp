#include "verification/blockage.h"

#include <cstddef>

namespace chute::verification {

std::optional<double> outflow_blockage_onset(const std::vector<TimeSample>& history,
                                             double inflow_rate) {
  const std::size_t n = history.size();
  if (n == 0)
    return std::nullopt;
  const double t_last = history.back().t;
  bool any_out = false;
  for (std::size_t k = 0; k < n; ++k) {
    const TimeSample& h = history[k];
    any_out = any_out || h.mass_out > 0.0;
    if (!(any_out || h.t > blockage_onset_without_outflow) || h.t + blockage_window > t_last + 1e-9)
      continue;
    bool holds = true;
    std::size_t windows = 0;
    for (std::size_t m = k; m < n && holds; ++m) {
      std::size_t e = m;
      while (e + 1 < n && history[e].t < history[m].t + blockage_window)
        ++e;
      if (history[e].t < history[m].t + blockage_window - 1e-9)
        break; // no full window from m on
      const double dt = history[e].t - history[m].t;
      const double q_out = (history[e].mass_out - history[m].mass_out) / dt;
      const double grow = history[e].mass_in_domain - history[m].mass_in_domain;
      holds = q_out < blocked_outflow_fraction * inflow_rate &&
              grow > blocked_growth_fraction * inflow_rate * dt;
      ++windows;
    }
    if (holds && windows > 0)
      return h.t;
  }
  return std::nullopt;
}

} // namespace chute::verification
