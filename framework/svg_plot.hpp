#pragma once
// Line charts as standalone SVG files: axes with round-number ticks, one polyline per series, a legend.
// Enough for the pictures a run leaves (stress–strain curves); opens in any browser.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace rockdem::svg {

struct Line {
  std::string name;
  std::vector<double> x, y;
  bool markers = false;  // points as circles (break points, envelope points) instead of a polyline
  int colour = -1;       // palette index (-1: the line's own index), so that related lines can share a colour
  bool dashed = false;
};

struct Chart {
  std::string title, x_label, y_label;
  std::vector<Line> lines;
  std::vector<std::pair<double, std::string>> marks;  // labelled vertical lines (stage bounds)
  std::string y2_label;                               // a second y axis on the right, for `right`
  std::vector<Line> right;                            // series drawn against the right axis (dashed)
};

namespace detail {
inline std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}
// Text as SVG holds it: a label such as "lateral < 0" must not open a tag.
inline std::string text(const std::string& raw) {
  std::string out;
  for (char ch : raw) {
    if (ch == '<') out += "&lt;";
    else if (ch == '>') out += "&gt;";
    else if (ch == '&') out += "&amp;";
    else out += ch;
  }
  return out;
}
inline double nice_step(double span, int target) {
  double raw = span / target, mag = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (raw <= m * mag) return m * mag;
  return 10 * mag;
}
inline const char* color(size_t k) {
  static const char* palette[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#17becf"};
  return palette[k % 7];
}
}  // namespace detail

