#include "app/report/material_report.h"

#include "app/report/svg_plot.h"

#include <fmt/format.h>

#include <cctype>
#include <cmath>
#include <numbers>

namespace chute::app {
namespace {

using design::LevelResult;
using design::MaterialResult;
using design::SampleResult;
using units::Dimension;
constexpr auto STD = Provenance::standard;
constexpr auto DER = Provenance::derived;
constexpr auto NF = Provenance::placeholder;
constexpr auto PUB = Provenance::published;
constexpr auto IN = Provenance::measured;

Column label(std::string key, std::string header) {
  return {std::move(key), std::move(header)};
}
Column stress(std::string key, std::string header, Provenance p) {
  return {std::move(key), std::move(header), Dimension::stress, "kPa", p};
}
Column angle(std::string key, std::string header, Provenance p) {
  return {std::move(key), std::move(header), Dimension::angle, "deg", p};
}
Column plain(std::string key, std::string header, Provenance p, int precision = 4) {
  return {std::move(key), std::move(header), std::nullopt, "", p, precision};
}
Column percent(std::string key, std::string header) {
  return {std::move(key), std::move(header), Dimension::fraction, "%", IN, 3};
}

std::string mc_label(double mc) {
  return fmt::format("MC {:.3g} %", 100 * mc);
}

// A file-name-safe form of a user's label.
std::string safe_name(std::string s) {
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '.' && c != '-')
      c = '_';
  return s;
}

std::string file_stem(const std::string& ore, double mc) {
  return safe_name(fmt::format("{}_mc{:.3g}", ore, 100 * mc));
}

// tau(sigma) sampled over [lo, hi].
void sample_locus(const design::YieldLocus& l, double lo, double hi, std::vector<double>& x,
                  std::vector<double>& y) {
  const int n = 80;
  for (int i = 0; i <= n; ++i) {
    const double s = lo + (hi - lo) * i / n;
    if (s <= l.sigma_tension())
      continue;
    x.push_back(s / 1e3);
    y.push_back(l.tau(s) / 1e3);
  }
}

void circle(const design::MohrCircle& c, std::vector<double>& x, std::vector<double>& y) {
  for (int i = 0; i <= 90; ++i) {
    const double a = std::numbers::pi * i / 90;
    x.push_back((c.centre + c.radius * std::cos(a)) / 1e3);
    y.push_back(c.radius * std::sin(a) / 1e3);
  }
}

std::string yield_locus_plot(const std::string& ore, const SampleResult& s,
                             const design::OreSample& in) {
  SvgPlot plot(fmt::format("{} {}: yield loci and Mohr circles", ore, mc_label(s.moisture_content)),
               "normal stress σ [kPa]   (points: tests; dashed: σ_c and σ_1 circles)",
               "shear stress τ [kPa]");
  plot.equal_aspect();
  plot.y_from_zero();
  for (std::size_t k = 0; k < s.levels.size(); ++k) {
    const LevelResult& level = s.levels[k];
    const int c = static_cast<int>(k);
    std::vector<double> x, y;
    if (k < in.shear_tests.size()) {
      for (const auto& p : in.shear_tests[k].points) {
        x.push_back(p.sigma / 1e3);
        y.push_back(p.tau / 1e3);
      }
    }
    x.push_back(level.pre_shear.sigma / 1e3);
    y.push_back(level.pre_shear.tau / 1e3);
    plot.markers("", x, y, c);
    std::vector<double> lx, ly;
    const double lo = std::max(level.locus_for_mohr.sigma_tension(), -level.sigma_1());
    sample_locus(level.locus_for_mohr, lo, level.sigma_1(), lx, ly);
    plot.line(fmt::format("σP {:.3g} kPa ({})", level.pre_shear.sigma / 1e3,
                          // The locus drawn, fitted or given directly (a given one has no fit).
                          level.locus_for_mohr.kind == design::YieldLocus::Kind::warren_spring
                              ? "Warren Spring"
                              : "linear"),
              lx, ly, c);
    std::vector<double> cx, cy, ux, uy;
    circle(level.consolidation.circle, cx, cy);
    plot.line("", cx, cy, c, true);
    circle({level.unconfined.sigma_c / 2, level.unconfined.sigma_c / 2}, ux, uy);
    plot.line("", ux, uy, c, true);
  }
  return plot.render();
}

std::string flow_function_plot(const MaterialResult& r) {
  SvgPlot plot(fmt::format("{}: flow function", r.ore), "major consolidation stress sigma_1 [kPa]",
               "unconfined yield strength sigma_c [kPa]");
  plot.x_from_zero();
  plot.y_from_zero();
  double s1_max = 0;
  for (std::size_t i = 0; i < r.samples.size(); ++i) {
    std::vector<double> x, y;
    for (const auto& level : r.samples[i].levels) {
      x.push_back(level.sigma_1() / 1e3);
      y.push_back(level.unconfined.sigma_c / 1e3);
      s1_max = std::max(s1_max, level.sigma_1() / 1e3);
    }
    plot.line(mc_label(r.samples[i].moisture_content), x, y, static_cast<int>(i));
    plot.markers("", x, y, static_cast<int>(i));
  }
  // Jenike's class boundaries ff_c = 2, 4, 10 as reference lines: grey, each its own dashes.
  int c = plot_colour::conveyor;
  for (const double ff : {2.0, 4.0, 10.0}) {
    plot.line(fmt::format("ff_c = {:g}", ff), {0.0, s1_max}, {0.0, s1_max / ff}, c, true);
    c += 10;
  }
  return plot.render();
}

std::string wall_plot(const MaterialResult& r, const design::Ore& ore,
                      const design::MaterialInput& input) {
  SvgPlot plot(fmt::format("{}: wall yield loci", r.ore), "wall normal stress σ_w [kPa]",
               "wall shear stress τ_w [kPa]");
  plot.x_from_zero();
  plot.y_from_zero();
  for (std::size_t i = 0; i < r.samples.size(); ++i)
    for (std::size_t w = 0; w < r.samples[i].walls.size(); ++w) {
      const auto& wr = r.samples[i].walls[w];
      // The liner's colour; each further moisture content another dash pattern and marker.
      const int c = liner_colour(input, wr.liner) % 10 + 10 * static_cast<int>(i);
      const auto& wd = ore.samples[i].walls[w];
      std::vector<double> x, y;
      double s_max = 0;
      for (const auto& t : wd.tests)
        for (const auto& p : t.points) {
          x.push_back(p.sigma / 1e3);
          y.push_back(p.tau / 1e3);
          s_max = std::max(s_max, p.sigma);
        }
      if (s_max == 0)
        s_max = 10e3;
      const std::string name =
          fmt::format("{} {}", wr.liner, mc_label(r.samples[i].moisture_content));
      plot.markers("", x, y, c);
      plot.line(name, {0.0, s_max / 1e3},
                {wr.pooled.tau_wa / 1e3, (wr.pooled.tau_wa + s_max * wr.pooled.line.slope) / 1e3},
                c);
    }
  return plot.render();
}

} // namespace

