#include "app/report/svg_plot.h"

#include "app/report/html_page.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace chute::app {
namespace {

constexpr std::array<const char*, 8> palette{"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e",
                                             "#9467bd", "#8c564b", "#e377c2", "#17becf"};

const char* colour_of(int i) {
  return palette[static_cast<std::size_t>(i) % palette.size()];
}

// Round tick spacing (1, 2 or 5 times a power of ten) giving about `target` ticks.
double tick_step(double span, int target) {
  const double raw = span / target;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double r = raw / mag;
  return (r < 1.5 ? 1.0 : r < 3.5 ? 2.0 : r < 7.5 ? 5.0 : 10.0) * mag;
}

} // namespace

SvgPlot::SvgPlot(std::string title, std::string x_label, std::string y_label)
    : title_(std::move(title)), x_label_(std::move(x_label)), y_label_(std::move(y_label)) {}

void SvgPlot::line(std::string label, std::vector<double> x, std::vector<double> y, int colour,
                   bool dashed) {
  series_.push_back({std::move(label), std::move(x), std::move(y), colour, true, dashed});
}

void SvgPlot::markers(std::string label, std::vector<double> x, std::vector<double> y, int colour) {
  series_.push_back({std::move(label), std::move(x), std::move(y), colour, false, false});
}

void SvgPlot::note(double x, double y, std::string text) {
  notes_.push_back({x, y, std::move(text)});
}

