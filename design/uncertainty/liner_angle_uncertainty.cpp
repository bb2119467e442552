#include "design/uncertainty/liner_angle_uncertainty.h"

#include "core/errors.h"
#include "design/physical_ranges.h"

#include <fmt/format.h>

#include <algorithm>
#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <limits>
#include <numbers>

namespace chute::design::uncertainty {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double deg = std::numbers::pi / 180.0;
/// Steepest wall or internal friction a draw may take: beyond it the loci are not friction laws.
const double tan_phi_max = std::tan(89.0 * deg);

void require_positive_factor(const std::optional<Distribution>& d, const char* key) {
  if (!d)
    return;
  validate(*d, key);
  const auto [lo, hi] = support(*d);
  if (!(lo > 0.0) || !std::isfinite(hi))
    throw InputError(key, fmt::format("= {} can reach {}; a property factor must stay in (0, "
                                      "infinity): give a range (or truncation) inside it",
                                      d->describe(), lo > 0.0 ? "infinity" : "zero or below"));
}

const WallResult* wall_on(const SampleResult& s, const std::string& liner) {
  for (const auto& w : s.walls)
    if (w.liner == liner)
      return &w;
  return nullptr;
}

double standardised(const FitCoefficients& f, const Eigen::Vector2d& v, int k) {
  const double var = f.covariance(k, k);
  return var > 0.0 ? (v[k] - f.estimate[k]) / std::sqrt(var) : 0.0;
}

bool scatters(const std::optional<FitCoefficients>& f) {
  return f && f->dof > 0 && (f->covariance(0, 0) > 0.0 || f->covariance(1, 1) > 0.0);
}

// One tested sample's row with its fits drawn and the factors applied.
LinerAngleRow perturbed(const OreLinerModel::Sample& smp, const CommonColumns& common,
                        const UncertaintySettings& u, const double* p,
                        const LinerAngleSettings& settings, bool& clipped, FitDeviations& dev) {
  LinerAngleRow row = smp.base;
  const bool fits = u.fit_scatter == FitScatter::student_t;
  bool changed = false;
  double tan_phi_w = std::tan(row.props.phi_w);
  double tau_wa = row.props.tau_wa;
  if (fits && smp.wyl) {
    const Eigen::Vector2d v = smp.wyl->draw(p[smp.col_wyl], p[smp.col_wyl + 1], p[smp.col_wyl + 2]);
    dev.wyl_intercept = standardised(*smp.wyl, v, 0);
    dev.wyl_slope = standardised(*smp.wyl, v, 1);
    tan_phi_w = v[1];
    if (row.tau_wa_source == TauWaSource::pooled)
      tau_wa = v[0];
    changed = true;
  }
  if (fits && smp.kwa) {
    const Eigen::Vector2d v = smp.kwa->draw(p[smp.col_kwa], p[smp.col_kwa + 1], p[smp.col_kwa + 2]);
    dev.wyl_intercept = standardised(*smp.kwa, v, 0);
    tau_wa = v[0];
    row.k_wa = v[1];
    changed = true;
  }
  if (fits && smp.calibrated_se) {
    const auto [se, dof] = *smp.calibrated_se;
    const double t =
        boost::math::quantile(boost::math::students_t(static_cast<double>(dof)), p[smp.col_cal]);
    dev.calibration = t;
    tau_wa = row.props.tau_wa + t * se;
    changed = true;
  }
  if (fits && smp.iyl) {
    const Eigen::Vector2d v = smp.iyl->draw(p[smp.col_iyl], p[smp.col_iyl + 1], p[smp.col_iyl + 2]);
    dev.iyl_intercept = standardised(*smp.iyl, v, 0);
    dev.iyl_slope = standardised(*smp.iyl, v, 1);
    const double tan_phi_t = std::clamp(v[1], std::tan(1.0 * deg), tan_phi_max);
    clipped = clipped || tan_phi_t != v[1] || v[0] < 0.0;
    if (row.props.bulk.kind == YieldLocus::Kind::linear)
      row.props.bulk = YieldLocus::linear(std::max(0.0, v[0]), std::atan(tan_phi_t));
    if (!settings.stream_friction_angle)
      row.mu_int = tan_phi_t;
  }
  const auto factor = [&](const std::optional<std::size_t>& col,
                          const std::optional<Distribution>& d) {
    return col ? d->quantile(p[*col]) : 1.0;
  };
  if (common.tau_wa) {
    tau_wa *= factor(common.tau_wa, u.tau_wa_factor);
    changed = true;
  }
  if (common.wall_friction) {
    tan_phi_w *= factor(common.wall_friction, u.wall_friction_factor);
    changed = true;
  }
  if (common.cohesion && row.props.bulk.kind == YieldLocus::Kind::linear)
    row.props.bulk.b *= factor(common.cohesion, u.cohesion_factor);
  if (common.bulk_density) {
    const double f = factor(common.bulk_density, u.bulk_density_factor);
    row.props.rho *= f;
    if (!settings.stream_density)
      row.rho_s *= f;
  }
  if (changed) {
    const double held_phi = std::clamp(tan_phi_w, 0.0, tan_phi_max);
    clipped = clipped || held_phi != tan_phi_w || tau_wa < 0.0;
    row.props.phi_w = std::atan(held_phi);
    row.props.tau_wa = std::max(0.0, tau_wa);
    if (row.k_wa && *row.k_wa < -held_phi) { // the linear law needs tan phi_w + k_wa >= 0
      row.k_wa = -held_phi;
      clipped = true;
    }
    row.props.sigma_cut_w = wall_tension_cutoff(row.sigma_WA, row.props.tau_wa, row.props.phi_w);
  }
  return row;
}

// The median among the draws of one tail of an input (by value, ties by index).
double tail_median(const std::vector<double>& input, const std::vector<double>& output, double tail,
                   bool upper) {
  const std::size_t n = input.size();
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i)
    order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return input[a] < input[b]; });
  const std::size_t k =
      std::max<std::size_t>(1, static_cast<std::size_t>(tail * static_cast<double>(n)));
  std::vector<double> picked;
  picked.reserve(k);
  for (std::size_t j = 0; j < k; ++j)
    picked.push_back(output[order[upper ? n - 1 - j : j]]);
  return quantile(picked, 0.5).value;
}

} // namespace

