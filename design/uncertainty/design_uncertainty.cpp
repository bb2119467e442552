#include "design/uncertainty/design_uncertainty.h"

#include "core/errors.h"
#include "design/head_chute/head_chute_evaluation.h"
#include "design/head_chute/ore_on_liner.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace chute::design::uncertainty {
namespace {

const OreLinerModel* model_of(const SampledStudy& s, const std::string& ore,
                              const std::string& liner) {
  for (const auto& m : s.models)
    if (m.ore == ore && m.liner == liner)
      return &m;
  return nullptr;
}

// The ends of a distribution: its support where bounded, else its 0.5 % and 99.5 % values.
std::pair<double, double> ends_of(const Distribution& d) {
  auto [lo, hi] = support(d);
  if (!std::isfinite(lo))
    lo = d.quantile(0.005);
  if (!std::isfinite(hi))
    hi = d.quantile(0.995);
  return {lo, hi};
}

// The ore-on-liner row at moisture content mc, fits at their estimates, factors at their medians.
LinerAngleRow row_at(const OreLinerModel& model, const SampledStudy& sampled,
                     const UncertaintySettings& u, double mc, const LinerAngleSettings& settings) {
  OreLinerModel at = model;
  const Distribution fixed = Distribution::fixed(mc);
  at.moisture = &fixed;
  UncertaintySettings nominal = u;
  nominal.fit_scatter = FitScatter::none;
  const std::vector<double> middle(sampled.dimensions, 0.5);
  bool ignored = false;
  return sampled_row(at, sampled.common, nominal, middle.data(), settings, ignored);
}

HeadChuteInput input_at(const DesignUncertaintyInput& in, const LinerAngleRow& row, double mdot,
                        double V_b) {
  HeadChuteInput x = in.nominal;
  apply_ore_on_liner(x, row, in.stream_density);
  x.load.mdot = mdot;
  x.load.V_b = V_b;
  return x;
}

bool all_met(const HeadChuteDesign& d) {
  return d.status == HeadChuteDesign::Status::designed;
}

// Build-up: a station whose running layer grows, or a layer thicker than t_min (§4.8b).
bool builds_up(const HeadChuteDesign& d, double t_min) {
  if (!d.adhesion)
    return false;
  return d.adhesion->building_stations > 0 || d.adhesion->thickest_bounded_layer > t_min;
}

// The stream stalls on a surface (or the verification never reaches the lip).
bool stalls(const HeadChuteDesign& d) {
  const bool hood_ok = d.impact_plate || d.hood_flow.status == FlowStatus::exits;
  return d.status == HeadChuteDesign::Status::no_discharge || !hood_ok ||
         d.spoon_flow.status != FlowStatus::exits;
}

// The constraints that say whether a surface stays clean: the §4.8b bond-depth ones and sliding
// with adhesion (on the spoon and at its lip). The others (free fall, landing, loading zone) are
// the design's quality limits: reported with their probability, not part of "self-cleaning".
bool is_self_cleaning_constraint(const DesignConstraint& c) {
  return c.name.find("(§4.8b)") != std::string::npos ||
         c.name.find("sliding with adhesion") != std::string::npos;
}

// Every surface self-cleaning: no layer grows or exceeds t_min, the stream slides with adhesion
// wherever it is judged, and nothing stalls.
bool self_cleaning(const HeadChuteDesign& d, double t_min) {
  if (builds_up(d, t_min) || stalls(d))
    return false;
  return std::none_of(d.constraints.begin(), d.constraints.end(), [](const DesignConstraint& c) {
    return is_self_cleaning_constraint(c) && !c.satisfied();
  });
}

// A constraint's margin on a common scale (about 1 = comfortably met), for "closest to failing".
double scaled_margin(const DesignConstraint& c, double t_min) {
  if (!c.margin)
    return -10.0;
  const double m = *c.margin;
  if (c.unit == "deg")
    return m / 10.0;
  if (c.unit == "m/s^2")
    return m / 9.81;
  if (c.unit == "m^2/s^2")
    return m / 10.0;
  if (c.unit == "-")
    return m / 0.1;
  if (c.unit == "m")
    return c.name.find("t_min") != std::string::npos ? m / std::max(t_min, 1e-3) : m;
  if (c.unit == "stations") // a count: 0 stations building is comfortably met
    return m < 0.0 ? m : 1.0;
  return m; // m/s
}

std::string surface_of(const DesignConstraint& c, const HeadChuteDesign& d) {
  for (const char* part : {"spoon lip", "spoon", "hood", "impact plate", "receiving belt"})
    if (c.name.find(part) != std::string::npos)
      return part;
  if (d.adhesion && d.adhesion->worst_station)
    return d.adhesion->stations[*d.adhesion->worst_station].part;
  return "";
}

} // namespace

