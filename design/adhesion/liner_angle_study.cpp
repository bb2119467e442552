#include "design/adhesion/liner_angle_study.h"

#include "core/errors.h"
#include "design/checks.h"
#include "design/physical_ranges.h"
#include "design/stream/stream_width.h"

#include <fmt/format.h>

#include <algorithm>
#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <limits>
#include <numbers>

namespace chute::design {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double deg = std::numbers::pi / 180.0;

using checks::require;

YieldLocus bulk_locus(const LevelResult& l) {
  return l.linear ? YieldLocus::linear(l.linear->b, l.linear->phi_t) : l.locus_for_mohr;
}

double internal_friction(const LevelResult& l) {
  return l.linear ? l.linear->line.slope : l.locus_for_mohr.slope(l.consolidation.sigma_T);
}

const WallResult* wall_of(const SampleResult& s, const std::string& liner) {
  for (const auto& w : s.walls)
    if (w.liner == liner)
      return &w;
  return nullptr;
}

// Granular floor: the larger of d50 and the agglomerate size (agglomeration raises it).
double granular_floor(const Ore& ore, const LinerAngleSettings& settings) {
  return std::max(ore.d50.value_or(0.0), settings.agglomerate_size.value_or(0.0));
}

} // namespace

const LevelResult& reference_level(const SampleResult& s, double sigma_ref) {
  const LevelResult* best = &s.levels.front();
  for (const auto& l : s.levels)
    if (std::abs(l.sigma_1() - sigma_ref) < std::abs(best->sigma_1() - sigma_ref))
      best = &l;
  return *best;
}

void evaluate_criteria(LinerAngleRow& row, const LinerAngleSettings& settings) {
  const double g = settings.g;
  const std::optional<double> h = stream_thickness(settings, row.rho_s);
  CHUTE_REQUIRE(h.has_value(), "validate() guarantees a stream thickness");
  row.h = *h;
  row.h_given = settings.stream_thickness.has_value();
  row.static_angle = static_shedding_angle(row.props, row.t_ref, g);
  row.sliding = sliding_angle(row.rho_s, row.h, row.props.phi_w, row.props.tau_wa, g, row.k_wa);
  row.dynamic =
      dynamic_window(row.rho_s, row.v, row.props.phi_w, row.props.tau_wa, row.mu_int, row.k_wa);
  AdhesionProperties layer = row.props;
  layer.t_min = row.t_ref; // the shut-down layer is at least t_ref (default t_min)
  row.no_flow = no_flow_angle(layer, SlidingStream{row.rho_s, row.h, row.mu_int}, g, row.k_wa);

  row.critical_angle.reset();
  row.running_critical_angle.reset();
  row.governs.reset();
  row.margin_over_next.reset();
  row.no_angle_reason.clear();
  std::vector<std::pair<Criterion, double>> angles;
  std::vector<std::string> missing;
  if (row.sliding.beta)
    angles.emplace_back(Criterion::sliding, *row.sliding.beta);
  else
    missing.push_back(fmt::format("the stream never slides on a plane (tau_wa0 cos phi_w' > rho_s "
                                  "g h = {:.3g} kPa)",
                                  1e-3 * row.rho_s * g * row.h));
  if (row.dynamic.edges)
    angles.emplace_back(Criterion::impact, row.dynamic.edges->beta_star_d);
  else
    missing.push_back(
        fmt::format("the impact never strips the liner ({})", name_of(row.dynamic.status)));
  const bool running = row.sliding.beta && row.dynamic.edges;
  if (running)
    row.running_critical_angle = std::max(*row.sliding.beta, row.dynamic.edges->beta_star_d);
  if (row.no_flow.beta)
    angles.emplace_back(Criterion::no_flow, *row.no_flow.beta);
  else
    missing.push_back(fmt::format("no angle sheds the shut-down layer: needs a steeper face "
                                  "(overhang), another liner, or cleaning ({:.3g} mm stays on a "
                                  "vertical liner)",
                                  1e3 * row.no_flow.t_holds_vertical));
  if (missing.empty())
    row.critical_angle =
        std::max({*row.sliding.beta, row.dynamic.edges->beta_star_d, *row.no_flow.beta});
  else
    for (std::size_t i = 0; i < missing.size(); ++i)
      row.no_angle_reason += (i ? "; " : "") + missing[i];
  // The governing criterion among those the printed angle is made of.
  std::vector<std::pair<Criterion, double>> pool;
  for (const auto& a : angles)
    if (row.critical_angle || (running && a.first != Criterion::no_flow))
      pool.push_back(a);
  std::sort(pool.begin(), pool.end(),
            [](const auto& a, const auto& b) { return a.second > b.second; });
  if (!pool.empty()) {
    row.governs = pool.front().first;
    if (pool.size() > 1)
      row.margin_over_next = pool[0].second - pool[1].second;
  }
}

