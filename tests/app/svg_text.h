#pragma once
// The extent of every <text> of an SVG as the reports estimate it (text_width, svg_plot.h), for
// the tests that check that no text leaves its picture or overprints another.

#include "app/report/svg_plot.h"

#include <doctest/doctest.h>
#include <fmt/format.h>

#include <regex>
#include <string>
#include <utility>
#include <vector>

namespace chute::app::svg_test {

inline std::string attribute(const std::string& tag, const std::string& name) {
  const std::regex re(fmt::format(" {}=\"([^\"]*)\"", name));
  std::smatch m;
  return std::regex_search(tag, m, re) ? m[1].str() : std::string();
}

// The characters a reader sees: entities (&amp;) count as one.
inline std::string unescaped(const std::string& s) {
  return std::regex_replace(s, std::regex("&[a-z#0-9]+;"), "x");
}

struct TextBox {
  std::string text;
  double x0, x1, y0, y1;
};

// Every <text> element of an SVG with its estimated extent: text_width along the baseline, the
// ascent 0.8 em above it and the descent 0.2 em below (a sans-serif's proportions).
inline std::vector<TextBox> text_boxes(const std::string& svg) {
  std::vector<TextBox> boxes;
  const std::regex element("<text([^>]*)>([^<]*)</text>");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), element);
       it != std::sregex_iterator(); ++it) {
    const std::string tag = (*it)[1].str(), text = unescaped((*it)[2].str());
    const std::string size = attribute(tag, "font-size");
    const double fs = size.empty() ? 12.0 : std::stod(size);
    const double w = text_width(text, fs, attribute(tag, "font-weight") == "bold");
    const std::string anchor = attribute(tag, "text-anchor");
    const double shift = anchor == "middle" ? -w / 2 : anchor == "end" ? -w : 0.0;
    std::smatch rot;
    const std::string transform = attribute(tag, "transform");
    if (std::regex_search(transform, rot,
                          std::regex(R"(translate\(([-0-9.]+),([-0-9.]+)\) rotate\(-90\))"))) {
      // Turned a quarter anticlockwise: the text runs up from (a, b), its ascent towards -x.
      const double a = std::stod(rot[1].str()), b = std::stod(rot[2].str());
      boxes.push_back({text, a - 0.8 * fs, a + 0.2 * fs, b - shift - w, b - shift});
      continue;
    }
    const double x = std::stod(attribute(tag, "x")), y = std::stod(attribute(tag, "y"));
    boxes.push_back({text, x + shift, x + shift + w, y - 0.8 * fs, y + 0.2 * fs});
  }
  return boxes;
}

inline std::pair<double, double> svg_size(const std::string& svg) {
  const std::string head = svg.substr(0, svg.find('>'));
  return {std::stod(attribute(head, "width")), std::stod(attribute(head, "height"))};
}

inline void check_inside(const std::string& svg) {
  const auto [w, h] = svg_size(svg);
  const auto boxes = text_boxes(svg);
  REQUIRE_FALSE(boxes.empty());
  for (const auto& b : boxes) {
    INFO("text '" << b.text << "' spans x " << b.x0 << ".." << b.x1 << ", y " << b.y0 << ".."
                  << b.y1 << " in a " << w << " x " << h << " picture");
    CHECK(b.x0 >= 0.0);
    CHECK(b.x1 <= w);
    CHECK(b.y0 >= 0.0);
    CHECK(b.y1 <= h);
  }
}

/// The boxes overlap (touching is apart).
inline bool overlap(const TextBox& a, const TextBox& b) {
  return a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1;
}

} // namespace chute::app::svg_test
