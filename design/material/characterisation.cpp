#include "design/material/characterisation.h"

#include "core/errors.h"
#include "design/checks.h"
#include "design/physical_ranges.h"

#include <fmt/format.h>

// Boost 1.74 pchip.hpp calls isnan unqualified: boost::math::isnan must be declared first.
// clang-format off
#include <boost/math/special_functions/fpclassify.hpp>
#include <boost/math/interpolators/pchip.hpp>
// clang-format on

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <set>

namespace chute::design {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double deg = std::numbers::pi / 180.0;

std::string pa(double v) {
  return fmt::format("{:.6g} Pa", v);
}
std::string degrees(double rad) {
  return fmt::format("{:.6g} deg", rad / deg);
}

using checks::require;

// "> 0 Pa and <= 1e+06 Pa (the stresses of a bulk-solids tester)"
std::string stress_range(const char* lower) {
  return fmt::format("{} and <= {:.3g} Pa (the stresses of a bulk-solids tester)", lower,
                     ranges::max_test_stress);
}
std::string density_range() {
  return fmt::format("{:.3g} kg/m^3 to {:.3g} kg/m^3", ranges::min_density, ranges::max_density);
}

void validate_pull_off(const PullOffTest& t, const std::string& key) {
  require(t.stress >= 0.0 && t.stress <= ranges::max_test_stress, key + ".stress", pa(t.stress),
          stress_range(">= 0 Pa"));
  if (t.consolidation)
    require(*t.consolidation > 0.0 && *t.consolidation <= ranges::max_test_stress,
            key + ".consolidation", pa(*t.consolidation), stress_range("> 0 Pa"));
  const std::string lengths = fmt::format("> 0 m and <= {:.3g} m", ranges::max_test_length);
  if (t.separation)
    require(*t.separation > 0.0 && *t.separation <= ranges::max_test_length, key + ".separation",
            fmt::format("{:.6g} m", *t.separation), lengths);
  if (t.sample_height)
    require(*t.sample_height > 0.0 && *t.sample_height <= ranges::max_test_length,
            key + ".sample_height", fmt::format("{:.6g} m", *t.sample_height), lengths);
}

void validate_points(const std::vector<StressPoint>& points, const std::string& key,
                     std::size_t min_points, bool tau_strictly_positive) {
  if (points.size() < min_points)
    throw InputError(
        key, fmt::format("has {} point(s); at least {} are needed", points.size(), min_points));
  std::set<double> distinct;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const std::string k = fmt::format("{}[{}]", key, i);
    require(points[i].sigma > 0.0 && points[i].sigma <= ranges::max_test_stress, k,
            pa(points[i].sigma), stress_range("normal stress > 0 Pa (compression positive)"));
    if (tau_strictly_positive)
      require(points[i].tau > 0.0 && points[i].tau <= ranges::max_test_stress, k, pa(points[i].tau),
              stress_range("shear stress > 0 Pa"));
    else
      require(points[i].tau >= 0.0 && points[i].tau <= ranges::max_test_stress, k,
              pa(points[i].tau), stress_range("shear stress >= 0 Pa"));
    distinct.insert(points[i].sigma);
  }
  if (distinct.size() < 2)
    throw InputError(key, "has every point at the same normal stress; a locus needs at least two "
                          "distinct normal stresses");
}