namespace {

double lerp(double a, double b, double f) {
  return a + (b - a) * f;
}

} // namespace

const char* name_of(Criterion c) {
  switch (c) {
  case Criterion::sliding:
    return "sliding";
  case Criterion::impact:
    return "impact";
  case Criterion::no_flow:
    return "shut-down";
  }
  return "?";
}

const char* name_of(TauWaSource s) {
  switch (s) {
  case TauWaSource::pooled:
    return "pooled WYL";
  case TauWaSource::consolidation:
    return "tau_wa0 + k_wa sigma_1c";
  case TauWaSource::calibrated:
    return "calibrated (residual mass)";
  }
  return "?";
}

std::optional<double> stream_thickness(const LinerAngleSettings& s, double rho_s) {
  if (s.stream_thickness)
    return s.stream_thickness;
  if (!s.feed_throughput || !s.feed_belt_width)
    return std::nullopt;
  const double b_w = 0.9 * *s.feed_belt_width - 0.05; // CEMA edge distance, flat belt
  return *s.feed_throughput / (rho_s * s.impact_velocity * b_w);
}

KwaTest test_k_wa(const std::optional<LineFit>& fit, double phi_w) {
  KwaTest t;
  if (!fit) {
    t.reason = "fewer than two wall tests with a stated consolidation: pooled tau_wa";
    return t;
  }
  t.points = fit->points;
  t.slope = fit->slope;
  if (fit->points < 3) {
    t.reason = fmt::format("k_wa = {:.3g} from {} consolidation levels has no error estimate "
                           "(n - 2 = 0 dof): pooled tau_wa",
                           fit->slope, fit->points);
    return t;
  }
  const boost::math::students_t dist(fit->points - 2);
  const double q = boost::math::quantile(boost::math::complement(dist, 0.025));
  t.lower = fit->slope - q * fit->slope_stderr;
  t.upper = fit->slope + q * fit->slope_stderr;
  const bool significant = *t.lower > 0.0 || *t.upper < 0.0;
  if (!significant) {
    t.reason = fmt::format("k_wa = {:.3g}, 95 % interval [{:.3g}, {:.3g}] includes 0: pooled "
                           "tau_wa",
                           fit->slope, *t.lower, *t.upper);
    return t;
  }
  if (!(std::tan(phi_w) + fit->slope >= 0.0)) {
    t.reason = fmt::format("k_wa = {:.3g} < -tan(phi_w): outside the linear law's range; pooled "
                           "tau_wa",
                           fit->slope);
    return t;
  }
  t.used = true;
  t.reason = fmt::format("k_wa = {:.3g}, 95 % interval [{:.3g}, {:.3g}] excludes 0: tau_wa0 + "
                         "k_wa sigma_1c",
                         fit->slope, *t.lower, *t.upper);
  return t;
}

const char* name_of(MoistureThreshold::Status s) {
  switch (s) {
  case MoistureThreshold::Status::found:
    return "stops self-cleaning above";
  case MoistureThreshold::Status::self_cleaning_at_all:
    return "self-cleaning at every tested MC";
  case MoistureThreshold::Status::never_self_cleaning:
    return "not self-cleaning at any tested MC";
  case MoistureThreshold::Status::single_sample:
    return "one moisture content only";
  }
  return "?";
}