const Distribution* moisture_of(const UncertaintySettings& u, const std::string& ore) {
  const Distribution* every = nullptr;
  for (const auto& [name, d] : u.moisture_content) {
    if (name == ore)
      return &d;
    if (name.empty())
      every = &d;
  }
  return every;
}

void validate(const UncertaintySettings& u, const LinerAngleInput& input) {
  if (u.moisture_bands < 1 || u.moisture_bands > 100)
    throw InputError("uncertainty.moisture_bands",
                     fmt::format("= {} is outside the allowed range 1 ... 100", u.moisture_bands));
  if (!(u.tail > 0.0 && u.tail <= 0.5))
    throw InputError("uncertainty.tornado_tail",
                     fmt::format("= {:.3g} is outside the allowed range (0, 0.5]", u.tail));
  for (const auto& [name, d] : u.moisture_content) {
    const std::string key =
        name.empty() ? "uncertainty.moisture_content" : "uncertainty.moisture_content." + name;
    validate(d, key);
    const Ore* ore = nullptr;
    for (const auto& o : input.material->ores)
      if (o.name == name)
        ore = &o;
    if (!name.empty() && !ore)
      throw InputError(key, fmt::format("names ore '{}', which is not an ore of this case", name));
    const auto [lo, hi] = support(d);
    for (const auto& o : input.material->ores) {
      if (ore ? &o != ore : moisture_of(u, o.name) != &d)
        continue;
      double mc_min = inf, mc_max = -inf;
      for (const auto& s : o.samples) {
        mc_min = std::min(mc_min, s.moisture_content);
        mc_max = std::max(mc_max, s.moisture_content);
      }
      if (lo < mc_min - 1e-12 || hi > mc_max + 1e-12)
        throw InputError(
            key,
            fmt::format("= {} reaches outside the moisture contents tested for ore '{}' "
                        "({:.4g} % ... {:.4g} %); the loci are not extrapolated: test the ore "
                        "over the range, or narrow (truncate) the distribution to it",
                        d.describe("%", 100.0), o.name, 100 * mc_min, 100 * mc_max),
            o.key + ".samples");
    }
  }
  if (u.throughput) {
    validate(*u.throughput, "uncertainty.throughput");
    if (!(support(*u.throughput).first > 0.0))
      throw InputError("uncertainty.throughput",
                       fmt::format("= {} can reach zero or below; give a range above 0 t/h",
                                   u.throughput->describe("t/h", 3.6)));
    // conveyor.throughput's own range (a draw of 1e300 t/h gave sigma_n = inf under no key).
    if (!(support(*u.throughput).second <= ranges::max_throughput))
      throw InputError("uncertainty.throughput",
                       fmt::format("= {} reaches beyond {:.3g} t/h (the range of "
                                   "conveyor.throughput)",
                                   u.throughput->describe("t/h", 3.6),
                                   3.6 * ranges::max_throughput));
  }
  for (const auto& [d, key] : {std::pair{&u.belt_speed, "uncertainty.belt_speed"},
                               std::pair{&u.impact_velocity, "uncertainty.impact_velocity"}}) {
    if (!*d)
      continue;
    validate(**d, key);
    if (!(support(**d).first > 0.0))
      throw InputError(key, fmt::format("= {} can reach zero or below; give a range above 0 m/s",
                                        (*d)->describe("m/s")));
  }
  require_positive_factor(u.tau_wa_factor, "uncertainty.factors.wall_adhesion");
  require_positive_factor(u.wall_friction_factor, "uncertainty.factors.wall_friction");
  require_positive_factor(u.cohesion_factor, "uncertainty.factors.cohesion");
  require_positive_factor(u.bulk_density_factor, "uncertainty.factors.bulk_density");
}

