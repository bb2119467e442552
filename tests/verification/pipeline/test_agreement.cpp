// The agreement of the analytic design with the DEM (verification/agreement.h, docs/verification.md
// "Agreement"): deviations as a percentage of each quantity's scale, the band, pass / fail / not
// judged, and the headline, on synthetic results.

#include "verification/agreement.h"

#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

namespace {

using chute::verification::AgreementInput;
using chute::verification::AgreementSummary;
using chute::verification::judge_agreement;
using chute::verification::Judgement;

constexpr double deg_per_rad = 180.0 / std::numbers::pi;

/// The five quantities of a verification with the given DEM values; the design's are fixed:
/// 5 m/s at 30 deg, 50 mm thick, 5 m/s along the belt, impact at x = 2 m after a 1.6 m reach.
std::vector<AgreementInput> five(double speed, double direction, double thickness, double landing,
                                 double impact) {
  return {
      {"exit speed", "m/s", 5.0, speed, std::nullopt, "of the design's", ""},
      {"exit direction", "deg", 30.0, direction, deg_per_rad, "100 x radians", ""},
      {"thickness at the lip", "mm", 50.0, thickness, std::nullopt, "of the design's", ""},
      {"landing speed", "m/s", 5.0, landing, std::nullopt, "of the design's", ""},
      {"impact point", "m", 2.0, impact, 1.6, "of the reach", ""},
  };
}

} // namespace

TEST_CASE("agreement: every quantity within the band agrees, the headline gives the worst") {
  // Deviations by hand: (5.3 - 5) / 5 = +6 %; 3 deg = 0.05236 rad = +5.236 %;
  // (46 - 50) / 50 = -8 %; (4.8 - 5) / 5 = -4 %; (1.9 - 2) / 1.6 = -6.25 %.
  const AgreementSummary a = judge_agreement(five(5.3, 33.0, 46.0, 4.8, 1.9), true, "", 0.10);
  REQUIRE(a.items.size() == 5);
  const std::array<double, 5> expected = {6.0, 5.235987755982989, -8.0, -4.0, -6.25};
  for (std::size_t k = 0; k < 5; ++k) {
    CAPTURE(a.items[k].quantity);
    REQUIRE(a.items[k].deviation);
    CHECK(*a.items[k].deviation == doctest::Approx(expected[k]).epsilon(1e-12));
    CHECK(a.items[k].judgement == Judgement::agrees);
    CHECK(a.items[k].band == doctest::Approx(10.0));
    CHECK(a.items[k].reason.empty());
  }
  CHECK(a.judged);
  CHECK(a.headline == "the analytic design agrees with the DEM within 8.0 % on exit speed, exit "
                      "direction, thickness at the lip, landing speed and impact point (band "
                      "+-10 %)");
}

TEST_CASE("agreement: quantities outside the band disagree and are named with their deviation") {
  // Issue 22's 80 mm run against its design: 3.67 against 5.92 m/s is -38.0 %; 35.8 against 28.0
  // deg is 7.8 deg = 0.13614 rad, +13.6 %. The rest agree.
  std::vector<AgreementInput> in = five(5.2, 33.0, 52.0, 5.1, 2.05);
  in[0].predicted = 5.92;
  in[0].simulated = 3.67;
  in[1].predicted = 28.0;
  in[1].simulated = 35.8;
  const AgreementSummary a = judge_agreement(in, true, "", 0.10);
  CHECK(*a.items[0].deviation == doctest::Approx(100.0 * (3.67 - 5.92) / 5.92));
  CHECK(*a.items[1].deviation == doctest::Approx(13.61356816555577));
  CHECK(a.items[0].judgement == Judgement::disagrees);
  CHECK(a.items[1].judgement == Judgement::disagrees);
  // (52 - 50) / 50 = +4 %, (5.1 - 5) / 5 = +2 %, (2.05 - 2) / 1.6 = +3.125 %.
  CHECK(a.items[2].judgement == Judgement::agrees);
  CHECK(a.headline == "the analytic design agrees with the DEM within 4.0 % on thickness at the "
                      "lip, landing speed and impact point (band +-10 %); not on exit speed "
                      "(-38.0 %) and exit direction (+13.6 %)");
}