void validate(const LinerAngleInput& input) {
  const LinerAngleSettings& s = input.settings;
  require(s.impact_velocity > 0.0 && s.impact_velocity <= ranges::max_stream_speed,
          "liner_angle.impact_velocity", fmt::format("{:.6g} m/s", s.impact_velocity),
          fmt::format("> 0 m/s and <= {:.3g} m/s", ranges::max_stream_speed));
  if (s.stream_density)
    require(
        *s.stream_density >= ranges::min_density && *s.stream_density <= ranges::max_density,
        "liner_angle.stream_density", fmt::format("{:.6g} kg/m^3", *s.stream_density),
        fmt::format("{:.3g} kg/m^3 to {:.3g} kg/m^3", ranges::min_density, ranges::max_density));
  if (s.stream_friction_angle)
    require(*s.stream_friction_angle > 0.0 && *s.stream_friction_angle < 90 * deg,
            "liner_angle.stream_friction_angle",
            fmt::format("{:.6g} deg", *s.stream_friction_angle / deg), "0 deg < angle < 90 deg");
  if (s.installed_angle)
    require(*s.installed_angle >= 0.0 && *s.installed_angle <= 90 * deg,
            "liner_angle.installed_angle", fmt::format("{:.6g} deg", *s.installed_angle / deg),
            "0 deg <= angle <= 90 deg (a vertical stream needs a liner facing up)");
  for (std::size_t i = 0; i < input.installed_angles.size(); ++i) {
    const double b = input.installed_angles[i].second;
    require(b >= 0.0 && b <= 90 * deg, fmt::format("liners[{}].installed_angle", i),
            fmt::format("{:.6g} deg", b / deg), "0 deg <= angle <= 90 deg");
  }
  if (s.reference_thickness)
    require(*s.reference_thickness > 0.0, "liner_angle.reference_thickness",
            fmt::format("{:.6g} m", *s.reference_thickness), "> 0 m");
  if (s.agglomerate_size)
    require(*s.agglomerate_size > 0.0 && *s.agglomerate_size <= ranges::max_particle_size,
            "liner_angle.agglomerate_size", fmt::format("{:.6g} m", *s.agglomerate_size),
            fmt::format("> 0 m and <= {:.3g} m", ranges::max_particle_size));
  if (s.stream_thickness)
    require(*s.stream_thickness > 0.0 && *s.stream_thickness <= ranges::max_stream_thickness,
            "liner_angle.stream_thickness", fmt::format("{:.6g} m", *s.stream_thickness),
            fmt::format("> 0 m and <= {:.3g} m", ranges::max_stream_thickness));
  // A derived stream thickness h = Q / (rho v b_w) (stream_thickness) must be a stream's: a slow
  // impact speed (1e-300 m/s) spread the feed into an infinite layer, reported as sigma_n = inf.
  // (A throughput or belt width out of its own range is named by validate(BeltSettings).)
  if (!s.stream_thickness && s.feed_throughput && s.feed_belt_width &&
      *s.feed_throughput <= ranges::max_throughput && *s.feed_belt_width <= ranges::max_belt_width)
    for (const auto& ore : input.material->ores)
      for (const auto& sample : ore.samples) {
        const double h = *stream_thickness(s, s.stream_density.value_or(sample.bulk_density));
        require(h <= ranges::max_stream_thickness, "liner_angle.impact_velocity",
                fmt::format("{:.6g} m/s", s.impact_velocity),
                fmt::format("a speed that carries the feed in a stream at most {:.3g} m thick "
                            "(Q / (rho v b) = {:.3g} m for ore '{}'; or give "
                            "liner_angle.stream_thickness)",
                            ranges::max_stream_thickness, h, ore.name));
      }
  if (!s.reference_thickness && !s.agglomerate_size)
    for (const auto& ore : input.material->ores)
      if (!ore.d50)
        throw InputError(ore.key + ".d50",
                         "is missing; the granular floor t_min needs the ore's d50 (or set "
                         "liner_angle.reference_thickness or liner_angle.agglomerate_size)");
  // Every chute liner needs the ore's wall data in at least one sample: a table row without
  // phi_w and tau_wa would be a guess.
  for (const auto& ore : input.material->ores)
    for (const auto& liner : input.material->liners) {
      if (s.belt && liner.name == s.belt->belt_liner)
        continue;
      bool named = false;
      for (const auto& sample : ore.samples)
        for (const auto& wall : sample.walls)
          named = named || wall.liner == liner.name;
      if (!named)
        throw InputError(ore.key + ".samples",
                         fmt::format("name no wall data for liner '{}' (listed under liners); "
                                     "chute liner-angle needs the ore's wall yield locus on every "
                                     "liner it reports",
                                     liner.name));
    }
  if (const auto& b = s.belt) {
    bool known = false;
    for (const auto& l : input.material->liners)
      known = known || l.name == b->belt_liner;
    if (!known)
      throw InputError("conveyor.belt_liner",
                       fmt::format("= '{}' is not a liner in the liners section", b->belt_liner));
    validate(*b);
  }
  if (!s.stream_thickness) {
    if (!s.feed_throughput || !s.feed_belt_width)
      throw InputError("liner_angle.stream_thickness",
                       "is missing; the sliding criterion needs the stream thickness h: set it, "
                       "or give conveyor.throughput and conveyor.belt_width (h = mdot / (rho_s v "
                       "b_w))");
    require(*s.feed_throughput > 0.0, "conveyor.throughput",
            fmt::format("{:.6g} kg/s", *s.feed_throughput), "> 0 kg/s");
    require(0.9 * *s.feed_belt_width - 0.05 > 0.0, "conveyor.belt_width",
            fmt::format("{:.6g} m", *s.feed_belt_width),
            "> 0.0556 m (burden width 0.9 B - 0.05 m)");
  }
}

