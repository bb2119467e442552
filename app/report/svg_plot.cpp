#include "app/report/svg_plot.h"

#include "app/report/html_page.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

namespace chute::app {
namespace {

// Ten colours that stay apart on screen and in print (the "Tableau 10" set, matplotlib's default);
// further series reuse them with another dash pattern and marker shape.
constexpr std::array<const char*, 10> palette{"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e",
                                              "#9467bd", "#8c564b", "#e377c2", "#7f7f7f",
                                              "#bcbd22", "#17becf"};
// Per group of ten styles: the solid line's dash pattern, the dashed variant's and the marker.
constexpr std::array<const char*, 4> solid_dash{"", "12,3,3,3", "2,2", "9,3,2,3,2,3"};
constexpr std::array<const char*, 4> dashed_dash{"6,4", "4,2,1,2", "10,5", "1,3"};
enum class Shape { circle, square, triangle, diamond };
constexpr std::array<Shape, 4> shapes{Shape::circle, Shape::square, Shape::triangle,
                                      Shape::diamond};

constexpr double font_size = 12, title_size = 15, note_size = 11;
constexpr double line_height = 15, title_line_height = 19;
constexpr double min_plot_width = 320, min_plot_height = 200;
constexpr double legend_text_max = 250; // wider legend text wraps

std::size_t group_of(int style) {
  return static_cast<std::size_t>(std::max(style, 0)) / palette.size() % solid_dash.size();
}

const char* colour_of(int style) {
  return palette[static_cast<std::size_t>(std::max(style, 0)) % palette.size()];
}

std::string dash_attribute(int style, bool dashed) {
  const char* d = dashed ? dashed_dash[group_of(style)] : solid_dash[group_of(style)];
  return *d ? fmt::format(" stroke-dasharray=\"{}\"", d) : std::string();
}

std::string marker(int style, double x, double y) {
  const char* c = colour_of(style);
  switch (shapes[group_of(style)]) {
  case Shape::circle:
    return fmt::format("<circle cx=\"{:.2f}\" cy=\"{:.2f}\" r=\"3.5\" fill=\"{}\"/>\n", x, y, c);
  case Shape::square:
    return fmt::format(
        "<rect x=\"{:.2f}\" y=\"{:.2f}\" width=\"6.5\" height=\"6.5\" fill=\"{}\"/>\n", x - 3.25,
        y - 3.25, c);
  case Shape::triangle:
    return fmt::format("<polygon points=\"{:.2f},{:.2f} {:.2f},{:.2f} {:.2f},{:.2f}\" "
                       "fill=\"{}\"/>\n",
                       x, y - 4.2, x - 4.0, y + 3.0, x + 4.0, y + 3.0, c);
  case Shape::diamond:
    return fmt::format(
        "<polygon points=\"{:.2f},{:.2f} {:.2f},{:.2f} {:.2f},{:.2f} {:.2f},{:.2f}\" "
        "fill=\"{}\"/>\n",
        x, y - 4.5, x + 4.0, y, x, y + 4.5, x - 4.0, y, c);
  }
  return {};
}

std::size_t code_points(const std::string& s) {
  std::size_t n = 0;
  for (const char c : s)
    if ((static_cast<unsigned char>(c) & 0xC0U) != 0x80U)
      ++n;
  return n;
}

// The first `n` code points of `s`.
std::string first_code_points(const std::string& s, std::size_t n) {
  std::size_t seen = 0, i = 0;
  for (; i < s.size(); ++i)
    if ((static_cast<unsigned char>(s[i]) & 0xC0U) != 0x80U && seen++ == n)
      break;
  return s.substr(0, i);
}

// `text` in lines no wider than `room` px, broken at spaces; a word wider than `room` alone is
// cut and ends in an ellipsis (the last resort: the picture grows first wherever it can).
std::vector<std::string> wrap(const std::string& text, double size, double room,
                              bool bold = false) {
  std::vector<std::string> lines;
  std::string current;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t end = text.find(' ', start);
    if (end == std::string::npos)
      end = text.size();
    std::string word = text.substr(start, end - start);
    start = end + 1;
    if (word.empty())
      continue;
    if (text_width(word, size, bold) > room) {
      std::size_t keep = code_points(word);
      while (keep > 1 && text_width(first_code_points(word, keep) + "…", size, bold) > room)
        --keep;
      word = first_code_points(word, keep) + "…";
    }
    std::string joined = current;
    if (!joined.empty())
      joined += ' ';
    joined += word;
    if (!current.empty() && text_width(joined, size, bold) > room) {
      lines.push_back(current);
      current = word;
    } else {
      current = joined;
    }
  }
  if (!current.empty())
    lines.push_back(current);
  return lines;
}

// A stable name for this plot's clip path: several plots inline in one HTML page must not share
// an id (a later plot would clip to the first one's frame).
std::string clip_id(const std::string& seed) {
  std::uint32_t h = 2166136261U; // FNV-1a
  for (const char c : seed) {
    h ^= static_cast<unsigned char>(c);
    h *= 16777619U;
  }
  return fmt::format("plot-{:08x}", h);
}

} // namespace

