// Benchmark (not a test): the design under uncertainty (docs/models.md §7.7-7.8, issue 19 item 6).
//  1. 10 000 draws of the full liner-angle study of example 04 (3 ores x 3 liners, every ore over
//     its tested moisture range, fit scatter, a throughput range), on 1 thread and on 2.
//  2. 10 000 draws of the design's constraints: example 08's envelope design, then 10 000
//     judgements of the chosen chute (evaluate_head_chute), on 1 thread and on 2.
// Targets: each under 5 s on one core; 2 threads at least 1.8 times faster.

#include "app/case_file.h"
#include "app/commands/design_input.h"
#include "design/uncertainty/design_uncertainty.h"
#include "design/uncertainty/liner_angle_uncertainty.h"

#include <fmt/format.h>

#include <array>
#include <chrono>
#include <string>

using namespace chute;
using namespace chute::design::uncertainty;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

app::CaseFile read(const std::string& example) {
  app::SourceMap source;
  return app::read_case_file(std::string(CHUTE_SOURCE_DIR) + "/examples/" + example + "/case.yaml",
                             source);
}

void report(const char* what, double one, double two) {
  fmt::print("{}\n  1 thread {:.2f} s ({})   2 threads {:.2f} s   speed-up {:.2f} ({})\n", what,
             one, one < 5.0 ? "target < 5 s met" : "target < 5 s MISSED", two, one / two,
             one / two >= 1.8 ? "target >= 1.8 met" : "target >= 1.8 missed");
}

} // namespace

int main() {
  constexpr std::size_t n = 10000;
  {
    const app::CaseFile c = read("04_critical_liner_angle");
    design::LinerAngleInput input;
    input.material = &c.material;
    input.settings = *c.liner_angle;
    input.installed_angles = c.installed_angles;
    input.residual_mass = c.residual_mass;
    for (const auto& ore : c.material.ores)
      input.characterised.push_back(design::characterise(ore, c.material.liners));
    const design::LinerAngleStudy study = design::liner_angle_study(input);
    UncertaintySettings u;
    u.plan.samples = n;
    u.moisture_content = {{"UCID", Distribution::uniform(0.06, 0.08)},
                          {"LCID", Distribution::triangular(0.08, 0.10, 0.12)},
                          {"Denatured", Distribution::normal(0.11, 0.01, 0.09, 0.13)}};
    u.throughput = Distribution::uniform(5000 / 3.6, 6000 / 3.6);
    std::array<double, 2> t{};
    for (unsigned threads : {1u, 2u}) {
      u.threads = threads;
      const auto t0 = std::chrono::steady_clock::now();
      const LinerAngleUncertainty r = liner_angle_uncertainty(input, study, u);
      t[threads - 1] = seconds_since(t0);
      if (threads == 1)
        fmt::print("liner-angle study: {} ore x liner pairs, {} dimensions\n", r.pairs.size(),
                   r.dimensions);
    }
    report("10 000 draws of the full liner-angle study (example 04)", t[0], t[1]);
  }
  {
    const app::CaseFile c = read("08_design_under_uncertainty");
    const app::DesignContext ctx = app::design_context(c);
    DesignUncertaintyInput ui;
    ui.nominal = ctx.input;
    ui.study_input = &ctx.liner_angle_input;
    ui.study = &ctx.study;
    ui.ore = ctx.ore;
    ui.liner = ctx.liner;
    ui.settings = *c.uncertainty;
    ui.settings.plan.samples = n;
    std::array<double, 2> t{};
    for (unsigned threads : {1u, 2u}) {
      ui.settings.threads = threads;
      const auto t0 = std::chrono::steady_clock::now();
      const DesignUnderUncertainty r = design_under_uncertainty(ui);
      t[threads - 1] = seconds_since(t0);
      if (threads == 1)
        fmt::print("design: {} nodes, {} candidates, P(build-up) {:.3g} %\n", r.nodes.size(),
                   r.candidates.size(), 100 * r.build_up.p);
    }
    report("envelope design + 10 000 judged draws of the design's constraints (example 08)", t[0],
           t[1]);
  }
  return 0;
}
