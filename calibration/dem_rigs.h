#pragma once
// The DEM rigs (dem/rigs/) as calibration rig sets (docs/calibration.md §5.6): each calibration
// parameter sets one field of the rig's materials (`particle_wall.friction`, ...), the rig runs at
// the point, and its measurement is the response. The case-file key of a parameter
// (`interactions[ore,liner].friction`) is mapped to a rig field by the caller, which knows which
// case materials the rig's two species stand for.

#include "calibration/calibration.h"

#include "dem/rigs/angle_of_repose.h"
#include "dem/rigs/residual_mass.h"
#include "dem/rigs/rig_common.h"
#include "dem/rigs/shear_cell.h"
#include "dem/rigs/sliding_layer.h"
#include "dem/rigs/slot_discharge.h"
#include "dem/rigs/tilting_coupon.h"
#include "dem/rigs/wall_shear.h"

#include <functional>
#include <string>
#include <vector>

namespace chute::calibration {

/// The RigMaterials fields a parameter can set: particle.{youngs_modulus, poisson_ratio,
/// density}, wall.{youngs_modulus, poisson_ratio}, and particle_particle.<f> and
/// particle_wall.<f> for f in {restitution, friction, rolling_friction, cohesion_energy_density,
/// unloading_stiffness_ratio, pull_off_force, surface_energy}.
const std::vector<std::string>& rig_material_fields();

/// Sets `field` of `materials` to `value`; InputError naming `key` for a field not in
/// rig_material_fields() (the value itself is checked by the rig's validate).
void set_rig_material(dem::rigs::RigMaterials& materials, const std::string& field, double value,
                      const std::string& key = "calibration.rig_fields");

/// The value of `field` in `materials` (a field of rig_material_fields(); InputError naming
/// `key` otherwise).
double rig_material(const dem::rigs::RigMaterials& materials, const std::string& field,
                    const std::string& key = "calibration.rig_fields");

/// Every material value and the contact law as one line of text: the part of a rig's identity
/// (its run cache's header) the materials fix.
std::string describe(const dem::rigs::RigMaterials& m);
/// The law's global settings where they act, as "; liquid ...", "; eepa ...", "; options ..."
/// (empty for a dry law at LIGGGHTS' default switches, so a cache written before they were listed
/// still matches such a case): the liquid bridge and the species' liquid for a law that moves
/// liquid, EEPA's exponents, the model switches when not the defaults.
std::string describe_settings(const dem::rigs::RigMaterials& m);

/// `rigs` whose every evaluation then calls `after_run` (a progress line); unchanged when it is
/// empty.
RigSet with_after_run(RigSet rigs, const std::function<void()>& after_run);

/// `materials` with each rig field of `fields` set to the value of the same index in `values`
/// (the inverse's parameters).
dem::rigs::RigMaterials solved_materials(dem::rigs::RigMaterials materials,
                                         const std::vector<std::string>& fields,
                                         const std::vector<double>& values);

/// The tilting coupon (§2): one response, `coupon.slip_angle` [deg]. fields[j] is the field the
/// plan's parameter j sets. Replicate r runs with seed base.seed + r. When start_below > 0 the
/// tilt starts that far below the Coulomb angle atan(min(μ_pw, μ_r,pw)) of each point (a
/// laboratory tilts quickly to near the expected angle) instead of at base.start_tilt [rad].
/// A point at which the bed does not slip by max_tilt throws chute::Error naming the point.
/// With `censor` a point that does not slip returns max_tilt (a lower bound on its slip angle:
/// the ore sticks at any angle the rig can tilt to) instead of throwing.
RigSet tilting_coupon_rig_set(const dem::rigs::TiltingCouponSetup& base,
                              const std::vector<std::string>& fields, double start_below = 0.0,
                              bool censor = false);

/// The residual-mass plate (§3): one response per plate angle β of base.plate_angles,
/// `residual_mass.retained_per_area[<β in deg>]` [kg/m²]. Seeds as for the coupon.
RigSet residual_mass_rig_set(const dem::rigs::ResidualMassSetup& base,
                             const std::vector<std::string>& fields);

/// The angle of repose (§4): one response, `repose.angle` [deg]. Seeds as for the coupon.
RigSet angle_of_repose_rig_set(const dem::rigs::AngleOfReposeSetup& base,
                               const std::vector<std::string>& fields);

/// The slot discharge / draw-down test (§4a): three responses from one run,
/// `slot_discharge.mass_flow` W [kg/s] over the steady window, `slot_discharge.drained_angle`
/// ε_D [deg] and `slot_discharge.bulk_density` ρ_b of the settled fill [kg/m³] (which turns W
/// into Beverloo's size-free coefficient, calibration/draw_down_stage.h). Seeds as for the
/// coupon. A point whose pack arches over the slot (at once or after
/// some flow) throws chute::Error naming the point; with `censor` it returns W = 0 and ε_D = 90°
/// instead, with the fill's ρ_b (no flow, and the material stands at the slot's edge: the upper
/// bound of the angle), so that a box reaching into arching ground still runs. A flowing point with
/// no steady window (under 8 samples in it) or whose flanks give no slope to fit throws in either
/// case.
RigSet slot_discharge_rig_set(const dem::rigs::SlotDischargeSetup& base,
                              const std::vector<std::string>& fields, bool censor = false);
inline const char* const slot_discharge_mass_flow_response = "slot_discharge.mass_flow";
inline const char* const slot_discharge_drained_angle_response = "slot_discharge.drained_angle";
inline const char* const slot_discharge_bulk_density_response = "slot_discharge.bulk_density";

/// The wall shear test (§2a): one response per normal stress σ of base.normal_stresses,
/// `wall_shear.secant_angle[<σ in kPa>kPa]` = atan(τ_w / σ_w) [deg], all from one run. Seeds as
/// for the coupon.
RigSet wall_shear_rig_set(const dem::rigs::WallShearSetup& base,
                          const std::vector<std::string>& fields);

/// One line that fixes a wall shear test's result: every rig field and both materials.
std::string wall_shear_identity(const dem::rigs::WallShearSetup& rig);

/// The response name wall_shear_rig_set gives the stress σ [Pa].
std::string wall_shear_response(double sigma);

/// The sliding layer (§2c) at several normal stresses, one run each: stresses[k] on its own
/// slope slopes[k] [rad] (steep enough for the layer to slide), one response per stress,
/// `sliding_layer.secant_angle[<p in kPa>kPa]` = atan(τ/p) [deg] with τ/p from
/// sliding_wall_friction (a layer that holds gives its slope: a lower bound). Seeds as for the
/// coupon. InputError naming "sliding_layer.slopes" when the two lists differ in length.
RigSet sliding_layer_rig_set(const dem::rigs::SlidingLayerSetup& base,
                             const std::vector<double>& stresses, const std::vector<double>& slopes,
                             const std::vector<std::string>& fields);

/// The response name sliding_layer_rig_set gives the stress p [Pa].
std::string sliding_layer_response(double sigma);

/// The shear cell (§2b): the particle-particle parameters' rig. Responses, all from one run:
/// `shear_cell.pre_shear_angle` = atan(τ_P / σ_P), then one per stress σ of
/// base.shear_stresses, `shear_cell.secant_angle[<σ in kPa>kPa]` = atan(τ_sh / σ_sh) [deg] (the
/// IYL point as the angle of its secant through the origin), then `shear_cell.bulk_density`
/// [kg/m³]. Seeds as for the coupon.
RigSet shear_cell_rig_set(const dem::rigs::ShearCellSetup& base,
                          const std::vector<std::string>& fields);

/// The response names shear_cell_rig_set gives the shear stress σ [Pa], the pre-shear and the
/// bulk density.
std::string shear_cell_response(double sigma);
inline const char* const shear_cell_pre_shear_response = "shear_cell.pre_shear_angle";
inline const char* const shear_cell_bulk_density_response = "shear_cell.bulk_density";

/// Several rig sets run at the same parameter point: their responses concatenated (names must
/// differ), their checks all applied.
RigSet combined_rig_set(const std::vector<RigSet>& sets);

} // namespace chute::calibration
