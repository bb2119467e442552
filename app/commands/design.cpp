#include "app/case_file.h"
#include "app/commands/commands.h"
#include "app/commands/design_input.h"
#include "app/commands/output.h"
#include "app/report/design_report.h"
#include "app/report/html_page.h"
#include "app/report/input_tables.h"
#include "app/report/uncertainty_report.h"
#include "design/uncertainty/design_uncertainty.h"

#include <fmt/format.h>

namespace chute::app {

int run_design(const CommonOptions& options, SourceMap& source) {
  const CaseFile c = read_case_file(options.case_file, source);
  require_material(c);
  DesignContext ctx = design_context(c);
  design::HeadChuteDesign d;
  Report extra;
  bool envelope_holds = true;
  if (c.uncertainty) {
    // The envelope design (docs/models.md §7.8) replaces the design at one sample.
    design::uncertainty::DesignUncertaintyInput ui;
    ui.nominal = ctx.input;
    ui.stream_density = c.design->stream_density;
    ui.study_input = &ctx.liner_angle_input;
    ui.study = &ctx.study;
    ui.ore = ctx.ore;
    ui.liner = ctx.liner;
    ui.settings = *c.uncertainty;
    const auto u = design::uncertainty::design_under_uncertainty(ui);
    extra = design_uncertainty_report(u, *c.uncertainty);
    envelope_holds =
        u.outcome == design::uncertainty::DesignUnderUncertainty::Outcome::holds_everywhere;
    if (u.outcome != design::uncertainty::DesignUnderUncertainty::Outcome::no_design) {
      d = u.candidates[u.chosen].design;
      ctx.input = u.chosen_input;
      ctx.liner_row = u.chosen_row;
      ctx.moisture_content = u.chosen_row.moisture_content;
      const auto& at = u.candidates[u.chosen].designed_at;
      ctx.notes.push_back(fmt::format(
          "the envelope design: designed at MC {:.4g} %, {:.4g} t/h, belt {:.3g} m/s (the tables "
          "above are at that node) and judged at {} nodes of the moisture and operating ranges",
          100 * at.moisture_content, 3.6 * at.throughput, at.belt_speed, u.nodes.size()));
    } else {
      d = design::design_head_chute(ctx.input);
    }
  } else {
    d = design::design_head_chute(ctx.input);
  }
  std::optional<design::RockBoxDesign> box;
  if (d.envelopes.centroid)
    box = design::design_rock_box(ctx.rock_box, *d.envelopes.centroid);
  Report report =
      design_report(ctx, d, box, extra, {c.name, options.case_file, options.version, utc_now()});
  report.inputs = {conveyor_inputs(ctx), ore_inputs(c.material), liner_inputs(c.material)};
  report.case_files = source.files();
  emit(report, "design", options,
       {{"command", "design"}, {"case_file", options.case_file}, {"case_name", c.name}});
  // No design that meets every constraint (over the whole envelope, under uncertainty), or no
  // discharge: the physics has no answer (exit 3), and the report above says which constraint
  // fails and by how much.
  return d.status == design::HeadChuteDesign::Status::designed && envelope_holds ? 0 : 3;
}

int run_trajectory(const CommonOptions& options, SourceMap& source) {
  const CaseFile c = read_case_file(options.case_file, source);
  require_material(c);
  const DesignContext ctx = design_context(c);
  design::validate(ctx.input); // the hood, spoon and receiving belt too, though not used here
  const design::PulleyDischarge dis =
      design::head_pulley_discharge(ctx.input.load, ctx.input.pulley, ctx.input.g);
  design::TrajectoryOptions topt;
  topt.g = ctx.input.g;
  topt.t_max = 3.0;
  topt.output_interval = 0.01;
  const design::StreamTrajectories env =
      design::stream_trajectories(dis, ctx.input.drag, std::nullopt, topt, ctx.input.rho_s);
  Report report = trajectory_report(ctx, dis, env);
  report.inputs = {conveyor_inputs(ctx), ore_inputs(c.material)};
  report.case_files = source.files();
  emit(report, "trajectory", options,
       {{"command", "trajectory"}, {"case_file", options.case_file}, {"case_name", c.name}});
  return env.centroid ? 0 : 3;
}

} // namespace chute::app