std::string SvgPlot::render(int width, int height) const {
  const double left = 70, right = 190, top = 40, bottom = 55;
  const double pw = width - left - right, ph = height - top - bottom;
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
  for (const auto& s : series_)
    for (std::size_t i = 0; i < s.x.size(); ++i)
      if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) {
        x0 = std::min(x0, s.x[i]);
        x1 = std::max(x1, s.x[i]);
        y0 = std::min(y0, s.y[i]);
        y1 = std::max(y1, s.y[i]);
      }
  if (!(x1 >= x0)) {
    x0 = 0;
    x1 = 1;
    y0 = 0;
    y1 = 1;
  }
  if (x_from_zero_)
    x0 = std::min(x0, 0.0);
  if (y_from_zero_)
    y0 = std::min(y0, 0.0);
  if (x1 - x0 <= 0)
    x1 = x0 + 1;
  if (y1 - y0 <= 0)
    y1 = y0 + 1;
  const double pad_x = 0.04 * (x1 - x0), pad_y = 0.06 * (y1 - y0);
  x0 -= x_from_zero_ && x0 == 0.0 ? 0.0 : pad_x;
  x1 += pad_x;
  y0 -= y_from_zero_ && y0 == 0.0 ? 0.0 : pad_y;
  y1 += pad_y;
  if (equal_aspect_) {
    // Grow the shorter range so one data unit has the same length on both axes.
    const double sx = pw / (x1 - x0), sy = ph / (y1 - y0);
    if (sx > sy)
      x1 = x0 + pw / sy;
    else
      y1 = y0 + ph / sx;
  }
  auto X = [&](double x) { return left + (x - x0) / (x1 - x0) * pw; };
  auto Y = [&](double y) { return top + ph - (y - y0) / (y1 - y0) * ph; };

  std::string svg = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{}\" height=\"{}\" viewBox=\"0 0 {} {}\" "
      "font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" "
      "fill=\"white\"/>\n",
      width, height, width, height);
  svg += fmt::format("<text x=\"{}\" y=\"22\" font-size=\"15\" font-weight=\"bold\">{}</text>\n",
                     left, html_escape(title_));
  // Grid and ticks.
  const double dx = tick_step(x1 - x0, 6), dy = tick_step(y1 - y0, 6);
  for (double t = std::ceil(x0 / dx) * dx; t <= x1 + 1e-9 * dx; t += dx) {
    svg += fmt::format("<line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{0:.1f}\" y2=\"{2:.1f}\" "
                       "stroke=\"#e5e5e5\"/>\n<text x=\"{0:.1f}\" y=\"{3:.1f}\" "
                       "text-anchor=\"middle\">{4:g}</text>\n",
                       X(t), top, top + ph, top + ph + 16, std::abs(t) < 1e-12 * dx ? 0.0 : t);
  }
  for (double t = std::ceil(y0 / dy) * dy; t <= y1 + 1e-9 * dy; t += dy) {
    svg +=
        fmt::format("<line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{2:.1f}\" y2=\"{1:.1f}\" "
                    "stroke=\"#e5e5e5\"/>\n<text x=\"{3:.1f}\" y=\"{4:.1f}\" "
                    "text-anchor=\"end\">{5:g}</text>\n",
                    left, Y(t), left + pw, left - 6, Y(t) + 4, std::abs(t) < 1e-12 * dy ? 0.0 : t);
  }
  if (x0 < 0 && x1 > 0)
    svg += fmt::format("<line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{0:.1f}\" y2=\"{2:.1f}\" "
                       "stroke=\"#888\"/>\n",
                       X(0), top, top + ph);
  if (y0 < 0 && y1 > 0)
    svg += fmt::format("<line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{2:.1f}\" y2=\"{1:.1f}\" "
                       "stroke=\"#888\"/>\n",
                       left, Y(0), left + pw);
  svg += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" "
                     "stroke=\"#333\"/>\n",
                     left, top, pw, ph);
  svg += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">{}</text>\n", left + pw / 2,
                     height - 14, html_escape(x_label_));
  svg += fmt::format("<text transform=\"translate(18,{}) rotate(-90)\" "
                     "text-anchor=\"middle\">{}</text>\n",
                     top + ph / 2, html_escape(y_label_));
  // Data, clipped to the plot area.
  svg += fmt::format("<clipPath id=\"plot\"><rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\"/>"
                     "</clipPath>\n<g clip-path=\"url(#plot)\">\n",
                     left, top, pw, ph);
  for (const auto& s : series_) {
    if (s.is_line) {
      std::string pts;
      for (std::size_t i = 0; i < s.x.size(); ++i)
        if (std::isfinite(s.x[i]) && std::isfinite(s.y[i]))
          pts += fmt::format("{:.2f},{:.2f} ", X(s.x[i]), Y(s.y[i]));
      svg += fmt::format(
          "<polyline points=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"1.8\"{}/>\n", pts,
          colour_of(s.colour), s.dashed ? " stroke-dasharray=\"6,4\"" : "");
    } else {
      for (std::size_t i = 0; i < s.x.size(); ++i)
        if (std::isfinite(s.x[i]) && std::isfinite(s.y[i]))
          svg += fmt::format("<circle cx=\"{:.2f}\" cy=\"{:.2f}\" r=\"3.5\" fill=\"{}\"/>\n",
                             X(s.x[i]), Y(s.y[i]), colour_of(s.colour));
    }
  }
  for (const auto& n : notes_)
    svg += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" font-size=\"11\" fill=\"#333\">{}</text>\n",
                       X(n.x), Y(n.y), html_escape(n.text));
  svg += "</g>\n";
  // Legend.
  double ly = top + 8;
  for (const auto& s : series_) {
    if (s.label.empty())
      continue;
    const double lx = left + pw + 14;
    if (s.is_line)
      svg += fmt::format("<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke=\"{}\" "
                         "stroke-width=\"2\"{}/>\n",
                         lx, ly, lx + 22, ly, colour_of(s.colour),
                         s.dashed ? " stroke-dasharray=\"6,4\"" : "");
    else
      svg += fmt::format("<circle cx=\"{}\" cy=\"{}\" r=\"3.5\" fill=\"{}\"/>\n", lx + 11, ly,
                         colour_of(s.colour));
    svg +=
        fmt::format("<text x=\"{}\" y=\"{}\">{}</text>\n", lx + 28, ly + 4, html_escape(s.label));
    ly += 18;
  }
  svg += "</svg>\n";
  return svg;
}

} // namespace chute::app
