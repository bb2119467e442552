#include "app/calibration_section.h"

#include "calibration/bulk_stage.h"

#include "core/errors.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <set>

namespace chute::app {
namespace {

using units::Dimension;

struct VariedField {
  const char* name;
  std::optional<Dimension> dimension; ///< none: a plain number
  bool log_scale;
};

// The particle-wall properties a calibration may vary (dem::Interaction's fields).
constexpr auto varied_fields = std::to_array<VariedField>({
    {"friction", Dimension::fraction, false},
    {"rolling_friction", Dimension::fraction, false},
    {"restitution", Dimension::fraction, false},
    {"cohesion_energy_density", Dimension::stress, false},
    {"unloading_stiffness_ratio", Dimension::fraction, false},
    {"pull_off_force", Dimension::force, false},
    {"surface_energy", Dimension::surface_energy, false},
});

double value_of(const YamlNode& node, std::optional<Dimension> dim) {
  return dim ? node.quantity(*dim) : node.number();
}

std::size_t whole_number(const YamlNode& node, double lo, double hi) {
  const double v = node.number();
  if (!(v >= lo && v <= hi && std::floor(v) == v))
    throw InputError(
        node.path(),
        fmt::format("= {} is out of range (expected a whole number {} to {})", v, lo, hi));
  return static_cast<std::size_t>(v);
}

/// The bulk stage may also vary the ore species' own density (docs/calibration.md §8, "The
/// particle density by bulk calibration").
constexpr VariedField species_density{calibration::sphere_density_field.data(), Dimension::density,
                                      false};

/// A `vary` mapping: property -> [low, high], each a parameter keyed
/// dem.interactions[<species>,<partner>].<property> (dem.species[<species>].density for the
/// density, where `with_density`) and labelled "<property> (<label>)".
void read_vary(const YamlNode& vary, const std::string& species, const std::string& partner,
               const std::string& label, const char* pair_kind, std::vector<std::string>& fields,
               std::vector<calibration::Parameter>& parameters, bool with_density = false) {
  if (!vary.is_map())
    throw InputError(vary.path(), "is not a mapping (expected property: [low, high], e.g. "
                                  "friction: [0.2 -, 0.9 -])");
  for (const auto& [name, range] : vary.entries()) {
    const VariedField* field = nullptr;
    for (const VariedField& f : varied_fields)
      if (name == f.name)
        field = &f;
    if (with_density && name == species_density.name)
      field = &species_density;
    if (field == nullptr) {
      std::string known;
      for (const VariedField& f : varied_fields)
        known += (known.empty() ? "" : ", ") + std::string(f.name);
      if (with_density)
        known += std::string(", ") + species_density.name;
      throw InputError(range.path(), fmt::format("is not a {} property the "
                                                 "calibration can vary (expected one of {})",
                                                 pair_kind, known));
    }
    const auto items = range.items();
    if (items.size() != 2)
      throw InputError(range.path(),
                       fmt::format("has {} value(s); a box is [low, high]", items.size()));
    calibration::Parameter par;
    par.name = fmt::format("{} ({})", name, label);
    par.key = field == &species_density
                  ? fmt::format("dem.species[{}].density", species)
                  : fmt::format("dem.interactions[{},{}].{}", species, partner, name);
    par.lower = value_of(items[0], field->dimension);
    par.upper = value_of(items[1], field->dimension);
    par.log_scale = field->log_scale;
    if (!(par.lower < par.upper))
      throw InputError(range.path(), fmt::format("= [{:g}, {:g}] (SI) is empty (expected low < "
                                                 "high)",
                                                 par.lower, par.upper));
    fields.push_back(name);
    parameters.push_back(par);
  }
  if (fields.empty())
    throw InputError(vary.path(), "is empty (expected at least one property to vary)");
  calibration::validate(parameters, vary.path());
}

CalibrationPair pair(const YamlNode& node, const std::string& species) {
  node.allow_only({"liner", "vary"});
  CalibrationPair p;
  p.key = node.path();
  p.liner = node.required("liner").text();
  read_vary(node.required("vary"), species, p.liner, p.liner, "particle-wall", p.fields,
            p.parameters);
  return p;
}

double bounded(const YamlNode& node, Dimension dim, double lo, double hi, double display,
               const char* unit) {
  const double v = node.quantity(dim);
  if (!(v >= lo && v <= hi))
    throw InputError(node.path(),
                     fmt::format("= {:.4g} {} is out of range (expected {:g} {} to "
                                 "{:g} {})",
                                 v * display, unit, lo * display, unit, hi * display, unit));
  return v;
}

CalibrationBulk bulk(const YamlNode& node, const std::string& species) {
  node.allow_only({"vary", "consolidation", "more_consolidations", "particles", "replicates",
                   "tolerances", "bulk_density", "preparation"});
  CalibrationBulk b;
  b.key = node.path();
  read_vary(node.required("vary"), species, species, "bulk", "particle-particle", b.fields,
            b.parameters, true);
  if (const auto c = node.optional("consolidation")) {
    b.consolidation = bounded(*c, Dimension::stress, 100.0, 1.0e6, 1e-3, "kPa");
    b.consolidation_key = c->path();
  }
  if (const auto m = node.optional("more_consolidations")) {
    const auto items = m->items(1);
    if (items.size() > 4)
      throw InputError(m->path(), fmt::format("has {} levels (expected 1 to 4)", items.size()));
    for (const auto& item : items) {
      b.more_consolidations.push_back(bounded(item, Dimension::stress, 100.0, 1.0e6, 1e-3, "kPa"));
      b.more_consolidation_keys.push_back(item.path());
    }
  }
  if (const auto n = node.optional("particles"))
    b.particles = whole_number(*n, 100, 20000);
  if (const auto r = node.optional("replicates"))
    b.replicates = whole_number(*r, 1, 10);
  if (const auto t = node.optional("tolerances")) {
    t->allow_only({"angle", "bulk_density"});
    if (const auto a = t->optional("angle"))
      b.angle_tolerance =
          bounded(*a, Dimension::angle, 0.1 * 0.0174533, 10 * 0.0174533, 1.0 / 0.0174533, "deg");
    if (const auto d = t->optional("bulk_density"))
      b.density_tolerance = bounded(*d, Dimension::fraction, 0.01, 0.5, 100.0, "%");
  }
  // A varied sphere density is pinned by the bulk density alone, so it is fitted then.
  const bool density_varied = calibration::varies_sphere_density(b.fields);
  b.fit_bulk_density = density_varied;
  if (const auto d = node.optional("bulk_density")) {
    b.fit_bulk_density = d->choice({"report", "fit"}) == "fit";
    if (density_varied && !b.fit_bulk_density)
      throw InputError(d->path(), "= report, but vary.density is given: only the bulk density "
                                  "pins the sphere density (expected fit, or leave the key out)");
  }
  if (const auto p = node.optional("preparation"))
    b.cohesionless_preparation = p->choice({"cohesionless", "cohesive"}) == "cohesionless";
  return b;
}

CalibrationDrawDown draw_down(const YamlNode& node, const std::string& species) {
  node.allow_only({"vary", "slot_width", "slot_length", "mass_flow", "drained_angle", "particles",
                   "replicates", "tolerances", "weights"});
  CalibrationDrawDown d;
  d.key = node.path();
  read_vary(node.required("vary"), species, species, "draw-down", "particle-particle", d.fields,
            d.parameters);
  d.slot_width = bounded(node.required("slot_width"), Dimension::length, 0.005, 2.0, 1e3, "mm");
  if (const auto w = node.optional("mass_flow")) {
    const double v = w->quantity(Dimension::mass_flow);
    if (!(v > 0.0 && v <= 1000.0))
      throw InputError(w->path(), fmt::format("= {:.4g} kg/s is out of range (expected above 0 to "
                                              "1000 kg/s)",
                                              v));
    d.mass_flow = v;
    const std::optional<YamlNode> l = node.optional("slot_length");
    if (!l)
      throw InputError(node.path() + ".slot_length",
                       "is missing (mass_flow is the rate through the whole lab slot; give its "
                       "length, e.g. 1 m for a rate per metre of slot)");
    d.slot_length = bounded(*l, Dimension::length, 0.005, 20.0, 1e3, "mm");
  } else if (const auto l = node.optional("slot_length")) {
    throw InputError(l->path(), "is given without mass_flow (the length turns a measured rate "
                                "into a rate per metre; expected both or neither)");
  }
  if (const auto a = node.optional("drained_angle"))
    d.drained_angle =
        bounded(*a, Dimension::angle, 0.0174533, 89 * 0.0174533, 1.0 / 0.0174533, "deg");
  if (!d.mass_flow && !d.drained_angle)
    throw InputError(node.path(), "has no target (expected mass_flow with slot_length, "
                                  "drained_angle, or both)");
  if (const auto n = node.optional("particles"))
    d.particles = whole_number(*n, 200, 20000);
  if (const auto r = node.optional("replicates"))
    d.replicates = whole_number(*r, 1, 10);
  if (const auto t = node.optional("tolerances")) {
    t->allow_only({"mass_flow", "drained_angle"});
    if (const auto m = t->optional("mass_flow"))
      d.flow_tolerance = bounded(*m, Dimension::fraction, 0.01, 0.5, 100.0, "%");
    if (const auto a = t->optional("drained_angle"))
      d.angle_tolerance =
          bounded(*a, Dimension::angle, 0.1 * 0.0174533, 10 * 0.0174533, 1.0 / 0.0174533, "deg");
  }
  if (const auto w = node.optional("weights")) {
    w->allow_only({"mass_flow", "drained_angle"});
    const auto weight = [](const YamlNode& n) {
      const double v = n.number();
      if (!(v >= 0.0 && v <= 100.0))
        throw InputError(n.path(),
                         fmt::format("= {:g} is out of range (expected 0 to 100; 0 reports the "
                                     "target without fitting it)",
                                     v));
      return v;
    };
    if (const auto m = w->optional("mass_flow"))
      d.flow_weight = weight(*m);
    if (const auto a = w->optional("drained_angle"))
      d.angle_weight = weight(*a);
    if (!((d.mass_flow && d.flow_weight > 0.0) || (d.drained_angle && d.angle_weight > 0.0)))
      throw InputError(w->path(), "leaves no fitted target (expected a weight above 0 on a "
                                  "target the test gives)");
  }
  return d;
}

} // namespace

CalibrationSection read_calibration_section(const YamlNode& node, const std::string& only_ore) {
  node.allow_only({"ore", "species", "moisture_content", "particle_diameter", "coarse_graining",
                   "normal_stresses", "wall_rig", "wall_replicates", "design", "confirmations",
                   "refinements", "threads", "tolerances", "bulk", "draw_down", "pairs", "output"});
  CalibrationSection s;
  if (const auto o = node.optional("ore"))
    s.ore = o->text();
  else if (only_ore.empty())
    throw InputError(node.path() + ".ore", "is missing (the case has several ores: name the one "
                                           "whose tests are the targets)");
  else
    s.ore = only_ore;
  s.species = s.ore;
  if (const auto sp = node.optional("species"))
    s.species = sp->text();
  s.moisture_content = node.optional_quantity("moisture_content", Dimension::fraction);
  const YamlNode d = node.required("particle_diameter");
  s.particle_diameter = d.quantity(Dimension::length);
  if (!(s.particle_diameter >= 1.0e-4 && s.particle_diameter <= 0.2))
    throw InputError(d.path(), fmt::format("= {:.4g} mm is out of range (expected 0.1 mm to 200 "
                                           "mm)",
                                           1e3 * s.particle_diameter));
  if (const auto n = node.optional("normal_stresses")) {
    s.normal_stresses.clear();
    const auto items = n->items(1);
    if (items.size() > 4)
      throw InputError(n->path(), fmt::format("has {} stresses (expected 1 to 4)", items.size()));
    for (const auto& item : items) {
      const double sigma = item.quantity(Dimension::stress);
      if (!(sigma >= 100.0 && sigma <= 50.0e3))
        throw InputError(item.path(), fmt::format("= {:.4g} kPa is out of range (expected 0.1 kPa "
                                                  "to 50 kPa, a wall test's range)",
                                                  sigma / 1e3));
      s.normal_stresses.push_back(sigma);
    }
  }
  if (const auto w = node.optional("wall_rig"))
    s.wall_rig = w->choice({"wall_shear", "sliding_layer"}) == "sliding_layer"
                     ? calibration::WallRig::sliding_layer
                     : calibration::WallRig::wall_shear;
  s.wall_replicates = s.wall_rig == calibration::WallRig::sliding_layer ? 2 : 1;
  if (const auto r = node.optional("wall_replicates"))
    s.wall_replicates = whole_number(*r, 1, 10);
  if (const auto r = node.optional("coarse_graining"))
    s.rule = dem::parse_coarse_grain_rule(r->choice({"cohesive_stress", "bond_number"}), r->path());
  if (const auto des = node.optional("design")) {
    des->allow_only({"levels", "samples", "seed"});
    if (const auto l = des->optional("levels")) {
      s.design.kind = calibration::DesignKind::full_factorial;
      s.design.levels = whole_number(*l, 3, 9);
    }
    if (const auto n = des->optional("samples")) {
      if (des->has("levels"))
        throw InputError(n->path(), "is given with levels; a design is a full factorial "
                                    "(levels) or a Latin hypercube (samples)");
      s.design.kind = calibration::DesignKind::latin_hypercube;
      s.design.samples = whole_number(*n, 1, 1000);
    }
    if (const auto seed = des->optional("seed"))
      s.design.seed = whole_number(*seed, 0, 9.0e15);
  }
  if (const auto c = node.optional("confirmations"))
    s.confirmations = whole_number(*c, 1, 20);
  if (const auto r = node.optional("refinements"))
    s.refinements = whole_number(*r, 0, 3);
  if (const auto t = node.optional("threads"))
    s.threads = static_cast<unsigned>(whole_number(*t, 0, 64));
  if (const auto t = node.optional("tolerances")) {
    t->allow_only({"slip_angle", "retained_mass"});
    if (const auto a = t->optional("slip_angle")) {
      s.slip_angle_tolerance = a->quantity(Dimension::angle);
      if (!(s.slip_angle_tolerance >= 0.1 * 0.0174533 && s.slip_angle_tolerance <= 0.174533))
        throw InputError(a->path(), fmt::format("= {:.3g} deg is out of range (expected 0.1 deg "
                                                "to 10 deg)",
                                                s.slip_angle_tolerance / 0.0174533));
    }
    if (const auto m = t->optional("retained_mass")) {
      s.retained_mass_tolerance = m->quantity(Dimension::fraction);
      if (!(s.retained_mass_tolerance >= 0.01 && s.retained_mass_tolerance <= 1.0))
        throw InputError(m->path(), fmt::format("= {:.3g} % is out of range (expected 1 % to "
                                                "100 %)",
                                                100 * s.retained_mass_tolerance));
    }
  }
  if (const auto b = node.optional("bulk"))
    s.bulk = bulk(*b, s.species);
  if (const auto dd = node.optional("draw_down")) {
    s.draw_down = draw_down(*dd, s.species);
    // Both stages set the ore-ore interaction; one field set by both would be overwritten by
    // the later stage without the earlier one's targets knowing.
    if (s.bulk)
      for (const std::string& f : s.draw_down->fields)
        if (std::find(s.bulk->fields.begin(), s.bulk->fields.end(), f) != s.bulk->fields.end())
          throw InputError(dd->path() + ".vary." + f,
                           "is varied by calibration.bulk too (expected each particle-particle "
                           "property in one stage: the draw-down stage runs after the bulk "
                           "stage and would overwrite its value)");
  }
  std::set<std::string> liners;
  // A particle-particle stage may run alone; without one the pairs are the calibration.
  const std::optional<YamlNode> pairs = s.bulk || s.draw_down
                                            ? node.optional("pairs")
                                            : std::optional<YamlNode>(node.required("pairs"));
  for (const auto& item : pairs ? pairs->items(1) : std::vector<YamlNode>{}) {
    s.pairs.push_back(pair(item, s.species));
    if (!liners.insert(s.pairs.back().liner).second)
      throw InputError(
          item.path() + ".liner",
          fmt::format("= '{}' is given twice; one pair per liner", s.pairs.back().liner));
  }
  if (const auto o = node.optional("output")) {
    s.output = o->text();
    if (s.output.empty() || s.output.find('/') != std::string::npos)
      throw InputError(o->path(), fmt::format("= '{}' is not a file name (expected a name "
                                              "without folders, written into -o)",
                                              s.output));
  }
  return s;
}

} // namespace chute::app
