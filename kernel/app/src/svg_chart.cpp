#include <algorithm>
#include <charconv>
#include <chord/app/svg_chart.hpp>
#include <chord/app/xml_text.hpp>
#include <cmath>
#include <cstdio>
#include <limits>

namespace chord {
namespace {

/// A pixel coordinate with one decimal (enough at 800 pixels), formatted by hand: a chart
/// has thousands of them, and snprintf costs more than the rest of the chart.
void coordinate(std::string& out, double v) {
  if (!(std::abs(v) < 1e9)) v = 0.0;  // off any picture (or NaN): never reached by the data
  const long tenths = std::lround(v * 10.0);
  // The digits from the last, into one small buffer appended once (a picture has thousands).
  unsigned long u = static_cast<unsigned long>(tenths < 0 ? -tenths : tenths);
  char text[24];
  char* p = text + sizeof text;
  *--p = static_cast<char>('0' + u % 10);
  *--p = '.';
  u /= 10;
  do {
    *--p = static_cast<char>('0' + u % 10);
    u /= 10;
  } while (u != 0);
  if (tenths < 0) *--p = '-';
  out.append(p, static_cast<std::size_t>(text + sizeof text - p));
}

/// A tick's number: as many decimals as the step needs, no "-0"; appended to `out`.
/// (std::to_chars with a precision writes what printf's %.3g and %.*f write, without
/// printf's format parsing.)
void append_tick_text(std::string& out, double v, double step) {
  if (std::abs(v) < step * 1e-9) v = 0.0;
  char text[64];  // %.10f of a number below 1e6 (or %.3g of any) fits
  const double magnitude = std::max(std::abs(v), step);
  std::to_chars_result r{};
  if (magnitude >= 1e6 || magnitude < 1e-4 || !std::isfinite(v)) {
    r = std::to_chars(text, text + sizeof text, v, std::chars_format::general, 3);
  } else {
    const int decimals = std::max(0, -static_cast<int>(std::floor(std::log10(step) + 1e-9)));
    r = std::to_chars(text, text + sizeof text, v, std::chars_format::fixed,
                      std::min(decimals, 10));
  }
  out.append(text, r.ptr);
}

/// A 1-2-5 step giving about `target` intervals over `range`.
double nice_step(double range, int target) {
  const double raw = range / target;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / magnitude;
  return (f < 1.5 ? 1.0 : f < 3.0 ? 2.0 : f < 7.0 ? 5.0 : 10.0) * magnitude;
}

struct Axis {
  double lo = 0.0, hi = 1.0, step = 0.2;
};

/// The data's range widened to whole steps (gnuplot's autoscale "extend"); a flat range
/// is opened around its value.
Axis make_axis(double lo, double hi, int target) {
  if (!(lo <= hi)) lo = 0.0, hi = 1.0;  // no finite data
  if (hi - lo <= 1e-12 * std::max(std::abs(lo), std::abs(hi))) {
    const double half = lo == 0.0 ? 1.0 : 0.1 * std::abs(lo);
    lo -= half;
    hi += half;
  }
  Axis a;
  a.step = nice_step(hi - lo, target);
  a.lo = std::floor(lo / a.step + 1e-9) * a.step;
  a.hi = std::ceil(hi / a.step - 1e-9) * a.step;
  return a;
}

constexpr double kLeft = 78.0, kRight = 22.0, kTop = 36.0, kBottom = 52.0;

void panel(std::string& out, const SvgPanel& p, double x0, double width, double height) {
  double lo[2] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  double hi[2] = {-lo[0], -lo[1]};
  const auto widen = [&](double x, double y) {
    if (!std::isfinite(x) || !std::isfinite(y)) return;
    lo[0] = std::min(lo[0], x), hi[0] = std::max(hi[0], x);
    lo[1] = std::min(lo[1], y), hi[1] = std::max(hi[1], y);
  };
  for (const SvgCurve& c : p.curves)
    for (const auto& q : c.points) widen(q[0], q[1]);
  for (const auto& [x, h] : p.bars) widen(x, h);
  if (!p.bars.empty()) lo[1] = std::min(lo[1], 0.0);

  const double left = x0 + kLeft, top = kTop, plot_w = width - kLeft - kRight,
               plot_h = height - kTop - kBottom;
  Axis ax, ay;
  if (!p.bars.empty()) {
    ax = Axis{lo[0] - 0.6, hi[0] + 0.6, 1.0};
    ay = make_axis(0.0, hi[1], 6);
    ay.lo = 0.0;
  } else if (p.equal_scale && lo[0] <= hi[0]) {
    // One scale for both axes: the range of the fuller direction, the other centred.
    const double span = std::max({hi[0] - lo[0], (hi[1] - lo[1]) * plot_w / plot_h, 1e-300});
    const double margin = 0.05 * span;
    const double cx = 0.5 * (lo[0] + hi[0]), cy = 0.5 * (lo[1] + hi[1]);
    const double half_x = 0.5 * span + margin, half_y = half_x * plot_h / plot_w;
    ax = Axis{cx - half_x, cx + half_x, nice_step(2 * half_x, 8)};
    ay = Axis{cy - half_y, cy + half_y, ax.step};
  } else {
    ax = make_axis(lo[0], hi[0], 7);
    ay = make_axis(lo[1], hi[1], 6);
  }
  const auto px = [&](double x) { return left + (x - ax.lo) / (ax.hi - ax.lo) * plot_w; };
  const auto py = [&](double y) { return top + (ay.hi - y) / (ay.hi - ay.lo) * plot_h; };

  // Grid and tick numbers.
  if (p.numbered) {
    std::string grid, numbers;
    const auto ticks = [](const Axis& a, double step) {
      std::vector<double> t;
      for (double v = std::ceil(a.lo / step - 1e-9) * step; v <= a.hi + 1e-9 * step; v += step)
        t.push_back(v);
      return t;
    };
    for (double v : ticks(ax, ax.step)) {
      const double x = px(v);
      grid += "M";
      coordinate(grid, x);
      grid += " ";
      coordinate(grid, top);
      grid += "V";
      coordinate(grid, top + plot_h);
      numbers += "<text x=\"";
      coordinate(numbers, x);
      numbers += "\" y=\"";
      coordinate(numbers, top + plot_h + 16);
      numbers += "\" text-anchor=\"middle\">";
      append_tick_text(numbers, v, ax.step);
      numbers += "</text>\n";
    }
    for (double v : ticks(ay, ay.step)) {
      const double y = py(v);
      grid += "M";
      coordinate(grid, left);
      grid += " ";
      coordinate(grid, y);
      grid += "H";
      coordinate(grid, left + plot_w);
      numbers += "<text x=\"";
      coordinate(numbers, left - 6);
      numbers += "\" y=\"";
      coordinate(numbers, y + 4);
      numbers += "\" text-anchor=\"end\">";
      append_tick_text(numbers, v, ay.step);
      numbers += "</text>\n";
    }
    out += "<path d=\"";
    out += grid;
    out += "\" stroke=\"#d8d8d8\" stroke-width=\"1\" fill=\"none\"/>\n";
    out += numbers;
  }
  out += "<rect x=\"";
  coordinate(out, left);
  out += "\" y=\"";
  coordinate(out, top);
  out += "\" width=\"";
  coordinate(out, plot_w);
  out += "\" height=\"";
  coordinate(out, plot_h);
  out += "\" fill=\"none\" stroke=\"#000000\" stroke-width=\"1\"/>\n";

  // Clip the data to the frame (a curve of equal scale may pass its edge).
  const std::string clip = "clip" + std::to_string(static_cast<long>(x0));
  out += "<clipPath id=\"" + clip + "\"><rect x=\"";
  coordinate(out, left);
  out += "\" y=\"";
  coordinate(out, top);
  out += "\" width=\"";
  coordinate(out, plot_w);
  out += "\" height=\"";
  coordinate(out, plot_h);
  out += "\"/></clipPath>\n<g clip-path=\"url(#" + clip + ")\">\n";
  if (!p.bars.empty()) {
    std::string boxes;
    for (const auto& [x, h] : p.bars) {
      if (!std::isfinite(x) || !std::isfinite(h)) continue;
      boxes += "M";
      coordinate(boxes, px(x - 0.3));
      boxes += " ";
      coordinate(boxes, py(0.0));
      boxes += "V";
      coordinate(boxes, py(h));
      boxes += "H";
      coordinate(boxes, px(x + 0.3));
      boxes += "V";
      coordinate(boxes, py(0.0));
      boxes += "Z";
    }
    out += "<path d=\"";
    out += boxes;
    out += "\" fill=\"#1f5fa8\" fill-opacity=\"0.6\" stroke=\"#1f5fa8\" stroke-width=\"1\"/>\n";
  }
  for (const SvgCurve& c : p.curves) {
    std::string d;
    d.reserve(16 * c.points.size());  // "L1234.5 678.9" a point
    bool pen_down = false;
    for (const auto& q : c.points) {
      if (!std::isfinite(q[0]) || !std::isfinite(q[1])) {
        pen_down = false;
        continue;
      }
      d += pen_down ? "L" : "M";
      coordinate(d, px(q[0]));
      d += " ";
      coordinate(d, py(q[1]));
      pen_down = true;
    }
    if (d.empty()) continue;
    const char* dots = c.dots ? " marker-start=\"url(#dot)\" marker-mid=\"url(#dot)\" "
                                "marker-end=\"url(#dot)\""
                              : "";
    out += "<path d=\"";
    out += d;
    out += "\" fill=\"none\" stroke=\"";
    out += xml_escaped(c.colour);
    out += "\" stroke-width=\"";
    append_tick_text(out, c.width, 0.1);
    out += "\" stroke-linejoin=\"round\"";
    if (c.dashed) out += " stroke-dasharray=\"6,4\"";
    out += dots;
    out += "/>\n";
  }
  out += "</g>\n";

  // Title and axis labels.
  out += "<text x=\"";
  coordinate(out, left + plot_w / 2);
  out +=
      "\" y=\"22\" text-anchor=\"middle\" font-size=\"14\">" + xml_escaped(p.title) + "</text>\n";
  if (!p.x_label.empty()) {
    out += "<text x=\"";
    coordinate(out, left + plot_w / 2);
    out += "\" y=\"";
    coordinate(out, height - 12);
    out += "\" text-anchor=\"middle\">" + xml_escaped(p.x_label) + "</text>\n";
  }
  if (!p.y_label.empty()) {
    out += "<text transform=\"translate(";
    coordinate(out, x0 + 16);
    out += ",";
    coordinate(out, top + plot_h / 2);
    out += ") rotate(-90)\" text-anchor=\"middle\">" + xml_escaped(p.y_label) + "</text>\n";
  }
}

}  // namespace

std::string svg_document(const std::vector<SvgPanel>& panels, int width, int height) {
  const std::string w = std::to_string(width), h = std::to_string(height);
  std::string out =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" +
      w + "\" height=\"" + h + "\" viewBox=\"0 0 " + w + " " + h +
      "\" font-family=\"Arial, Helvetica, sans-serif\" font-size=\"12\">\n"
      "<defs><marker id=\"dot\" viewBox=\"0 0 6 6\" refX=\"3\" refY=\"3\" markerWidth=\"3\" "
      "markerHeight=\"3\" markerUnits=\"strokeWidth\"><circle cx=\"3\" cy=\"3\" r=\"3\" "
      "fill=\"#1f5fa8\"/></marker></defs>\n"
      "<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n";
  const double panel_w = panels.empty() ? width : static_cast<double>(width) / panels.size();
  for (std::size_t i = 0; i < panels.size(); ++i)
    panel(out, panels[i], panel_w * static_cast<double>(i), panel_w, height);
  return out + "</svg>\n";
}

}  // namespace chord