std::optional<double> median(std::vector<double> v) {
  if (v.empty())
    return std::nullopt;
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

std::optional<LineFit> try_fit(const std::vector<double>& x, const std::vector<double>& y,
                               const char* key) {
  if (std::set<double>(x.begin(), x.end()).size() < 2)
    return std::nullopt;
  return fit_line(x, y, key);
}

LevelResult level_from_test(const ShearTest& test, const std::string& key) {
  LevelResult level;
  level.pre_shear = test.pre_shear;
  level.linear = fit_linear_locus(test.points, key.c_str());
  if (test.points.size() >= 3) {
    level.parabolic = fit_quadratic_locus(test.points, key.c_str());
    level.sigma_a_par = level.parabolic->tension_intercept;
    level.warren_spring = fit_warren_spring(test.points, key.c_str());
    level.locus_for_mohr = level.warren_spring->locus();
  } else {
    level.locus_for_mohr = YieldLocus::linear(level.linear->b, level.linear->phi_t);
  }
  level.sigma_a_lin = level.linear->b > 0.0 ? level.linear->b / level.linear->line.slope : 0.0;
  if (level.warren_spring)
    level.sigma_a_ws = level.warren_spring->T;
  return level;
}

void finish_level(LevelResult& level) {
  level.consolidation = major_consolidation_circle(level.locus_for_mohr, level.pre_shear);
  level.unconfined = unconfined_yield_strength(level.locus_for_mohr);
  const double sigma_1 = level.sigma_1();
  level.ff_c = level.unconfined.sigma_c > 0.0 ? sigma_1 / level.unconfined.sigma_c : inf;
  level.flow_class = classify_flow(level.ff_c);
}

double energy_density(const PullOffTest& t) {
  // Linear softening from the peak to rupture: work = 1/2 sigma x_sep per unit area [NF stand-in].
  return 0.5 * t.stress * *t.separation / *t.sample_height;
}

} // namespace

FlowClass classify_flow(double ff_c) {
  if (ff_c < 1.0)
    return FlowClass::not_flowing;
  if (ff_c < 2.0)
    return FlowClass::very_cohesive;
  if (ff_c < 4.0)
    return FlowClass::cohesive;
  if (ff_c < 10.0)
    return FlowClass::easy_flowing;
  return FlowClass::free_flowing;
}

const char* name_of(FlowClass c) {
  switch (c) {
  case FlowClass::not_flowing:
    return "not flowing";
  case FlowClass::very_cohesive:
    return "very cohesive";
  case FlowClass::cohesive:
    return "cohesive";
  case FlowClass::easy_flowing:
    return "easy flowing";
  case FlowClass::free_flowing:
    return "free flowing";
  }
  return "?";
}

