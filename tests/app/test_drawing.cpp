// The engineering drawing (app/report/chute_drawing.h, app/report/drawing.h) of examples 05 (hood
// and spoon) and 07 (impact plate and spoon): its dimensions carry the design's numbers, its
// texts stay on the sheet and apart, the liner bands sit behind the wear faces, and the DXF is in
// millimetres with a layer per part and DIMENSION entities with their blocks. The DXF is read
// back with ezdxf by tests/app/check_drawing_dxf.py.

#include "tests/app/svg_text.h"

#include "app/case_file.h"
#include "app/commands/design_input.h"
#include "app/report/chute_drawing.h"

#include <doctest/doctest.h>
#include <fmt/format.h>

#include <array>
#include <cmath>
#include <regex>
#include <string>

using namespace chute;
using namespace chute::app;
using namespace chute::app::svg_test;

namespace {

struct Designed {
  DesignContext ctx;
  design::HeadChuteDesign d;
};

Designed design_example(const std::string& example) {
  SourceMap source;
  const CaseFile c =
      read_case_file(std::string(CHUTE_SOURCE_DIR) + "/examples/" + example + "/case.yaml", source);
  Designed out{design_context(c), {}};
  out.d = design::design_head_chute(out.ctx.input);
  REQUIRE(out.d.status == design::HeadChuteDesign::Status::designed);
  return out;
}

const DrawingInfo info{"example", "examples/case.yaml", "chute 0.0.0 (revision test)",
                       "2026-12-24 00:00 UTC"};

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1))
    ++n;
  return n;
}

// Every text of the sheet lies on it and no two overprint.
void check_texts(const std::string& svg) {
  check_inside(svg);
  const auto boxes = text_boxes(svg);
  for (std::size_t i = 0; i < boxes.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      CHECK_MESSAGE(!overlap(boxes[i], boxes[j]),
                    "'" << boxes[i].text << "' overprints '" << boxes[j].text << "'");
}

// The written number of a dimension ("R2565", "37.1°", "2995").
double written(const std::string& text) {
  std::smatch m;
  REQUIRE(std::regex_search(text, m, std::regex("[-0-9.]+")));
  return std::stod(m[0].str());
}

// The distance of the middle vertex of a band's back (the second half of its points, reversed)
// from `centre` [mm].
double back_radius(const DrawingPath& band, double cx, double cy) {
  const auto& p = band.points[band.points.size() * 3 / 4];
  return std::hypot(p.x - cx, p.y - cy);
}

const DrawingPath* path_on(const Drawing& dw, const std::string& layer) {
  for (const auto& p : dw.paths())
    if (p.layer == layer)
      return &p;
  return nullptr;
}

} // namespace

