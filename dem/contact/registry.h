#pragma once
// The production contact laws (docs/dem/contact-laws.md §4): the three slot lists, from which
// LawTable (law_table.h) generates AnyContactLaw, every allowed combination as one alternative;
// the force loop is a template on the law, entered through one std::visit per force pass. Also:
// parsing the case-file words, validation of the properties, and the per-species-pair parameter
// table.
//
// Adding a model: its header, and its type in one of the lists below (docs/ARCHITECTURE.md
// "Adding a contact model"). Today: hertz x {none, sjkr, sjkr2, easo, sjkr + easo, dmt,
// sjkr + dmt} x {none, cdt, epsd2} and eepa x {none, cdt, epsd2} (EEPA carries its own adhesion:
// `allowed` admits no cohesion term with it), 24 laws.

#include "dem/contact/cohesion/dmt.h"
#include "dem/contact/cohesion/easo.h"
#include "dem/contact/cohesion/none.h"
#include "dem/contact/cohesion/sjkr.h"
#include "dem/contact/cohesion/sum.h"
#include "dem/contact/law.h"
#include "dem/contact/law_table.h"
#include "dem/contact/normal/eepa.h"
#include "dem/contact/normal/hertz.h"
#include "dem/contact/properties.h"
#include "dem/contact/rolling/rolling.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace chute::dem {

/// The slot models a case file can name, in the order of their words in error messages.
using NormalModels = TypeList<Hertz, Eepa>;
using CohesionModels = TypeList<NoCohesion, Sjkr, Sjkr2, Easo, SjkrEaso, Dmt, SjkrDmt>;
using RollingModels = TypeList<NoRolling, Cdt, Epsd2>;

using ContactLaws = LawTable<NormalModels, CohesionModels, RollingModels>;
using AnyContactLaw = ContactLaws::AnyLaw;

/// Mixed parameters of every species pair, n x n, built once at set-up. Pairs of two wall
/// materials never meet and keep default parameters.
template <class Law> class PairTable {
public:
  explicit PairTable(const ContactProperties& props) : n_(props.species_count()), table_(n_ * n_) {
    for (std::size_t a = 0; a < n_; ++a)
      for (std::size_t b = 0; b < n_; ++b)
        if (!(props.species[a].is_wall && props.species[b].is_wall))
          table_[a * n_ + b] =
              Law::mix(props, static_cast<std::uint32_t>(a), static_cast<std::uint32_t>(b));
  }
  const typename Law::Params& operator()(std::uint32_t a, std::uint32_t b) const {
    return table_[a * n_ + b];
  }
  std::size_t species_count() const { return n_; }

private:
  std::size_t n_;
  std::vector<typename Law::Params> table_;
};

/// The law for a model choice; an unsupported combination is an InputError("dem.contact", ...)
/// that lists the supported ones.
AnyContactLaw make_contact_law(const ContactModelSpec& spec);

/// "hertz + mindlin + sjkr + epsd2" (also for unsupported combinations).
std::string describe(const ContactModelSpec& spec);

/// Names of every supported combination, in AnyContactLaw order.
std::vector<std::string> supported_contact_laws();

/// Reads the three case-file words (the models' `word` traits): normal "hertz" | "eepa"; cohesion
/// "none" | "sjkr" | "sjkr2" | "easo" | "sjkr+easo" | "dmt" | "sjkr+dmt"; rolling "none" | "cdt" |
/// "epsd2". An unknown word is an InputError keyed key_prefix + ".normal" (".cohesion", ".rolling")
/// listing the choices; EEPA with a cohesion term is an InputError keyed key_prefix + ".cohesion".
ContactModelSpec parse_contact_model(const std::string& normal, const std::string& cohesion,
                                     const std::string& rolling, const std::string& key_prefix);

/// The case-file words parse_contact_model reads, for writing a contact law back out.
std::string_view case_file_word(NormalModel model);
std::string_view case_file_word(CohesionModel model);
std::string_view case_file_word(RollingModel model);

/// The chosen cohesion model moves liquid between particles (Easo, SJKR + Easo): the run tracks
/// each particle's liquid.
bool moves_liquid(const ContactModelSpec& spec);

/// How the LIGGGHTS export writes the chosen law's models (InputError as make_contact_law).
LawLiggghtsKeywords liggghts_keywords(const ContactModelSpec& spec);

/// Every species and species-pair value the chosen law reads is in range, the interaction table
/// is n x n and symmetric and there is at least one particle species; the solver and the
/// LIGGGHTS export both check a case with it. InputError keys: "dem.species[<name>].<field>",
/// "dem.interactions[<a>,<b>].<field>", "dem.liquid_bridge.<field>", "dem.eepa.<field>",
/// "dem.contact" (see docs/dem/contact-laws.md).
void validate(const ContactProperties& props, const ContactModelSpec& spec);

/// Wall rule for the neighbour search: list a particle-wall contact while the centre-to-wall
/// distance d <= (2 f_c − 1) R_i, i.e. treat the wall as a sphere of radius R_i in the pair rule
/// r <= f_c (R_i + R_j) (Easo does the same: R_j := R_i). f_c = 1 gives d <= R_i.
inline double wall_contact_distance(double contact_distance_factor, double R_i) {
  return (2.0 * contact_distance_factor - 1.0) * R_i;
}

} // namespace chute::dem