TEST_CASE("agreement: nothing within the band") {
  const AgreementSummary a = judge_agreement(five(3.0, 45.0, 80.0, 3.0, 1.0), true, "", 0.10);
  for (const auto& item : a.items)
    CHECK(item.judgement == Judgement::disagrees);
  CHECK(a.judged);
  CHECK(a.headline.rfind("the analytic design does NOT agree with the DEM within +-10 % on any "
                         "quantity judged: exit speed (-40.0 %), ",
                         0) == 0);
}

TEST_CASE("agreement: not judged without steady flow, whatever the deviations") {
  // The same values as the agreeing case: outside the steady window they judge nothing, but the
  // deviations are still reported.
  const AgreementSummary a =
      judge_agreement(five(5.3, 33.0, 46.0, 4.8, 1.9), false, "outflow still rising", 0.10);
  for (const auto& item : a.items) {
    CHECK(item.judgement == Judgement::not_judged);
    CHECK(item.reason == "steady flow not reached: outflow still rising");
    CHECK(item.deviation);
  }
  CHECK_FALSE(a.judged);
  CHECK(a.headline ==
        "the analytic design is NOT JUDGED against the DEM: steady flow was not reached");
}

TEST_CASE("agreement: a quantity the run cannot judge, or has no value for, is named apart") {
  std::vector<AgreementInput> in = five(5.3, 33.0, 12.0, 4.8, 1.9);
  in[2].not_judged = "1.1 particles across the design's 50 mm";
  in[4].simulated = std::nullopt; // no DEM contact on the hood
  const AgreementSummary a = judge_agreement(in, true, "", 0.10);
  CHECK(a.items[2].judgement == Judgement::not_judged);
  CHECK(a.items[2].reason == "1.1 particles across the design's 50 mm");
  CHECK(*a.items[2].deviation == doctest::Approx(-76.0)); // reported, not judged
  CHECK(a.items[4].judgement == Judgement::not_judged);
  CHECK(a.items[4].reason == "the DEM did not measure it");
  CHECK_FALSE(a.items[4].deviation);
  CHECK(a.headline == "the analytic design agrees with the DEM within 6.0 % on exit speed, exit "
                      "direction and landing speed (band +-10 %); not judged: thickness at the "
                      "lip and impact point");
  // Steady, but nothing judgeable: said so, not "agrees".
  for (auto& q : in)
    q.simulated = std::nullopt;
  const AgreementSummary none = judge_agreement(in, true, "", 0.10);
  CHECK_FALSE(none.judged);
  CHECK(none.headline.rfind("the analytic design is NOT JUDGED against the DEM: no quantity could "
                            "be judged",
                            0) == 0);
}

TEST_CASE("agreement: the band is inclusive and follows the tolerance, a sweep flips once") {
  // Exit speed 5 m/s; DEM from 4 to 6 m/s in 0.01 steps: |deviation| = 20 |v - 5| %, within a 5 %
  // band for v in [4.75, 5.25] (inclusive; checked away from the edges' round-off).
  for (int k = 0; k <= 200; ++k) {
    const double v = 4.0 + 0.01 * k;
    const AgreementSummary a = judge_agreement(
        {{"exit speed", "m/s", 5.0, v, std::nullopt, "of the design's", ""}}, true, "", 0.05);
    CAPTURE(v);
    CHECK(*a.items[0].deviation == doctest::Approx(20.0 * (v - 5.0)).epsilon(1e-9));
    if (std::abs(v - 5.0) < 0.2499)
      CHECK(a.items[0].judgement == Judgement::agrees);
    else if (std::abs(v - 5.0) > 0.2501)
      CHECK(a.items[0].judgement == Judgement::disagrees);
    CHECK(a.items[0].band == doctest::Approx(5.0));
  }
  // A zero prediction has no relative scale: not judged rather than a division by zero.
  const AgreementSummary zero = judge_agreement(
      {{"build-up", "mm", 0.0, 3.0, std::nullopt, "of the design's", ""}}, true, "", 0.10);
  CHECK(zero.items[0].judgement == Judgement::not_judged);
  CHECK_FALSE(zero.items[0].deviation);
}