double tick_step(double span, int target) {
  const double raw = span / target;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double r = raw / mag;
  return (r < 1.5 ? 1.0 : r < 3.5 ? 2.0 : r < 7.5 ? 5.0 : 10.0) * mag;
}

double text_width(const std::string& text, double size, bool bold) {
  return static_cast<double>(code_points(text)) * size * (bold ? 0.68 : 0.62);
}

SvgPlot::SvgPlot(std::string title, std::string x_label, std::string y_label)
    : title_(std::move(title)), x_label_(std::move(x_label)), y_label_(std::move(y_label)) {}

void SvgPlot::line(std::string label, std::vector<double> x, std::vector<double> y, int style,
                   bool dashed) {
  series_.push_back({std::move(label), std::move(x), std::move(y), style, true, dashed});
}

void SvgPlot::markers(std::string label, std::vector<double> x, std::vector<double> y, int style) {
  series_.push_back({std::move(label), std::move(x), std::move(y), style, false, false});
}

void SvgPlot::note(double x, double y, std::string text) {
  notes_.push_back({x, y, std::move(text)});
}

std::string SvgPlot::render(int width_min, int height_min) const {
  double width = width_min, height = height_min;

  // The legend column: as wide as its longest line (long entries wrap).
  struct Entry {
    const Series* series;
    std::vector<std::string> lines;
  };
  std::vector<Entry> legend;
  double legend_text = 0, legend_height = 0;
  for (const auto& s : series_) {
    // No entry for a series with nothing drawn (a property that does not exist at any point).
    bool drawn = false;
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i)
      drawn = drawn || (std::isfinite(s.x[i]) && std::isfinite(s.y[i]));
    if (s.label.empty() || !drawn)
      continue;
    Entry e{&s, wrap(s.label, font_size, legend_text_max)};
    for (const auto& l : e.lines)
      legend_text = std::max(legend_text, text_width(l, font_size));
    legend_height += line_height * static_cast<double>(e.lines.size()) + 4;
    legend.push_back(std::move(e));
  }
  const double right = legend.empty() ? 24 : 14 + 28 + legend_text + 12;

  // Data range.
  double dx0 = std::numeric_limits<double>::infinity(), dx1 = -dx0, dy0 = dx0, dy1 = -dx0;
  for (const auto& s : series_)
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i)
      if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) {
        dx0 = std::min(dx0, s.x[i]);
        dx1 = std::max(dx1, s.x[i]);
        dy0 = std::min(dy0, s.y[i]);
        dy1 = std::max(dy1, s.y[i]);
      }
  if (!(dx1 >= dx0)) {
    dx0 = 0;
    dx1 = 1;
    dy0 = 0;
    dy1 = 1;
  }
  if (x_from_zero_)
    dx0 = std::min(dx0, 0.0);
  if (y_from_zero_)
    dy0 = std::min(dy0, 0.0);
  if (dx1 - dx0 <= 0)
    dx1 = dx0 + 1;
  if (dy1 - dy0 <= 0)
    dy1 = dy0 + 1;
  {
    const double pad_x = 0.04 * (dx1 - dx0), pad_y = 0.06 * (dy1 - dy0);
    dx0 -= x_from_zero_ && dx0 == 0.0 ? 0.0 : pad_x;
    dx1 += pad_x;
    dy0 -= y_from_zero_ && dy0 == 0.0 ? 0.0 : pad_y;
    dy1 += pad_y;
  }

  // Title and x label wrap to the picture's width (which only grows below, so they stay inside).
  const auto title_lines = wrap(title_, title_size, width - 20, true);
  const auto x_label_lines = wrap(x_label_, font_size, width - 20);
  const double top = 8 + title_line_height * static_cast<double>(title_lines.size()) + 14;
  const double bottom = 24 + line_height * static_cast<double>(x_label_lines.size()) + 8;
  height = std::max({height, top + bottom + min_plot_height, top + legend_height + 16});

  // Axis ranges and ticks for a frame; the y tick labels fix the left margin, which changes the
  // frame (and with equal_aspect the ranges): two passes settle it.
  double left = 60, pw = 0, ph = height - top - bottom;
  double x0 = dx0, x1 = dx1, y0 = dy0, y1 = dy1, step_x = 1, step_y = 1;
  std::vector<std::string> y_label_lines;
  const auto tick_text = [](double t, double step) {
    return fmt::format("{:g}", std::abs(t) < 1e-12 * step ? 0.0 : t);
  };
  for (int pass = 0; pass < 3; ++pass) {
    width = std::max(width, left + right + min_plot_width);
    pw = width - left - right;
    x0 = dx0, x1 = dx1, y0 = dy0, y1 = dy1;
    if (equal_aspect_) {
      // Grow the shorter range so one data unit has the same length on both axes.
      const double sx = pw / (x1 - x0), sy = ph / (y1 - y0);
      if (sx > sy)
        x1 = x0 + pw / sy;
      else
        y1 = y0 + ph / sx;
    }
    step_x = tick_step(x1 - x0, 6);
    step_y = tick_step(y1 - y0, 6);
    double tick_w = 0;
    for (double t = std::ceil(y0 / step_y) * step_y; t <= y1 + 1e-9 * step_y; t += step_y)
      tick_w = std::max(tick_w, text_width(tick_text(t, step_y), font_size));
    const double centre = top + ph / 2;
    y_label_lines = wrap(y_label_, font_size, 2 * std::min(centre, height - centre) - 12);
    left = 8 + line_height * static_cast<double>(y_label_lines.size()) + 8 + tick_w + 6;
  }
  width = std::max(width, left + right + min_plot_width);
  pw = width - left - right;
  auto X = [&](double x) { return left + (x - x0) / (x1 - x0) * pw; };
  auto Y = [&](double y) { return top + ph - (y - y0) / (y1 - y0) * ph; };

  std::string svg = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0:.0f}\" height=\"{1:.0f}\" "
      "viewBox=\"0 0 {0:.0f} {1:.0f}\" font-family=\"sans-serif\" font-size=\"{2:g}\">\n"
      "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n",
      width, height, font_size);
  for (std::size_t i = 0; i < title_lines.size(); ++i)
    svg += fmt::format("<text x=\"10\" y=\"{:.1f}\" font-size=\"{:g}\" font-weight=\"bold\">{}"
                       "</text>\n",
                       8 + title_line_height * static_cast<double>(i + 1) - 4, title_size,
                       html_escape(title_lines[i]));
  // Grid and ticks.
  for (double t = std::ceil(x0 / step_x) * step_x; t <= x1 + 1e-9 * step_x; t += step_x)
    svg += fmt::format("<line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{0:.1f}\" y2=\"{2:.1f}\" "
                       "stroke=\"#e5e5e5\"/>\n<text x=\"{0:.1f}\" y=\"{3:.1f}\" "
                       "text-anchor=\"middle\">{4}</text>\n",
                       X(t), top, top + ph, top + ph + 16, tick_text(t, step_x));
  for (double t = std::ceil(y0 / step_y) * step_y; t <= y1 + 1e-9 * step_y; t += step_y)
    svg += fmt::format("<line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{2:.1f}\" y2=\"{1:.1f}\" "
                       "stroke=\"#e5e5e5\"/>\n<text x=\"{3:.1f}\" y=\"{4:.1f}\" "
                       "text-anchor=\"end\">{5}</text>\n",
                       left, Y(t), left + pw, left - 6, Y(t) + 4, tick_text(t, step_y));
  if (x0 < 0 && x1 > 0)
    svg += fmt::format("<line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{0:.1f}\" y2=\"{2:.1f}\" "
                       "stroke=\"#888\"/>\n",
                       X(0), top, top + ph);
  if (y0 < 0 && y1 > 0)
    svg += fmt::format("<line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{2:.1f}\" y2=\"{1:.1f}\" "
                       "stroke=\"#888\"/>\n",
                       left, Y(0), left + pw);
  svg += fmt::format("<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" "
                     "fill=\"none\" stroke=\"#333\"/>\n",
                     left, top, pw, ph);
  for (std::size_t i = 0; i < x_label_lines.size(); ++i) {
    // Centred under the plot, or moved towards the middle of the picture when that is too close
    // to its edge for the line's width.
    const double half = text_width(x_label_lines[i], font_size) / 2;
    const double centre = std::clamp(left + pw / 2, std::min(10 + half, width / 2),
                                     std::max(width - 10 - half, width / 2));
    svg += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"middle\">{}</text>\n", centre,
                       top + ph + 24 + line_height * static_cast<double>(i + 1) - 3,
                       html_escape(x_label_lines[i]));
  }
  for (std::size_t i = 0; i < y_label_lines.size(); ++i)
    svg += fmt::format("<text transform=\"translate({:.1f},{:.1f}) rotate(-90)\" "
                       "text-anchor=\"middle\">{}</text>\n",
                       8 + line_height * static_cast<double>(i + 1) - 3, top + ph / 2,
                       html_escape(y_label_lines[i]));
  // Data, clipped to the plot area.
  const std::string clip = clip_id(svg);
  svg += fmt::format("<clipPath id=\"{}\"><rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" "
                     "height=\"{:.1f}\"/></clipPath>\n<g clip-path=\"url(#{})\">\n",
                     clip, left, top, pw, ph, clip);
  for (const auto& s : series_) {
    if (s.is_line) {
      std::string pts;
      for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i)
        if (std::isfinite(s.x[i]) && std::isfinite(s.y[i]))
          pts += fmt::format("{:.2f},{:.2f} ", X(s.x[i]), Y(s.y[i]));
      svg += fmt::format("<polyline points=\"{}\" fill=\"none\" stroke=\"{}\" "
                         "stroke-width=\"1.8\"{}/>\n",
                         pts, colour_of(s.style), dash_attribute(s.style, s.dashed));
      // A line through one point draws nothing: mark the point so the legend entry is seen.
      std::size_t finite = 0, last = 0;
      for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i)
        if (std::isfinite(s.x[i]) && std::isfinite(s.y[i]))
          ++finite, last = i;
      if (finite == 1)
        svg += marker(s.style, X(s.x[last]), Y(s.y[last]));
    } else {
      for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i)
        if (std::isfinite(s.x[i]) && std::isfinite(s.y[i]))
          svg += marker(s.style, X(s.x[i]), Y(s.y[i]));
    }
  }
  svg += "</g>\n";
  // Notes: moved into the frame where their text would leave it, and down (else up) a line at a
  // time where they would overprint a note placed before.
  struct Box {
    double x0, x1, y0, y1;
  };
  std::vector<Box> placed;
  for (const auto& n : notes_) {
    const double w = text_width(n.text, note_size);
    const double x = std::max(left + 3, std::min(X(n.x), left + pw - 3 - w));
    const double y_lo = top + note_size + 2, y_hi = top + ph - 4;
    const auto free_at = [&](double y) {
      return std::ranges::none_of(placed, [&](const Box& b) {
        return x < b.x1 && b.x0 < x + w && y - note_size < b.y1 && b.y0 < y + 3;
      });
    };
    const double wanted = std::clamp(Y(n.y), y_lo, y_hi);
    double y = wanted;
    for (int k = 1; !free_at(y) && k < 40; ++k) {
      const double down = wanted + (note_size + 3) * k, up = wanted - (note_size + 3) * k;
      if (down <= y_hi && free_at(down))
        y = down;
      else if (up >= y_lo && free_at(up))
        y = up;
    }
    placed.push_back({x, x + w, y - note_size, y + 3});
    svg += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" font-size=\"{:g}\" fill=\"#333\">{}"
                       "</text>\n",
                       x, y, note_size, html_escape(n.text));
  }
  // Legend.
  double ly = top + 8;
  const double lx = left + pw + 14;
  for (const auto& e : legend) {
    const Series& s = *e.series;
    if (s.is_line)
      svg +=
          fmt::format("<line x1=\"{:.1f}\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\" "
                      "stroke=\"{}\" stroke-width=\"2\"{}/>\n",
                      lx, ly, lx + 22, ly, colour_of(s.style), dash_attribute(s.style, s.dashed));
    else
      svg += marker(s.style, lx + 11, ly);
    for (std::size_t i = 0; i < e.lines.size(); ++i)
      svg += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\">{}</text>\n", lx + 28,
                         ly + 4 + line_height * static_cast<double>(i), html_escape(e.lines[i]));
    ly += line_height * static_cast<double>(e.lines.size()) + 4;
  }
  svg += "</svg>\n";
  return svg;
}

} // namespace chute::app