void validate(const BeltSettings& belt) {
  const BeltSettings* b = &belt;
  require(b->belt_speed > 0.0 && b->belt_speed <= ranges::max_belt_speed, "conveyor.belt_speed",
          fmt::format("{:.6g} m/s", b->belt_speed),
          fmt::format("> 0 m/s and <= {:.3g} m/s", ranges::max_belt_speed));
  require(b->pulley_diameter > 0.0 && b->pulley_diameter <= ranges::max_pulley_diameter,
          "conveyor.pulley_diameter", fmt::format("{:.6g} m", b->pulley_diameter),
          fmt::format("> 0 m and <= {:.3g} m", ranges::max_pulley_diameter));
  require(b->belt_thickness >= 0.0 && b->belt_thickness < 0.5 * b->pulley_diameter,
          "conveyor.belt_thickness", fmt::format("{:.6g} m", b->belt_thickness),
          ">= 0 m and below the pulley radius");
  require(b->belt_width > 0.1 && b->belt_width <= ranges::max_belt_width, "conveyor.belt_width",
          fmt::format("{:.6g} m", b->belt_width),
          fmt::format("> 0.1 m and <= {:.3g} m", ranges::max_belt_width));
  require(std::abs(b->inclination) < 90 * deg, "conveyor.inclination",
          fmt::format("{:.6g} deg", b->inclination / deg), "-90 deg < angle < 90 deg");
  require(b->wrap_end > -b->inclination && b->wrap_end <= 270 * deg, "conveyor.wrap_end",
          fmt::format("{:.6g} deg", b->wrap_end / deg),
          "beyond the tangent point and <= 270 deg from top dead centre");
  if (b->throughput)
    require(*b->throughput > 0.0 && *b->throughput <= ranges::max_throughput, "conveyor.throughput",
            fmt::format("{:.6g} t/h", 3.6 * *b->throughput),
            fmt::format("> 0 t/h and <= {:.3g} t/h", 3.6 * ranges::max_throughput));
  if (b->carry_back_width)
    require(*b->carry_back_width > 0.0 && *b->carry_back_width <= b->belt_width,
            "conveyor.carry_back_width", fmt::format("{:.6g} m", *b->carry_back_width),
            "> 0 m and <= the belt width");
  validate(b->cleaning);
}

AdhesionProperties adhesion_properties(const Ore& ore, const SampleResult& sample,
                                       const WallResult& wall, const LinerAngleSettings& settings) {
  (void)settings;
  AdhesionProperties p;
  p.key = fmt::format("{} on {}", ore.name, wall.liner);
  p.rho = sample.bulk_density;
  p.phi_w = wall.pooled.phi_w;
  p.tau_wa = std::max(0.0, wall.pooled.tau_wa);
  p.sigma_cut_w = wall_tension_cutoff(wall.sigma_WA.value_or(inf), p.tau_wa, p.phi_w);
  p.sigma_cut_b = std::min(sample.sigma_IPA.value_or(inf), sample.sigma_a_lin_ref.value_or(inf));
  p.t_min = granular_floor(ore, settings);
  return p;
}

namespace {

// Props with tau_wa at the consolidation sigma_1c of a zone (k_wa law where significant).
AdhesionProperties consolidated(const LinerAngleRow& row, double sigma_1c) {
  AdhesionProperties props = row.props;
  if (row.k_wa) {
    props.tau_wa = std::max(0.0, row.props.tau_wa + *row.k_wa * sigma_1c);
    props.sigma_cut_w =
        std::min(row.props.sigma_cut_w, wall_tension_cutoff(inf, props.tau_wa, props.phi_w));
  }
  return props;
}

int severity(Verdict v) {
  return v == Verdict::self_cleaning ? 0 : v == Verdict::coats ? 1 : 2;
}

} // namespace

