#include "calibration/bulk_stage.h"
#include "calibration/dem_rigs.h"

#include "app/report/calibration_report.h"
#include "app/report/material_report.h"
#include "app/report/quantity_table.h"
#include "app/report/svg_plot.h"

#include <doctest/doctest.h>

#include <limits>

using namespace chute::app;
using chute::Provenance;
using chute::units::Dimension;

TEST_SUITE("app.report") {
  TEST_CASE("tables show display units in text and SI with provenance in JSON") {
    Table t("t", "title",
            {Column("ore", "ore"), Column("b", "b", Dimension::stress, "kPa", Provenance::standard),
             Column("ff_c", "ff_c", std::nullopt, "", Provenance::standard)});
    t.add_row({std::string("UCID"), 1500.0, std::numeric_limits<double>::infinity()});
    t.add_row({std::string("LCID"), Cell(), 3.0});
    const std::string text = t.to_text();
    CHECK(text.find("b [kPa]") != std::string::npos);
    CHECK(text.find("1.5") != std::string::npos);
    CHECK(text.find("inf") != std::string::npos);
    const auto j = t.to_json();
    CHECK(j[0]["b"]["value"] == 1500.0);
    CHECK(j[0]["b"]["unit"] == "Pa");
    CHECK(j[0]["b"]["provenance"] == "STD");
    CHECK(j[0]["ff_c"]["value"].is_null()); // infinity never reaches JSON as a number
    CHECK(j[0]["ff_c"]["note"] == "infinite");
    CHECK(j[1]["b"]["value"].is_null());
  }

  TEST_CASE("a NaN reaching a report is an internal error, not a printed NaN") {
    Table t("t", "title", {Column("b", "b", Dimension::stress, "kPa", Provenance::standard)});
    t.add_row({std::numeric_limits<double>::quiet_NaN()});
    CHECK_THROWS(t.to_text());
  }

  TEST_CASE("SVG plots are standalone documents with the series and legend") {
    SvgPlot p("title <x>", "x", "y");
    p.line("locus", {0, 1, 2}, {0, 1, 4}, 0);
    p.markers("points", {0.5, 1.5}, {0.2, 2.0}, 1);
    const std::string svg = p.render();
    CHECK(svg.rfind("<svg", 0) == 0);
    CHECK(svg.find("polyline") != std::string::npos);
    CHECK(svg.find("title &lt;x&gt;") != std::string::npos);
    CHECK(svg.find("</svg>") != std::string::npos);
  }

  TEST_CASE("calibration responses carry their units, a further Jenike level's as its first's") {
    namespace cal = chute::calibration;
    CHECK(response_unit(cal::shear_cell_pre_shear_response) == "deg");
    CHECK(response_unit(cal::more_level_prefix(0) + cal::shear_cell_pre_shear_response) == "deg");
    CHECK(response_unit(cal::more_level_prefix(1) + cal::shear_cell_response(8000.0)) == "deg");
    CHECK(response_unit(cal::more_level_prefix(0) + cal::shear_cell_bulk_density_response) ==
          "kg/m^3");
    CHECK(response_unit("residual_mass.retained_per_area[45deg]") == "kg/m^2");
  }
}
