// Drawing a costmap or a world box, and robot shapes, into an SVG picture, shared by every domain
// that draws a plan (the car's too): the map scaled to at most `max_pixels` on its longer side
// (each drawn block is as dark as its worst cell), world-to-picture coordinates, a title line, a
// legend and a scale bar. Numbers print rounded to what a reader needs.
#pragma once

#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "mhs/robot/costmap.hpp"
#include "mhs/robot/swept_cells.hpp"

namespace mhs::robot {

class svg_canvas {
public:
  /// y_down: draw the map's row 0 at the top (files that list rows top down).
  svg_canvas(const costmap& m, std::uint8_t blocked_from, bool y_down, double max_pixels = 800);
  /// An empty white world box [x0, x1] x [y0, y1] (metres, y up).
  svg_canvas(double x0, double y0, double x1, double y1, double max_pixels = 800);

  double px(double wx) const;
  double py(double wy) const;
  double scale() const { return scale_; }
  std::ostringstream& body() { return body_; }

  void polyline(const std::vector<point2>& pts, const std::string& colour, double width);
  void polygon(const std::vector<point2>& pts, const std::string& stroke, const std::string& fill);
  void circle(point2 c, double radius_m, const std::string& stroke, const std::string& fill);
  void dot(point2 c, double radius_px, const std::string& fill);
  /// Title (shortened to fit), legend entries {colour, label} and a scale bar; returns the SVG.
  std::string finish(const std::string& title, const std::vector<std::pair<std::string, std::string>>& legend);

private:
  /// The picture's size and scale for a world box of that size, and its white background.
  void frame(double width_m, double height_m, double scale);

  double origin_x_ = 0, origin_y_ = 0, width_m_ = 0;
  bool y_down_ = false;
  double scale_ = 1, w_ = 0, h_ = 0;
  std::ostringstream body_;
};

/// A number rounded to `decimals` places, without trailing noise.
std::string rounded(double v, int decimals);

} // namespace mhs::robot
