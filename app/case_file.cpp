#include "app/case_file.h"

#include "core/errors.h"

#include <fmt/format.h>

#include <numbers>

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

design::WallData wall_data(const std::string& liner, const YamlNode& node) {
  node.allow_only({"tests", "wall_friction_angle", "wall_adhesion", "tensile_adhesion"});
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

design::OreSample sample(const YamlNode& node, std::optional<double> ore_bulk_density) {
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
    for (const auto& [liner, data] : walls->entries())
      s.walls.push_back(wall_data(liner, data));
  return s;
}

design::Ore ore(const YamlNode& node) {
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
  for (const auto& item : node.required("samples").items(1))
    o.samples.push_back(sample(item, bulk_density));
  return o;
}

design::Liner liner(const YamlNode& node) {
  node.allow_only({"name", "description", "roughness_ra"});
  design::Liner l;
  l.name = node.required("name").text();
  if (const auto d = node.optional("description"))
    l.description = d->text();
  l.roughness_Ra = node.optional_quantity("roughness_ra", Dimension::length);
  return l;
}

} // namespace

CaseFile read_case_file(const std::string& file, SourceMap& source) {
  const YamlNode root = load_case_file(file, source);
  root.allow_only({"case", "ore", "ores", "liners"});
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
  if (const auto one = root.optional("ore"))
    c.material.ores.push_back(ore(*one));
  else if (const auto many = root.optional("ores"))
    for (const auto& item : many->items(1))
      c.material.ores.push_back(ore(item));
  else
    throw InputError("ore", "is missing (required: one ore, or a list under ores)");
  for (const auto& item : root.required("liners").items(1))
    c.material.liners.push_back(liner(item));
  design::validate(c.material);
  return c;
}

} // namespace chute::app