InstalledCheck check_liner_angle(const LinerAngleRow& row, double beta, double g) {
  InstalledCheck c;
  c.beta = beta;
  c.phi_imp = 90 * deg - beta;
  // Impact zone: the vertical stream at v; the impact consolidates the film, sigma_1c = p_imp.
  c.traction = impact_traction(row.rho_s, row.v, c.phi_imp, row.mu_int);
  const AdhesionProperties impact_props = consolidated(row, c.traction.p_s);
  c.tau_wa = impact_props.tau_wa;
  c.bond = bond_depth_planar(impact_props, beta, c.traction, g);
  c.failure = failure_location(impact_props, c.traction.p_s);
  // Sliding zone: the stream of thickness h running down the liner, sigma_1c = p_s.
  ZoneCheck& z = c.sliding_zone;
  z.traction = sliding_stream_traction(row.rho_s, row.h, 1.0, inf, beta, row.mu_int, 0.0, g);
  AdhesionProperties slide_props = consolidated(row, z.traction.p_s);
  z.tau_wa = slide_props.tau_wa;
  z.bond = bond_depth_planar(slide_props, beta, z.traction, g);
  z.failure = failure_location(slide_props, z.traction.p_s);
  // The criteria and the verdict compare the same angles (issue 20 item 6): the stream slides iff
  // beta >= beta*_sl, the shut-down layer sheds iff beta >= beta*_ns (on [beta*_ns, 90 deg]).
  c.stream_slides = row.sliding.beta && beta >= *row.sliding.beta;
  slide_props.t_min = row.t_ref;
  c.shut_down = shut_down_check(slide_props, beta, z.bond, g);
  if (row.no_flow.status == StaticSheddingStatus::sheds && beta <= 90 * deg)
    c.shut_down.sheds = beta >= *row.no_flow.beta;
  z.verdict = classify({z.bond, z.failure, c.stream_slides, c.shut_down});
  // The impact zone, with the window: below beta*_d the normal momentum dominates and the impact
  // stalls (an impact build-up, §2.7); without a window the impact never strips the liner.
  Classification impact = classify({c.bond, c.failure, c.stream_slides, c.shut_down});
  if (impact.verdict == Verdict::self_cleaning || impact.verdict == Verdict::coats) {
    if (!row.dynamic.edges) {
      if (impact.verdict == Verdict::self_cleaning)
        impact = {Verdict::coats, fmt::format("the impact never strips the liner ({}): a film "
                                              "of {:.3g} mm stays",
                                              name_of(row.dynamic.status), 1e3 * c.bond.t_b)};
    } else if (beta < row.dynamic.edges->beta_star_d) {
      impact = {Verdict::builds_up,
                fmt::format("below beta*_d = {:.2f} deg the impact stalls: an impact build-up "
                            "forms",
                            row.dynamic.edges->beta_star_d / deg)};
    }
  }
  // The worse zone; on a tie the zone with a running reason (the shut-down is common to both).
  const int si = severity(impact.verdict), sz = severity(z.verdict.verdict);
  const bool impact_worse =
      si > sz || (si == sz && impact.detail.find("shut-down") == std::string::npos);
  c.verdict = impact_worse ? impact.verdict : z.verdict.verdict;
  const Classification& worse = impact_worse ? impact : z.verdict;
  const bool shut_down_reason = worse.detail.find("shut-down") != std::string::npos;
  c.detail = (shut_down_reason ? "after shut-down: "
              : impact_worse   ? "impact zone: "
                               : "sliding zone: ") +
             worse.detail;
  return c;
}

namespace {

LinerAngleRow make_row(const Ore& ore, const MaterialResult& r, std::size_t s,
                       const WallResult& wall, const LinerAngleSettings& settings) {
  const SampleResult& sample = r.samples[s];
  LinerAngleRow row;
  row.ore = ore.name;
  row.liner = wall.liner;
  row.sample = s;
  row.moisture_content = sample.moisture_content;
  row.props = adhesion_properties(ore, sample, wall, settings);
  const LevelResult& level = reference_level(sample, r.reference_consolidation);
  // Scattered shear points can fit a linear locus through a negative cohesion (a point of
  // 1e-300 kPa did): the bond model needs b >= 0, and the fault is the data's, so it is named
  // where the data are.
  if (level.linear && !(level.linear->b >= 0.0)) {
    std::size_t t = 0;
    while (t + 1 < sample.levels.size() && &sample.levels[t] != &level)
      ++t;
    throw InputError(
        fmt::format("{}.samples[{}].shear_tests[{}].shear_points", ore.key, s, t),
        fmt::format("fit a linear yield locus with cohesion b = {:.6g} Pa < 0 (the reference "
                    "consolidation's test, used for the liner-angle study): the points fall "
                    "more steeply than a yield locus can; check them",
                    level.linear->b));
  }
  row.props.bulk = bulk_locus(level);
  row.mu_int = settings.stream_friction_angle ? std::tan(*settings.stream_friction_angle)
                                              : internal_friction(level);
  row.rho_s = settings.stream_density.value_or(sample.bulk_density);
  row.v = settings.impact_velocity;
  row.t_ref = settings.reference_thickness.value_or(row.props.t_min);
  row.tau_wa_jenike = wall.pooled.tau_wa;
  row.sigma_WA = wall.sigma_WA.value_or(inf);
  // k_wa only when the data show it (95 % interval excludes 0), never on its sign alone.
  row.k_wa_test = test_k_wa(wall.tau_wa_vs_consolidation, wall.pooled.phi_w);
  if (row.k_wa_test.used) {
    row.k_wa = wall.tau_wa_vs_consolidation->slope;
    row.props.tau_wa = std::max(0.0, wall.tau_wa_vs_consolidation->intercept);
    row.tau_wa_source = TauWaSource::consolidation;
  }
  return row;
}

} // namespace

