#pragma once
// Provenance tags (docs/models.md, opening paragraph). Every number a report prints carries one, so
// a reader can tell established results from this project's derivations.

#include <string_view>

namespace chute {

enum class Provenance {
  standard,            ///< STD: standard mechanics (Mohr circle, least squares)
  published,           ///< PUB: form read in a retrieved public source
  published_rederived, ///< PUB-R: well-known published result, re-derived and checked here
  derived,             ///< DER: derived by this project from first principles; calibrate
  placeholder,         ///< NF: thesis quantity whose public form was not found; documented stand-in
  measured,            ///< given in the case file (test data or a property entered directly)
};

constexpr std::string_view tag(Provenance p) {
  switch (p) {
  case Provenance::standard:
    return "STD";
  case Provenance::published:
    return "PUB";
  case Provenance::published_rederived:
    return "PUB-R";
  case Provenance::derived:
    return "DER";
  case Provenance::placeholder:
    return "NF";
  case Provenance::measured:
    return "INPUT";
  }
  return "?";
}

} // namespace chute