namespace {

void validate_ore(const Ore& ore, const std::set<std::string>& liner_names) {
  const std::string& ok = ore.key;
  if (ore.name.empty())
    throw InputError(ok + ".name", "is empty; give the ore a name");
  if (ore.particle_density)
    require(*ore.particle_density >= ranges::min_density &&
                *ore.particle_density <= ranges::max_density,
            ok + ".particle_density", fmt::format("{:.6g} kg/m^3", *ore.particle_density),
            density_range());
  if (ore.d50)
    require(*ore.d50 > 0.0 && *ore.d50 <= ranges::max_particle_size, ok + ".d50",
            fmt::format("{:.6g} m", *ore.d50),
            fmt::format("> 0 m and <= {:.3g} m", ranges::max_particle_size));
  if (ore.reference_consolidation)
    require(*ore.reference_consolidation > 0.0 &&
                *ore.reference_consolidation <= ranges::max_test_stress,
            ok + ".reference_consolidation", pa(*ore.reference_consolidation),
            stress_range("> 0 Pa"));
  if (ore.samples.empty())
    throw InputError(ok + ".samples", "is empty; give at least one sample (one moisture content)");

  std::set<double> moisture;
  for (std::size_t s = 0; s < ore.samples.size(); ++s) {
    const OreSample& sample = ore.samples[s];
    const std::string key = fmt::format("{}.samples[{}]", ok, s);
    require(sample.moisture_content >= 0.0 && sample.moisture_content < 1.0,
            key + ".moisture_content", fmt::format("{:.6g} %", 100 * sample.moisture_content),
            "0 % <= MC < 100 %");
    if (!moisture.insert(sample.moisture_content).second)
      throw InputError(key + ".moisture_content",
                       fmt::format("= {:.6g} % repeats another sample's moisture content; merge "
                                   "their tests into one sample",
                                   100 * sample.moisture_content));
    require(
        sample.bulk_density >= ranges::min_density && sample.bulk_density <= ranges::max_density,
        key + ".bulk_density", fmt::format("{:.6g} kg/m^3", sample.bulk_density), density_range());
    if (ore.particle_density)
      require(sample.bulk_density < *ore.particle_density, key + ".bulk_density",
              fmt::format("{:.6g} kg/m^3", sample.bulk_density),
              fmt::format("< {}.particle_density = {:.6g} kg/m^3 (voidage must be > 0)", ok,
                          *ore.particle_density));
    if (sample.shear_tests.empty() == !sample.given_locus)
      throw InputError(key, "needs exactly one of shear_tests (Jenike data) or yield_locus "
                            "(properties given directly)");
    for (std::size_t t = 0; t < sample.shear_tests.size(); ++t) {
      const ShearTest& test = sample.shear_tests[t];
      const std::string tk = fmt::format("{}.shear_tests[{}]", key, t);
      require(test.pre_shear.sigma > 0.0 && test.pre_shear.tau > 0.0 &&
                  test.pre_shear.sigma <= ranges::max_test_stress &&
                  test.pre_shear.tau <= ranges::max_test_stress,
              tk + ".pre_shear",
              fmt::format("({}, {})", pa(test.pre_shear.sigma), pa(test.pre_shear.tau)),
              stress_range("normal and shear stress > 0 Pa"));
      validate_points(test.points, tk + ".shear_points", 2, true);
      for (std::size_t p = 0; p < test.points.size(); ++p)
        require(test.points[p].sigma < test.pre_shear.sigma,
                fmt::format("{}.shear_points[{}]", tk, p), pa(test.points[p].sigma),
                fmt::format("normal stress < the pre-shear normal stress {} (ASTM D6128)",
                            pa(test.pre_shear.sigma)));
    }
    if (sample.given_locus) {
      const std::string lk = key + ".yield_locus";
      const YieldLocus& l = sample.given_locus->locus;
      if (l.kind == YieldLocus::Kind::linear) {
        require(l.b >= 0.0 && l.b <= ranges::max_test_stress, lk + ".cohesion", pa(l.b),
                stress_range(">= 0 Pa"));
        require(l.tan_phi > 0.0, lk + ".internal_friction_angle", degrees(std::atan(l.tan_phi)),
                "0 deg < phi_t < 90 deg");
      } else {
        require(l.C > 0.0 && l.C <= ranges::max_test_stress, lk + ".cohesion", pa(l.C),
                stress_range("> 0 Pa"));
        require(l.T > 0.0 && l.T <= ranges::max_test_stress, lk + ".tensile_strength", pa(l.T),
                stress_range("> 0 Pa"));
        require(l.n >= 1.0 && l.n <= 2.0, lk + ".shear_index", fmt::format("{:.6g}", l.n),
                "1 <= n <= 2");
      }
      if (!sample.given_locus->pre_shear)
        throw InputError(lk + ".pre_shear", "is missing; a yield locus belongs to a consolidation "
                                            "state, give its pre-shear point [sigma_P, tau_P]");
      const StressPoint P = *sample.given_locus->pre_shear;
      require(P.sigma > 0.0 && P.tau > 0.0 && P.sigma <= ranges::max_test_stress &&
                  P.tau <= ranges::max_test_stress,
              lk + ".pre_shear", fmt::format("({}, {})", pa(P.sigma), pa(P.tau)),
              stress_range("normal and shear stress > 0 Pa"));
    }
    if (sample.inter_particle_adhesion)
      validate_pull_off(*sample.inter_particle_adhesion, key + ".inter_particle_adhesion");

    std::set<std::string> seen;
    for (const WallData& wall : sample.walls) {
      const std::string wk = fmt::format("{}.wall_tests.{}", key, wall.liner);
      if (!liner_names.contains(wall.liner)) {
        std::string known;
        for (const auto& n : liner_names)
          known += (known.empty() ? "" : ", ") + n;
        throw InputError(wk, fmt::format("names liner '{}', which the liners section does not "
                                         "define (defined: {})",
                                         wall.liner, known.empty() ? "none" : known));
      }
      if (!seen.insert(wall.liner).second)
        throw InputError(wk, "repeats a liner");
      const bool given = wall.given_phi_w.has_value();
      if (given == !wall.tests.empty())
        throw InputError(wk, "needs exactly one of tests (wall yield locus points) or "
                             "wall_friction_angle with wall_adhesion");
      if (given) {
        require(*wall.given_phi_w >= 0.0 && *wall.given_phi_w < 90.0 * deg,
                wk + ".wall_friction_angle", degrees(*wall.given_phi_w), "0 deg <= phi_w < 90 deg");
        require(wall.given_tau_wa.value_or(-1.0) >= 0.0 &&
                    wall.given_tau_wa.value_or(-1.0) <= ranges::max_test_stress,
                wk + ".wall_adhesion", pa(wall.given_tau_wa.value_or(-1.0)),
                stress_range(">= 0 Pa"));
      }
      for (std::size_t t = 0; t < wall.tests.size(); ++t) {
        const std::string tk = fmt::format("{}.tests[{}]", wk, t);
        validate_points(wall.tests[t].points, tk + ".shear_points", 2, false);
        if (wall.tests[t].consolidation)
          require(*wall.tests[t].consolidation > 0.0 &&
                      *wall.tests[t].consolidation <= ranges::max_test_stress,
                  tk + ".consolidation", pa(*wall.tests[t].consolidation), stress_range("> 0 Pa"));
      }
      if (wall.tensile_adhesion)
        validate_pull_off(*wall.tensile_adhesion, wk + ".tensile_adhesion");
    }
  }
}

} // namespace

