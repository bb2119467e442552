#pragma once
// The analytic design held against the DEM (docs/verification.md "Agreement", issue 22 item 6):
// each prediction's deviation from the DEM as a percentage of a documented scale, judged against
// a tolerance band, only over the steady window; and the headline a designer reads first, "the
// analytic design agrees with the DEM within X % on ..., not on ...".

#include <optional>
#include <string>
#include <vector>

namespace chute::verification {

/// One prediction and its DEM measurement, with how the deviation is expressed.
struct AgreementInput {
  std::string quantity; ///< "exit speed", as the headline names it
  std::string unit;     ///< of predicted and simulated
  std::optional<double> predicted, simulated;
  /// The deviation is 100 (simulated - predicted) / scale [%]; nothing: |predicted|.
  std::optional<double> scale;
  std::string scale_basis; ///< what the percentage is of, for the report
  /// Set when the run cannot judge this quantity whatever it measured: the reason (a stream
  /// too coarse for its thickness, ...).
  std::string not_judged;
};

enum class Judgement { agrees, disagrees, not_judged };
const char* name_of(Judgement j); ///< "agrees", "disagrees", "not judged"

struct Agreement {
  std::string quantity, unit;
  std::optional<double> predicted, simulated;
  std::optional<double> deviation; ///< signed, DEM above the design > 0 [%]
  double band = 0.0;               ///< the tolerance, +- [%]
  Judgement judgement = Judgement::not_judged;
  std::string basis;  ///< what the percentage is of
  std::string reason; ///< why not judged; empty otherwise
};

struct AgreementSummary {
  std::vector<Agreement> items;
  std::string headline;
  bool judged = false; ///< at least one quantity was judged
};

/// Judges each input: not judged when the flow was not steady (`steady` false: every quantity,
/// `not_steady` says why), when the input names a reason, when either value is missing or the
/// scale is zero; otherwise agrees when |deviation| <= 100 tolerance %, else disagrees.
/// `tolerance`: the band as a fraction (0.10 for +-10 %).
AgreementSummary judge_agreement(const std::vector<AgreementInput>& inputs, bool steady,
                                 const std::string& not_steady, double tolerance);

} // namespace chute::verification