const char* name_of(DesignUnderUncertainty::Outcome o) {
  switch (o) {
  case DesignUnderUncertainty::Outcome::holds_everywhere:
    return "self-cleaning over the whole envelope (fits at their estimates)";
  case DesignUnderUncertainty::Outcome::lowest_risk:
    return "no design holds everywhere: the lowest probability of build-up";
  case DesignUnderUncertainty::Outcome::no_design:
    return "no design";
  }
  return "?";
}

void validate(const DesignUncertaintyInput& in) {
  CHUTE_REQUIRE(in.study_input && in.study, "the design under uncertainty needs the study");
  validate(in.settings, *in.study_input);
  if (!moisture_of(in.settings, in.ore))
    throw InputError("uncertainty.moisture_content",
                     fmt::format("is missing for the design's ore '{}'; the envelope design needs "
                                 "its ROM moisture range",
                                 in.ore));
  // The burden at the heaviest load the ranges reach (most throughput on the slowest belt) must
  // fit the belt: a draw beyond it has no discharge model.
  if (in.settings.throughput || in.settings.belt_speed) {
    BeltLoad load = in.nominal.load;
    if (in.settings.throughput)
      load.mdot = ends_of(*in.settings.throughput).second;
    if (in.settings.belt_speed)
      load.V_b = ends_of(*in.settings.belt_speed).first;
    try {
      (void)burden_section(load);
    } catch (const InputError& e) {
      throw InputError(in.settings.throughput ? "uncertainty.throughput" : "uncertainty.belt_speed",
                       fmt::format("reaches {:.4g} t/h on a belt at {:.3g} m/s, which the belt "
                                   "cannot carry ({}): narrow the range",
                                   3.6 * load.mdot, load.V_b, e.what()));
    }
  }
  bool row = false;
  for (const auto& r : in.study->rows)
    row = row || (r.ore == in.ore && r.liner == in.liner);
  if (!row)
    throw InputError("design.liner", fmt::format("= '{}': ore '{}' has no liner-angle row on it",
                                                 in.liner, in.ore));
}

