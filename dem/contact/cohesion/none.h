#pragma once
// The empty cohesion slot.

#include "dem/contact/slots.h"

#include <cstdint>

namespace chute::dem {

struct NoCohesion {
  struct Params {};
  static constexpr std::size_t history_size = 0;
  static constexpr std::string_view word = "none";
  static constexpr const char* name = "";
  static constexpr bool has_range = false;
  static constexpr bool branch_free = true;
  static constexpr bool moves_liquid = false;
  static constexpr LiggghtsKeyword liggghts{.pair = "", .wall = ""};

  static Params mix(const ContactProperties&, std::uint32_t, std::uint32_t) { return {}; }
  static double contact_distance_factor(const ContactProperties&) { return 1.0; }
  static CohesionResult touching(const Params&, const ContactGeometry&, double*) { return {}; }
  static CohesionResult separated(const Params&, const ContactGeometry&, double*) { return {}; }
};

} // namespace chute::dem
