#include "mhs/robot/svg_map.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>

namespace mhs::robot {

std::string rounded(double v, int decimals) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(decimals) << v;
  return s.str();
}

void svg_canvas::frame(double width_m, double height_m, double scale) {
  width_m_ = width_m;
  scale_ = scale;
  w_ = width_m * scale_;
  h_ = height_m * scale_;
  body_ << std::fixed << std::setprecision(1);
  body_ << "<rect x=\"0\" y=\"0\" width=\"" << w_ << "\" height=\"" << h_ << "\" fill=\"#ffffff\"/>\n";
}

svg_canvas::svg_canvas(double x0, double y0, double x1, double y1, double max_pixels)
    : origin_x_(x0), origin_y_(y0) {
  frame(x1 - x0, y1 - y0, max_pixels / std::max(x1 - x0, y1 - y0));
}

svg_canvas::svg_canvas(const costmap& m, std::uint8_t blocked_from, bool y_down, double max_pixels)
    : origin_x_(m.origin_x), origin_y_(m.origin_y), y_down_(y_down) {
  const int longer = std::max(m.width, m.height);
  const int block = std::max(1, static_cast<int>(std::ceil(longer / max_pixels)));
  // Pixels per metre: the map at most max_pixels wide, a cell at most 12 pixels.
  frame(m.width * m.cell_size, m.height * m.cell_size,
        std::min(max_pixels / (longer * m.cell_size), 12.0 / m.cell_size));
  // Blocks of block x block cells; runs along each row become one subpath of their shade's
  // path (a few bytes a run, so a large map stays a small file).
  std::ostringstream shade_paths[2];
  for (int by = 0; by < m.height; by += block) {
    int run_start = -1, run_shade = -1;
    const auto flush = [&](int bx_end) {
      if (run_start < 0 || run_shade < 0) return;
      const double x0 = px(m.origin_x + run_start * m.cell_size);
      const double x1 = px(m.origin_x + bx_end * m.cell_size);
      const double ya = py(m.origin_y + by * m.cell_size);
      const double yb = py(m.origin_y + std::min(by + block, m.height) * m.cell_size);
      auto& out = shade_paths[run_shade];
      out << std::fixed << std::setprecision(1) << 'M' << x0 << ' ' << std::min(ya, yb) << 'h'
          << x1 - x0 << 'v' << std::fabs(yb - ya) << 'h' << x0 - x1 << 'z';
    };
    for (int bx = 0; bx < m.width; bx += block) {
      int worst = 0;
      for (int y = by; y < std::min(by + block, m.height); ++y)
        for (int x = bx; x < std::min(bx + block, m.width); ++x)
          worst = std::max<int>(worst, m.at(x, y));
      // Blocked (0): dark grey; costly but passable, an inflated map's margin (1): light grey;
      // free: nothing.
      const int shade = worst >= blocked_from ? 0 : worst > 0 ? 1 : -1;
      if (shade != run_shade) {
        flush(bx);
        run_start = bx;
        run_shade = shade;
      }
    }
    flush(m.width);
  }
  const char* fills[2] = {"rgb(60,60,60)", "rgb(215,215,215)"};
  for (int k : {1, 0})
    if (!shade_paths[k].str().empty())
      body_ << "<path fill=\"" << fills[k] << "\" d=\"" << shade_paths[k].str() << "\"/>\n";
}

double svg_canvas::px(double wx) const { return (wx - origin_x_) * scale_; }
double svg_canvas::py(double wy) const {
  const double d = (wy - origin_y_) * scale_;
  return y_down_ ? d : h_ - d;
}

void svg_canvas::polyline(const std::vector<point2>& pts, const std::string& colour, double width) {
  body_ << "<polyline fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"" << width << "\" points=\"";
  for (const point2 p : pts)
    body_ << px(p.x) << ',' << py(p.y) << ' ';
  body_ << "\"/>\n";
}

void svg_canvas::polygon(const std::vector<point2>& pts, const std::string& stroke, const std::string& fill) {
  body_ << "<polygon fill=\"" << fill << "\" stroke=\"" << stroke << "\" stroke-width=\"1\" points=\"";
  for (const point2 p : pts)
    body_ << px(p.x) << ',' << py(p.y) << ' ';
  body_ << "\"/>\n";
}

void svg_canvas::circle(point2 c, double r, const std::string& stroke, const std::string& fill) {
  body_ << "<circle cx=\"" << px(c.x) << "\" cy=\"" << py(c.y) << "\" r=\"" << std::max(r * scale_, 1.0)
        << "\" fill=\"" << fill << "\" stroke=\"" << stroke << "\" stroke-width=\"1\"/>\n";
}

void svg_canvas::dot(point2 c, double r, const std::string& fill) {
  body_ << "<circle cx=\"" << px(c.x) << "\" cy=\"" << py(c.y) << "\" r=\"" << r << "\" fill=\"" << fill
        << "\"/>\n";
}

std::string svg_canvas::finish(const std::string& title,
                               const std::vector<std::pair<std::string, std::string>>& legend) {
  const double pad = 10, head = 24, foot = 22 + 16.0 * static_cast<double>(legend.size());
  const double W = std::max(w_ + 2 * pad, 360.0), H = h_ + head + foot + pad;
  std::ostringstream s;
  s << std::fixed << std::setprecision(1);
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H
    << "\" viewBox=\"0 0 " << W << ' ' << H << "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  // The title in one line that fits: about 6.5 px a character at 12 px.
  const std::size_t fit = static_cast<std::size_t>(std::max(20.0, (W - 2 * pad) / 6.5));
  const std::string t = title.size() > fit ? title.substr(0, fit - 1) + "\u2026" : title;
  s << "<text x=\"" << pad << "\" y=\"16\">" << t << "</text>\n";
  s << "<g transform=\"translate(" << pad << ',' << head << ")\">\n" << body_.str() << "</g>\n";
  // Scale bar: a round length near a fifth of the map's width.
  const double target = width_m_ / 5;
  const double p10 = std::pow(10.0, std::floor(std::log10(std::max(target, 1e-9))));
  const double len = target >= 5 * p10 ? 5 * p10 : target >= 2 * p10 ? 2 * p10 : p10;
  const double y0 = head + h_ + 14;
  s << "<line x1=\"" << pad << "\" y1=\"" << y0 << "\" x2=\"" << pad + len * scale_ << "\" y2=\"" << y0
    << "\" stroke=\"#000\" stroke-width=\"3\"/>\n";
  s << "<text x=\"" << pad + len * scale_ + 6 << "\" y=\"" << y0 + 4 << "\">" << rounded(len, len < 1 ? 2 : 0)
    << " m</text>\n";
  double ly = y0 + 18;
  for (const auto& [colour, label] : legend) {
    s << "<rect x=\"" << pad << "\" y=\"" << ly - 9 << "\" width=\"12\" height=\"10\" fill=\"" << colour
      << "\"/><text x=\"" << pad + 18 << "\" y=\"" << ly << "\">" << label << "</text>\n";
    ly += 16;
  }
  s << "</svg>\n";
  return s.str();
}

} // namespace mhs::robot