void validate(const MaterialInput& input) {
  std::set<std::string> liner_names;
  for (std::size_t i = 0; i < input.liners.size(); ++i) {
    const std::string key = fmt::format("liners[{}]", i);
    if (input.liners[i].name.empty())
      throw InputError(key + ".name", "is empty; give the liner a name");
    if (!liner_names.insert(input.liners[i].name).second)
      throw InputError(key + ".name",
                       fmt::format("= '{}' names a liner twice", input.liners[i].name));
    if (input.liners[i].roughness_Ra)
      require(*input.liners[i].roughness_Ra >= 0.0 &&
                  *input.liners[i].roughness_Ra <= ranges::max_roughness,
              key + ".roughness_ra", fmt::format("{:.6g} m", *input.liners[i].roughness_Ra),
              fmt::format(">= 0 m and <= {:.3g} m", ranges::max_roughness));
  }
  if (input.ores.empty())
    throw InputError("ore", "is missing; the case needs an ore (or a list under ores)");
  std::set<std::string> ore_names;
  for (const Ore& ore : input.ores) {
    validate_ore(ore, liner_names);
    if (!ore_names.insert(ore.name).second)
      throw InputError(ore.key + ".name", fmt::format("= '{}' names an ore twice", ore.name));
  }
}

LevelResult characterise_level(const ShearTest& test, const std::string& key) {
  LevelResult level = level_from_test(test, key);
  finish_level(level);
  return level;
}