LinerAngleRow interpolate_row(const LinerAngleRow& a, const LinerAngleRow& b, double mc,
                              const LinerAngleSettings& settings) {
  const double f = (mc - a.moisture_content) / (b.moisture_content - a.moisture_content);
  LinerAngleRow row = a;
  row.moisture_content = mc;
  row.props.rho = lerp(a.props.rho, b.props.rho, f);
  row.props.phi_w = lerp(a.props.phi_w, b.props.phi_w, f);
  row.props.tau_wa = lerp(a.props.tau_wa, b.props.tau_wa, f);
  if (std::isfinite(a.props.sigma_cut_w) && std::isfinite(b.props.sigma_cut_w))
    row.props.sigma_cut_w = lerp(a.props.sigma_cut_w, b.props.sigma_cut_w, f);
  if (std::isfinite(a.props.sigma_cut_b) && std::isfinite(b.props.sigma_cut_b))
    row.props.sigma_cut_b = lerp(a.props.sigma_cut_b, b.props.sigma_cut_b, f);
  if (a.props.bulk.kind == YieldLocus::Kind::linear &&
      b.props.bulk.kind == YieldLocus::Kind::linear)
    row.props.bulk =
        YieldLocus::linear(lerp(a.props.bulk.b, b.props.bulk.b, f),
                           std::atan(lerp(a.props.bulk.tan_phi, b.props.bulk.tan_phi, f)));
  row.mu_int = lerp(a.mu_int, b.mu_int, f);
  row.rho_s = lerp(a.rho_s, b.rho_s, f);
  if (a.k_wa || b.k_wa)
    row.k_wa = lerp(a.k_wa.value_or(0.0), b.k_wa.value_or(0.0), f);
  if (std::isfinite(a.sigma_WA) && std::isfinite(b.sigma_WA))
    row.sigma_WA = lerp(a.sigma_WA, b.sigma_WA, f);
  evaluate_criteria(row, settings);
  return row;
}

namespace {

bool is_self_cleaning(const LinerAngleRow& row, std::optional<double> installed, double g) {
  if (installed)
    return check_liner_angle(row, *installed, g).verdict == Verdict::self_cleaning;
  return row.critical_angle && *row.critical_angle <= 90 * deg;
}

MoistureThreshold threshold_of(std::vector<const LinerAngleRow*> rows,
                               std::optional<double> installed,
                               const LinerAngleSettings& settings) {
  const double g = settings.g;
  MoistureThreshold t;
  t.ore = rows.front()->ore;
  t.liner = rows.front()->liner;
  t.at_installed_angle = installed.has_value();
  if (rows.size() < 2)
    return t;
  std::sort(rows.begin(), rows.end(),
            [](const auto* a, const auto* b) { return a->moisture_content < b->moisture_content; });
  std::vector<bool> clean;
  clean.reserve(rows.size());
  for (const auto* r : rows)
    clean.push_back(is_self_cleaning(*r, installed, g));
  const auto n_clean = std::count(clean.begin(), clean.end(), true);
  if (n_clean == static_cast<long>(clean.size())) {
    t.status = MoistureThreshold::Status::self_cleaning_at_all;
    return t;
  }
  if (n_clean == 0) {
    t.status = MoistureThreshold::Status::never_self_cleaning;
    return t;
  }
  for (std::size_t i = 0; i + 1 < rows.size(); ++i) {
    if (clean[i] && !clean[i + 1]) {
      // Bisection on the moisture content between the two samples.
      double lo = rows[i]->moisture_content, hi = rows[i + 1]->moisture_content;
      for (int it = 0; it < 60; ++it) {
        const double mid = 0.5 * (lo + hi);
        (is_self_cleaning(interpolate_row(*rows[i], *rows[i + 1], mid, settings), installed, g)
             ? lo
             : hi) = mid;
      }
      t.status = MoistureThreshold::Status::found;
      t.moisture_content = 0.5 * (lo + hi);
      return t;
    }
  }
  // Only dirty-to-clean transitions: wetter ore cleans better here (reported as never above).
  t.status = MoistureThreshold::Status::never_self_cleaning;
  return t;
}

} // namespace

