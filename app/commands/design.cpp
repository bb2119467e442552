#include "app/case_file.h"
#include "app/commands/commands.h"
#include "app/commands/design_input.h"
#include "app/commands/output.h"
#include "app/report/design_report.h"

namespace chute::app {

int run_design(const CommonOptions& options, SourceMap& source) {
  const CaseFile c = read_case_file(options.case_file, source);
  require_material(c);
  const DesignContext ctx = design_context(c);
  const design::HeadChuteDesign d = design::design_head_chute(ctx.input);
  std::optional<design::RockBoxDesign> box;
  if (d.envelopes.centroid)
    box = design::design_rock_box(ctx.rock_box, *d.envelopes.centroid);
  const Report report = design_report(ctx, d, box);
  emit(report, "design", options,
       {{"command", "design"}, {"case_file", options.case_file}, {"case_name", c.name}});
  // No design that meets every constraint, or no discharge: the physics has no answer (exit 3),
  // and the report above says which constraint fails and by how much.
  return d.status == design::HeadChuteDesign::Status::designed ? 0 : 3;
}

int run_trajectory(const CommonOptions& options, SourceMap& source) {
  const CaseFile c = read_case_file(options.case_file, source);
  require_material(c);
  const DesignContext ctx = design_context(c);
  const design::PulleyDischarge dis =
      design::head_pulley_discharge(ctx.input.load, ctx.input.pulley, ctx.input.g);
  design::TrajectoryOptions topt;
  topt.g = ctx.input.g;
  topt.t_max = 3.0;
  topt.output_interval = 0.01;
  const design::StreamTrajectories env =
      design::stream_trajectories(dis, ctx.input.drag, std::nullopt, topt, ctx.input.rho_s);
  const Report report = trajectory_report(ctx, dis, env);
  emit(report, "trajectory", options,
       {{"command", "trajectory"}, {"case_file", options.case_file}, {"case_name", c.name}});
  return env.centroid ? 0 : 3;
}

} // namespace chute::app
