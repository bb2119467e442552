#pragma once
// A small x-y plot written as standalone SVG: lines, markers, axes with round-number ticks and a
// legend. Enough for yield loci, Mohr circles, flow functions and later trajectories; no plotting
// library in Debian 12 writes SVG from C++ without pulling in a GUI stack.

#include <string>
#include <vector>

namespace chute::app {

class SvgPlot {
public:
  SvgPlot(std::string title, std::string x_label, std::string y_label);

  void line(std::string label, std::vector<double> x, std::vector<double> y, int colour,
            bool dashed = false);
  void markers(std::string label, std::vector<double> x, std::vector<double> y, int colour);
  /// A text note at data coordinates (dimensions, part names).
  void note(double x, double y, std::string text);
  /// One unit on x is as long as one unit on y (circles stay round).
  void equal_aspect() { equal_aspect_ = true; }
  void x_from_zero() { x_from_zero_ = true; }
  void y_from_zero() { y_from_zero_ = true; }
  bool empty() const { return series_.empty(); }

  std::string render(int width = 760, int height = 500) const;

private:
  struct Series {
    std::string label;
    std::vector<double> x, y;
    int colour = 0;
    bool is_line = true, dashed = false;
  };
  std::string title_, x_label_, y_label_;
  std::vector<Series> series_;
  struct Note {
    double x, y;
    std::string text;
  };
  std::vector<Note> notes_;
  bool equal_aspect_ = false, x_from_zero_ = false, y_from_zero_ = false;
};

} // namespace chute::app