SampledStudy sampled_study(const LinerAngleInput& input, const LinerAngleStudy& study,
                           const UncertaintySettings& u) {
  SampledStudy s;
  std::size_t d = 0;
  const auto take = [&](std::size_t k) {
    const std::size_t at = d;
    d += k;
    return at;
  };
  const auto& ores = input.material->ores;
  const bool fits = u.fit_scatter == FitScatter::student_t;
  std::vector<std::optional<std::size_t>> moisture_col(ores.size());
  // The IYL of a sample is the ore's, whatever the liner: one set of columns per ore x sample.
  std::vector<std::vector<std::optional<std::size_t>>> iyl_col(ores.size());
  for (std::size_t o = 0; o < ores.size(); ++o) {
    if (moisture_of(u, ores[o].name))
      moisture_col[o] = take(1);
    iyl_col[o].resize(ores[o].samples.size());
  }
  for (const LinerAngleRow& row : study.rows) {
    std::size_t o = 0;
    while (o < ores.size() && ores[o].name != row.ore)
      ++o;
    CHUTE_REQUIRE(o < ores.size(), "a study row names an ore of the input");
    if (!moisture_col[o])
      continue;
    OreLinerModel* m = nullptr;
    for (auto& each : s.models)
      if (each.ore == row.ore && each.liner == row.liner)
        m = &each;
    if (!m) {
      s.models.push_back({});
      m = &s.models.back();
      m->ore = row.ore;
      m->liner = row.liner;
      m->moisture = moisture_of(u, row.ore);
      m->col_moisture = *moisture_col[o];
      if (row.installed)
        m->installed_angle = row.installed->beta;
    }
    OreLinerModel::Sample smp;
    smp.base = row;
    // Each draw copies its rows: drop the text no draw reads (reasons, details), and give the
    // properties a short key, so that a copy does not allocate.
    smp.base.installed.reset();
    smp.base.no_angle_reason.clear();
    smp.base.no_angle_reason.shrink_to_fit();
    smp.base.k_wa_test.reason.clear();
    smp.base.k_wa_test.reason.shrink_to_fit();
    smp.base.props.key = "sample";
    const SampleResult& sample = input.characterised[o].samples[row.sample];
    const WallResult* wall = wall_on(sample, row.liner);
    CHUTE_REQUIRE(wall != nullptr, "a study row has its wall data");
    if (fits && !wall->given) {
      smp.wyl = fit_coefficients(wall->pooled.line);
      if (!scatters(smp.wyl))
        smp.wyl.reset();
      else
        smp.col_wyl = take(3);
    }
    if (fits && row.tau_wa_source == TauWaSource::consolidation && wall->tau_wa_vs_consolidation) {
      smp.kwa = fit_coefficients(*wall->tau_wa_vs_consolidation);
      if (!scatters(smp.kwa))
        smp.kwa.reset();
      else
        smp.col_kwa = take(3);
    }
    if (fits && row.tau_wa_source == TauWaSource::calibrated) {
      for (const CalibrationRow& cal : study.calibrations)
        if (cal.ore == row.ore && cal.liner == row.liner &&
            std::abs(cal.moisture_content - row.moisture_content) <= 1e-12 && cal.tau_wa.std_dev &&
            cal.tau_wa.n_estimates >= 2) {
          const auto n = static_cast<double>(cal.tau_wa.n_estimates);
          smp.calibrated_se = std::pair{*cal.tau_wa.std_dev / std::sqrt(n),
                                        static_cast<int>(cal.tau_wa.n_estimates) - 1};
          smp.col_cal = take(1);
        }
    }
    if (fits) {
      const LevelResult& level =
          reference_level(sample, input.characterised[o].reference_consolidation);
      if (level.linear) {
        FitCoefficients f = fit_coefficients(level.linear->line);
        if (scatters(f)) {
          if (!iyl_col[o][row.sample])
            iyl_col[o][row.sample] = take(3);
          smp.iyl = f;
          smp.col_iyl = *iyl_col[o][row.sample];
        }
      }
    }
    m->samples.push_back(std::move(smp));
  }
  for (auto& m : s.models) {
    std::stable_sort(m.samples.begin(), m.samples.end(), [](const auto& a, const auto& b) {
      return a.base.moisture_content < b.base.moisture_content;
    });
    // validate() holds the range inside the ore's tested samples; an ore without wall data on
    // this liner at its driest or wettest sample has a narrower range here, and beyond it the
    // rows would be extrapolated (a bulk cohesion of -431 Pa, reported under no key).
    const auto [lo, hi] = support(*m.moisture);
    const double first = m.samples.front().base.moisture_content;
    const double last = m.samples.back().base.moisture_content;
    if (lo < first - 1e-12 || hi > last + 1e-12) {
      std::string key = "uncertainty.moisture_content";
      for (const auto& [name, distribution] : u.moisture_content)
        if (&distribution == m.moisture && !name.empty())
          key += "." + name;
      throw InputError(key, fmt::format("= {} reaches outside the moisture contents at which ore "
                                        "'{}' has wall data on liner '{}' ({:.4g} % ... {:.4g} "
                                        "%); the loci are not extrapolated: give that liner's "
                                        "wall tests at every sample, or narrow the distribution",
                                        m.moisture->describe("%", 100.0), m.ore, m.liner,
                                        100 * first, 100 * last));
    }
  }
  if (u.throughput)
    s.common.throughput = take(1);
  if (u.belt_speed)
    s.common.belt_speed = take(1);
  if (u.impact_velocity)
    s.common.impact_velocity = take(1);
  if (u.tau_wa_factor)
    s.common.tau_wa = take(1);
  if (u.wall_friction_factor)
    s.common.wall_friction = take(1);
  if (u.cohesion_factor)
    s.common.cohesion = take(1);
  if (u.bulk_density_factor)
    s.common.bulk_density = take(1);
  s.dimensions = std::max<std::size_t>(d, 1);
  return s;
}