DesignUnderUncertainty design_under_uncertainty(const DesignUncertaintyInput& in) {
  validate(in);
  const UncertaintySettings& u = in.settings;
  DesignUnderUncertainty out;
  const SampledStudy sampled = sampled_study(*in.study_input, *in.study, u);
  const OreLinerModel* model = model_of(sampled, in.ore, in.liner);
  CHUTE_REQUIRE(model != nullptr, "validate() found the design's ore x liner");
  LinerAngleSettings settings = in.study_input->settings;
  settings.belt.reset();
  const double t_min = in.nominal.adhesion ? in.nominal.adhesion->props.t_min : 0.0;

  // The envelope's nodes: the moisture range's ends and the tested samples inside it, each with
  // the operating ranges' ends and the case's operating point.
  const auto [mc_lo, mc_hi] = ends_of(*model->moisture);
  std::vector<double> mcs{mc_lo};
  for (const auto& s : model->samples)
    if (s.base.moisture_content > mc_lo + 1e-9 && s.base.moisture_content < mc_hi - 1e-9)
      mcs.push_back(s.base.moisture_content);
  if (mc_hi > mc_lo)
    mcs.push_back(mc_hi);
  const double mdot0 = in.nominal.load.mdot, V0 = in.nominal.load.V_b;
  const auto operating = [&](const std::optional<Distribution>& d, double nominal) {
    std::vector<double> v{nominal};
    if (d) {
      const auto [lo, hi] = ends_of(*d);
      for (const double x : {lo, hi})
        if (std::abs(x - nominal) > 1e-9 * std::abs(nominal))
          v.push_back(x);
    }
    return v;
  };
  const std::vector<double> mdots = operating(u.throughput, mdot0);
  const std::vector<double> speeds = operating(u.belt_speed, V0);
  std::vector<LinerAngleRow> node_rows;
  node_rows.reserve(mcs.size());
  for (const double mc : mcs)
    node_rows.push_back(row_at(*model, sampled, u, mc, settings));
  std::vector<std::size_t> node_row; // per node: its row in node_rows
  for (std::size_t k = 0; k < mcs.size(); ++k)
    for (const double m : mdots)
      for (const double v : speeds) {
        out.nodes.push_back({mcs[k], m, v});
        node_row.push_back(k);
      }

  // A candidate designed at every node, judged at every node.
  for (std::size_t k = 0; k < out.nodes.size(); ++k) {
    EnvelopeCandidate c;
    c.node = k;
    c.designed_at = out.nodes[k];
    c.design = design_head_chute(
        input_at(in, node_rows[node_row[k]], out.nodes[k].throughput, out.nodes[k].belt_speed));
    if (c.design.status == HeadChuteDesign::Status::no_discharge)
      continue;
    c.at_nodes.resize(out.nodes.size());
    parallel_for(out.nodes.size(), u.threads, [&](std::size_t j) {
      const EnvelopeNode& node = out.nodes[j];
      c.at_nodes[j] = evaluate_head_chute(
          input_at(in, node_rows[node_row[j]], node.throughput, node.belt_speed), c.design);
    });
    c.nodes_met =
        static_cast<std::size_t>(std::count_if(c.at_nodes.begin(), c.at_nodes.end(), all_met));
    c.nodes_clean = static_cast<std::size_t>(
        std::count_if(c.at_nodes.begin(), c.at_nodes.end(),
                      [&](const HeadChuteDesign& x) { return self_cleaning(x, t_min); }));
    out.candidates.push_back(std::move(c));
  }
  if (out.candidates.empty()) {
    out.outcome = DesignUnderUncertainty::Outcome::no_design;
    out.warnings.emplace_back("the burden does not discharge at any node: no head chute to judge");
    return out;
  }

  // The sampled draws, shared by the ranking and the propagation (common random numbers).
  const Eigen::MatrixXd points = unit_points(u.plan, sampled.dimensions, "uncertainty");
  const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> cube = points;
  const std::size_t n = u.plan.samples;
  const auto draw_input = [&](std::size_t i, bool& clipped, FitDeviations* dev) {
    const double* p = cube.data() + i * static_cast<std::size_t>(cube.cols());
    const LinerAngleRow row = sampled_row(*model, sampled.common, u, p, settings, clipped, dev);
    const double mdot =
        sampled.common.throughput ? u.throughput->quantile(p[*sampled.common.throughput]) : mdot0;
    const double V_b =
        sampled.common.belt_speed ? u.belt_speed->quantile(p[*sampled.common.belt_speed]) : V0;
    return std::pair{input_at(in, row, mdot, V_b), row.moisture_content};
  };

  const std::size_t n_nodes = out.nodes.size();
  std::size_t best = 0;
  for (std::size_t k = 1; k < out.candidates.size(); ++k) {
    const auto& a = out.candidates[k];
    const auto& b = out.candidates[best];
    const auto key = [](const EnvelopeCandidate& e) {
      return std::pair{e.nodes_clean, e.nodes_met};
    };
    if (key(a) > key(b) || (key(a) == key(b) && a.design.objective < b.design.objective))
      best = k;
  }
  if (out.candidates[best].nodes_clean == n_nodes) {
    out.outcome = DesignUnderUncertainty::Outcome::holds_everywhere;
  } else {
    // Rank by the probability of build-up over the first ranking_draws draws.
    out.outcome = DesignUnderUncertainty::Outcome::lowest_risk;
    const std::size_t m = std::min(n, std::max<std::size_t>(in.ranking_draws, 2));
    for (auto& c : out.candidates) {
      std::vector<char> built(m);
      parallel_for(m, u.threads, [&](std::size_t i) {
        bool clipped = false;
        const auto [x, mc] = draw_input(i, clipped, nullptr);
        built[i] = static_cast<char>(!self_cleaning(evaluate_head_chute(x, c.design), t_min));
      });
      c.build_up =
          probability(static_cast<std::size_t>(std::count(built.begin(), built.end(), 1)), m);
    }
    best = 0;
    for (std::size_t k = 1; k < out.candidates.size(); ++k) {
      const auto& a = out.candidates[k];
      const auto& b = out.candidates[best];
      if (a.build_up->p < b.build_up->p ||
          (a.build_up->p == b.build_up->p && a.nodes_clean > b.nodes_clean))
        best = k;
    }
  }
  out.chosen = best;
  const EnvelopeCandidate& chosen = out.candidates[best];
  out.chosen_row = node_rows[node_row[chosen.node]];
  out.chosen_input =
      input_at(in, out.chosen_row, chosen.designed_at.throughput, chosen.designed_at.belt_speed);

  // The governing self-cleaning criterion: the smallest scaled margin over the nodes.
  double worst = std::numeric_limits<double>::infinity();
  for (std::size_t j = 0; j < n_nodes; ++j)
    for (const auto& c : chosen.at_nodes[j].constraints) {
      if (!is_self_cleaning_constraint(c))
        continue;
      const double s = scaled_margin(c, t_min);
      if (s < worst) {
        worst = s;
        out.governing = {out.nodes[j], c.name, c.unit, c.margin, surface_of(c, chosen.at_nodes[j])};
      }
    }

  // Where the chosen design stops meeting its constraints along MC at the case's operating point.
  const auto holds_at = [&](double mc) {
    return self_cleaning(
        evaluate_head_chute(input_at(in, row_at(*model, sampled, u, mc, settings), mdot0, V0),
                            chosen.design),
        t_min);
  };
  const std::size_t per_mc = mdots.size() * speeds.size();
  for (std::size_t k = 0; k + 1 < mcs.size(); ++k) {
    const bool a = self_cleaning(chosen.at_nodes[k * per_mc], t_min);
    const bool b = self_cleaning(chosen.at_nodes[(k + 1) * per_mc], t_min);
    if (a == b)
      continue;
    double lo = mcs[k], hi = mcs[k + 1];
    for (int it = 0; it < 30 && hi - lo > 1e-5; ++it) {
      const double mid = 0.5 * (lo + hi);
      (holds_at(mid) == a ? lo : hi) = mid;
    }
    if (a && !out.fails_above)
      out.fails_above = 0.5 * (lo + hi);
    if (!a && b)
      out.fails_below = 0.5 * (lo + hi);
  }

  // The propagation through the chosen design.
  struct Draw {
    double mc = 0.0;
    bool met = false, built = false, stalled = false, clipped = false;
    std::vector<char> failed; // per constraint name (out.constraints)
    std::vector<char> part_coats, part_builds, part_shut_down;
    FitDeviations dev;
  };
  for (const auto& c : chosen.design.constraints)
    out.constraints.push_back({c.name, c.unit, {}});
  std::vector<std::string> extra_names; // constraints only some draws have ("stream meets ...")
  if (chosen.design.adhesion)
    for (const auto& st : chosen.design.adhesion->stations)
      if (std::none_of(out.parts.begin(), out.parts.end(),
                       [&](const PartRisk& p) { return p.part == st.part; }))
        out.parts.push_back({st.part, {}, {}, {}});
  std::vector<Draw> draws(n);
  parallel_for(n, u.threads, [&](std::size_t i) {
    Draw& dr = draws[i];
    const auto [x, mc] = draw_input(i, dr.clipped, &dr.dev);
    dr.mc = mc;
    const HeadChuteDesign d = evaluate_head_chute(x, chosen.design);
    dr.met = all_met(d);
    dr.built = !self_cleaning(d, t_min);
    dr.stalled = stalls(d);
    dr.failed.assign(out.constraints.size() + 1, 0); // the last: a constraint not in the design's
    for (const auto& c : d.constraints) {
      if (c.satisfied())
        continue;
      std::size_t k = 0;
      while (k < out.constraints.size() && out.constraints[k].name != c.name)
        ++k;
      dr.failed[k] = 1;
    }
    dr.part_coats.assign(out.parts.size(), 0);
    dr.part_builds.assign(out.parts.size(), 0);
    dr.part_shut_down.assign(out.parts.size(), 0);
    if (d.adhesion)
      for (const auto& st : d.adhesion->stations) {
        if (st.judged_in_flow)
          continue;
        for (std::size_t k = 0; k < out.parts.size(); ++k)
          if (out.parts[k].part == st.part) {
            // Under flow: a layer that grows, or one thicker than t_min; after a stop: the
            // shut-down layer that stays (reported, not a failure: §4.8b).
            const bool grows = !std::isfinite(st.bond.t_b) || st.verdict == Verdict::builds_up;
            if (grows)
              dr.part_builds[k] = 1;
            if (!grows && st.bond.effective_t_b() > t_min)
              dr.part_coats[k] = 1;
            if (st.shutdown_coats)
              dr.part_shut_down[k] = 1;
          }
      }
  });
  out.draws = n;
  const auto count = [&](auto pred) {
    return static_cast<std::size_t>(std::count_if(draws.begin(), draws.end(), pred));
  };
  out.any_failure = probability(count([](const Draw& d) { return !d.met; }), n);
  out.build_up = probability(count([](const Draw& d) { return d.built; }), n);
  out.stall = probability(count([](const Draw& d) { return d.stalled; }), n);
  for (std::size_t k = 0; k < out.constraints.size(); ++k)
    out.constraints[k].fails = probability(count([&](const Draw& d) { return d.failed[k]; }), n);
  const std::size_t other = count([&](const Draw& d) { return d.failed.back(); });
  if (other > 0)
    out.constraints.push_back({"stream meets the deflector and falls onto the spoon (geometry)",
                               "-", probability(other, n)});
  for (std::size_t k = 0; k < out.parts.size(); ++k) {
    out.parts[k].coats = probability(count([&](const Draw& d) { return d.part_coats[k]; }), n);
    out.parts[k].builds_up = probability(count([&](const Draw& d) { return d.part_builds[k]; }), n);
    out.parts[k].shut_down_layer =
        probability(count([&](const Draw& d) { return d.part_shut_down[k]; }), n);
  }
  for (const auto& c : out.constraints)
    if (c.fails.p > 0.05)
      out.warnings.push_back(fmt::format("the chosen design misses \"{}\" in {:.3g} % of the "
                                         "draws",
                                         c.name, 100 * c.fails.p));
  const std::size_t clipped = count([](const Draw& d) { return d.clipped; });
  if (clipped > n / 20)
    out.warnings.push_back(
        fmt::format("{:.1f} % of the draws took a property outside its physical "
                    "range (held at the bound)",
                    100.0 * static_cast<double>(clipped) / static_cast<double>(n)));

  // Moisture bands.
  const int bands = mc_hi > mc_lo ? u.moisture_bands : 1;
  for (int b = 0; b < bands; ++b) {
    DesignBand band;
    band.mc_low = mc_lo + (mc_hi - mc_lo) * b / bands;
    band.mc_high = b + 1 == bands ? mc_hi : mc_lo + (mc_hi - mc_lo) * (b + 1) / bands;
    std::size_t in_band = 0, built = 0, failed = 0;
    for (const Draw& d : draws) {
      const bool inside =
          b + 1 == bands ? d.mc >= band.mc_low : d.mc >= band.mc_low && d.mc < band.mc_high;
      if (!inside)
        continue;
      ++in_band;
      built += d.built;
      failed += !d.met;
    }
    band.draws = in_band;
    if (in_band > 0) {
      band.build_up = probability(built, in_band);
      band.any_failure = probability(failed, in_band);
    }
    out.bands.push_back(band);
  }

  // The tornado of P(build-up).
  std::vector<char> built(n);
  std::vector<double> built_value(n);
  for (std::size_t i = 0; i < n; ++i) {
    built[i] = static_cast<char>(draws[i].built);
    built_value[i] = draws[i].built ? 1.0 : 0.0;
  }
  const auto add = [&](std::string name, std::string source, std::vector<double> values) {
    if (std::all_of(values.begin(), values.end(), [&](double v) { return v == values.front(); }))
      return;
    ProbabilitySensitivity s{std::move(name), std::move(source),
                             conditional_probability(values, built, u.tail),
                             spearman_rank_correlation(values, built_value)};
    out.sensitivities.push_back(std::move(s));
  };
  const auto column = [&](auto get) {
    std::vector<double> v(n);
    for (std::size_t i = 0; i < n; ++i)
      v[i] = get(i);
    return v;
  };
  add("moisture content", "uncertainty.moisture_content",
      column([&](std::size_t i) { return draws[i].mc; }));
  const std::string walls = fmt::format("wall yield loci of {} on {}", in.ore, in.liner);
  add("wall adhesion tau_wa (fit scatter)", walls,
      column([&](std::size_t i) { return draws[i].dev.wyl_intercept; }));
  add("wall friction phi_w (fit scatter)", walls,
      column([&](std::size_t i) { return draws[i].dev.wyl_slope; }));
  add("calibrated tau_wa,eff (test scatter)",
      fmt::format("residual-mass tests of {} on {}", in.ore, in.liner),
      column([&](std::size_t i) { return draws[i].dev.calibration; }));
  add("cohesion b (fit scatter)", fmt::format("yield loci of {}", in.ore),
      column([&](std::size_t i) { return draws[i].dev.iyl_intercept; }));
  add("internal friction tan phi_t (fit scatter)", fmt::format("yield loci of {}", in.ore),
      column([&](std::size_t i) { return draws[i].dev.iyl_slope; }));
  const auto common = [&](const std::optional<std::size_t>& col,
                          const std::optional<Distribution>& d, const char* name, const char* key) {
    if (!col)
      return;
    add(name, key, column([&](std::size_t i) {
          return d->quantile(cube(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(*col)));
        }));
  };
  common(sampled.common.throughput, u.throughput, "throughput", "uncertainty.throughput");
  common(sampled.common.belt_speed, u.belt_speed, "belt speed", "uncertainty.belt_speed");
  common(sampled.common.tau_wa, u.tau_wa_factor, "wall adhesion factor",
         "uncertainty.factors.wall_adhesion");
  common(sampled.common.wall_friction, u.wall_friction_factor, "wall friction factor",
         "uncertainty.factors.wall_friction");
  common(sampled.common.cohesion, u.cohesion_factor, "cohesion factor",
         "uncertainty.factors.cohesion");
  common(sampled.common.bulk_density, u.bulk_density_factor, "bulk density factor",
         "uncertainty.factors.bulk_density");
  std::stable_sort(out.sensitivities.begin(), out.sensitivities.end(),
                   [](const auto& a, const auto& b) {
                     return std::abs(a.build_up.swing()) > std::abs(b.build_up.swing());
                   });
  return out;
}

} // namespace chute::design::uncertainty
