#include "app/commands/design_input.h"

#include "core/errors.h"
#include "design/head_chute/ore_on_liner.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace chute::app {

std::size_t select_sample(const design::Ore& ore, std::optional<double> moisture_content,
                          const std::string& key) {
  std::size_t s = 0;
  for (std::size_t i = 0; i < ore.samples.size(); ++i) {
    if (moisture_content) {
      if (std::abs(ore.samples[i].moisture_content - *moisture_content) < 1e-9)
        return i;
    } else if (ore.samples[i].moisture_content > ore.samples[s].moisture_content) {
      s = i;
    }
  }
  if (moisture_content) {
    std::string tested;
    for (const auto& sample : ore.samples)
      tested +=
          fmt::format("{}{:.4g} %", tested.empty() ? "" : ", ", 100 * sample.moisture_content);
    throw InputError(key, fmt::format("= {:.4g} % matches no sample of ore '{}' (its "
                                      "{}.samples[].moisture_content: {})",
                                      100 * *moisture_content, ore.name, ore.key, tested));
  }
  return s;
}

DesignContext design_context(const CaseFile& c) {
  if (!c.design)
    throw InputError("design", "is missing; chute design needs the design section (liner, "
                               "chute_width)");
  if (!c.conveyor)
    throw InputError("conveyor", "is missing; the design starts at the head pulley");
  if (!c.receiving)
    throw InputError("receiving_belt", "is missing; the design ends on the receiving belt");
  const DesignSection& ds = *c.design;
  const design::BeltSettings& belt = *c.conveyor;
  design::validate(belt);
  if (!belt.throughput)
    throw InputError("conveyor.throughput", "is missing; the design needs the mass flow");

  DesignContext ctx;
  // The ore.
  const auto& ores = c.material.ores;
  std::size_t o = 0;
  if (ds.ore.empty()) {
    if (ores.size() > 1)
      throw InputError("design.ore", "is missing; the case has several ores, name one");
  } else {
    while (o < ores.size() && ores[o].name != ds.ore)
      ++o;
    if (o == ores.size())
      throw InputError("design.ore", fmt::format("= '{}' is not an ore of this case", ds.ore));
  }
  const design::Ore& ore = ores[o];
  const std::size_t s = select_sample(ore, ds.moisture_content, "design.moisture_content");
  // The liner, with the ore's wall data on it.
  bool liner_known = false;
  for (const auto& l : c.material.liners)
    liner_known = liner_known || l.name == ds.liner;
  std::optional<double> liner_thickness;
  for (const auto& [name, t] : c.liner_thicknesses)
    if (name == ds.liner)
      liner_thickness = t;
  if (!liner_known)
    throw InputError("design.liner", fmt::format("= '{}' is not in the liners section", ds.liner));

  design::LinerAngleSettings settings;
  if (c.liner_angle) {
    settings = *c.liner_angle;
  } else {
    settings.impact_velocity = belt.belt_speed;
    settings.feed_throughput = belt.throughput;
    settings.feed_belt_width = belt.belt_width;
    ctx.notes.emplace_back("no liner_angle section: the critical angle is for a stream at the belt "
                           "speed");
  }
  if (!belt.belt_liner.empty())
    settings.belt = belt;
  // The same study input as chute liner-angle's: the residual-mass tests calibrate tau_wa
  // (docs/models.md §2.10).
  design::LinerAngleInput la = liner_angle_input(c, settings);
  ctx.study = design::liner_angle_study(la);
  const design::LinerAngleStudy& study = ctx.study;
  for (const auto& row : study.rows)
    if (row.ore == ore.name && row.liner == ds.liner && row.sample == s)
      ctx.liner_row = row;
  if (!ctx.liner_row) {
    // Name the data that is missing too: it often lives in an included ore file.
    std::string on;
    for (const auto& w : ore.samples[s].walls)
      on += (on.empty() ? "" : ", ") + w.liner;
    throw InputError("design.liner",
                     fmt::format("= '{}': ore '{}' has no wall data on it at {:.4g} % moisture "
                                 "({}.samples[{}].wall_tests has {})",
                                 ds.liner, ore.name, 100 * ore.samples[s].moisture_content, ore.key,
                                 s, on.empty() ? "no liner" : "only " + on));
  }
  for (const auto& b : study.belt)
    if (b.ore == ore.name && std::abs(b.moisture_content - ore.samples[s].moisture_content) < 1e-12)
      ctx.carry_back = b;

  const design::LinerAngleRow& row = *ctx.liner_row;
  design::HeadChuteInput& in = ctx.input;
  in.g = la.settings.g;
  const double rho = ore.samples[s].bulk_density;
  in.load.key = "conveyor";
  in.load.mdot = *belt.throughput;
  in.load.rho_bulk = rho;
  in.load.V_b = belt.belt_speed;
  if (c.trough) {
    in.load.section = design::BeltSection::cema_troughed;
    in.load.trough = *c.trough;
    in.load.trough.belt_width = belt.belt_width;
  } else {
    in.load.section = design::BeltSection::rectangular;
    in.load.b_w = 0.9 * belt.belt_width - 0.05; // CEMA edge distance, flat belt
  }
  in.pulley.key = "conveyor";
  in.pulley.R_h = 0.5 * belt.pulley_diameter;
  in.pulley.t_belt = belt.belt_thickness;
  in.pulley.alpha_b = belt.inclination;
  in.pulley.theta_end = belt.wrap_end;
  in.pulley.kinematics = belt.kinematics;
  if (ctx.carry_back)
    in.pulley.sigma_hold = ctx.carry_back->sigma_hold;
  // Slip check with the ore's wall locus on the belt cover (kinetic phi_w stands for mu_st).
  if (!belt.belt_liner.empty())
    for (const auto& w : la.characterised[o].samples[s].walls)
      if (w.liner == belt.belt_liner) {
        in.pulley.belt_mu_static = std::tan(w.pooled.phi_w);
        in.pulley.belt_tau_wa = std::max(0.0, w.pooled.tau_wa);
      }
  in.drag = ds.drag;
  in.liner.name = ds.liner;
  design::apply_ore_on_liner(in, row, ds.stream_density);
  // tau_wa: the residual-mass calibration of this sample x liner where the case has one
  // (supersedes the Jenike value), else the pooled WYL or tau_wa0 + k_wa sigma_1c (significant).
  if (row.tau_wa_source == design::TauWaSource::calibrated) {
    ctx.notes.push_back(fmt::format(
        "tau_wa = {:.3g} kPa calibrated from the residual-mass tests of {} on {} (Jenike WYL "
        "{:.3g} kPa){}",
        row.props.tau_wa / 1e3, ore.name, ds.liner, row.tau_wa_jenike / 1e3,
        row.calibration_cv && *row.calibration_cv > design::calibration_cv_limit
            ? fmt::format("; CV {:.2f} > {:.1f}: the tests disagree, the value is uncertain",
                          *row.calibration_cv, design::calibration_cv_limit)
            : std::string()));
  } else {
    ctx.notes.push_back(fmt::format("tau_wa = {:.3g} kPa ({}): {}", row.props.tau_wa / 1e3,
                                    design::name_of(row.tau_wa_source), row.k_wa_test.reason));
  }
  in.liner.K_v = ds.K_v;
  // The full critical angle (sliding, impact, shut-down); without one, the running angle with a
  // note: the shut-down layer then stays on the liner whatever the spoon does.
  if (!row.critical_angle && row.running_critical_angle) {
    ctx.notes.push_back(fmt::format("liner {} has no full critical angle for {} at {:.3g} % ({}); "
                                    "the spoon-lip constraint uses the running angle {:.3g} deg",
                                    ds.liner, ore.name, 100 * ore.samples[s].moisture_content,
                                    row.no_angle_reason,
                                    *row.running_critical_angle * 180.0 / std::numbers::pi));
  } else if (!row.critical_angle) {
    // No screening value: reported as "-"; the spoon lip is checked by sliding with adhesion at
    // its own stress (docs/models.md §4.8 (d)), which needs no liner-study angle.
    ctx.notes.push_back(fmt::format("liner {} has no critical angle for {} at {:.3g} % ({}): "
                                    "the spoon lip is still checked by sliding with adhesion at "
                                    "its stress",
                                    ds.liner, ore.name, 100 * ore.samples[s].moisture_content,
                                    row.no_angle_reason));
  }
  // The rock-box alternative: floor above the receiving belt, room up to just below the pulley.
  design::RockBoxDesignInput& rb = ctx.rock_box;
  rb.floor_y = c.receiving->surface_y + ds.rock_box_floor_above_belt;
  rb.floor_note =
      fmt::format("design.rock_box.floor_above_belt = {:.3g} m{}", ds.rock_box_floor_above_belt,
                  ds.rock_box_floor_given ? "" : " by default");
  rb.ceiling_y = -(in.pulley.R_h + in.pulley.t_belt) - 0.3;
  rb.lip_height = ds.rock_box_lip_height;
  rb.static_angle_measured = ds.rock_box_static_angle.has_value();
  rb.static_angle =
      ds.rock_box_static_angle.value_or(std::atan(row.mu_int) + 5.0 * std::numbers::pi / 180.0);
  rb.x_min = c.receiving->x_min;
  rb.x_max = c.receiving->x_max;
  rb.mdot = *belt.throughput;
  rb.rho_s = ds.stream_density.value_or(rho);
  rb.b_w = ds.chute_width;
  rb.mu_int = row.mu_int;
  rb.tau_a = std::max(0.0, in.build_up->C_h); // a fitted cohesion below zero is no drag
  // The cohesive-ore gate: ff_c at the reference consolidation, the wall adhesion on the liner
  // and the liner study's verdict at the installed angle.
  rb.ff_c = la.characterised[o].samples[s].K_f;
  rb.wet_sticky = rb.ff_c < 4.0;
  rb.tau_wa = row.props.tau_wa;
  rb.liner_coats = row.installed && row.installed->verdict != design::Verdict::self_cleaning;
  rb.allow_cohesive = ds.rock_box_allow_cohesive;
  rb.belt_y = c.receiving->surface_y;
  rb.belt_speed = c.receiving->speed;
  rb.g = la.settings.g;
  in.receiving = *c.receiving;
  in.chute_width = ds.chute_width;
  in.stream_width = ds.stream_width;
  in.limits = ds.limits;
  in.impact_plate = ds.impact_plate;
  ctx.ore = ore.name;
  ctx.liner = ds.liner;
  ctx.liner_thickness = liner_thickness;
  ctx.liner_angle_input = std::move(la);
  ctx.moisture_content = ore.samples[s].moisture_content;
  if (ds.chute_width > belt.belt_width * 1.5 || ds.chute_width < 0.5 * belt.belt_width)
    ctx.notes.push_back(fmt::format("chute width {:.3g} m is far from the belt width {:.3g} m",
                                    ds.chute_width, belt.belt_width));
  return ctx;
}

