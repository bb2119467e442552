#include "calibration/dem_rigs.h"

#include "core/errors.h"
#include "dem/contact/registry.h"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>

namespace chute::calibration {

namespace {

constexpr double degrees_per_radian = 180.0 / std::numbers::pi;

using dem::Interaction;
using dem::rigs::RigMaterials;

double* interaction_field(Interaction& in, const std::string& name) {
  if (name == "restitution")
    return &in.restitution;
  if (name == "friction")
    return &in.friction;
  if (name == "rolling_friction")
    return &in.rolling_friction;
  if (name == "cohesion_energy_density")
    return &in.cohesion_energy_density;
  if (name == "unloading_stiffness_ratio")
    return &in.unloading_stiffness_ratio;
  if (name == "pull_off_force")
    return &in.pull_off_force;
  if (name == "surface_energy")
    return &in.surface_energy;
  return nullptr;
}

double* material_field(RigMaterials& m, const std::string& field) {
  const std::size_t dot = field.find('.');
  if (dot == std::string::npos)
    return nullptr;
  const std::string group = field.substr(0, dot), name = field.substr(dot + 1);
  if (group == "particle_particle")
    return interaction_field(m.particle_particle, name);
  if (group == "particle_wall")
    return interaction_field(m.particle_wall, name);
  dem::Material* material = group == "particle" ? &m.particle : group == "wall" ? &m.wall : nullptr;
  if (material == nullptr)
    return nullptr;
  if (name == "youngs_modulus")
    return &material->youngs_modulus;
  if (name == "poisson_ratio")
    return &material->poisson_ratio;
  if (name == "density" && group == "particle")
    return &material->density;
  return nullptr;
}

/// Checks the fields once, before any run, naming calibration.rig_fields[j].
void check_fields(const std::vector<std::string>& fields) {
  if (fields.empty())
    throw InputError("calibration.rig_fields", "is empty (expected one rig field per parameter)");
  RigMaterials probe;
  std::set<std::string> seen;
  for (std::size_t j = 0; j < fields.size(); ++j) {
    const std::string key = fmt::format("calibration.rig_fields[{}]", j);
    set_rig_material(probe, fields[j], 0.0, key);
    if (!seen.insert(fields[j]).second)
      throw InputError(key, "= " + fields[j] + " is set by two parameters");
  }
}

template <class Setup>
Setup at_point(const Setup& base, const std::vector<std::string>& fields,
               const std::vector<double>& p, std::size_t replicate) {
  if (p.size() != fields.size())
    throw InternalError(
        fmt::format("rig set: {} parameters for {} fields", p.size(), fields.size()));
  Setup rig = base;
  for (std::size_t j = 0; j < fields.size(); ++j)
    set_rig_material(rig.materials, fields[j], p[j]);
  rig.seed = base.seed + replicate;
  return rig;
}

std::string point_text(const std::vector<std::string>& fields, const std::vector<double>& p) {
  std::string s;
  for (std::size_t j = 0; j < p.size(); ++j)
    s += fmt::format("{}{} = {}", j == 0 ? "" : ", ", fields[j], p[j]);
  return s;
}

std::string describe(const dem::Interaction& in) {
  return fmt::format("e {} mu {} mu_r {} ced {} k2/k1 {} f0 {} dgamma {}", in.restitution,
                     in.friction, in.rolling_friction, in.cohesion_energy_density,
                     in.unloading_stiffness_ratio, in.pull_off_force, in.surface_energy);
}

} // namespace

std::string describe_settings(const RigMaterials& m) {
  std::string s;
  if (dem::moves_liquid(m.model))
    s += fmt::format("; liquid s {} theta {} wall theta {} gamma {} mu_f {} lambda {} {}",
                     m.particle.liquid_content, m.particle.contact_angle, m.wall.contact_angle,
                     m.liquid.surface_tension, m.liquid.viscosity, m.liquid.min_separation_ratio,
                     m.liquid.max_separation_ratio);
  if (m.model.normal == dem::NormalModel::eepa)
    s += fmt::format("; eepa n {} x {}", m.eepa.overlap, m.eepa.adhesion);
  const dem::ContactOptions defaults;
  if (m.options.limit_force != defaults.limit_force ||
      m.options.tangential_damping != defaults.tangential_damping ||
      m.options.tangential_reduce != defaults.tangential_reduce)
    s += fmt::format("; options {}{}{}", m.options.limit_force ? 1 : 0,
                     m.options.tangential_damping ? 1 : 0, m.options.tangential_reduce ? 1 : 0);
  return s;
}

/// Every material value and the contact law (the calibrated fields included: the base values
/// they replace do not matter, but listing them all keeps the text one simple rule), then the
/// law's global settings where they act (describe_settings).
std::string describe(const RigMaterials& m) {
  return fmt::format("particle E {} nu {} rho {}; wall E {} nu {}; pp {}; pw {}; law {}/{}/{}",
                     m.particle.youngs_modulus, m.particle.poisson_ratio, m.particle.density,
                     m.wall.youngs_modulus, m.wall.poisson_ratio, describe(m.particle_particle),
                     describe(m.particle_wall), m.model.normal.word, m.model.cohesion.word,
                     m.model.rolling.word) +
         describe_settings(m);
}

const std::vector<std::string>& rig_material_fields() {
  static const std::vector<std::string> fields = [] {
    std::vector<std::string> f = {"particle.youngs_modulus", "particle.poisson_ratio",
                                  "particle.density", "wall.youngs_modulus", "wall.poisson_ratio"};
    for (const char* pair : {"particle_particle", "particle_wall"})
      for (const char* name :
           {"restitution", "friction", "rolling_friction", "cohesion_energy_density",
            "unloading_stiffness_ratio", "pull_off_force", "surface_energy"})
        f.push_back(std::string(pair) + "." + name);
    return f;
  }();
  return fields;
}

double rig_material(const RigMaterials& materials, const std::string& field,
                    const std::string& key) {
  RigMaterials copy = materials;
  const double* value = material_field(copy, field);
  if (value == nullptr)
    set_rig_material(copy, field, 0.0, key); // throws, naming the fields there are
  return *value;
}

void set_rig_material(RigMaterials& materials, const std::string& field, double value,
                      const std::string& key) {
  double* target = material_field(materials, field);
  if (target == nullptr) {
    std::string known;
    for (const std::string& f : rig_material_fields())
      known += (known.empty() ? "" : ", ") + f;
    throw InputError(key,
                     "= " + field + " is not a rig material field (expected one of " + known + ")");
  }
  *target = value;
}

RigSet tilting_coupon_rig_set(const dem::rigs::TiltingCouponSetup& base,
                              const std::vector<std::string>& fields, double start_below,
                              bool censor) {
  check_fields(fields);
  base.validate();
  if (!(std::isfinite(start_below) && start_below >= 0.0))
    throw InputError("calibration.start_below",
                     fmt::format("= {} rad is out of range (expected >= 0)", start_below));
  const auto setup = [base, fields, start_below](const std::vector<double>& p,
                                                 std::size_t replicate) {
    dem::rigs::TiltingCouponSetup rig = at_point(base, fields, p, replicate);
    if (start_below > 0.0) {
      const double coulomb = std::atan(std::min(rig.materials.particle_wall.friction,
                                                rig.materials.particle_wall.rolling_friction));
      rig.start_tilt = std::max(0.0, coulomb - start_below);
    }
    return rig;
  };
  RigSet set;
  set.responses = {"coupon.slip_angle"};
  set.identity = fmt::format(
      "tilting_coupon R {} n {} coupon {} bed {} settle {} start {} below {} step {} dwell {} "
      "max {} v_th {} g {} dt {} seed {}{}; {}",
      base.particle_radius, base.particle_count, base.coupon_half_length, base.bed_half_length,
      base.settle_time, base.start_tilt, start_below, base.tilt_step, base.dwell, base.max_tilt,
      base.slip_speed, base.gravity, base.rayleigh_fraction, base.seed, censor ? " censored" : "",
      describe(base.materials));
  set.check = [setup](const std::vector<double>& p) { setup(p, 0).validate(); };
  set.evaluate = [setup, fields, censor, max_tilt = base.max_tilt](const std::vector<double>& p,
                                                                   std::size_t replicate) {
    const dem::rigs::TiltingCouponResult r = dem::rigs::run_tilting_coupon(setup(p, replicate));
    if (!r.slipped && censor)
      return std::vector<double>{max_tilt * degrees_per_radian};
    if (!r.slipped)
      throw Error(fmt::format("tilting coupon: the bed did not slip by max_tilt at {} "
                              "(replicate {}): narrow the box or raise max_tilt",
                              point_text(fields, p), replicate));
    return std::vector<double>{r.slip_angle * degrees_per_radian};
  };
  return set;
}

RigSet residual_mass_rig_set(const dem::rigs::ResidualMassSetup& base,
                             const std::vector<std::string>& fields) {
  check_fields(fields);
  base.validate();
  if (base.plate_angles.empty())
    throw InputError("residual_mass.plate_angles", "is empty (expected at least one angle)");
  RigSet set;
  for (const double beta : base.plate_angles)
    set.responses.push_back(
        fmt::format("residual_mass.retained_per_area[{:g}deg]", beta * degrees_per_radian));
  std::string angles;
  for (const double beta : base.plate_angles)
    angles += fmt::format(" {}", beta);
  set.identity = fmt::format(
      "residual_mass R {} plate {} drop {} stream {} speed {} rate {} time {} drain {} rest {} g "
      "{} dt {} seed {} angles{}; {}",
      base.particle_radius, base.plate_half_length, base.drop_height, base.stream_half_width,
      base.stream_speed, base.mass_flow_rate, base.stream_time, base.drain_time, base.rest_speed,
      base.gravity, base.rayleigh_fraction, base.seed, angles, describe(base.materials));
  set.check = [base, fields](const std::vector<double>& p) {
    at_point(base, fields, p, 0).validate();
  };
  set.evaluate = [base, fields](const std::vector<double>& p, std::size_t replicate) {
    const dem::rigs::ResidualMassResult r =
        dem::rigs::run_residual_mass(at_point(base, fields, p, replicate));
    std::vector<double> y;
    for (const dem::rigs::ResidualMassPoint& point : r.points)
      y.push_back(point.retained_mass_per_area);
    return y;
  };
  return set;
}

std::string wall_shear_response(double sigma) {
  return fmt::format("wall_shear.secant_angle[{:g}kPa]", sigma / 1e3);
}

std::string wall_shear_identity(const dem::rigs::WallShearSetup& rig) {
  std::string stresses;
  for (const double sigma : rig.normal_stresses)
    stresses += fmt::format(" {}", sigma);
  return fmt::format(
      "wall_shear R {} n {} frame {} stresses{} speed {} settle {} transient {} measure {} dt {} "
      "seed {}; {}",
      rig.particle_radius, rig.particle_count, rig.frame_half_length, stresses, rig.shear_speed,
      rig.settle_time, rig.transient_time, rig.measure_time, rig.rayleigh_fraction, rig.seed,
      describe(rig.materials));
}

RigSet wall_shear_rig_set(const dem::rigs::WallShearSetup& base,
                          const std::vector<std::string>& fields) {
  check_fields(fields);
  base.validate();
  RigSet set;
  for (const double sigma : base.normal_stresses)
    set.responses.push_back(wall_shear_response(sigma));
  set.identity = wall_shear_identity(base);
  set.check = [base, fields](const std::vector<double>& p) {
    at_point(base, fields, p, 0).validate();
  };
  set.evaluate = [base, fields](const std::vector<double>& p, std::size_t replicate) {
    const dem::rigs::WallShearResult r =
        dem::rigs::run_wall_shear(at_point(base, fields, p, replicate));
    std::vector<double> y;
    for (const dem::rigs::WallShearPoint& point : r.points)
      y.push_back(point.secant_angle * degrees_per_radian);
    return y;
  };
  return set;
}

std::string sliding_layer_response(double sigma) {
  return fmt::format("sliding_layer.secant_angle[{:g}kPa]", sigma / 1e3);
}

RigSet sliding_layer_rig_set(const dem::rigs::SlidingLayerSetup& base,
                             const std::vector<double>& stresses, const std::vector<double>& slopes,
                             const std::vector<std::string>& fields) {
  check_fields(fields);
  if (stresses.empty() || slopes.size() != stresses.size())
    throw InputError("sliding_layer.slopes",
                     fmt::format("holds {} slopes for {} stresses (expected one per stress, at "
                                 "least one)",
                                 slopes.size(), stresses.size()));
  const auto setup = [base, stresses, slopes, fields](const std::vector<double>& p,
                                                      std::size_t replicate, std::size_t k) {
    dem::rigs::SlidingLayerSetup rig = at_point(base, fields, p, replicate);
    rig.normal_stress = stresses[k];
    rig.slope = slopes[k];
    return rig;
  };
  RigSet set;
  std::string loads;
  for (std::size_t k = 0; k < stresses.size(); ++k) {
    dem::rigs::SlidingLayerSetup loaded = base;
    loaded.normal_stress = stresses[k];
    loaded.slope = slopes[k];
    loaded.validate();
    set.responses.push_back(sliding_layer_response(stresses[k]));
    loads += fmt::format(" {}@{}", stresses[k], slopes[k]);
  }
  set.identity = fmt::format(
      "sliding_layer R {} n {} box {} {} loads{} settle {} run {} sample {} window {} dt {} seed "
      "{}; {}",
      base.particle_radius, base.particle_count, base.box_length, base.box_width, loads,
      base.settle_time, base.run_time, base.sample_interval, base.window, base.rayleigh_fraction,
      base.seed, describe(base.materials));
  set.check = [setup, n = stresses.size()](const std::vector<double>& p) {
    for (std::size_t k = 0; k < n; ++k)
      setup(p, 0, k).validate();
  };
  set.evaluate = [setup, n = stresses.size()](const std::vector<double>& p, std::size_t replicate) {
    std::vector<double> y;
    for (std::size_t k = 0; k < n; ++k) {
      const dem::rigs::SlidingLayerSetup rig = setup(p, replicate, k);
      const dem::rigs::SlidingLayerResult r = dem::rigs::run_sliding_layer(rig);
      y.push_back(std::atan(dem::rigs::sliding_wall_friction(r, rig.slope)) * degrees_per_radian);
    }
    return y;
  };
  return set;
}

std::string shear_cell_response(double sigma) {
  return fmt::format("shear_cell.secant_angle[{:g}kPa]", sigma / 1e3);
}

RigSet shear_cell_rig_set(const dem::rigs::ShearCellSetup& base,
                          const std::vector<std::string>& fields) {
  check_fields(fields);
  base.validate();
  RigSet set;
  set.responses.emplace_back(shear_cell_pre_shear_response);
  std::string stresses;
  for (const double sigma : base.shear_stresses) {
    set.responses.push_back(shear_cell_response(sigma));
    stresses += fmt::format(" {}", sigma);
  }
  set.responses.emplace_back(shear_cell_bulk_density_response);
  set.identity = fmt::format(
      "shear_cell R {} n {} radii {} {} pre {} stresses{} speed {} fill {} consolidate {} "
      "pre_shear {} {} window {} relax {} shear {} smoothing {} lid {} {} dt {} seed {}; {}",
      base.particle_radius, base.particle_count, base.inner_radius, base.outer_radius,
      base.pre_shear_stress, stresses, base.shear_speed, base.fill_time, base.consolidation_time,
      base.first_pre_shear_time, base.pre_shear_time, base.pre_shear_window, base.relax_time,
      base.shear_time, base.smoothing_time, base.lid_mass_ratio, base.lid_damping_time,
      base.rayleigh_fraction, base.seed, describe(base.materials));
  // Only the new preparation adds a word, so that caches of the cohesive one stay valid.
  if (base.cohesionless_preparation)
    set.identity += "; prepared cohesionless";
  set.check = [base, fields](const std::vector<double>& p) {
    at_point(base, fields, p, 0).validate();
  };
  set.evaluate = [base, fields](const std::vector<double>& p, std::size_t replicate) {
    const dem::rigs::ShearCellResult r =
        dem::rigs::run_shear_cell(at_point(base, fields, p, replicate));
    const auto secant = [](const dem::rigs::ShearCellPoint& point) {
      return std::atan2(point.shear_stress, point.normal_stress) * degrees_per_radian;
    };
    std::vector<double> y{secant(r.pre_shear)};
    for (const dem::rigs::ShearCellPoint& point : r.shear_points)
      y.push_back(secant(point));
    y.push_back(r.bulk_density);
    return y;
  };
  return set;
}

RigSet angle_of_repose_rig_set(const dem::rigs::AngleOfReposeSetup& base,
                               const std::vector<std::string>& fields) {
  check_fields(fields);
  base.validate();
  RigSet set;
  set.responses = {"repose.angle"};
  set.identity = fmt::format(
      "angle_of_repose R {} n {} cylinder {} base {} segments {} settle {} lift {} rest {} "
      "rest_speed {} g {} dt {} seed {}; {}",
      base.particle_radius, base.particle_count, base.cylinder_radius, base.base_radius,
      base.segments, base.settle_time, base.lift_speed, base.rest_time, base.rest_speed,
      base.gravity, base.rayleigh_fraction, base.seed, describe(base.materials));
  set.check = [base, fields](const std::vector<double>& p) {
    at_point(base, fields, p, 0).validate();
  };
  set.evaluate = [base, fields](const std::vector<double>& p, std::size_t replicate) {
    const dem::rigs::AngleOfReposeResult r =
        dem::rigs::run_angle_of_repose(at_point(base, fields, p, replicate));
    if (r.profile.fitted_bins < 2)
      throw Error(fmt::format("angle of repose: no heap slope to fit at {} (replicate {})",
                              point_text(fields, p), replicate));
    return std::vector<double>{r.repose_angle * degrees_per_radian};
  };
  return set;
}

RigSet slot_discharge_rig_set(const dem::rigs::SlotDischargeSetup& base,
                              const std::vector<std::string>& fields, bool censor) {
  check_fields(fields);
  base.validate();
  RigSet set;
  set.responses = {slot_discharge_mass_flow_response, slot_discharge_drained_angle_response,
                   slot_discharge_bulk_density_response};
  set.identity = fmt::format(
      "slot_discharge R {} n {} box {} {} slot {} settle {} {} discharge {} start {} stop {} "
      "window {} {} sample {} g {} dt {} seed {}{}; {}",
      base.particle_radius, base.particle_count, base.box_width, base.box_depth, base.slot_width,
      base.settle_time, base.settle_speed, base.discharge_time, base.flow_start_time,
      base.stop_time, base.window_from, base.window_to, base.sample_interval, base.gravity,
      base.rayleigh_fraction, base.seed, censor ? " censored" : "", describe(base.materials));
  set.check = [base, fields](const std::vector<double>& p) {
    at_point(base, fields, p, 0).validate();
  };
  set.evaluate = [base, fields, censor](const std::vector<double>& p, std::size_t replicate) {
    const dem::rigs::SlotDischargeResult r =
        dem::rigs::run_slot_discharge(at_point(base, fields, p, replicate));
    if (r.arched && censor)
      return std::vector<double>{0.0, 90.0, r.bulk_density};
    if (r.arched)
      throw Error(fmt::format("slot discharge: the pack arched over the slot at {} (replicate "
                              "{}; {:.3g} of {:.3g} kg out): narrow the box, widen the slot or "
                              "censor the point",
                              point_text(fields, p), replicate, r.discharged_mass, r.fill_mass));
    if (!(r.window_end > r.window_start))
      throw Error(fmt::format("slot discharge: no steady window at {} (replicate {}): fewer than "
                              "8 samples between window_from and window_to of the mass out "
                              "(lower sample_interval)",
                              point_text(fields, p), replicate));
    return std::vector<double>{r.mass_flow, r.drained_angle * degrees_per_radian, r.bulk_density};
  };
  return set;
}

RigSet combined_rig_set(const std::vector<RigSet>& sets) {
  RigSet all;
  std::set<std::string> seen;
  for (const RigSet& s : sets)
    for (const std::string& r : s.responses) {
      if (!seen.insert(r).second)
        throw InputError("calibration.responses", "= " + r + " is reported by two rigs");
      all.responses.push_back(r);
    }
  for (const RigSet& s : sets)
    all.identity += (all.identity.empty() ? "" : " | ") + s.identity;
  all.check = [sets](const std::vector<double>& p) {
    for (const RigSet& s : sets)
      if (s.check)
        s.check(p);
  };
  all.evaluate = [sets](const std::vector<double>& p, std::size_t replicate) {
    std::vector<double> y;
    for (const RigSet& s : sets) {
      const std::vector<double> part = s.evaluate(p, replicate);
      y.insert(y.end(), part.begin(), part.end());
    }
    return y;
  };
  return all;
}

RigSet with_after_run(RigSet rigs, const std::function<void()>& after_run) {
  if (after_run)
    rigs.evaluate = [run = rigs.evaluate, after_run](const std::vector<double>& p,
                                                     std::size_t replicate) {
      std::vector<double> y = run(p, replicate);
      after_run();
      return y;
    };
  return rigs;
}

dem::rigs::RigMaterials solved_materials(dem::rigs::RigMaterials materials,
                                         const std::vector<std::string>& fields,
                                         const std::vector<double>& values) {
  CHUTE_REQUIRE(fields.size() == values.size(), "a value for every rig field");
  for (std::size_t j = 0; j < fields.size(); ++j)
    set_rig_material(materials, fields[j], values[j]);
  return materials;
}

} // namespace chute::calibration
