#pragma once
// Shared helpers of the dem/insertion tests.

#include "core/errors.h"
#include "dem/particles.h"

#include <cmath>
#include <cstddef>
#include <optional>
#include <string>

namespace chute::dem::testing {

/// The InputError that `f` throws, if any.
template <class F> std::optional<InputError> input_error(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e;
  }
  return std::nullopt;
}

/// The key of the InputError that `f` throws ("" if none).
template <class F> std::string error_key(F&& f) {
  const auto e = input_error(f);
  return e ? e->key() : std::string();
}

inline bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

/// Pairs among particles [0, n) that overlap by more than a relative 1e-12, by brute force.
inline std::size_t overlapping_pairs(const ParticleStore& p) {
  std::size_t bad = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      const double reach = (p.radius[i] + p.radius[j]) * (1.0 - 1e-12);
      if (norm2(p.position[i] - p.position[j]) < reach * reach)
        ++bad;
    }
  return bad;
}

} // namespace chute::dem::testing