MaterialResult characterise(const Ore& ore, std::span<const Liner> liners) {
  MaterialResult result;
  result.ore = ore.name;

  // Pass 1: yield loci and Mohr constructions per level.
  std::vector<double> all_sigma_1;
  for (std::size_t s = 0; s < ore.samples.size(); ++s) {
    const OreSample& sample = ore.samples[s];
    SampleResult out;
    out.moisture_content = sample.moisture_content;
    out.bulk_density = sample.bulk_density;
    if (ore.particle_density)
      out.voidage = 1.0 - sample.bulk_density / *ore.particle_density;
    if (sample.inter_particle_adhesion)
      out.sigma_IPA = sample.inter_particle_adhesion->stress;
    for (std::size_t t = 0; t < sample.shear_tests.size(); ++t) {
      const std::string key =
          fmt::format("{}.samples[{}].shear_tests[{}].shear_points", ore.key, s, t);
      out.levels.push_back(level_from_test(sample.shear_tests[t], key));
    }
    if (sample.given_locus) {
      LevelResult level;
      level.locus_for_mohr = sample.given_locus->locus;
      level.pre_shear = *sample.given_locus->pre_shear;
      level.sigma_a_lin = -level.locus_for_mohr.sigma_tension();
      if (level.locus_for_mohr.kind == YieldLocus::Kind::warren_spring)
        level.sigma_a_ws = level.locus_for_mohr.T;
      out.levels.push_back(level);
    }
    for (auto& level : out.levels) {
      finish_level(level);
      all_sigma_1.push_back(level.sigma_1());
      out.warnings.insert(out.warnings.end(), level.consolidation.warnings.begin(),
                          level.consolidation.warnings.end());
      if (level.warren_spring)
        out.warnings.insert(out.warnings.end(), level.warren_spring->warnings.begin(),
                            level.warren_spring->warnings.end());
    }
    result.samples.push_back(std::move(out));
  }
  result.reference_consolidation = ore.reference_consolidation.value_or(*median(all_sigma_1));
  const double sigma_ref = result.reference_consolidation;

  // Pass 2: flow function, adhesion trends, walls and rankings per sample.
  for (std::size_t s = 0; s < ore.samples.size(); ++s) {
    const OreSample& sample = ore.samples[s];
    SampleResult& out = result.samples[s];
    std::vector<double> s1, sc, sa;
    out.flow_function.ff_c_min = inf;
    out.flow_function.ff_c_max = 0.0;
    for (const auto& level : out.levels) {
      s1.push_back(level.sigma_1());
      sc.push_back(level.unconfined.sigma_c);
      sa.push_back(level.sigma_a_lin.value_or(0.0));
      out.flow_function.ff_c_min = std::min(out.flow_function.ff_c_min, level.ff_c);
      out.flow_function.ff_c_max = std::max(out.flow_function.ff_c_max, level.ff_c);
    }
    out.flow_function.class_min = classify_flow(out.flow_function.ff_c_min);
    out.flow_function.class_max = classify_flow(out.flow_function.ff_c_max);
    out.flow_function.line = try_fit(s1, sc, "flow function");
    out.sigma_a_lin_vs_sigma_1 = try_fit(s1, sa, "adhesion against consolidation");

    // At the reference consolidation: the fitted line, or constant ff_c with a single level.
    const LevelResult& first = out.levels.front();
    out.sigma_c_ref = out.flow_function.line
                          ? std::max(0.0, out.flow_function.line->intercept +
                                              out.flow_function.line->slope * sigma_ref)
                          : first.unconfined.sigma_c * sigma_ref / first.sigma_1();
    if (out.sigma_a_lin_vs_sigma_1)
      out.sigma_a_lin_ref = std::max(0.0, out.sigma_a_lin_vs_sigma_1->intercept +
                                              out.sigma_a_lin_vs_sigma_1->slope * sigma_ref);
    else if (first.sigma_a_lin)
      out.sigma_a_lin_ref = *first.sigma_a_lin;

    if (out.sigma_IPA && *out.sigma_IPA > 0.0 && sample.inter_particle_adhesion->consolidation) {
      const double at = *sample.inter_particle_adhesion->consolidation;
      const double predicted =
          out.sigma_a_lin_vs_sigma_1
              ? out.sigma_a_lin_vs_sigma_1->intercept + out.sigma_a_lin_vs_sigma_1->slope * at
              : first.sigma_a_lin.value_or(0.0);
      out.sigma_a_lin_over_IPA = std::max(0.0, predicted) / *out.sigma_IPA;
    }

    out.K_f = out.sigma_c_ref > 0.0 ? sigma_ref / out.sigma_c_ref : inf;
    const double sigma_co = out.sigma_IPA.value_or(out.sigma_a_lin_ref.value_or(0.0));
    out.K_c = sigma_co > 0.0 ? sigma_ref / sigma_co : inf;
    if (sample.inter_particle_adhesion && sample.inter_particle_adhesion->separation &&
        sample.inter_particle_adhesion->sample_height)
      out.omega_CED = energy_density(*sample.inter_particle_adhesion);

    for (const WallData& wall : sample.walls) {
      WallResult w;
      w.liner = wall.liner;
      const std::string key = fmt::format("{}.samples[{}].wall_tests.{}", ore.key, s, wall.liner);
      if (wall.given_phi_w) {
        w.given = true;
        w.pooled.phi_w = *wall.given_phi_w;
        w.pooled.tau_wa = *wall.given_tau_wa;
        w.pooled.line.slope = std::tan(*wall.given_phi_w);
        w.pooled.line.intercept = *wall.given_tau_wa;
        w.pooled.line.r_squared = 1.0;
      } else {
        std::vector<StressPoint> pooled;
        std::vector<double> cons, tau_wa;
        for (const WallTest& t : wall.tests) {
          w.tests.push_back({t.consolidation, fit_wall_locus(t.points, key.c_str())});
          pooled.insert(pooled.end(), t.points.begin(), t.points.end());
          if (t.consolidation) {
            cons.push_back(*t.consolidation);
            tau_wa.push_back(w.tests.back().fit.tau_wa);
          }
        }
        w.pooled = fit_wall_locus(pooled, key.c_str());
        w.tau_wa_vs_consolidation = try_fit(cons, tau_wa, key.c_str());
      }
      if (wall.tensile_adhesion) {
        w.sigma_WA = wall.tensile_adhesion->stress;
        if (wall.tensile_adhesion->separation && wall.tensile_adhesion->sample_height)
          w.omega_AED = energy_density(*wall.tensile_adhesion);
      }
      const double sigma_ao = w.sigma_WA.value_or(w.pooled.sigma_wa_extrapolated());
      w.K_a = sigma_ao > 0.0 ? sigma_ref / sigma_ao : inf;
      out.walls.push_back(std::move(w));
    }
  }

  // Moisture trends, one series per quantity.
  auto add_trend = [&](const std::string& name, auto value_of) {
    MoistureTrend trend;
    trend.quantity = name;
    for (const auto& sample : result.samples)
      if (const std::optional<double> v = value_of(sample); v && std::isfinite(*v)) {
        trend.moisture_content.push_back(sample.moisture_content);
        trend.value.push_back(*v);
      }
    if (trend.value.empty())
      return;
    trend.line = try_fit(trend.moisture_content, trend.value, name.c_str());
    describe_trend(trend);
    result.moisture_trends.push_back(std::move(trend));
  };
  add_trend("sigma_c", [](const SampleResult& r) { return std::optional(r.sigma_c_ref); });
  add_trend("ff_c", [](const SampleResult& r) { return std::optional(r.K_f); });
  add_trend("sigma_a_lin", [](const SampleResult& r) { return r.sigma_a_lin_ref; });
  for (const auto& liner : liners) {
    auto wall_of = [&](const SampleResult& r) -> const WallResult* {
      for (const auto& w : r.walls)
        if (w.liner == liner.name)
          return &w;
      return nullptr;
    };
    add_trend("phi_w:" + liner.name, [&](const SampleResult& r) {
      const WallResult* w = wall_of(r);
      return w ? std::optional(w->pooled.phi_w) : std::nullopt;
    });
    add_trend("tau_wa:" + liner.name, [&](const SampleResult& r) {
      const WallResult* w = wall_of(r);
      return w ? std::optional(w->pooled.tau_wa) : std::nullopt;
    });
  }
  return result;
}

