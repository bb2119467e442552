#include "app/case_file.h"

#include "app/dem_section.h"
#include "app/uncertainty_section.h"
#include "core/errors.h"
#include "dem/insertion/size_distribution.h"
#include "design/physical_ranges.h"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <tuple>

namespace chute::app {
namespace {

using units::Dimension;

design::StressPoint stress_pair(const YamlNode& node) {
  const auto items = node.items();
  if (items.size() != 2)
    throw InputError(node.path(), fmt::format("has {} value(s); a stress pair is [normal, shear], "
                                              "e.g. [4.0 kPa, 3.1 kPa]",
                                              items.size()));
  return {items[0].quantity(Dimension::stress), items[1].quantity(Dimension::stress)};
}

std::vector<design::StressPoint> stress_pairs(const YamlNode& node) {
  std::vector<design::StressPoint> out;
  for (const auto& item : node.items())
    out.push_back(stress_pair(item));
  return out;
}

design::PullOffTest pull_off(const YamlNode& node) {
  node.allow_only({"stress", "consolidation", "separation", "sample_height"});
  design::PullOffTest t;
  t.stress = node.required("stress").quantity(Dimension::stress);
  t.consolidation = node.optional_quantity("consolidation", Dimension::stress);
  t.separation = node.optional_quantity("separation", Dimension::length);
  t.sample_height = node.optional_quantity("sample_height", Dimension::length);
  return t;
}

design::GivenYieldLocus given_locus(const YamlNode& node) {
  const std::string model = node.required("model").choice({"linear", "warren_spring"});
  design::GivenYieldLocus given;
  if (model == "linear") {
    node.allow_only({"model", "cohesion", "internal_friction_angle", "pre_shear"});
    // phi_t is range-checked here because the locus keeps only tan(phi_t).
    const double phi = node.required("internal_friction_angle").quantity(Dimension::angle);
    if (!(phi > 0.0 && phi < 0.5 * std::numbers::pi))
      throw InputError(node.path() + ".internal_friction_angle",
                       fmt::format("= {:.6g} deg is out of range (expected 0 deg < phi_t < 90 deg)",
                                   phi * 180.0 / std::numbers::pi));
    given.locus =
        design::YieldLocus::linear(node.required("cohesion").quantity(Dimension::stress), phi);
  } else {
    node.allow_only({"model", "cohesion", "tensile_strength", "shear_index", "pre_shear"});
    given.locus = design::YieldLocus::warren_spring(
        node.required("cohesion").quantity(Dimension::stress),
        node.required("tensile_strength").quantity(Dimension::stress),
        node.required("shear_index").number());
  }
  if (const auto p = node.optional("pre_shear"))
    given.pre_shear = stress_pair(*p);
  return given;
}

design::ResidualMassTests residual_mass_tests(const YamlNode& node) {
  node.allow_only({"sample_area", "impact_velocity", "tests"});
  design::ResidualMassTests r;
  // Checked here, where each value still has its key and line: the study reads them only for
  // the ore and liner it calibrates, and a slip (1e300 deg) surfaced there as an unnamed angle.
  const YamlNode area = node.required("sample_area");
  r.sample_area = area.quantity(Dimension::area);
  if (!(r.sample_area > 0.0 && r.sample_area <= design::ranges::max_sample_area))
    throw InputError(area.path(), fmt::format("= {:.6g} m^2 is out of range (expected > 0 m^2 and "
                                              "<= {:.3g} m^2)",
                                              r.sample_area, design::ranges::max_sample_area));
  r.impact_velocity = node.optional_quantity("impact_velocity", Dimension::velocity);
  if (r.impact_velocity &&
      !(*r.impact_velocity >= 0.0 && *r.impact_velocity <= design::ranges::max_stream_speed))
    throw InputError(node.path() + ".impact_velocity",
                     fmt::format("= {:.6g} m/s is out of range (expected 0 m/s to {:.3g} m/s)",
                                 *r.impact_velocity, design::ranges::max_stream_speed));
  for (const auto& item : node.required("tests").items(1)) {
    const auto pair = item.items();
    if (pair.size() != 2)
      throw InputError(item.path(), fmt::format("has {} value(s); a residual-mass test is "
                                                "[liner angle, residual mass], e.g. [40 deg, 12 g]",
                                                pair.size()));
    const double beta = pair[0].quantity(Dimension::angle);
    const double mass = pair[1].quantity(Dimension::mass);
    if (!(beta >= 0.0 && beta <= std::numbers::pi / 2.0))
      throw InputError(pair[0].path(), fmt::format("= {:.6g} deg is out of range (expected a "
                                                   "liner angle of 0 deg to 90 deg)",
                                                   beta * 180.0 / std::numbers::pi));
    if (!(mass >= 0.0 && mass <= design::ranges::max_residual_mass))
      throw InputError(pair[1].path(),
                       fmt::format("= {:.6g} kg is out of range (expected 0 kg to {:.3g} kg)", mass,
                                   design::ranges::max_residual_mass));
    r.tests.emplace_back(beta, mass);
  }
  return r;
}

design::WallData wall_data(const std::string& liner, const YamlNode& node,
                           std::optional<design::ResidualMassTests>& residual) {
  node.allow_only(
      {"tests", "wall_friction_angle", "wall_adhesion", "tensile_adhesion", "residual_mass_tests"});
  if (const auto r = node.optional("residual_mass_tests"))
    residual = residual_mass_tests(*r);
  design::WallData wall;
  wall.liner = liner;
  if (const auto tests = node.optional("tests")) {
    for (const auto& t : tests->items(1)) {
      t.allow_only({"consolidation", "shear_points"});
      wall.tests.push_back({t.optional_quantity("consolidation", Dimension::stress),
                            stress_pairs(t.required("shear_points"))});
    }
  }
  wall.given_phi_w = node.optional_quantity("wall_friction_angle", Dimension::angle);
  wall.given_tau_wa = node.optional_quantity("wall_adhesion", Dimension::stress);
  if (wall.given_phi_w.has_value() != wall.given_tau_wa.has_value())
    throw InputError(node.path() + (wall.given_phi_w ? ".wall_adhesion" : ".wall_friction_angle"),
                     "is missing; a wall locus given directly needs both wall_friction_angle and "
                     "wall_adhesion");
  if (const auto t = node.optional("tensile_adhesion"))
    wall.tensile_adhesion = pull_off(*t);
  return wall;
}

design::OreSample sample(const YamlNode& node, std::optional<double> ore_bulk_density,
                         std::size_t index, std::vector<design::ResidualMassData>& residual) {
  node.allow_only({"moisture_content", "bulk_density", "shear_tests", "yield_locus",
                   "inter_particle_adhesion", "wall_tests"});
  design::OreSample s;
  s.moisture_content = node.required("moisture_content").quantity(Dimension::fraction);
  if (const auto rho = node.optional_quantity("bulk_density", Dimension::density))
    s.bulk_density = *rho;
  else if (ore_bulk_density)
    s.bulk_density = *ore_bulk_density;
  else
    throw InputError(node.path() + ".bulk_density",
                     "is missing (required here, or once for the whole ore)");
  if (const auto tests = node.optional("shear_tests")) {
    for (const auto& t : tests->items(1)) {
      t.allow_only({"pre_shear", "shear_points"});
      s.shear_tests.push_back(
          {stress_pair(t.required("pre_shear")), stress_pairs(t.required("shear_points"))});
    }
  }
  if (const auto l = node.optional("yield_locus"))
    s.given_locus = given_locus(*l);
  if (const auto a = node.optional("inter_particle_adhesion"))
    s.inter_particle_adhesion = pull_off(*a);
  if (const auto walls = node.optional("wall_tests"))
    for (const auto& [liner, data] : walls->entries()) {
      std::optional<design::ResidualMassTests> tests;
      s.walls.push_back(wall_data(liner, data, tests));
      if (tests)
        residual.push_back({index, liner, *tests});
    }
  return s;
}

design::Ore ore(const YamlNode& node, std::vector<design::ResidualMassData>& residual) {
  node.allow_only({"name", "description", "data_source", "particle_density", "bulk_density", "d50",
                   "reference_consolidation", "samples"});
  design::Ore o;
  o.key = node.path();
  o.name = node.required("name").text();
  if (const auto d = node.optional("description"))
    o.description = d->text();
  if (const auto src = node.optional("data_source"))
    o.data_source = src->text();
  o.particle_density = node.optional_quantity("particle_density", Dimension::density);
  const auto bulk_density = node.optional_quantity("bulk_density", Dimension::density);
  o.d50 = node.optional_quantity("d50", Dimension::length);
  o.reference_consolidation = node.optional_quantity("reference_consolidation", Dimension::stress);
  const auto samples = node.required("samples").items(1);
  for (std::size_t i = 0; i < samples.size(); ++i)
    o.samples.push_back(sample(samples[i], bulk_density, i, residual));
  return o;
}

design::Liner liner(const YamlNode& node, CaseFile& c) {
  node.allow_only({"name", "description", "roughness_ra", "installed_angle", "thickness"});
  design::Liner l;
  l.name = node.required("name").text();
  if (const auto beta = node.optional_quantity("installed_angle", Dimension::angle)) {
    // Checked here, not only by the liner-angle study: every command refuses a bad value.
    if (!(*beta >= 0.0 && *beta <= 0.5 * std::numbers::pi))
      throw InputError(node.path() + ".installed_angle",
                       fmt::format("= {:.6g} deg is out of range (expected 0 deg <= angle <= "
                                   "90 deg)",
                                   *beta * 180.0 / std::numbers::pi));
    c.installed_angles.emplace_back(l.name, *beta);
  }
  if (const auto d = node.optional("description"))
    l.description = d->text();
  l.roughness_Ra = node.optional_quantity("roughness_ra", Dimension::length);
  // The liner's thickness only draws it (the drawing's liner bands); a plate thicker than the
  // largest allowed is a unit slip (300 mm, not 300 m).
  if (const auto t = node.optional_quantity("thickness", Dimension::length)) {
    if (!(*t > 0.0 && *t <= design::ranges::max_liner_thickness))
      throw InputError(node.path() + ".thickness",
                       fmt::format("= {:.6g} mm is out of range (expected > 0 mm and <= {:.3g} mm)",
                                   1e3 * *t, 1e3 * design::ranges::max_liner_thickness));
    c.liner_thicknesses.emplace_back(l.name, *t);
  }
  return l;
}

design::BeltSettings conveyor(const YamlNode& node, CaseFile& c) {
  node.allow_only({"belt_liner", "belt_speed", "pulley_diameter", "belt_thickness", "belt_width",
                   "inclination", "wrap_end", "throughput", "carry_back_width", "burden_kinematics",
                   "trough", "cleaning"});
  design::BeltSettings b;
  if (const auto l = node.optional("belt_liner"))
    b.belt_liner = l->text();
  if (const auto t = node.optional("trough")) {
    t->allow_only({"centre_roll", "trough_angle", "surcharge_angle", "edge_distance"});
    design::TroughedBelt tb;
    tb.centre_roll = t->required("centre_roll").quantity(Dimension::length);
    tb.trough_angle = t->required("trough_angle").quantity(Dimension::angle);
    tb.surcharge_angle = t->required("surcharge_angle").quantity(Dimension::angle);
    tb.edge_distance = t->optional_quantity("edge_distance", Dimension::length);
    c.trough = tb;
    b.trough = tb;
  }
  b.belt_speed = node.required("belt_speed").quantity(Dimension::velocity);
  b.pulley_diameter = node.required("pulley_diameter").quantity(Dimension::length);
  b.belt_thickness = node.optional_quantity("belt_thickness", Dimension::length).value_or(0.0);
  b.belt_width = node.required("belt_width").quantity(Dimension::length);
  b.inclination = node.optional_quantity("inclination", Dimension::angle).value_or(0.0);
  b.wrap_end = node.optional_quantity("wrap_end", Dimension::angle).value_or(std::numbers::pi);
  b.throughput = node.optional_quantity("throughput", Dimension::mass_flow);
  b.carry_back_width = node.optional_quantity("carry_back_width", Dimension::length);
  if (const auto k = node.optional("burden_kinematics"))
    b.kinematics = k->choice({"classical", "rigid_rotation"}) == "classical"
                       ? design::BurdenKinematics::classical
                       : design::BurdenKinematics::rigid_rotation;
  if (const auto cl = node.optional("cleaning")) {
    // The belt cleaners (docs/models.md §2.8a); validated with the conveyor (design::validate).
    cl->allow_only({"system", "primary_efficiency", "secondary_efficiency", "plausibility_limit"});
    design::BeltCleaning& cleaning = b.cleaning;
    cleaning.key = cl->path();
    const std::string system =
        cl->required("system").choice({"none", "primary", "primary_secondary"});
    cleaning.system = system == "none"      ? design::CleaningSystem::none
                      : system == "primary" ? design::CleaningSystem::primary
                                            : design::CleaningSystem::primary_secondary;
    cleaning.primary_efficiency = cl->optional_quantity("primary_efficiency", Dimension::fraction);
    cleaning.secondary_efficiency =
        cl->optional_quantity("secondary_efficiency", Dimension::fraction);
    if (const auto q = cl->optional_quantity("plausibility_limit", Dimension::areal_density))
      cleaning.plausibility_limit = *q;
  }
  return b;
}

design::LinerAngleSettings liner_angle(const YamlNode& node) {
  node.allow_only({"impact_velocity", "stream_density", "stream_friction_angle", "installed_angle",
                   "reference_thickness", "agglomerate_size", "stream_thickness", "gravity"});
  design::LinerAngleSettings s;
  s.impact_velocity = node.required("impact_velocity").quantity(Dimension::velocity);
  s.stream_density = node.optional_quantity("stream_density", Dimension::density);
  s.stream_friction_angle = node.optional_quantity("stream_friction_angle", Dimension::angle);
  s.installed_angle = node.optional_quantity("installed_angle", Dimension::angle);
  s.reference_thickness = node.optional_quantity("reference_thickness", Dimension::length);
  s.agglomerate_size = node.optional_quantity("agglomerate_size", Dimension::length);
  s.stream_thickness = node.optional_quantity("stream_thickness", Dimension::length);
  if (const auto g = node.optional_quantity("gravity", Dimension::acceleration)) {
    if (!(*g > 0.0))
      throw InputError("liner_angle.gravity",
                       fmt::format("= {:.6g} m/s^2 is out of range (expected > 0 m/s^2)", *g));
    s.g = *g;
  }
  return s;
}

design::ReceivingBelt receiving_belt(const YamlNode& node) {
  node.allow_only({"speed", "elevation", "loading_zone", "lip_clearance"});
  design::ReceivingBelt r;
  r.speed = node.required("speed").quantity(Dimension::velocity);
  r.surface_y = node.required("elevation").quantity(Dimension::length);
  const auto zone = node.required("loading_zone");
  const auto items = zone.items();
  if (items.size() != 2)
    throw InputError(zone.path(), fmt::format("has {} value(s); the loading zone is [from, to] "
                                              "ahead of the head-pulley centre, e.g. [0.5 m, 4 m]",
                                              items.size()));
  r.x_min = items[0].quantity(Dimension::length);
  r.x_max = items[1].quantity(Dimension::length);
  // The receiving-belt mesh and the DEM domain are built along the zone, so its reach bounds
  // their cost: 50 m ahead of or behind the head pulley is far beyond any transfer's skirted
  // loading zone (a few metres; docs/case-file.md) and still a mesh of a few thousand triangles.
  constexpr double max_loading_zone_reach = 50.0; // [m]
  for (std::size_t k = 0; k < 2; ++k) {
    const double x = k == 0 ? r.x_min : r.x_max;
    if (!(std::abs(x) <= max_loading_zone_reach))
      throw InputError(items[k].path(),
                       fmt::format("= {:.6g} m is out of range (expected -{:.0f} m ... {:.0f} m "
                                   "from the head-pulley centre; the receiving belt is meshed "
                                   "along the loading zone)",
                                   x, max_loading_zone_reach, max_loading_zone_reach));
  }
  r.clearance = node.optional_quantity("lip_clearance", Dimension::length).value_or(0.1);
  return r;
}

std::pair<double, double> length_range(const YamlNode& node) {
  const auto items = node.items();
  if (items.size() != 2)
    throw InputError(node.path(),
                     fmt::format("has {} value(s); expected [min, max]", items.size()));
  // The design's search ranges (hood entry and radius, spoon radius, plate entry) are chute
  // dimensions: beyond 100 m a value is a slip (1e300 m ran the search to "no solution").
  constexpr double max_chute_dimension = 100.0;
  std::pair<double, double> r;
  const std::array<double*, 2> ends = {&r.first, &r.second};
  for (std::size_t k = 0; k < 2; ++k) {
    *ends[k] = items[k].quantity(Dimension::length);
    if (!(std::abs(*ends[k]) <= max_chute_dimension))
      throw InputError(items[k].path(),
                       fmt::format("= {:.6g} m is out of range (expected within +-{:.0f} m, a "
                                   "chute's dimensions)",
                                   *ends[k], max_chute_dimension));
  }
  return r;
}

std::pair<double, double> angle_range(const YamlNode& node) {
  const auto items = node.items();
  if (items.size() != 2)
    throw InputError(node.path(),
                     fmt::format("has {} value(s); expected [min, max]", items.size()));
  return {items[0].quantity(Dimension::angle), items[1].quantity(Dimension::angle)};
}

DesignSection design_section(const YamlNode& node) {
  node.allow_only({"ore",
                   "moisture_content",
                   "liner",
                   "chute_width",
                   "stream_density",
                   "impingement_angle",
                   "hood_entry",
                   "hood_radius",
                   "hood_exit_angle",
                   "spoon_radius",
                   "spoon_exit_margin",
                   "spoon_exit_max",
                   "spoon_lead_in",
                   "hood_extension",
                   "side_wall_pressure_ratio",
                   "search_grid",
                   "air_drag",
                   "rock_box",
                   "impact_plate",
                   "limits",
                   "stream_width"});
  DesignSection d;
  if (const auto o = node.optional("ore"))
    d.ore = o->text();
  d.moisture_content = node.optional_quantity("moisture_content", Dimension::fraction);
  d.liner = node.required("liner").text();
  d.chute_width = node.required("chute_width").quantity(Dimension::length);
  d.stream_width = node.optional_quantity("stream_width", Dimension::length);
  d.stream_density = node.optional_quantity("stream_density", Dimension::density);
  auto& l = d.limits;
  if (const auto v = node.optional_quantity("impingement_angle", Dimension::angle))
    l.impingement = *v;
  if (const auto r = node.optional("hood_entry"))
    std::tie(l.hood_entry_min, l.hood_entry_max) = length_range(*r);
  if (const auto r = node.optional("hood_radius"))
    std::tie(l.hood_radius_min, l.hood_radius_max) = length_range(*r);
  if (const auto r = node.optional("hood_exit_angle"))
    std::tie(l.hood_exit_min, l.hood_exit_max) = angle_range(*r);
  if (const auto r = node.optional("spoon_radius"))
    std::tie(l.spoon_radius_min, l.spoon_radius_max) = length_range(*r);
  if (const auto v = node.optional_quantity("spoon_exit_margin", Dimension::angle))
    l.spoon_exit_margin = *v;
  if (const auto v = node.optional_quantity("spoon_exit_max", Dimension::angle))
    l.spoon_exit_max = *v;
  if (const auto v = node.optional_quantity("spoon_lead_in", Dimension::length))
    l.spoon_lead_in = *v;
  if (const auto v = node.optional_quantity("hood_extension", Dimension::length))
    l.hood_extension = *v;
  if (const auto v = node.optional("side_wall_pressure_ratio"))
    d.K_v = v->number();
  if (const auto v = node.optional("search_grid")) {
    const double n = v->number();
    if (!(n >= 2 && n <= 15 && n == std::floor(n)))
      throw InputError(v->path(), fmt::format("= {:g} is out of range (expected a whole number "
                                              "from 2 to 15)",
                                              n));
    l.grid = static_cast<int>(n);
  }
  if (const auto lim = node.optional("limits")) {
    // The landing and free-fall limits of the search (docs/models.md §4.8 (a)-(c)).
    lim->allow_only({"max_free_fall_to_hood", "max_landing_normal_speed", "belt_speed_ratio"});
    if (const auto v = lim->optional_quantity("max_free_fall_to_hood", Dimension::length)) {
      if (!(*v > 0.0 && *v <= 20.0))
        throw InputError(
            lim->path() + ".max_free_fall_to_hood",
            fmt::format("= {:.4g} m is out of range (expected 0 m < drop <= 20 m)", *v));
      l.max_free_fall_to_hood = *v;
    }
    if (const auto v = lim->optional_quantity("max_landing_normal_speed", Dimension::velocity)) {
      if (!(*v > 0.0 && *v <= 50.0))
        throw InputError(lim->path() + ".max_landing_normal_speed",
                         fmt::format("= {:.4g} m/s is out of range (expected 0 m/s < speed <= 50 "
                                     "m/s)",
                                     *v));
      l.max_landing_normal_speed = *v;
    }
    if (const auto r = lim->optional("belt_speed_ratio")) {
      const auto items = r->items();
      if (items.size() != 2)
        throw InputError(r->path(),
                         fmt::format("has {} value(s); expected [min, max]", items.size()));
      const double lo = items[0].number(), hi = items[1].number();
      if (!(lo > 0.0 && hi >= lo && hi <= 5.0))
        throw InputError(r->path(), fmt::format("= [{:.4g}, {:.4g}] is out of range (expected 0 "
                                                "< min <= max <= 5)",
                                                lo, hi));
      l.speed_ratio_min = lo;
      l.speed_ratio_max = hi;
    }
  }
  if (const auto ip = node.optional("impact_plate")) {
    // The plate replaces the hood: the hood's own parameters would be silently unused.
    for (const char* hood_only : {"hood_entry", "hood_radius", "hood_exit_angle"})
      if (const auto h = node.optional(hood_only))
        throw InputError(h->path(),
                         "applies to the curved hood only; with design.impact_plate set the "
                         "plate's ranges with design.impact_plate.entry and .slope");
    ip->allow_only({"entry", "slope", "max_impact_angle", "run_out"});
    design::ImpactPlateLimits& p = d.impact_plate.emplace();
    if (const auto r = ip->optional("entry"))
      std::tie(p.entry_min, p.entry_max) = length_range(*r);
    if (const auto r = ip->optional("slope"))
      std::tie(p.slope_min, p.slope_max) = angle_range(*r);
    if (const auto v = ip->optional_quantity("max_impact_angle", Dimension::angle))
      p.max_impact_angle = *v;
    if (const auto v = ip->optional_quantity("run_out", Dimension::length))
      p.run_out = *v;
  }
  if (const auto rb = node.optional("rock_box")) {
    d.rock_box = true;
    rb->allow_only({"static_angle", "lip_height", "floor_above_belt", "allow_cohesive"});
    d.rock_box_static_angle = rb->optional_quantity("static_angle", Dimension::angle);
    if (d.rock_box_static_angle &&
        !(*d.rock_box_static_angle > 0.0 && *d.rock_box_static_angle < 0.5 * std::numbers::pi))
      throw InputError(rb->path() + ".static_angle",
                       fmt::format("= {:.4g} deg is out of range (expected 0 deg < angle < 90 deg)",
                                   *d.rock_box_static_angle * 180.0 / std::numbers::pi));
    d.rock_box_lip_height = rb->optional_quantity("lip_height", Dimension::length).value_or(0.3);
    const auto floor = rb->optional_quantity("floor_above_belt", Dimension::length);
    d.rock_box_floor_given = floor.has_value();
    d.rock_box_floor_above_belt = floor.value_or(1.0);
    if (const auto a = rb->optional("allow_cohesive"))
      d.rock_box_allow_cohesive = a->choice({"true", "false"}) == "true";
    if (!(d.rock_box_lip_height > 0.0))
      throw InputError(
          rb->path() + ".lip_height",
          fmt::format("= {:.4g} m is out of range (expected > 0 m)", d.rock_box_lip_height));
    if (!(d.rock_box_floor_above_belt > 0.0))
      throw InputError(
          rb->path() + ".floor_above_belt",
          fmt::format("= {:.4g} m is out of range (expected > 0 m)", d.rock_box_floor_above_belt));
  }
  if (const auto a = node.optional("air_drag")) {
    a->allow_only({"model", "particle_size", "particle_density"});
    const std::string model = a->required("model").choice({"none", "quadratic"});
    if (model == "quadratic") {
      d.drag.model = design::DragModel::quadratic;
      d.drag.d_p = a->required("particle_size").quantity(Dimension::length);
      d.drag.rho_p = a->required("particle_density").quantity(Dimension::density);
    }
  }
  return d;
}

/// `mesh.import[i].regions[j]`: name, liner and a box and/or a normal cone.
geometry::LinerRegion liner_region(const YamlNode& node) {
  node.allow_only({"name", "liner", "box", "normal"});
  geometry::LinerRegion r;
  r.name = node.required("name").text();
  r.liner = node.required("liner").text();
  if (const auto b = node.optional("box")) {
    b->allow_only({"min", "max"});
    r.box = geometry::RegionBox{b->required("min").quantity3(Dimension::length),
                                b->required("max").quantity3(Dimension::length)};
  }
  if (const auto n = node.optional("normal")) {
    n->allow_only({"direction", "within"});
    r.normal = geometry::RegionNormal{n->required("direction").numbers3(),
                                      n->required("within").quantity(Dimension::angle)};
  }
  return r;
}

MeshSection mesh_section(const YamlNode& node, const std::string& case_file) {
  node.allow_only({"target_edge_length", "import"});
  MeshSection m;
  m.target_edge_length = node.optional_quantity("target_edge_length", Dimension::length);
  if (m.target_edge_length && !(*m.target_edge_length >= 1e-3 && *m.target_edge_length <= 1.0))
    throw InputError(
        node.path() + ".target_edge_length",
        fmt::format("= {:.4g} m is out of range (expected 1 mm ... 1 m)", *m.target_edge_length));
  if (const auto list = node.optional("import")) {
    for (const auto& item : list->items(1)) {
      item.allow_only({"file", "part", "liner", "closed", "regions"});
      // Relative to the file the item was written in (the case file or one it includes).
      const std::filesystem::path base =
          std::filesystem::path(item.source_file().empty() ? case_file : item.source_file())
              .parent_path();
      MeshImport im;
      const std::filesystem::path f(item.required("file").text());
      im.file = (f.is_absolute() ? f : base / f).string();
      im.part = item.required("part").text();
      im.liner = item.required("liner").text();
      if (const auto cl = item.optional("closed"))
        im.closed = cl->choice({"true", "false"}) == "true";
      if (const auto rl = item.optional("regions")) {
        for (const auto& r : rl->items(1))
          im.regions.push_back(liner_region(r));
        geometry::validate(im.regions, rl->path());
      }
      m.imports.push_back(im);
    }
    // Every part (an import's own part and each region) is written as <part>.<ext> next to
    // assembly.<ext>: the names must differ from each other and from "assembly".
    std::vector<std::pair<std::string, std::string>> names{{"assembly", "the assembly file"}};
    const auto unique = [&names](const std::string& name, const std::string& key) {
      for (const auto& [n, owner] : names)
        if (n == name)
          throw InputError(key, fmt::format("= '{}' is already taken by {} (part names must be "
                                            "unique)",
                                            name, owner));
      names.emplace_back(name, key);
    };
    for (std::size_t i = 0; i < m.imports.size(); ++i) {
      unique(m.imports[i].part, fmt::format("{}.import[{}].part", node.path(), i));
      for (std::size_t j = 0; j < m.imports[i].regions.size(); ++j)
        unique(m.imports[i].regions[j].name,
               fmt::format("{}.import[{}].regions[{}].name", node.path(), i, j));
    }
  }
  return m;
}

} // namespace

CaseFile read_case_file(const std::string& file, SourceMap& source) {
  const YamlNode root = load_case_file(file, source);
  root.allow_only({"case", "ore", "ores", "liners", "liner_angle", "conveyor", "receiving_belt",
                   "design", "mesh", "dem", "verify", "uncertainty", "calibration"});
  CaseFile c;
  if (const auto meta = root.optional("case")) {
    meta->allow_only({"name", "description"});
    if (const auto n = meta->optional("name"))
      c.name = n->text();
    if (const auto d = meta->optional("description"))
      c.description = d->text();
  }
  if (root.has("ore") && root.has("ores"))
    throw InputError("ores", "is given together with ore; use ore for one ore or ores for a list");
  if (const auto one = root.optional("ore")) {
    c.residual_mass.emplace_back();
    c.material.ores.push_back(ore(*one, c.residual_mass.back()));
  } else if (const auto many = root.optional("ores")) {
    for (const auto& item : many->items(1)) {
      c.residual_mass.emplace_back();
      c.material.ores.push_back(ore(item, c.residual_mass.back()));
    }
  } else if (!root.has("dem"))
    throw InputError("ore", "is missing (required: one ore, or a list under ores)");
  // A pure DEM case (a dem section and no ore) needs no shear data; commands that do say so.
  if (!c.material.ores.empty() || !root.has("dem")) {
    for (const auto& item : root.required("liners").items(1))
      c.material.liners.push_back(liner(item, c));
    design::validate(c.material);
  }
  if (const auto belt = root.optional("conveyor"))
    c.conveyor = conveyor(*belt, c);
  if (const auto la = root.optional("liner_angle")) {
    c.liner_angle = liner_angle(*la);
    if (c.conveyor && !c.conveyor->belt_liner.empty())
      c.liner_angle->belt = c.conveyor;
    if (c.conveyor) { // the feed gives the sliding stream's thickness h = mdot / (rho_s v b_w)
      c.liner_angle->feed_throughput = c.conveyor->throughput;
      c.liner_angle->feed_belt_width = c.conveyor->belt_width;
    }
  }
  if (const auto r = root.optional("receiving_belt"))
    c.receiving = receiving_belt(*r);
  if (const auto d = root.optional("design"))
    c.design = design_section(*d);
  if (const auto u = root.optional("uncertainty"))
    c.uncertainty = read_uncertainty_section(*u);
  if (!root.optional("mesh") && root.has("mesh"))
    c.mesh = MeshSection{}; // `mesh:` written without keys: the commands name mesh.import
  if (const auto m = root.optional("mesh")) {
    c.mesh = mesh_section(*m, file);
    for (std::size_t i = 0; i < c.mesh->imports.size(); ++i) {
      bool known = false;
      for (const auto& l : c.material.liners)
        known = known || l.name == c.mesh->imports[i].liner;
      if (!known)
        throw InputError(
            fmt::format("mesh.import[{}].liner", i),
            fmt::format("= '{}' is not in the liners section", c.mesh->imports[i].liner));
      const auto& regions = c.mesh->imports[i].regions;
      for (std::size_t j = 0; j < regions.size(); ++j) {
        bool region_known = false;
        for (const auto& l : c.material.liners)
          region_known = region_known || l.name == regions[j].liner;
        if (!region_known)
          throw InputError(fmt::format("mesh.import[{}].regions[{}].liner", i, j),
                           fmt::format("= '{}' is not in the liners section", regions[j].liner));
      }
    }
  }
  if (const auto d = root.optional("dem")) {
    c.dem = read_dem_section(*d, file);
    c.dem_calibration = read_dem_calibration(*d);
  }
  if (const auto cal = root.optional("calibration")) {
    require_material(c);
    c.calibration = read_calibration_section(
        *cal, c.material.ores.size() == 1 ? c.material.ores.front().name : std::string());
  }
  if (const auto v = root.optional("verify")) {
    v->allow_only({"species", "sizes", "end_time", "quick_end_time", "sample_interval",
                   "mesh_edge_length", "feed_belt_length", "rest_speed", "blockage_fill_fraction",
                   "agreement_tolerance", "particles_across", "max_particles",
                   "quick_max_particles", "slice_width", "inflow"});
    VerifySection vs;
    vs.species = v->required("species").text();
    // Without sizes, chute verify sizes the particles by the resolution rule
    // (verification/resolution.h). Given sizes are checked here for every command, as the dem
    // section is (a negative diameter passed `design`); the verification's stream checks them
    // again.
    if (const auto sizes = v->optional("sizes")) {
      vs.sizes = read_size_classes(*sizes);
      (void)dem::SizeSampler(vs.sizes, "verify.sizes");
    }
    // At most 1e6 s (11 days) of plant time: a chute verification simulates seconds, and `chute
    // verify` refuses more than 1e9 steps itself; beyond it a time is a slip every command
    // refuses.
    constexpr double max_verify_time = 1e6;
    const auto positive_time = [&](const char* key, double& out) {
      if (const auto t = v->optional_quantity(key, units::Dimension::time)) {
        if (!(*t > 0.0 && *t <= max_verify_time))
          throw InputError(v->path() + "." + key,
                           fmt::format("= {} s is out of range (expected > 0 s and <= {:.0f} s)",
                                       *t, max_verify_time));
        out = *t;
      }
    };
    positive_time("end_time", vs.end_time);
    positive_time("quick_end_time", vs.quick_end_time);
    positive_time("sample_interval", vs.sample_interval);
    vs.mesh_edge_length = v->optional_quantity("mesh_edge_length", units::Dimension::length);
    // Against the particle size and the chute width in verification_setup, which knows both.
    vs.slice_width = v->optional_quantity("slice_width", units::Dimension::length);
    if (vs.slice_width && !(*vs.slice_width > 0.0 && *vs.slice_width <= 10.0))
      throw InputError(v->path() + ".slice_width",
                       fmt::format("= {:.4g} m is out of range (expected > 0 m and <= 10 m, at "
                                   "most the chute width)",
                                   *vs.slice_width));
    if (const auto f = v->optional_quantity("feed_belt_length", units::Dimension::length))
      vs.feed_belt_length = *f;
    if (const auto f = v->optional("inflow"))
      vs.packed_inflow = f->choice({"packed", "loose"}) == "packed";
    if (const auto r = v->optional_quantity("rest_speed", units::Dimension::velocity))
      vs.rest_speed = *r;
    if (const auto f = v->optional_quantity("blockage_fill_fraction", units::Dimension::fraction)) {
      if (!(*f > 0.0 && *f <= 1.0))
        throw InputError(v->path() + ".blockage_fill_fraction",
                         fmt::format("= {:.4g} is out of range (expected 0 < f <= 1)", *f));
      vs.blockage_fill_fraction = *f;
    }
    if (const auto f = v->optional_quantity("agreement_tolerance", units::Dimension::fraction)) {
      if (!(*f > 0.0 && *f <= 1.0))
        throw InputError(v->path() + ".agreement_tolerance",
                         fmt::format("= {:.4g} is out of range (expected 0 < f <= 1)", *f));
      vs.agreement_tolerance = *f;
    }
    if (const auto n = v->optional("particles_across")) {
      const double across = n->number();
      if (!(across >= 1.0 && across <= 100.0))
        throw InputError(v->path() + ".particles_across",
                         fmt::format("= {:g} is out of range (expected 1 to 100)", across));
      vs.particles_across = across;
    }
    const auto particle_count = [&](const char* key, double& out) {
      if (const auto n = v->optional(key)) {
        const double count = n->number();
        if (!(count >= 1e3 && count <= 1e8))
          throw InputError(v->path() + "." + key,
                           fmt::format("= {:g} is out of range (expected 1000 to 1e8)", count));
        out = count;
      }
    };
    particle_count("max_particles", vs.max_particles);
    particle_count("quick_max_particles", vs.quick_max_particles);
    if (!c.dem)
      throw InputError("dem", "is missing; chute verify takes the particle and liner materials "
                              "and the contact law from the dem section");
    c.verify = vs;
  }
  return c;
}

void require_material(const CaseFile& c) {
  if (c.material.ores.empty())
    throw InputError("ore", "is missing (required: one ore, or a list under ores; this case has "
                            "only a dem section)");
}

} // namespace chute::app
