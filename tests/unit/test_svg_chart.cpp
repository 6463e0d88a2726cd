// SVG charts written by chord (svg_chart.hpp): the document's size, ticks at 1-2-5 steps
// covering the data, one path per curve through every point, and text escaped for XML.

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <chord/app/svg_chart.hpp>
#include <cmath>
#include <cstdio>
#include <string>

namespace {

using chord::SvgCurve;
using chord::SvgPanel;

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(SvgChart, TicksCoverTheDataAtNiceSteps) {
  SvgPanel p;
  p.title = "load factor against node3.uy";
  p.x_label = "node3.uy";
  p.y_label = "load factor";
  SvgCurve c;
  for (int i = 0; i <= 10; ++i) c.points.push_back({-0.93 * i, 0.185 * i});  // to -9.3, 1.85
  p.curves.push_back(c);
  const std::string svg = chord::svg_document({p}, 800, 560);
  EXPECT_NE(svg.find("width=\"800\" height=\"560\""), std::string::npos);
  // x from -10 to 0 by 2, y from 0 to 2 by 0.5 (widened to whole steps).
  for (const char* tick : {">-10</text>", ">-2</text>", ">0</text>", ">0.5</text>", ">2.0</text>"})
    EXPECT_NE(svg.find(tick), std::string::npos) << tick;
  EXPECT_EQ(svg.find(">2.5</text>"), std::string::npos);
  // The curve: one move and ten lines.
  const std::string curve = svg.substr(svg.rfind("<path d=\"M"));
  EXPECT_EQ(std::count(curve.begin(), curve.begin() + static_cast<long>(curve.find('"', 9)), 'L'),
            10);
  EXPECT_NE(svg.find(">load factor against node3.uy</text>"), std::string::npos);
}

TEST(SvgChart, NonFiniteBreaksTheLineAndTextIsEscaped) {
  SvgPanel p;
  p.title = "a <b> & \"c\"";
  SvgCurve c;
  c.points = {{0, 0}, {1, 1}, {std::nan(""), 0}, {2, 0}, {3, 1}};
  p.curves.push_back(c);
  const std::string svg = chord::svg_document({p}, 400, 300);
  EXPECT_NE(svg.find("a &lt;b&gt; &amp; &quot;c&quot;"), std::string::npos);
  EXPECT_EQ(svg.find("<b>"), std::string::npos);
  const std::string curve = svg.substr(svg.rfind("<path d=\"M"));
  const std::string d = curve.substr(9, curve.find('"', 9) - 9);
  EXPECT_EQ(std::count(d.begin(), d.end(), 'M'), 2);  // two pieces
  EXPECT_EQ(std::count(d.begin(), d.end(), 'L'), 2);
  EXPECT_EQ(d.find("nan"), std::string::npos);
}

TEST(SvgChart, BarsAndPanelsSideBySide) {
  SvgPanel periods, frequencies;
  periods.bars = {{1, 0.47}, {2, 0.36}, {3, 0.16}};
  frequencies.bars = {{1, 2.1}, {2, 2.8}, {3, 6.4}};
  const std::string svg = chord::svg_document({periods, frequencies}, 800, 560);
  EXPECT_EQ(count(svg, "<clipPath"), 2u);                 // one plot area each
  EXPECT_EQ(count(svg, "Z"), 6u);                         // three boxes each
  EXPECT_NE(svg.find(">0.0</text>"), std::string::npos);  // the bars start at 0
}

// Tick numbers as printf writes them (%.*f with the step's decimals; %.3g for the very large
// and the very small): chord formats them with std::to_chars, which the standard defines as
// printf's text.
TEST(SvgChart, TickNumbersArePrintfsText) {
  for (const double scale : {1e-6, 3e-3, 0.07, 1.0, 45.0, 2.5e4, 7e7}) {
    SvgPanel p;
    SvgCurve c;
    for (int i = 0; i <= 8; ++i)
      c.points.push_back({-scale * i * 0.37, scale * (i * i - 20) * 0.11});
    p.curves.push_back(c);
    const std::string svg = chord::svg_document({p}, 800, 560);
    // Each tick's text, printed again by printf from the number it reads as.
    std::size_t ticks = 0;
    for (auto at = svg.find("text-anchor=\"middle\">"); at != std::string::npos;
         at = svg.find("text-anchor=\"middle\">", at + 1)) {
      const auto begin = at + 21, end = svg.find("</text>", begin);
      const std::string text = svg.substr(begin, end - begin);
      if (text.empty() || !(std::isdigit(static_cast<unsigned char>(text.back())))) continue;
      const double v = std::stod(text);
      const auto dot = text.find('.');
      char printed[64];
      if (text.find('e') != std::string::npos)
        std::snprintf(printed, sizeof printed, "%.3g", v);
      else
        std::snprintf(printed, sizeof printed, "%.*f",
                      dot == std::string::npos ? 0 : static_cast<int>(text.size() - dot - 1), v);
      EXPECT_EQ(text, printed) << scale;
      ++ticks;
    }
    EXPECT_GE(ticks, 3u) << scale;
  }
}

}  // namespace