LinerAngleRow sampled_row(const OreLinerModel& model, const CommonColumns& common,
                          const UncertaintySettings& u, const double* point,
                          const LinerAngleSettings& settings, bool& clipped,
                          FitDeviations* deviations) {
  LinerAngleSettings at = settings;
  if (common.throughput)
    at.feed_throughput = u.throughput->quantile(point[*common.throughput]);
  if (common.impact_velocity)
    at.impact_velocity = u.impact_velocity->quantile(point[*common.impact_velocity]);
  const double mc = model.moisture->quantile(point[model.col_moisture]);
  const auto& smp = model.samples;
  std::size_t hi = 0;
  while (hi + 1 < smp.size() && smp[hi].base.moisture_content < mc - 1e-12)
    ++hi;
  FitDeviations dev_a, dev_b;
  LinerAngleRow row;
  if (std::abs(smp[hi].base.moisture_content - mc) <= 1e-12 || hi == 0) {
    // At a tested moisture content (validate() keeps mc inside the tested range).
    row = perturbed(smp[hi], common, u, point, at, clipped, dev_a);
    evaluate_criteria(row, at);
    if (deviations)
      *deviations = dev_a;
  } else {
    const LinerAngleRow a = perturbed(smp[hi - 1], common, u, point, at, clipped, dev_a);
    const LinerAngleRow b = perturbed(smp[hi], common, u, point, at, clipped, dev_b);
    row = interpolate_row(a, b, mc, at);
    if (deviations) {
      const double f = (mc - a.moisture_content) / (b.moisture_content - a.moisture_content);
      const auto mix = [f](double x, double y) { return (1.0 - f) * x + f * y; };
      deviations->wyl_intercept = mix(dev_a.wyl_intercept, dev_b.wyl_intercept);
      deviations->wyl_slope = mix(dev_a.wyl_slope, dev_b.wyl_slope);
      deviations->iyl_intercept = mix(dev_a.iyl_intercept, dev_b.iyl_intercept);
      deviations->iyl_slope = mix(dev_a.iyl_slope, dev_b.iyl_slope);
      deviations->calibration = mix(dev_a.calibration, dev_b.calibration);
    }
  }
  if (model.installed_angle)
    row.installed = check_liner_angle(row, *model.installed_angle, at.g);
  return row;
}