LinerAngleStudy liner_angle_study(const LinerAngleInput& input) {
  const LinerAngleSettings& settings = input.settings;
  const double g = settings.g;
  LinerAngleStudy study;
  struct Series {
    std::size_t first, last;
    std::string liner;
  };
  std::vector<Series> series_ranges;
  auto installed_for = [&](const std::string& liner) -> std::optional<double> {
    for (const auto& [name, beta] : input.installed_angles)
      if (name == liner)
        return beta;
    return settings.installed_angle;
  };
  for (std::size_t o = 0; o < input.material->ores.size(); ++o) {
    const Ore& ore = input.material->ores[o];
    const MaterialResult& r = input.characterised[o];
    for (const auto& liner : input.material->liners) {
      if (settings.belt && liner.name == settings.belt->belt_liner)
        continue; // the belt cover is not a chute liner
      // Rows now; criteria, verdicts and thresholds once the calibrations are known (below).
      const std::size_t first = study.rows.size();
      for (std::size_t s = 0; s < r.samples.size(); ++s) {
        const WallResult* wall = wall_of(r.samples[s], liner.name);
        if (!wall)
          continue;
        study.rows.push_back(make_row(ore, r, s, *wall, settings));
      }
      if (study.rows.size() > first)
        series_ranges.push_back({first, study.rows.size(), liner.name});
      else
        study.warnings.push_back(
            fmt::format("{} has no wall data on liner {}: no row", ore.name, liner.name));
    }

    if (const auto& belt = settings.belt) {
      const double b_w = 0.9 * belt->belt_width - 0.05; // CEMA edge distance for a flat belt
      BeltWrap wrap;
      wrap.R_s = 0.5 * belt->pulley_diameter + belt->belt_thickness;
      wrap.V_b = belt->belt_speed;
      wrap.theta_0 = -belt->inclination;
      wrap.theta_end = belt->wrap_end;
      wrap.kinematics = belt->kinematics;
      for (const auto& sample : r.samples) {
        const WallResult* wall = wall_of(sample, belt->belt_liner);
        if (!wall) {
          study.warnings.push_back(fmt::format("{} at MC {:.3g} % has no wall data on the belt "
                                               "liner {}: no carry-back",
                                               ore.name, 100 * sample.moisture_content,
                                               belt->belt_liner));
          continue;
        }
        BeltRow row;
        row.ore = ore.name;
        row.moisture_content = sample.moisture_content;
        const double tau_wa = std::max(0.0, wall->pooled.tau_wa);
        row.sigma_hold =
            holding_strength(wall->sigma_WA.value_or(inf), sample.sigma_IPA.value_or(inf), tau_wa,
                             wall->pooled.phi_w);
        const BeltFilm film{"conveyor", sample.bulk_density, wall->pooled.phi_w, tau_wa,
                            row.sigma_hold};
        row.carry_back = carry_back_exact(film, wrap, g, 0.5 * wrap.R_s);
        row.thin_layer = carry_back_thin_layer(film, wrap, g);
        // The burden as chute design sees it: CEMA troughed with a trough, else the rectangle.
        std::optional<BurdenSection> section;
        BeltLoad load;
        if (belt->throughput) {
          load.key = "conveyor";
          load.mdot = *belt->throughput;
          load.rho_bulk = sample.bulk_density;
          load.V_b = wrap.V_b;
          load.b_w = b_w;
          if (belt->trough) {
            load.section = BeltSection::cema_troughed;
            load.trough = *belt->trough;
            load.trough.belt_width = belt->belt_width;
          }
          section = burden_section(load);
        }
        // The film covers the belt the burden wetted (§2.8a, §3.4).
        row.carry_back_width = belt->carry_back_width.value_or(
            section && belt->trough ? flattened_burden_width(load, *section) : b_w);
        row.carry_back_rate = carry_back_rate(sample.bulk_density, row.carry_back.t_bc,
                                              row.carry_back_width, wrap.V_b);
        CarryBackFilm through_cleaners;
        through_cleaners.rho = sample.bulk_density;
        through_cleaners.t_bc = row.carry_back.t_bc;
        through_cleaners.b_cb = row.carry_back_width;
        through_cleaners.V_b = wrap.V_b;
        through_cleaners.throughput = belt->throughput;
        through_cleaners.failure_mode =
            belt_failure_mode(wall->sigma_WA.value_or(inf), sample.sigma_IPA.value_or(inf), tau_wa,
                              wall->pooled.phi_w);
        row.cleaning = clean_carry_back(through_cleaners, belt->cleaning);
        for (const auto& w : row.cleaning.warnings) {
          if (w.starts_with("no belt cleaner")) { // the same for every row: say it once
            if (std::find(study.warnings.begin(), study.warnings.end(), w) == study.warnings.end())
              study.warnings.push_back(w);
            continue;
          }
          study.warnings.push_back(
              fmt::format("{} at MC {:.3g} %: {}", ore.name, 100 * sample.moisture_content, w));
        }
        if (section) {
          Burden burden;
          burden.rho_bulk = sample.bulk_density;
          burden.h_b = section->h_b;
          burden.y_c = section->y_c;
          row.discharge = adhesion_delayed_discharge(burden, row.sigma_hold, wrap, g);
        }
        study.belt.push_back(row);
      }
    }

    if (o < input.residual_mass.size()) {
      for (const auto& data : input.residual_mass[o]) {
        const SampleResult& sample = r.samples.at(data.sample);
        const WallResult* wall = wall_of(sample, data.liner);
        CHUTE_REQUIRE(wall != nullptr, "residual-mass tests on a liner without wall data");
        const LevelResult& level = reference_level(sample, r.reference_consolidation);
        const double mu_int = settings.stream_friction_angle
                                  ? std::tan(*settings.stream_friction_angle)
                                  : internal_friction(level);
        std::vector<ResidualMassTest> tests;
        for (const auto& [beta, m_1] : data.tests.tests) {
          ResidualMassTest t;
          t.beta = beta;
          t.m_1 = m_1;
          t.A_ws = data.tests.sample_area;
          if (data.tests.impact_velocity)
            t.traction = impact_traction(sample.bulk_density, *data.tests.impact_velocity,
                                         90 * deg - beta, mu_int);
          tests.push_back(t);
        }
        CalibrationRow row;
        row.ore = ore.name;
        row.liner = data.liner;
        row.moisture_content = sample.moisture_content;
        const std::string key = fmt::format("{}.samples[{}].wall_tests.{}.residual_mass_tests",
                                            ore.key, data.sample, data.liner);
        row.tau_wa = back_calculate_tau_wa(tests, sample.bulk_density, wall->pooled.phi_w, g, key);
        if (ore.d50)
          row.effective_angle =
              effective_angle_from_tests(tests, sample.bulk_density, *ore.d50, key);
        row.tau_wa_jenike = wall->pooled.tau_wa;
        study.calibrations.push_back(row);
      }
    }
  }

  // A residual-mass calibration of the sample x liner supersedes the Jenike tau_wa (issue 20).
  for (std::size_t i = 0; i < study.rows.size(); ++i) {
    LinerAngleRow& row = study.rows[i];
    for (const CalibrationRow& cal : study.calibrations) {
      if (cal.ore != row.ore || cal.liner != row.liner ||
          std::abs(cal.moisture_content - row.moisture_content) > 1e-12)
        continue;
      const auto& mean = cal.tau_wa.mean;
      if (!mean || !(*mean > 0.0)) {
        study.warnings.push_back(fmt::format(
            "{} on {} at MC {:.3g} %: the residual-mass tests give no positive tau_wa,eff; the "
            "Jenike tau_wa is used",
            row.ore, row.liner, 100 * row.moisture_content));
        continue;
      }
      row.tau_wa_calibrated = *mean;
      row.calibration_cv = cal.tau_wa.cv;
      row.props.tau_wa = *mean;
      row.props.sigma_cut_w = wall_tension_cutoff(row.sigma_WA, *mean, row.props.phi_w);
      row.k_wa.reset(); // an effective value at the tests' own consolidation
      row.tau_wa_source = TauWaSource::calibrated;
      if (cal.tau_wa.cv && *cal.tau_wa.cv > calibration_cv_limit)
        study.warnings.push_back(fmt::format(
            "{} on {} at MC {:.3g} %: the calibrated tau_wa,eff = {:.3g} kPa has CV {:.2f} > "
            "{:.1f} across the test angles; the tests disagree with the planar model, treat the "
            "value as uncertain",
            row.ore, row.liner, 100 * row.moisture_content, *mean / 1e3, *cal.tau_wa.cv,
            calibration_cv_limit));
    }
  }
  for (auto& row : study.rows) {
    evaluate_criteria(row, settings);
    if (const auto beta = installed_for(row.liner))
      row.installed = check_liner_angle(row, *beta, g);
  }
  for (const Series& sr : series_ranges) {
    std::vector<const LinerAngleRow*> series;
    for (std::size_t i = sr.first; i < sr.last; ++i)
      series.push_back(&study.rows[i]);
    study.thresholds.push_back(threshold_of(series, installed_for(sr.liner), settings));
  }
  return study;
}

} // namespace chute::design