int liner_colour(const design::MaterialInput& material, const std::string& liner) {
  for (std::size_t i = 0; i < material.liners.size(); ++i)
    if (material.liners[i].name == liner)
      return plot_colour::liner(i);
  return plot_colour::liner(material.liners.size());
}

std::string Report::to_text() const {
  std::string out;
  for (const auto& t : tables)
    out += t.to_text() + "\n";
  if (!warnings.empty()) {
    out += "Warnings\n";
    for (const auto& w : warnings)
      out += "  - " + w + "\n";
  }
  out += "Provenance: STD standard mechanics, PUB published form, PUB-R published result "
         "re-derived, DER derived by chute (calibrate), NF thesis form not found (placeholder), "
         "INPUT from the case file.\n";
  return out;
}

nlohmann::json Report::to_json() const {
  nlohmann::json j = extra_json;
  for (const auto& t : tables)
    j["tables"][t.key] = {{"title", t.title}, {"rows", t.to_json()}};
  j["warnings"] = warnings;
  return j;
}

Report material_report(const design::MaterialInput& input,
                       const std::vector<MaterialResult>& results) {
  Report rep;
  Table samples{"samples",
                "Ore samples at the reference consolidation sigma_1c",
                {label("ore", "ore"),
                 percent("moisture_content", "MC"),
                 {"bulk_density", "rho_bulk", Dimension::density, "t/m^3", IN},
                 plain("voidage", "eps", STD, 3),
                 stress("reference_consolidation", "sigma_1c", DER),
                 stress("sigma_c", "sigma_c", STD),
                 plain("K_f", "K_f=ff_c", DER),
                 label("flow_class", "class"),
                 stress("sigma_a_lin", "sigma_a(lin)", DER),
                 stress("sigma_IPA", "sigma_IPA", IN),
                 plain("sigma_a_lin_over_IPA", "sigma_a(lin)/sigma_IPA", DER, 3),
                 plain("K_c", "K_c", NF),
                 stress("omega_CED", "Omega_CED [kJ/m^3]", NF)}};
  samples.columns.back().unit = "kJ/m^3";
  samples.columns.back().header = "Omega_CED";
  Table loci{"yield_loci",
             "Instantaneous yield loci per consolidation level",
             {label("ore", "ore"), percent("moisture_content", "MC"), plain("level", "lvl", IN, 2),
              stress("sigma_P", "sigma_P", IN), stress("tau_P", "tau_P", IN), stress("b", "b", STD),
              angle("phi_t", "phi_t", STD), plain("r2_linear", "R2 lin", STD),
              stress("C", "C", PUB), stress("T", "T", PUB), plain("n", "n", PUB, 3),
              plain("n_ci95", "+-n", STD, 2), plain("r2_warren_spring", "R2 WS", STD)}};
  Table mohr{"mohr",
             "Mohr constructions and flow function (on the Warren Spring locus where fitted)",
             {label("ore", "ore"), percent("moisture_content", "MC"), plain("level", "lvl", IN, 2),
              stress("sigma_1", "sigma_1", STD), stress("sigma_2", "sigma_2", STD),
              stress("sigma_c", "sigma_c", STD), angle("delta", "delta", STD),
              plain("ff_c", "ff_c", STD, 3), label("flow_class", "class (Jenike)"),
              label("circle", "circle")}};
  Table adhesion{"adhesion",
                 "Adhesion from the extrapolated IYL",
                 {label("ore", "ore"), percent("moisture_content", "MC"),
                  plain("level", "lvl", IN, 2), stress("sigma_1", "sigma_1", STD),
                  stress("sigma_a_lin", "sigma_a(lin)", DER),
                  stress("sigma_a_par", "sigma_a(par)", DER), stress("sigma_a_ws", "T (WS)", DER)}};
  Table walls{"walls",
              "Wall yield loci per liner (all tests pooled)",
              {label("ore", "ore"), percent("moisture_content", "MC"), label("liner", "liner"),
               angle("phi_w", "phi_w", STD), stress("tau_wa", "tau_wa", STD),
               plain("r2", "R2", STD), stress("k_wa", "dtau_wa/dsigma_1c", STD),
               stress("sigma_wa_extrapolated", "tau_wa/tan phi_w", DER),
               stress("sigma_WA", "sigma_WA", IN), plain("K_a", "K_a", NF),
               stress("omega_AED", "Omega_AED", NF), label("source", "source")}};
  walls.columns[6] = plain("k_wa", "dtau_wa/dsigma_1c", STD, 3);
  walls.columns[10].unit = "kJ/m^3";
  Table trends{"moisture_trends",
               "Trends against moisture content: shape over the samples, and a least-squares "
               "line as a summary only where it describes them (between samples chute "
               "interpolates piecewise, never along the line)",
               {label("ore", "ore"), label("quantity", "quantity"), plain("samples", "N", IN, 2),
                label("shape", "shape"), percent("extreme_moisture_content", "extreme at"),
                plain("slope_per_percent", "slope per % MC", DER),
                plain("intercept", "at MC = 0", DER), plain("r2", "R2", STD),
                label("line", "line")}};

  for (std::size_t o = 0; o < results.size(); ++o) {
    const MaterialResult& r = results[o];
    const design::Ore& ore = input.ores[o];
    for (std::size_t i = 0; i < r.samples.size(); ++i) {
      const SampleResult& s = r.samples[i];
      samples.add_row({r.ore, s.moisture_content, s.bulk_density, cell(s.voidage),
                       r.reference_consolidation, s.sigma_c_ref, s.K_f,
                       std::string(design::name_of(design::classify_flow(s.K_f))),
                       cell(s.sigma_a_lin_ref), cell(s.sigma_IPA), cell(s.sigma_a_lin_over_IPA),
                       s.K_c, cell(s.omega_CED)});
      for (std::size_t k = 0; k < s.levels.size(); ++k) {
        const LevelResult& l = s.levels[k];
        const auto lvl = static_cast<double>(k + 1);
        const auto& ws = l.warren_spring;
        loci.add_row({r.ore, s.moisture_content, lvl, l.pre_shear.sigma, l.pre_shear.tau,
                      l.linear ? Cell(l.linear->b) : Cell(),
                      l.linear ? Cell(l.linear->phi_t) : Cell(),
                      l.linear ? Cell(l.linear->line.r_squared) : Cell(), ws ? Cell(ws->C) : Cell(),
                      ws ? Cell(ws->T) : Cell(), ws ? Cell(ws->n) : Cell(),
                      ws ? Cell(ws->n_ci95) : Cell(), ws ? Cell(ws->r_squared) : Cell()});
        const char* status =
            l.consolidation.status == design::ConsolidationCircle::Status::tangent ? "tangent"
            : l.consolidation.status == design::ConsolidationCircle::Status::end_point
                ? "end point (P above IYL)"
                : "no tangency";
        mohr.add_row({r.ore, s.moisture_content, lvl, l.sigma_1(), l.consolidation.circle.sigma_2(),
                      l.unconfined.sigma_c, cell(l.consolidation.delta), l.ff_c,
                      std::string(design::name_of(l.flow_class)), std::string(status)});
        adhesion.add_row({r.ore, s.moisture_content, lvl, l.sigma_1(), cell(l.sigma_a_lin),
                          cell(l.sigma_a_par), cell(l.sigma_a_ws)});
      }
      for (const auto& w : s.walls)
        walls.add_row({r.ore, s.moisture_content, w.liner, w.pooled.phi_w, w.pooled.tau_wa,
                       w.given ? Cell() : Cell(w.pooled.line.r_squared),
                       w.tau_wa_vs_consolidation ? Cell(w.tau_wa_vs_consolidation->slope) : Cell(),
                       w.pooled.sigma_wa_extrapolated(), cell(w.sigma_WA), w.K_a, cell(w.omega_AED),
                       std::string(w.given ? "given" : fmt::format("{} test(s)", w.tests.size()))});
      for (const auto& warning : s.warnings)
        rep.warnings.push_back(
            fmt::format("{} {}: {}", r.ore, mc_label(s.moisture_content), warning));
      rep.files.emplace_back("yield_loci_" + file_stem(r.ore, s.moisture_content) + ".svg",
                             yield_locus_plot(r.ore, s, ore.samples[i]));
    }
    std::vector<std::string> poor_lines;
    for (const auto& t : r.moisture_trends) {
      // Angles trend in deg per % and stresses in Pa per %, stated in the quantity name.
      const bool is_angle = t.quantity.rfind("phi_w", 0) == 0;
      const bool is_plain = t.quantity == "ff_c";
      const double scale = is_angle ? 180.0 / std::numbers::pi : 1.0;
      const std::string name = t.quantity + (is_angle ? " [deg]" : is_plain ? "" : " [Pa]");
      trends.add_row({r.ore, name, static_cast<double>(t.value.size()),
                      std::string(design::name_of(t.shape)), cell(t.extreme_moisture_content),
                      t.line ? Cell(t.line->slope * scale / 100.0) : Cell(),
                      t.line ? Cell(t.line->intercept * scale) : Cell(),
                      t.line ? Cell(t.line->r_squared) : Cell(),
                      std::string(t.line_adequate ? "fair" : "poor")});
      if (!t.remark.empty())
        poor_lines.push_back(fmt::format("{} ({})", t.quantity, t.remark));
    }
    if (!poor_lines.empty()) {
      std::string list;
      for (std::size_t k = 0; k < poor_lines.size(); ++k)
        list += (k ? "; " : "") + poor_lines[k];
      rep.warnings.push_back(fmt::format("{}: the moisture-trend line is a poor description of "
                                         "{}; chute uses the samples (piecewise between them)",
                                         r.ore, list));
    }
    // The HTML page's headline: the flowability at each moisture content.
    std::string flow;
    for (const auto& sample : r.samples)
      flow += fmt::format("{}{:.3g} at {}", flow.empty() ? "" : ", ", sample.K_f,
                          mc_label(sample.moisture_content));
    rep.summary.push_back(fmt::format("{}: ff_c at sigma_1c = {:.3g} kPa (K_f): {}", r.ore,
                                      r.reference_consolidation / 1e3, flow));
    rep.files.emplace_back("flow_function_" + safe_name(r.ore) + ".svg", flow_function_plot(r));
    if (!walls.rows.empty())
      rep.files.emplace_back("wall_yield_loci_" + safe_name(r.ore) + ".svg",
                             wall_plot(r, ore, input));
  }
  rep.tables = {samples, loci, mohr, adhesion, walls, trends};
  return rep;
}

} // namespace chute::app
