// The HTML report (app/report/html_page.h, app/commands/output.h) and the plots' layout
// (app/report/svg_plot.h): tables are real tables with units and provenance, every picture is
// embedded, and no text of a plot leaves its picture.

#include "tests/app/svg_text.h"

#include "app/commands/output.h"
#include "app/report/html_page.h"
#include "app/report/material_report.h"
#include "app/report/quantity_table.h"
#include "app/report/svg_plot.h"
#include "app/report/uncertainty_report.h"

#include <doctest/doctest.h>
#include <fmt/format.h>

#include <algorithm>
#include <cstddef>
#include <limits>
#include <regex>
#include <set>
#include <string>
#include <utility>
#include <vector>

using namespace chute::app;
using namespace chute::app::svg_test;
using chute::Provenance;
using chute::units::Dimension;

namespace {

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1))
    ++n;
  return n;
}

const std::string long_words =
    "a legend entry far longer than any legend column should be, with several words in it";

} // namespace

TEST_SUITE("app.report") {
  TEST_CASE("text widths follow the documented 0.62 em (0.68 em bold) per character") {
    // Hand: 3 characters x 0.62 x 10 px = 18.6 px; bold 3 x 0.68 x 10 = 20.4 px.
    CHECK(text_width("abc", 10.0) == doctest::Approx(18.6));
    CHECK(text_width("abc", 10.0, true) == doctest::Approx(20.4));
    // UTF-8: "σ_w" is three characters (σ takes two bytes).
    CHECK(text_width("σ_w", 12.0) == doctest::Approx(3 * 0.62 * 12));
  }

  TEST_CASE("no text of a plot leaves its picture, however long the labels") {
    SvgPlot p("A plot title that runs far wider than the picture it heads, so that it must wrap "
              "onto a second or third line to stay inside",
              "an x-axis label that is longer than the plot is wide and has to wrap onto more "
              "lines than one, like this one",
              "a y-axis label far taller than the plot, which must wrap into several rotated "
              "lines to stay inside the picture's height");
    std::vector<double> x{-12345.6, 0.0, 98765.4}, y{-0.000123, 0.5, 123456.0};
    for (int k = 0; k < 25; ++k)
      p.line(k % 3 == 0 ? long_words : fmt::format("series {}", k), x, y, k, k % 2 == 1);
    p.markers("Supercalifragilisticexpialidocious-and-a-hyphenated-word-no-column-can-hold", x, y,
              3);
    // Notes at the corners and beyond the data: moved into the frame.
    p.note(98765.4, 123456.0, "a note at the top-right corner that is long");
    p.note(-12345.6, -0.000123, "a note at the bottom-left corner");
    p.note(1e9, -1e9, "a note far outside the data");
    p.note(98765.4, 123456.0, "a second note on the first one");
    const std::string svg = p.render();
    check_inside(svg);
    // The over-long word was cut with an ellipsis (the last resort), the long entry wrapped.
    CHECK(svg.find("…") != std::string::npos);
    CHECK(svg.find(">a legend entry far longer") != std::string::npos);
    CHECK(svg.find(long_words) == std::string::npos);

    // The notes sit inside the plot frame and do not overprint one another.
    const std::regex frame("<rect x=\"([0-9.]+)\" y=\"([0-9.]+)\" width=\"([0-9.]+)\" "
                           "height=\"([0-9.]+)\" fill=\"none\"");
    std::smatch f;
    REQUIRE(std::regex_search(svg, f, frame));
    const double fx = std::stod(f[1].str()), fy = std::stod(f[2].str());
    const double fw = std::stod(f[3].str()), fh = std::stod(f[4].str());
    // The legend column took its room without squeezing the plot below its least width.
    CHECK(fw >= 320.0);
    CHECK(fh >= 200.0);
    std::vector<TextBox> notes;
    for (const auto& b : text_boxes(svg))
      if (b.text.find("note") != std::string::npos)
        notes.push_back(b);
    REQUIRE(notes.size() == 4);
    for (std::size_t i = 0; i < notes.size(); ++i) {
      CHECK(notes[i].x0 >= fx);
      CHECK(notes[i].x1 <= fx + fw);
      CHECK(notes[i].y0 >= fy);
      CHECK(notes[i].y1 <= fy + fh);
      for (std::size_t j = 0; j < i; ++j) {
        const bool apart = notes[i].x1 <= notes[j].x0 || notes[j].x1 <= notes[i].x0 ||
                           notes[i].y1 <= notes[j].y0 || notes[j].y1 <= notes[i].y0;
        CHECK_MESSAGE(apart, notes[i].text << " overprints " << notes[j].text);
      }
    }
  }

  TEST_CASE("a plain plot keeps its requested size and its text inside") {
    SvgPlot p("title", "x [m]", "y [m]");
    p.line("locus", {0, 1, 2}, {0, 1, 4}, 0);
    const std::string svg = p.render(760, 500);
    CHECK(svg_size(svg) == std::pair<double, double>{760.0, 500.0});
    check_inside(svg);
    // Asked for less room than its legend and least plot size need: the picture grows.
    SvgPlot q("title", "x [m]", "y [m]");
    q.line(long_words, {0, 1, 2}, {0, 1, 4}, 0);
    const std::string small = q.render(300, 150);
    CHECK(svg_size(small).first > 300.0);
    CHECK(svg_size(small).second > 150.0);
    check_inside(small);
  }

  TEST_CASE("tornado charts keep their long input names and title inside") {
    const std::string svg = tornado_svg(
        "A tornado chart title long enough to be wider than the bars and their label column",
        "median running critical angle [deg]",
        {{"internal friction tan phi_t (fit scatter), with a long name", 30.0, 40.0},
         {"moisture content", 32.0, 36.0}},
        35.0);
    check_inside(svg);
  }

  TEST_CASE("40 series stay distinct: colour x dash pattern, colour x marker shape") {
    SvgPlot lines("lines", "x", "y"), points("points", "x", "y");
    for (int k = 0; k < 40; ++k) {
      lines.line(fmt::format("l{}", k), {0.0, 1.0}, {0.0, 1.0 + k}, k);
      points.markers(fmt::format("m{}", k), {0.5}, {0.5 + k}, k);
    }
    std::set<std::pair<std::string, std::string>> styles;
    const std::string a = lines.render();
    const std::regex poly("<polyline[^>]*stroke=\"(#[0-9a-f]+)\"[^>]*?(?:stroke-dasharray=\"([^\"]"
                          "*)\")?/>");
    for (auto it = std::sregex_iterator(a.begin(), a.end(), poly); it != std::sregex_iterator();
         ++it)
      styles.insert({(*it)[1].str(), (*it)[2].str()});
    CHECK(styles.size() == 40);
    // Markers: the legend draws one of each; its element name and fill identify the style.
    std::set<std::pair<std::string, std::string>> marks;
    const std::string b = points.render();
    const std::regex mark("<(circle|rect|polygon)[^>]*fill=\"(#[0-9a-f]+)\"");
    for (auto it = std::sregex_iterator(b.begin(), b.end(), mark); it != std::sregex_iterator();
         ++it)
      marks.insert({fmt::format("{}{}", (*it)[1].str(), count((*it)[0].str(), ",") > 3 ? "4" : ""),
                    (*it)[2].str()});
    CHECK(marks.size() == 40);
  }

  TEST_CASE("a liner's colour is its index in the case's liners, the same in every plot") {
    chute::design::MaterialInput material;
    for (const char* name : {"ceramic", "uhmwpe", "steel_400"})
      material.liners.push_back({name, "", std::nullopt});
    CHECK(liner_colour(material, "ceramic") == 0);
    CHECK(liner_colour(material, "steel_400") == 2);
    CHECK(liner_colour(material, "not listed") == 3); // after every listed liner
    // Two plots drawing steel_400 among different series draw it in the same colour.
    SvgPlot a("a", "x", "y"), b("b", "x", "y");
    a.line("steel_400", {0, 1}, {0, 1}, liner_colour(material, "steel_400"));
    b.line("ceramic", {0, 1}, {1, 0}, liner_colour(material, "ceramic"));
    b.line("steel_400", {0, 1}, {0, 1}, liner_colour(material, "steel_400"));
    const auto stroke_of = [](const std::string& svg, const std::string& label) {
      // The legend line just before the label's text.
      const std::size_t text = svg.find(fmt::format(">{}</text>", label));
      const std::size_t line = svg.rfind("<line ", text);
      return attribute(svg.substr(line, text - line), "stroke");
    };
    CHECK(stroke_of(a.render(), "steel_400") == stroke_of(b.render(), "steel_400"));
    CHECK(stroke_of(b.render(), "ceramic") != stroke_of(b.render(), "steel_400"));
  }

  TEST_CASE("plots inline in one page do not share a clip path") {
    SvgPlot a("first", "x", "y"), b("second", "x", "y");
    a.line("a", {0, 1}, {0, 1}, 0);
    b.line("b", {0, 1}, {0, 2}, 1);
    const auto id = [](const std::string& svg) {
      return attribute(svg.substr(svg.find("<clipPath")), "id");
    };
    CHECK(id(a.render()) != id(b.render()));
    CHECK(a.render().find(fmt::format("url(#{})", id(a.render()))) != std::string::npos);
  }

  TEST_CASE("a series with nothing to draw has no legend entry") {
    SvgPlot p("title", "x", "y");
    p.line("drawn", {0, 1}, {0, 1}, 0);
    constexpr double none = std::numeric_limits<double>::quiet_NaN();
    p.markers("static angle (none exists)", {0, 1}, {none, none}, 1);
    CHECK(p.render().find("static angle") == std::string::npos);
  }

  TEST_CASE("tables render as HTML tables with symbols, units and provenance") {
    Table t("loci", "Yield loci <fit>",
            {Column("ore", "ore"),
             Column("sigma_c", "sigma_c", Dimension::stress, "kPa", Provenance::standard),
             Column("phi", "phi_e", Dimension::angle, "deg", Provenance::published_rederived)});
    t.add_row({std::string("UCID"), 4500.0, Cell()});
    const std::string html = html_table(t);
    CHECK(html.find("<table id=\"loci\">") != std::string::npos);
    CHECK(html.find("<caption>Yield loci &lt;fit&gt;</caption>") != std::string::npos);
    CHECK(html.find("<th>sigma_c</th>") != std::string::npos);
    CHECK(html.find("<th>kPa</th>") != std::string::npos); // the units row
    CHECK(html.find("<th>deg</th>") != std::string::npos);
    CHECK(html.find(">STD</abbr>") != std::string::npos); // the provenance row
    CHECK(html.find(">PUB-R</abbr>") != std::string::npos);
    // 4500 Pa shown in kPa, right-aligned; the label left-aligned; no value is "-".
    CHECK(html.find("<td class=\"n\">4.5</td>") != std::string::npos);
    CHECK(html.find("<td class=\"t\">UCID</td>") != std::string::npos);
    CHECK(html.find("<td class=\"n\">-</td>") != std::string::npos);
    CHECK(html.find("<pre") == std::string::npos);
  }

  TEST_CASE("a table whose rows carry their own units has no empty units row") {
    Table t("summary", "Summary",
            {Column("quantity", "quantity"), Column("symbol", "symbol"), Column("value", "value"),
             Column("unit", "unit")});
    t.add_row({std::string("ore"), std::string("-"), std::string("LCID"), std::string("-")});
    t.add_row(
        {std::string("belt speed"), std::string("V_b"), std::string("4.5"), std::string("m/s")});
    const std::string html = html_table(t);
    CHECK(html.find("class=\"unit\"") == std::string::npos);
    CHECK(html.find("class=\"prov\"") == std::string::npos);
    // "-" in a column of text stays left; the number in a mixed column goes right.
    CHECK(html.find("<td class=\"t\">-</td>") != std::string::npos);
    CHECK(html.find("<td class=\"n\">4.5</td>") != std::string::npos);
    CHECK(html.find("<td class=\"t\">m/s</td>") != std::string::npos);
  }

  TEST_CASE("a command's page: case, files, version, date, warnings first, inputs, every SVG") {
    Report rep;
    rep.html_title = "Design & check";
    Table result("summary", "Result",
                 {Column("v", "v", Dimension::velocity, "m/s", Provenance::standard)});
    result.add_row({4.2});
    rep.tables = {result};
    Table input("conveyor", "Conveyor",
                {Column("V_b", "V_b", Dimension::velocity, "m/s", Provenance::measured)});
    input.add_row({5.0});
    rep.inputs = {input};
    rep.warnings = {"the lip wears"};
    rep.summary = {"designed"};
    SvgPlot p1("one", "x", "y"), p2("two", "x", "y");
    p1.line("a", {0, 1}, {0, 1}, 0);
    p2.line("b", {0, 1}, {1, 0}, 1);
    rep.files = {{"one.svg", p1.render()}, {"data.csv", "x,y\n"}, {"two.svg", p2.render()}};
    rep.captions = {{"two.svg", "The second picture"}};
    rep.case_files = {"case.yaml", "library/ores.yaml"};
    CommonOptions options;
    options.version = "chute 9.9 (revision abc)";
    const std::string html =
        html_report(rep, "design", options,
                    {{"command", "design"}, {"case_name", "Site A"}, {"case_file", "case.yaml"}});
    CHECK(html.rfind("<!DOCTYPE html>", 0) == 0);
    CHECK(html.find("<title>Design &amp; check</title>") != std::string::npos);
    CHECK(html.find("Site A") != std::string::npos);
    CHECK(html.find("<dd>case.yaml</dd>") != std::string::npos);
    CHECK(html.find("<dd>library/ores.yaml</dd>") != std::string::npos);
    CHECK(html.find("chute 9.9 (revision abc)") != std::string::npos);
    CHECK(std::regex_search(html, std::regex("<dd>20[0-9]{2}-[0-9]{2}-[0-9]{2} [0-9]{2}:[0-9]{2} "
                                             "UTC</dd>")));
    // Warnings before the summary, inputs, plots and results.
    const auto at = [&](const std::string& s) { return html.find(s); };
    CHECK(at("the lip wears") < at("designed"));
    CHECK(at("the lip wears") < at("<table"));
    CHECK(at("<table id=\"conveyor\">") < at("<svg"));
    CHECK(at("<svg") < at("<table id=\"summary\">"));
    // Both SVGs inline (not the CSV), the caption with its file name.
    CHECK(count(html, "<svg") == 2);
    CHECK(html.find("x,y") == std::string::npos);
    CHECK(html.find("The second picture (two.svg)") != std::string::npos);
    CHECK(html.find("<figcaption>one.svg</figcaption>") != std::string::npos);
    CHECK(html.find("<pre") == std::string::npos);
    // Print: a stylesheet for paper, with a page break before the plots and the results.
    CHECK(html.find("@media print") != std::string::npos);
    CHECK(html.find("<section class=\"page figures\">") != std::string::npos);
    CHECK(html.find("<section class=\"page results\">") != std::string::npos);
  }
}