// Sorts the samples by MC, classifies the shape and says when the line is a poor description.
void describe_trend(MoistureTrend& t) {
  std::vector<std::size_t> order(t.value.size());
  for (std::size_t i = 0; i < order.size(); ++i)
    order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return t.moisture_content[a] < t.moisture_content[b];
  });
  std::vector<double> mc, v;
  for (const std::size_t i : order) {
    mc.push_back(t.moisture_content[i]);
    v.push_back(t.value[i]);
  }
  t.moisture_content = mc;
  t.value = v;
  if (v.size() < 2) {
    t.shape = TrendShape::single;
    return;
  }
  // Direction changes over the steps between samples (equal values carry no direction).
  int last = 0, changes = 0, first = 0;
  for (std::size_t i = 0; i + 1 < v.size(); ++i) {
    const int d = v[i + 1] > v[i] ? 1 : v[i + 1] < v[i] ? -1 : 0;
    if (d == 0)
      continue;
    if (first == 0)
      first = d;
    if (last != 0 && d != last)
      ++changes;
    last = d;
  }
  if (first == 0)
    t.shape = TrendShape::flat;
  else if (changes == 0)
    t.shape = first > 0 ? TrendShape::rising : TrendShape::falling;
  else if (changes == 1)
    t.shape = first > 0 ? TrendShape::peaked : TrendShape::dipped;
  else
    t.shape = TrendShape::scattered;
  if (t.shape == TrendShape::peaked || t.shape == TrendShape::dipped) {
    const auto it = t.shape == TrendShape::peaked ? std::max_element(v.begin(), v.end())
                                                  : std::min_element(v.begin(), v.end());
    t.extreme_moisture_content = mc[static_cast<std::size_t>(it - v.begin())];
  }
  const bool monotone = t.shape == TrendShape::flat || t.shape == TrendShape::rising ||
                        t.shape == TrendShape::falling;
  const double r2 = t.line ? t.line->r_squared : 0.0;
  t.line_adequate = monotone && (v.size() == 2 || r2 >= trend_line_r2_min);
  if (t.shape == TrendShape::peaked || t.shape == TrendShape::dipped)
    t.remark =
        fmt::format("{} at MC {:.3g} %", name_of(t.shape), 100 * *t.extreme_moisture_content);
  else if (t.shape == TrendShape::scattered)
    t.remark = "changes direction more than once";
  else if (!t.line_adequate)
    t.remark = fmt::format("R^2 = {:.2f} < {:.2f}", r2, trend_line_r2_min);
}