LinerAngleUncertainty liner_angle_uncertainty(const LinerAngleInput& input,
                                              const LinerAngleStudy& study,
                                              const UncertaintySettings& u) {
  validate(u, input);
  LinerAngleUncertainty out;
  out.plan = u.plan;
  out.fit_scatter = u.fit_scatter;
  const SampledStudy sampled = sampled_study(input, study, u);
  out.dimensions = sampled.dimensions;
  if (u.throughput && input.settings.stream_thickness)
    out.warnings.emplace_back(
        "liner_angle.stream_thickness fixes the study's stream thickness: the "
        "throughput range varies the design only, not the liner-angle rows");
  for (const auto& ore : input.material->ores)
    if (!moisture_of(u, ore.name))
      out.warnings.push_back(fmt::format("ore '{}' has no uncertainty.moisture_content: it is not "
                                         "sampled",
                                         ore.name));
  const Eigen::MatrixXd points = unit_points(u.plan, sampled.dimensions, "uncertainty");
  const std::size_t n = u.plan.samples, pairs = sampled.models.size();
  // Row-major copies of the points, so that a draw is one contiguous row.
  const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> cube = points;
  LinerAngleSettings settings = input.settings;
  settings.belt.reset(); // the rows need no belt; copying it per draw would allocate

  struct Outcome {
    double mc = 0.0, running = inf, critical = inf;
    int governs = -1;
    int verdict = -1; // 0 self-cleaning, 1 coats, 2 builds up; -1 no installed angle
    bool stalls = false, clipped = false;
    FitDeviations dev;
  };
  std::vector<Outcome> outcome(n * pairs);
  parallel_for(n, u.threads, [&](std::size_t i) {
    const double* p = cube.data() + i * static_cast<std::size_t>(cube.cols());
    for (std::size_t k = 0; k < pairs; ++k) {
      Outcome& o = outcome[k * n + i];
      const OreLinerModel& m = sampled.models[k];
      const LinerAngleRow row = sampled_row(m, sampled.common, u, p, settings, o.clipped, &o.dev);
      o.mc = row.moisture_content;
      o.running = row.running_critical_angle.value_or(inf);
      o.critical = row.critical_angle.value_or(inf);
      o.governs = row.governs ? static_cast<int>(*row.governs) : -1;
      if (row.installed) {
        o.verdict = row.installed->verdict == Verdict::self_cleaning ? 0
                    : row.installed->verdict == Verdict::coats       ? 1
                                                                     : 2;
        o.stalls = !row.installed->stream_slides;
      }
    }
  });

  // The inputs that vary, in the draw order, for the tornado.
  std::vector<SampledInput> common_inputs;
  const auto common_column = [&](const std::optional<std::size_t>& col,
                                 const std::optional<Distribution>& d, const char* name,
                                 const char* key, const char* unit, double scale) {
    if (!col || d->kind == Distribution::Kind::fixed)
      return;
    SampledInput in{name, key, unit, {}};
    in.values.resize(n);
    for (std::size_t i = 0; i < n; ++i)
      in.values[i] =
          d->quantile(cube(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(*col))) * scale;
    common_inputs.push_back(std::move(in));
  };
  common_column(sampled.common.throughput, u.throughput, "throughput", "uncertainty.throughput",
                "t/h", 3.6);
  common_column(sampled.common.impact_velocity, u.impact_velocity, "impact velocity",
                "uncertainty.impact_velocity", "m/s", 1.0);
  common_column(sampled.common.tau_wa, u.tau_wa_factor, "wall adhesion factor",
                "uncertainty.factors.wall_adhesion", "-", 1.0);
  common_column(sampled.common.wall_friction, u.wall_friction_factor, "wall friction factor",
                "uncertainty.factors.wall_friction", "-", 1.0);
  common_column(sampled.common.cohesion, u.cohesion_factor, "cohesion factor",
                "uncertainty.factors.cohesion", "-", 1.0);
  common_column(sampled.common.bulk_density, u.bulk_density_factor, "bulk density factor",
                "uncertainty.factors.bulk_density", "-", 1.0);

  // The summaries, one pair per task (sorting the draws is most of their cost).
  out.pairs.resize(pairs);
  parallel_for(pairs, u.threads, [&](std::size_t k) {
    const OreLinerModel& m = sampled.models[k];
    OreLinerUncertainty& r = out.pairs[k];
    r.ore = m.ore;
    r.liner = m.liner;
    r.installed_angle = m.installed_angle;
    r.moisture = m.moisture->describe("%", 100.0);
    r.draws = n;
    {
      UncertaintySettings fixed = u;
      fixed.fit_scatter = FitScatter::none;
      std::vector<double> middle(sampled.dimensions, 0.5);
      bool ignored = false;
      r.nominal = sampled_row(m, sampled.common, fixed, middle.data(), settings, ignored);
    }
    std::vector<double> running(n), critical(n), mc(n);
    std::array<std::size_t, 3> governs{};
    std::size_t no_running = 0, no_critical = 0, clean = 0, coats = 0, builds = 0, stalls = 0;
    std::vector<char> not_clean(n);
    for (std::size_t i = 0; i < n; ++i) {
      const Outcome& o = outcome[k * n + i];
      running[i] = o.running;
      critical[i] = o.critical;
      mc[i] = o.mc;
      no_running += !std::isfinite(o.running);
      no_critical += !std::isfinite(o.critical);
      if (o.governs >= 0)
        ++governs[static_cast<std::size_t>(o.governs)];
      clean += o.verdict == 0;
      coats += o.verdict == 1;
      builds += o.verdict == 2;
      stalls += o.stalls;
      not_clean[i] = static_cast<char>(o.verdict > 0);
      r.clipped += o.clipped;
    }
    r.running_p50 = quantile(running, 0.5);
    r.running_p90 = quantile(running, 0.9);
    r.running_p95 = quantile(running, 0.95);
    r.critical_p50 = quantile(critical, 0.5);
    r.critical_p90 = quantile(critical, 0.9);
    r.critical_p95 = quantile(critical, 0.95);
    r.no_running_angle = probability(no_running, n);
    r.no_critical_angle = probability(no_critical, n);
    for (std::size_t c = 0; c < 3; ++c)
      r.governs[c] = probability(governs[c], n);
    if (m.installed_angle) {
      r.self_cleaning = probability(clean, n);
      r.coats = probability(coats, n);
      r.builds_up = probability(builds, n);
      r.stream_stalls = probability(stalls, n);
    }
    // Moisture bands over the sampled range.
    const auto [mc_lo_it, mc_hi_it] = std::minmax_element(mc.begin(), mc.end());
    const double mc_lo = *mc_lo_it, mc_hi = *mc_hi_it;
    const int bands = mc_hi > mc_lo ? u.moisture_bands : 1;
    for (int b = 0; b < bands; ++b) {
      MoistureBand band;
      band.mc_low = mc_lo + (mc_hi - mc_lo) * b / bands;
      band.mc_high = b + 1 == bands ? mc_hi : mc_lo + (mc_hi - mc_lo) * (b + 1) / bands;
      std::vector<double> angles;
      std::size_t dirty = 0, built = 0;
      for (std::size_t i = 0; i < n; ++i) {
        const bool in_band =
            b + 1 == bands ? mc[i] >= band.mc_low : mc[i] >= band.mc_low && mc[i] < band.mc_high;
        if (!in_band)
          continue;
        angles.push_back(running[i]);
        const Outcome& o = outcome[k * n + i];
        dirty += o.verdict > 0;
        built += o.verdict == 2;
      }
      band.draws = angles.size();
      if (!angles.empty()) {
        band.angle_p05 = quantile(angles, 0.05);
        band.angle_p50 = quantile(angles, 0.5);
        band.angle_p95 = quantile(angles, 0.95);
        if (m.installed_angle) {
          band.not_clean = probability(dirty, angles.size());
          band.builds_up = probability(built, angles.size());
        }
      }
      r.bands.push_back(band);
    }
    // The tornado: every input that varies for this ore x liner.
    std::vector<SampledInput> inputs;
    if (m.moisture->kind != Distribution::Kind::fixed) {
      SampledInput in{"moisture content", "uncertainty.moisture_content", "%", {}};
      for (double v : mc)
        in.values.push_back(100 * v);
      inputs.push_back(std::move(in));
    }
    const auto deviation = [&](const char* name, const char* test, double FitDeviations::*field) {
      SampledInput in{name, fmt::format("{} of {} on {}", test, m.ore, m.liner), "sd", {}};
      in.values.resize(n);
      bool varies = false;
      for (std::size_t i = 0; i < n; ++i) {
        in.values[i] = outcome[k * n + i].dev.*field;
        varies = varies || in.values[i] != 0.0;
      }
      if (varies)
        inputs.push_back(std::move(in));
    };
    deviation("wall adhesion tau_wa (fit scatter)", "wall yield loci",
              &FitDeviations::wyl_intercept);
    deviation("wall friction phi_w (fit scatter)", "wall yield loci", &FitDeviations::wyl_slope);
    deviation("calibrated tau_wa,eff (test scatter)", "residual-mass tests",
              &FitDeviations::calibration);
    deviation("cohesion b (fit scatter)", "yield loci (reference level)",
              &FitDeviations::iyl_intercept);
    deviation("internal friction tan phi_t (fit scatter)", "yield loci (reference level)",
              &FitDeviations::iyl_slope);
    for (const auto& c : common_inputs)
      inputs.push_back(c);
    for (const SampledInput& in : inputs) {
      Sensitivity s;
      s.input = in.name;
      s.source = in.source;
      s.angle_low = tail_median(in.values, running, u.tail, false);
      s.angle_high = tail_median(in.values, running, u.tail, true);
      s.not_clean = conditional_probability(in.values, not_clean, u.tail);
      s.rank_correlation = spearman_rank_correlation(in.values, running);
      r.sensitivities.push_back(std::move(s));
    }
    const auto swing = [](const Sensitivity& s) {
      const double d = std::abs(s.angle_high - s.angle_low);
      return std::isnan(d) ? 0.0 : d; // both tails without an angle: no swing
    };
    std::stable_sort(r.sensitivities.begin(), r.sensitivities.end(),
                     [&](const auto& a, const auto& b) { return swing(a) > swing(b); });
  });
  for (const OreLinerUncertainty& r : out.pairs)
    if (r.clipped > n / 20)
      out.warnings.push_back(fmt::format(
          "{} on {}: {:.1f} % of the draws took a property outside its physical range (held at "
          "the bound); the loci's data are thin for this scatter",
          r.ore, r.liner, 100.0 * static_cast<double>(r.clipped) / static_cast<double>(n)));
  return out;
}

} // namespace chute::design::uncertainty
