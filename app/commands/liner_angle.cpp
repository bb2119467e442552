#include "app/case_file.h"
#include "app/commands/commands.h"
#include "app/commands/design_input.h"
#include "app/commands/output.h"
#include "app/report/input_tables.h"
#include "app/report/liner_angle_report.h"
#include "app/report/uncertainty_report.h"
#include "core/errors.h"

#include <fmt/format.h>

namespace chute::app {

int run_liner_angle(const CommonOptions& options, SourceMap& source) {
  CaseFile c = read_case_file(options.case_file, source);
  require_material(c);
  if (!c.liner_angle)
    throw InputError("liner_angle", "is missing; chute liner-angle needs the liner_angle section "
                                    "(at least impact_velocity)");
  const design::LinerAngleInput input = liner_angle_input(c, *c.liner_angle);
  // A case is refused for a bad value anywhere in it, also in the sections this command does not
  // use: the design and receiving belt are checked as chute design checks them.
  if (c.design || c.receiving)
    design::validate(design_context(c).input);
  const design::LinerAngleStudy study = design::liner_angle_study(input);
  Report report = liner_angle_report(input, study);
  if (c.uncertainty)
    add_liner_angle_uncertainty(
        report, design::uncertainty::liner_angle_uncertainty(input, study, *c.uncertainty),
        c.material);
  report.html_title = fmt::format("Critical liner angles and self-cleaning: {}", c.name);
  report.inputs = {ore_inputs(c.material), liner_inputs(c.material)};
  report.case_files = source.files();
  emit(report, "liner_angle", options,
       {{"command", "liner-angle"}, {"case_file", options.case_file}, {"case_name", c.name}});
  return 0;
}

} // namespace chute::app