const char* name_of(TrendShape s) {
  switch (s) {
  case TrendShape::single:
    return "one sample";
  case TrendShape::flat:
    return "flat";
  case TrendShape::rising:
    return "rising";
  case TrendShape::falling:
    return "falling";
  case TrendShape::peaked:
    return "peaked";
  case TrendShape::dipped:
    return "dipped";
  case TrendShape::scattered:
    return "scattered";
  }
  return "?";
}

std::optional<double> trend_value(const MoistureTrend& t, double mc) {
  const auto& x = t.moisture_content;
  const auto& y = t.value;
  if (x.empty() || !(mc >= x.front() && mc <= x.back()))
    return std::nullopt;
  if (x.size() == 1)
    return y.front();
  bool strictly_increasing = true;
  for (std::size_t i = 0; i + 1 < x.size(); ++i)
    strictly_increasing = strictly_increasing && x[i + 1] > x[i];
  if (x.size() >= 4 && strictly_increasing) {
    std::vector<double> xs(x), ys(y);
    const boost::math::interpolators::pchip<std::vector<double>> spline(std::move(xs),
                                                                        std::move(ys));
    return spline(mc);
  }
  // Piecewise linear between the adjacent samples (repeats at one MC: the first of them).
  for (std::size_t i = 0; i + 1 < x.size(); ++i)
    if (mc <= x[i + 1]) {
      const double dx = x[i + 1] - x[i];
      return dx > 0.0 ? y[i] + (y[i + 1] - y[i]) * (mc - x[i]) / dx : y[i];
    }
  return y.back();
}

} // namespace chute::design
