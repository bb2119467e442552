#include "verification/agreement.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace chute::verification {

const char* name_of(Judgement j) {
  switch (j) {
  case Judgement::agrees:
    return "agrees";
  case Judgement::disagrees:
    return "disagrees";
  case Judgement::not_judged:
    return "not judged";
  }
  return "not judged";
}

namespace {

/// "a", "a and b", "a, b and c".
std::string listed(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t k = 0; k < names.size(); ++k) {
    if (k > 0)
      out += k + 1 == names.size() ? " and " : ", ";
    out += names[k];
  }
  return out;
}

} // namespace

AgreementSummary judge_agreement(const std::vector<AgreementInput>& inputs, bool steady,
                                 const std::string& not_steady, double tolerance) {
  AgreementSummary out;
  const double band = 100.0 * tolerance;
  std::vector<std::string> agree, disagree, unjudged;
  double worst_agreeing = 0.0;
  for (const AgreementInput& in : inputs) {
    Agreement a;
    a.quantity = in.quantity;
    a.unit = in.unit;
    a.predicted = in.predicted;
    a.simulated = in.simulated;
    a.band = band;
    a.basis = in.scale_basis;
    const std::optional<double> scale =
        in.scale ? in.scale
                 : (in.predicted ? std::optional<double>(std::abs(*in.predicted)) : std::nullopt);
    if (in.predicted && in.simulated && scale && *scale > 0.0 && std::isfinite(*scale))
      a.deviation = 100.0 * (*in.simulated - *in.predicted) / *scale;
    // The order of the reasons: the run's state first (a deviation outside the steady window
    // means nothing), then the quantity's own.
    if (!steady)
      a.reason = "steady flow not reached" + (not_steady.empty() ? "" : ": " + not_steady);
    else if (!in.not_judged.empty())
      a.reason = in.not_judged;
    else if (!in.predicted)
      a.reason = "the design makes no prediction";
    else if (!in.simulated)
      a.reason = "the DEM did not measure it";
    else if (!a.deviation)
      a.reason = "no scale to express the deviation in (a zero prediction)";
    if (!a.reason.empty()) {
      a.judgement = Judgement::not_judged;
      unjudged.push_back(in.quantity);
    } else if (std::abs(*a.deviation) <= band) {
      a.judgement = Judgement::agrees;
      agree.push_back(in.quantity);
      worst_agreeing = std::max(worst_agreeing, std::abs(*a.deviation));
    } else {
      a.judgement = Judgement::disagrees;
      disagree.push_back(fmt::format("{} ({:+.1f} %)", in.quantity, *a.deviation));
    }
    out.items.push_back(std::move(a));
  }
  out.judged = !agree.empty() || !disagree.empty();
  std::string h;
  if (!steady)
    h = "the analytic design is NOT JUDGED against the DEM: steady flow was not reached";
  else if (!out.judged)
    h = "the analytic design is NOT JUDGED against the DEM: no quantity could be judged";
  else if (agree.empty())
    h = fmt::format("the analytic design does NOT agree with the DEM within +-{:.0f} % on any "
                    "quantity judged: {}",
                    band, listed(disagree));
  else {
    h = fmt::format("the analytic design agrees with the DEM within {:.1f} % on {} (band +-{:.0f} "
                    "%)",
                    worst_agreeing, listed(agree), band);
    if (!disagree.empty())
      h += "; not on " + listed(disagree);
  }
  if (steady && !unjudged.empty())
    h += "; not judged: " + listed(unjudged);
  out.headline = h;
  return out;
}

} // namespace chute::verification