TEST_SUITE("app.drawing") {
  TEST_CASE("example 05: the drawing's dimensions are the design's, its texts on the sheet") {
    const auto [ctx, d] = design_example("05_head_chute_design");
    const Drawing dw = chute_drawing(ctx, d, info);
    const auto& dims = dw.dimensions();
    REQUIRE(dims.size() == 10);
    using K = DrawingDimension::Kind;
    // In the documented order: x_1, y_1, x_lip, y_lip, drop, pulley, hood and spoon radii, the
    // hood lip and spoon lip angles.
    const design::Point2 entry = d.deflector_entry();
    const std::array<double, 10> expected = {1e3 * entry.x,
                                             1e3 * std::abs(entry.y),
                                             1e3 * d.spoon.x_end,
                                             1e3 * std::abs(d.spoon.y_end),
                                             5000.0, // receiving_belt.elevation -5.0 m
                                             625.0,  // pulley_diameter 1250 mm / 2
                                             1e3 * d.hood.radius,
                                             1e3 * d.spoon.radius,
                                             d.hood.psi_end * 180 / std::numbers::pi,
                                             d.exit_angle * 180 / std::numbers::pi};
    const std::array<K, 10> kinds = {K::horizontal, K::vertical, K::horizontal, K::vertical,
                                     K::vertical,   K::radius,   K::radius,     K::radius,
                                     K::angle,      K::angle};
    for (std::size_t i = 0; i < dims.size(); ++i) {
      INFO("dimension " << i << " '" << dims[i].text << "'");
      CHECK(dims[i].kind == kinds[i]);
      CHECK(dims[i].value == doctest::Approx(expected[i]).epsilon(1e-9));
      // Written to 1 mm (lengths) or 0.1 deg (angles).
      CHECK(std::abs(written(dims[i].text) - expected[i]) <= (i < 8 ? 0.5 : 0.05));
    }
    // The drop: 5.0 m below the pulley centre (the case's receiving belt elevation).
    CHECK(dims[4].text == "5000");

    // About 6.3 m from the head box's roof to the belt: 315 mm at 1:20, more than the 277 mm
    // frame, so 1:50 (the next ISO 5455 scale).
    CHECK(dw.scale() == 50.0);
    const std::string svg = dw.svg();
    check_texts(svg);
    // The sheet writes each dimension's text, tagged with its value.
    for (std::size_t i = 0; i < dims.size(); ++i) {
      const std::regex tagged(
          fmt::format("data-dimension=\"{}\" data-value=\"([-0-9.e+]+)\">([^<]*)<", i));
      std::smatch m;
      REQUIRE_MESSAGE(std::regex_search(svg, m, tagged), "dimension " << i);
      CHECK(std::stod(m[1].str()) == doctest::Approx(expected[i]).epsilon(1e-5));
      CHECK(m[2].str() == dims[i].text);
    }
    CHECK(svg.find(">1:50<") != std::string::npos);
    CHECK(svg.find(">HEAD CHUTE: SIDE ELEVATION<") != std::string::npos);
    CHECK(svg.find(">chute 0.0.0 (revision test)<") != std::string::npos);
    for (const char* layer : {"HOOD", "SPOON", "LINER_HOOD", "LINER_SPOON", "SIDE_WALL", "HEAD_BOX",
                              "STREAM", "PULLEY", "BELT", "DIMENSIONS", "TITLE"})
      CHECK_MESSAGE(svg.find(fmt::format("data-layer=\"{}\"", layer)) != std::string::npos, layer);

    // The ceramic liner is 25 mm thick (examples/library/liners.yaml), behind the wear faces:
    // outside the hood's arc (the stream runs under it) and below the spoon's (on it), so the
    // bands' backs lie at R + 25 mm from the arcs' centres.
    REQUIRE(ctx.liner_thickness);
    CHECK(*ctx.liner_thickness == doctest::Approx(0.025));
    const DrawingPath* hood_band = path_on(dw, "LINER_HOOD");
    const DrawingPath* spoon_band = path_on(dw, "LINER_SPOON");
    REQUIRE(hood_band);
    REQUIRE(spoon_band);
    CHECK(back_radius(*hood_band, 1e3 * d.hood.centre_x, 1e3 * d.hood.centre_y) ==
          doctest::Approx(1e3 * d.hood.radius + 25.0).epsilon(1e-3));
    CHECK(back_radius(*spoon_band, 1e3 * d.spoon.centre_x, 1e3 * d.spoon.centre_y) ==
          doctest::Approx(1e3 * d.spoon.radius + 25.0).epsilon(1e-3));

    // DXF: millimetres, a layer per part, ten DIMENSION entities each with its block.
    const std::string dxf = dw.dxf();
    CHECK(dxf.find("$INSUNITS\n 70\n     4\n") != std::string::npos);
    CHECK(count(dxf, "\n  0\nDIMENSION\n") == 10);
    for (int k = 1; k <= 10; ++k)
      CHECK(dxf.find(fmt::format("\n  0\nBLOCK\n  8\n0\n  2\n*D{}\n", k)) != std::string::npos);
    for (const char* layer : {"PULLEY", "BELT", "HOOD", "SPOON", "LINER_HOOD", "LINER_SPOON",
                              "SIDE_WALL", "HEAD_BOX", "STREAM", "DIMENSIONS", "TITLE"})
      CHECK_MESSAGE(dxf.find(fmt::format("\n  0\nLAYER\n  2\n{}\n", layer)) != std::string::npos,
                    layer);
  }

  TEST_CASE("example 07: an impact plate, its slope dimensioned, no hood") {
    const auto [ctx, d] = design_example("07_impact_plate_head_chute");
    REQUIRE(d.impact_plate);
    const Drawing dw = chute_drawing(ctx, d, info);
    const auto& dims = dw.dimensions();
    REQUIRE(dims.size() == 9); // no hood radius
    CHECK(dims[1].value == doctest::Approx(1e3 * std::abs(d.impact_plate->entry.y)));
    CHECK(dims[4].text == "5000");
    CHECK(dims[6].value == doctest::Approx(1e3 * d.spoon.radius));
    CHECK(dims[7].value == doctest::Approx(d.impact_plate->slope * 180 / std::numbers::pi));
    CHECK(dims[8].value == doctest::Approx(d.exit_angle * 180 / std::numbers::pi));
    check_texts(dw.svg());
    const std::string dxf = dw.dxf();
    CHECK(count(dxf, "\n  0\nDIMENSION\n") == 9);
    CHECK(dxf.find("\n  2\nIMPACT_PLATE\n") != std::string::npos);
    CHECK(dxf.find("\n  2\nLINER_IMPACT_PLATE\n") != std::string::npos);
    CHECK(dxf.find("HOOD") == std::string::npos);
  }

  TEST_CASE("a liner without a thickness draws no band and says so") {
    auto [ctx, d] = design_example("05_head_chute_design");
    ctx.liner_thickness.reset();
    const Drawing dw = chute_drawing(ctx, d, info);
    CHECK(path_on(dw, "LINER_HOOD") == nullptr);
    CHECK(path_on(dw, "LINER_SPOON") == nullptr);
    bool said = false;
    for (const auto& n : dw.notes())
      said = said || n.find("gives no thickness") != std::string::npos;
    CHECK(said);
    CHECK(dw.dxf().find("LINER_") == std::string::npos);
  }

  TEST_CASE("dimension texts that would overprint are moved apart, inside the frame") {
    // Two radii of one arc measured to the same point, and a part whose label sits on them.
    Drawing dw;
    dw.layer({"PART", 7, "CONTINUOUS", "#000", 0.5, "", "none"});
    dw.path("PART", {{0, 0}, {1000, 0}, {1000, 1000}});
    for (int k = 0; k < 3; ++k) {
      DrawingDimension r;
      r.kind = DrawingDimension::Kind::radius;
      r.a = {0, 0};
      r.b = {700, 700};
      r.value = 989.95;
      r.text = "R990";
      dw.dimension(r);
    }
    dw.label({"A PART NAME LONG ENOUGH TO REACH THE RADII", {350, 350}, 0.0, 0.0});
    // A line break in a title-block value must not break the DXF's group structure.
    dw.title.case_name = "two\nlines";
    // A 1 m square with 8 mm of room for labels on each side is 216 mm at 1:5: taller than the
    // frame above the title block (287 - 60 - 2 - 10 = 215 mm) and wider than the frame left of
    // it (230 - 2 - 20 = 208 mm), so the next ISO 5455 scale, 1:10.
    CHECK(dw.scale() == 10.0);
    check_texts(dw.svg());
    CHECK(dw.dxf().find("\n  1\ntwo lines\n") != std::string::npos);
  }
}