// Draws `chart` into the box (x0, y0, w, h) of an SVG document.
inline std::string draw(const Chart& c, double x0, double y0, double w, double h) {
  using detail::num;
  double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;
  for (const auto& l : c.lines)
    for (size_t k = 0; k < l.x.size(); ++k) {
      if (!std::isfinite(l.x[k]) || !std::isfinite(l.y[k])) continue;
      xmin = std::min(xmin, l.x[k]), xmax = std::max(xmax, l.x[k]);
      ymin = std::min(ymin, l.y[k]), ymax = std::max(ymax, l.y[k]);
    }
  for (const auto& l : c.right)
    for (size_t k = 0; k < l.x.size(); ++k)
      if (std::isfinite(l.x[k])) xmin = std::min(xmin, l.x[k]), xmax = std::max(xmax, l.x[k]);
  if (xmin > xmax) xmin = 0, xmax = 1, ymin = 0, ymax = 1;
  if (xmax - xmin < 1e-300) xmax = xmin + 1;
  if (ymax - ymin < 1e-300) ymax = ymin + 1;
  const double xs = detail::nice_step(xmax - xmin, 6), ys = detail::nice_step(ymax - ymin, 6);
  xmin = std::floor(xmin / xs) * xs, xmax = std::ceil(xmax / xs) * xs;
  ymin = std::floor(ymin / ys) * ys, ymax = std::ceil(ymax / ys) * ys;
  const double L = x0 + 70, R = x0 + w - (c.right.empty() ? 20 : 70), T = y0 + 30, B = y0 + h - 45;
  auto px = [&](double x) { return L + (x - xmin) / (xmax - xmin) * (R - L); };
  auto py = [&](double y) { return B - (y - ymin) / (ymax - ymin) * (B - T); };
  std::string s;
  s += "<text x='" + num((L + R) / 2) + "' y='" + num(y0 + 18) + "' text-anchor='middle' font-size='14'>" + detail::text(c.title) + "</text>\n";
  s += "<rect x='" + num(L) + "' y='" + num(T) + "' width='" + num(R - L) + "' height='" + num(B - T) +
       "' fill='none' stroke='#444'/>\n";
  auto tick = [](double v, double step) { return std::abs(v) < 1e-9 * step ? 0.0 : v; };  // no "-2.8e-17"
  for (double x = xmin; x <= xmax + 0.5 * xs; x += xs) {
    s += "<line x1='" + num(px(x)) + "' y1='" + num(T) + "' x2='" + num(px(x)) + "' y2='" + num(B) + "' stroke='#ddd'/>\n";
    s += "<text x='" + num(px(x)) + "' y='" + num(B + 15) + "' text-anchor='middle' font-size='11'>" + num(tick(x, xs)) + "</text>\n";
  }
  for (double y = ymin; y <= ymax + 0.5 * ys; y += ys) {
    s += "<line x1='" + num(L) + "' y1='" + num(py(y)) + "' x2='" + num(R) + "' y2='" + num(py(y)) + "' stroke='#ddd'/>\n";
    s += "<text x='" + num(L - 5) + "' y='" + num(py(y) + 4) + "' text-anchor='end' font-size='11'>" + num(tick(y, ys)) + "</text>\n";
  }
  s += "<text x='" + num((L + R) / 2) + "' y='" + num(B + 35) + "' text-anchor='middle' font-size='12'>" + detail::text(c.x_label) + "</text>\n";
  s += "<text transform='translate(" + num(x0 + 15) + "," + num((T + B) / 2) + ") rotate(-90)' text-anchor='middle' font-size='12'>" +
       detail::text(c.y_label) + "</text>\n";
  for (size_t m = 0; m < c.marks.size(); ++m) {
    const auto& [x, label] = c.marks[m];
    if (!std::isfinite(x) || x < xmin || x > xmax) continue;
    s += "<line x1='" + num(px(x)) + "' y1='" + num(T) + "' x2='" + num(px(x)) + "' y2='" + num(B) +
         "' stroke='#888' stroke-dasharray='4,3'/>\n";
    // Staggered: stage bounds often lie close together. Near the right edge a label reads leftwards, so that
    // it stays inside the plot.
    const bool near_right = px(x) > R - 90;
    s += "<text x='" + num(px(x) + (near_right ? -3 : 3)) + "' y='" + num(T + 12 + 11 * double(m % 4)) + "'" +
         (near_right ? " text-anchor='end'" : "") + " font-size='10' fill='#555'>" + detail::text(label) + "</text>\n";
  }
  std::vector<std::pair<double, double>> drawn;  // every plotted point and label, in pixels, to place the legend
  for (size_t m = 0; m < c.marks.size(); ++m)
    if (std::isfinite(c.marks[m].first) && c.marks[m].first >= xmin && c.marks[m].first <= xmax)
      for (double dx = -40; dx <= 40; dx += 10) drawn.push_back({px(c.marks[m].first) + dx, T + 8 + 11 * double(m % 4)});
  for (size_t k = 0; k < c.lines.size(); ++k) {
    const Line& l = c.lines[k];
    for (size_t q = 0; q < l.x.size(); ++q)
      if (std::isfinite(l.x[q]) && std::isfinite(l.y[q])) drawn.push_back({px(l.x[q]), py(l.y[q])});
    std::string pts;
    for (size_t q = 0; q < l.x.size(); ++q)
      if (std::isfinite(l.x[q]) && std::isfinite(l.y[q])) pts += num(px(l.x[q])) + "," + num(py(l.y[q])) + " ";
    const std::string colour = detail::color(l.colour >= 0 ? size_t(l.colour) : k);
    if (l.markers) {
      for (size_t q = 0; q < l.x.size(); ++q)
        if (std::isfinite(l.x[q]) && std::isfinite(l.y[q]))
          s += "<circle cx='" + num(px(l.x[q])) + "' cy='" + num(py(l.y[q])) + "' r='4' fill='none' stroke='" +
               colour + "' stroke-width='2'/>\n";
    } else {
      s += "<polyline fill='none' stroke='" + colour + "' stroke-width='1.5'" + (l.dashed ? " stroke-dasharray='6,3'" : "") +
           " points='" + pts + "'/>\n";
    }
  }
  if (!c.right.empty()) {
    double y2max = 0;
    for (const auto& l : c.right)
      for (double y : l.y)
        if (std::isfinite(y)) y2max = std::max(y2max, y);
    if (y2max <= 0) y2max = 1;
    const double y2s = detail::nice_step(y2max, 5);
    y2max = std::ceil(y2max / y2s) * y2s;
    auto py2 = [&](double y) { return B - y / y2max * (B - T); };
    for (double y = 0; y <= y2max + 0.5 * y2s; y += y2s)
      s += "<text x='" + num(R + 5) + "' y='" + num(py2(y) + 4) + "' font-size='11' fill='#555'>" + num(y) + "</text>\n";
    s += "<text transform='translate(" + num(x0 + w - 12) + "," + num((T + B) / 2) + ") rotate(90)' text-anchor='middle' font-size='12' fill='#555'>" +
         detail::text(c.y2_label) + "</text>\n";
    for (size_t k = 0; k < c.right.size(); ++k) {
      const Line& l = c.right[k];
      std::string pts;
      for (size_t q = 0; q < l.x.size(); ++q)
        if (std::isfinite(l.x[q]) && std::isfinite(l.y[q])) {
          pts += num(px(l.x[q])) + "," + num(py2(l.y[q])) + " ";
          drawn.push_back({px(l.x[q]), py2(l.y[q])});
        }
      s += "<polyline fill='none' stroke='#555' stroke-dasharray='5,3' stroke-width='1.2' points='" + pts + "'/>\n";
    }
  }
  // The legend, on a white box, in whichever corner of the plot covers the fewest plotted points and labels.
  std::vector<std::pair<std::string, std::string>> legend;  // text, colour
  for (size_t k = 0; k < c.lines.size(); ++k)
    legend.push_back({c.lines[k].name + (c.lines[k].dashed ? " (dashed)" : ""),
                      detail::color(c.lines[k].colour >= 0 ? size_t(c.lines[k].colour) : k)});
  for (const Line& l : c.right) legend.push_back({l.name + " (right axis, dashed)", "#555"});
  if (!legend.empty()) {
    size_t longest = 0;
    for (const auto& [text, colour] : legend) longest = std::max(longest, text.size());
    const double box_w = 6.2 * double(longest) + 12, box_h = 14 * double(legend.size()) + 8;
    const double corners[4][2] = {{R - 6 - box_w, T + 4}, {L + 6, T + 4}, {R - 6 - box_w, B - 4 - box_h}, {L + 6, B - 4 - box_h}};
    size_t best = 0, fewest = SIZE_MAX;
    for (size_t k = 0; k < 4; ++k) {
      size_t covered = 0;
      for (const auto& [x, y] : drawn)
        covered += x >= corners[k][0] && x <= corners[k][0] + box_w && y >= corners[k][1] && y <= corners[k][1] + box_h;
      if (covered < fewest) fewest = covered, best = k;
    }
    const double left = corners[best][0], top = corners[best][1];
    s += "<rect x='" + num(left) + "' y='" + num(top) + "' width='" + num(box_w) + "' height='" + num(box_h) +
         "' fill='white' fill-opacity='0.85' stroke='#ccc'/>\n";
    for (size_t k = 0; k < legend.size(); ++k)
      s += "<text x='" + num(left + box_w - 6) + "' y='" + num(top + 16 + 14 * double(k)) + "' text-anchor='end' font-size='11' fill='" +
           legend[k].second + "'>" + detail::text(legend[k].first) + "</text>\n";
  }
  return s;
}

// Charts stacked vertically in one document.
inline std::string document(const std::vector<Chart>& charts, double width = 640, double chart_height = 320) {
  std::string s = "<svg xmlns='http://www.w3.org/2000/svg' width='" + detail::num(width) + "' height='" +
                  detail::num(chart_height * double(charts.size())) + "' font-family='sans-serif'>\n" +
                  "<rect width='100%' height='100%' fill='white'/>\n";
  for (size_t k = 0; k < charts.size(); ++k) s += draw(charts[k], 0, chart_height * double(k), width, chart_height);
  return s + "</svg>\n";
}

}  // namespace rockdem::svg
