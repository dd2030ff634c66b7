#include "experiments/report/svg_bar_chart.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "experiments/report/html_text.h"
#include "experiments/report/svg_chart.h"

namespace silmocap {
namespace {

// Margins of the plot area, as svg_chart.cc's, with room under it for the group names.
constexpr double kLeft = 80, kRight = 16, kTop = 40, kBottom = 44;

std::string Num(double v) { return fmt::format("{:.1f}", v); }

std::string LegendSvg(const BarChart& chart) {
  // A bar's swatch is a 10 px block.
  std::vector<LegendEntry> entries;
  for (const BarSeries& s : chart.series) entries.push_back({s.name, s.colour});
  return LegendRowSvg(entries, kLeft, 20, 10);
}

double MaxValue(const BarChart& chart) {
  double hi = 0.0;
  for (const BarSeries& s : chart.series) {
    for (double v : s.values) {
      if (std::isfinite(v)) hi = std::max(hi, v);
    }
  }
  return hi > 0.0 ? hi : 1.0;
}

}  // namespace

std::string BarChartSvg(const BarChart& chart) {
  const double width = std::max(200, chart.width_px);
  const double height = std::max(120, chart.height_px);
  const double plot_w = width - kLeft - kRight;
  const double plot_h = height - kTop - kBottom;
  const std::vector<double> ticks = NiceTicks(0.0, MaxValue(chart) * 1.05, 5);
  // Headroom above the tallest bar, so that it does not touch the frame.
  const double top = std::max(ticks.empty() ? 1.0 : ticks.back(), MaxValue(chart) * 1.05);
  auto y_of = [&](double v) { return kTop + plot_h * (1.0 - v / top); };

  std::string svg = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"chart\" width=\"{0}\" height=\"{1}\" "
      "viewBox=\"0 0 {0} {1}\" role=\"img\" aria-label=\"{2}\">\n"
      "<text x=\"{3}\" y=\"14\" class=\"title\">{2}</text>\n",
      Num(width),
      Num(height),
      HtmlEscape(chart.title),
      Num(kLeft));
  svg += LegendSvg(chart);
  for (double t : ticks) {
    svg += fmt::format(
        "<line x1=\"{0}\" x2=\"{1}\" y1=\"{2}\" y2=\"{2}\" class=\"grid\"/>"
        "<text x=\"{3}\" y=\"{4}\" class=\"ytick\">{5}</text>\n",
        Num(kLeft),
        Num(width - kRight),
        Num(y_of(t)),
        Num(kLeft - 4),
        Num(y_of(t) + 4),
        fmt::format("{:g}", t));
  }
  const double groups = std::max<size_t>(1, chart.groups.size());
  const double group_w = plot_w / groups;
  const double bars = std::max<size_t>(1, chart.series.size());
  const double bar_w = group_w * 0.8 / bars;
  for (size_t g = 0; g < chart.groups.size(); ++g) {
    const double x0 = kLeft + group_w * static_cast<double>(g) + group_w * 0.1;
    for (size_t s = 0; s < chart.series.size(); ++s) {
      const BarSeries& series = chart.series[s];
      if (g >= series.values.size() || !std::isfinite(series.values[g])) continue;
      const double v = std::max(0.0, series.values[g]);
      svg += fmt::format(
          "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"{}\"><title>{}: {} = "
          "{:.2f}</title></rect>",
          Num(x0 + bar_w * static_cast<double>(s)),
          Num(y_of(v)),
          Num(std::max(1.0, bar_w - 1.0)),
          Num(kTop + plot_h - y_of(v)),
          HtmlEscape(series.colour),
          HtmlEscape(series.name),
          HtmlEscape(chart.groups[g]),
          v);
    }
    svg += fmt::format("<text x=\"{}\" y=\"{}\" class=\"xtick\">{}</text>\n",
                       Num(x0 + group_w * 0.4),
                       Num(kTop + plot_h + 14),
                       HtmlEscape(chart.groups[g]));
  }
  svg += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" class=\"frame\"/>\n",
                     Num(kLeft),
                     Num(kTop),
                     Num(plot_w),
                     Num(plot_h));
  svg +=
      fmt::format("<text transform=\"translate(14,{}) rotate(-90)\" class=\"ylabel\">{}</text>\n",
                  Num(kTop + plot_h / 2),
                  HtmlEscape(chart.y_label));
  svg += "</svg>\n";
  return svg;
}

}  // namespace silmocap
