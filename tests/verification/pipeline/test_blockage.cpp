// The outflow blockage criterion (verification/blockage.h, docs/verification.md "Blockage") on
// synthetic histories: a steady flow never blocks, whatever the last sample's time; a chute whose
// outflow stops while ore keeps coming blocks from the stop.

#include "verification/blockage.h"

#include <doctest/doctest.h>

#include <vector>

using namespace chute::verification;

namespace {

/// Samples every `dt` to `t_end`: inflow `q_in`, outflow `q_out` (after `first_out`) until
/// `stop`, none after it.
std::vector<TimeSample> history(double dt, double t_end, double q_in, double q_out,
                                double first_out, double stop) {
  std::vector<TimeSample> h;
  double out = 0.0;
  for (int k = 0; k * dt <= t_end + 1e-12; ++k) {
    TimeSample s;
    s.t = k * dt;
    if (s.t > first_out && s.t <= stop)
      out += q_out * dt;
    s.mass_inserted = q_in * s.t;
    s.mass_out = out;
    s.mass_in_domain = s.mass_inserted - out;
    h.push_back(s);
  }
  return h;
}

} // namespace

TEST_CASE("blockage: a steady flow never blocks, even when the last sample falls short of a "
          "window") {
  // 300 kg/s in and out from 1 s on, sampled every 25.1 ms: the samples end at 7.9819 s, and a
  // start at 7.5 s leaves no full 0.5 s window (example 05's slice ended so and was called
  // blocked).
  const std::vector<TimeSample> h = history(0.0251, 8.0, 300.0, 300.0, 1.0, 1e9);
  REQUIRE(h.back().t < 8.0);
  CHECK_FALSE(outflow_blockage_onset(h, 300.0).has_value());
  // Sampled exactly to the end.
  CHECK_FALSE(outflow_blockage_onset(history(0.025, 8.0, 300.0, 300.0, 1.0, 1e9), 300.0));
}

TEST_CASE("blockage: an outflow that stops while the ore keeps coming blocks from the stop") {
  const std::vector<TimeSample> h = history(0.025, 8.0, 300.0, 300.0, 1.0, 4.0);
  const auto onset = outflow_blockage_onset(h, 300.0);
  REQUIRE(onset.has_value());
  // The first window wholly past the stop starts within one sample of it; a window straddling it
  // has up to half its time at full outflow, so the onset lies in [stop - window/2, stop].
  CHECK(*onset >= 4.0 - 0.5 * blockage_window - 1e-9);
  CHECK(*onset <= 4.0 + 0.025);
  // An outflow at 60 % of the inflow is not a blockage (above half), though the hold-up grows.
  CHECK_FALSE(outflow_blockage_onset(history(0.025, 8.0, 300.0, 180.0, 1.0, 1e9), 300.0));
  // Nothing out at all: blocked, but not before 3 s.
  const auto none_out = outflow_blockage_onset(history(0.025, 8.0, 300.0, 0.0, 1.0, 1e9), 300.0);
  REQUIRE(none_out.has_value());
  CHECK(*none_out > blockage_onset_without_outflow);
  CHECK(*none_out < blockage_onset_without_outflow + 0.03);
}