void require_built_chute(const design::HeadChuteDesign& d, const char* verb) {
  if (d.status == design::HeadChuteDesign::Status::no_discharge)
    throw NoSolution(fmt::format(
        "the burden is carried back at the head pulley: there is no chute to {}", verb));
  if (d.deflector_built && d.spoon_built)
    return;
  std::string failed = "no constraint named";
  for (const auto& k : d.constraints)
    if (!k.satisfied()) {
      failed = k.margin ? fmt::format("'{}' (margin {:.4g} {})", k.name, *k.margin, k.unit)
                        : fmt::format("'{}' (never reached)", k.name);
      break;
    }
  throw NoSolution(fmt::format("the design search reached no {}: no design meets every "
                               "constraint and the least-bad candidate has no chute to {}; the "
                               "first constraint not met is {} (see chute design)",
                               d.deflector_built ? "spoon" : d.deflector_name(), verb, failed));
}

design::LinerAngleInput liner_angle_input(const CaseFile& c,
                                          const design::LinerAngleSettings& settings) {
  design::LinerAngleInput input;
  input.material = &c.material;
  input.settings = settings;
  input.installed_angles = c.installed_angles;
  input.residual_mass = c.residual_mass;
  design::validate(input);
  for (const auto& ore : c.material.ores)
    input.characterised.push_back(design::characterise(ore, c.material.liners));
  return input;
}

} // namespace chute::app
