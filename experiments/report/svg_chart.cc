#include "experiments/report/svg_chart.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "experiments/report/html_text.h"

namespace silmocap {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Margins of the plot area inside the SVG, in pixels: room for tick labels and axis titles.
constexpr double kLeft = 80, kRight = 16, kTop = 40, kBottom = 40;
constexpr double kTickRowPx = 16;

struct Range {
  double lo = kInf, hi = -kInf;
  void Add(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  // A usable range: a single value or no value still gives a non-empty interval.
  void Settle() {
    if (!(lo <= hi)) lo = 0.0, hi = 1.0;
    if (hi - lo < 1e-12) hi = lo + 1.0;
  }
};

std::string Num(double v) { return fmt::format("{:.1f}", v); }

std::string TickLabel(double v, double step) {
  const int decimals = step >= 1.0 ? 0 : static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
  return fmt::format("{:.{}f}", v, std::max(0, decimals));
}

// Linear map of [lo, hi] onto [a, b].
struct Scale {
  double lo, hi, a, b;
  double operator()(double v) const { return a + (v - lo) * (b - a) / (hi - lo); }
};

std::string SeriesPath(const ChartSeries& s, const Scale& sx, const Scale& sy) {
  std::string d;
  bool pen_down = false;
  for (size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
    if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) {
      pen_down = false;
      continue;
    }
    d += pen_down ? 'L' : 'M';
    d += Num(sx(s.x[i]));
    d += ',';
    d += Num(sy(s.y[i]));
    pen_down = true;
  }
  return d;
}

}  // namespace

std::vector<double> NiceTicks(double lo, double hi, int count) {
  std::vector<double> ticks;
  if (!(hi > lo) || count < 1) return ticks;
  const double raw = (hi - lo) / count;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double step = magnitude;
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    step = m * magnitude;
    if (step >= raw) break;
  }
  // Multiples of the step (not a running sum, which drifts).
  const double first = std::ceil(lo / step - 1e-9);
  for (double i = first; i * step <= hi + step * 1e-9; i += 1.0)
    ticks.push_back(i == 0.0 ? 0.0 : i * step);
  return ticks;
}

namespace {

// The plot area and its scales, shared by the pieces below.
struct Layout {
  double width = 0.0;   // the whole SVG
  double plot_h = 0.0;  // the plot area's height
  Scale sx{0, 1, 0, 1};
  Scale sy{0, 1, 0, 1};
};

std::string LegendSvg(const LineChart& chart) {
  // A line of its own under the title, from the left; a line's swatch is a 4 px stroke.
  std::vector<LegendEntry> entries;
  for (const ChartSeries& s : chart.series) entries.push_back({s.name, s.colour});
  return LegendRowSvg(entries, kLeft, 24, 4);
}

}  // namespace

std::string LegendRowSvg(const std::vector<LegendEntry>& entries,
                         double left_px,
                         double swatch_y_px,
                         double swatch_height_px) {
  std::string svg;
  double x = left_px;
  for (const LegendEntry& e : entries) {
    svg += fmt::format(
        "<rect x=\"{}\" y=\"{}\" width=\"12\" height=\"{}\" fill=\"{}\"/>"
        "<text x=\"{}\" y=\"30\" class=\"legend\">{}</text>\n",
        Num(x),
        swatch_y_px,
        swatch_height_px,
        HtmlEscape(e.colour),
        Num(x + 16),
        HtmlEscape(e.name));
    x += 6.5 * static_cast<double>(e.name.size()) + 30.0;
  }
  return svg;
}

namespace {

// Grid, tick labels, the plot's frame, the vertical lines and the axis titles.
std::string AxesSvg(const LineChart& chart,
                    const Layout& l,
                    const std::vector<double>& xticks,
                    const std::vector<double>& yticks) {
  std::string svg;
  for (double t : yticks) {
    svg += fmt::format(
        "<line x1=\"{0}\" x2=\"{1}\" y1=\"{2}\" y2=\"{2}\" class=\"grid\"/>"
        "<text x=\"{3}\" y=\"{4}\" class=\"ytick\">{5}</text>\n",
        Num(kLeft),
        Num(l.width - kRight),
        Num(l.sy(t)),
        Num(kLeft - 4),
        Num(l.sy(t) + 4),
        TickLabel(t, yticks.size() > 1 ? yticks[1] - yticks[0] : 1.0));
  }
  for (double t : xticks) {
    svg += fmt::format("<text x=\"{}\" y=\"{}\" class=\"xtick\">{}</text>\n",
                       Num(l.sx(t)),
                       Num(kTop + l.plot_h + 14),
                       TickLabel(t, xticks.size() > 1 ? xticks[1] - xticks[0] : 1.0));
  }
  svg += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" class=\"frame\"/>\n",
                     Num(kLeft),
                     Num(kTop),
                     Num(l.width - kLeft - kRight),
                     Num(l.plot_h));
  for (const ChartVLine& v : chart.vlines) {
    svg += fmt::format(
        "<line x1=\"{0}\" x2=\"{0}\" y1=\"{1}\" y2=\"{2}\" stroke=\"{3}\" class=\"vline\"/>\n",
        Num(l.sx(v.x)),
        Num(kTop),
        Num(kTop + l.plot_h),
        HtmlEscape(v.colour));
  }
  svg += fmt::format("<text x=\"{}\" y=\"{}\" class=\"xlabel\">{}</text>\n",
                     Num((kLeft + l.width - kRight) / 2),
                     Num(kTop + l.plot_h + 32),
                     HtmlEscape(chart.x_label));
  svg +=
      fmt::format("<text transform=\"translate(14,{}) rotate(-90)\" class=\"ylabel\">{}</text>\n",
                  Num(kTop + l.plot_h / 2),
                  HtmlEscape(chart.y_label));
  return svg;
}

// One series: its line, then its points and their labels.
std::string SeriesSvg(const ChartSeries& s, const Layout& l) {
  const std::string colour = HtmlEscape(s.colour);
  std::string svg = fmt::format("<g class=\"series\" data-name=\"{}\">", HtmlEscape(s.name));
  if (s.lines) {
    svg += fmt::format("<path d=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"1.6\"/>",
                       SeriesPath(s, l.sx, l.sy),
                       colour);
  }
  for (size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
    if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
    if (s.points) {
      svg += fmt::format("<circle cx=\"{}\" cy=\"{}\" r=\"3.5\" fill=\"{}\"/>",
                         Num(l.sx(s.x[i])),
                         Num(l.sy(s.y[i])),
                         colour);
    }
    if (i < s.point_labels.size() && !s.point_labels[i].empty()) {
      svg += fmt::format("<text x=\"{}\" y=\"{}\" class=\"plabel\">{}</text>",
                         Num(l.sx(s.x[i]) + 5),
                         Num(l.sy(s.y[i]) - 5),
                         HtmlEscape(s.point_labels[i]));
    }
  }
  svg += "</g>\n";
  return svg;
}

// The tick rows below the axis titles: one row per kind, one lane per series of ticks.
std::string TickRowsSvg(const LineChart& chart, const Layout& l) {
  std::string svg;
  for (size_t r = 0; r < chart.tick_rows.size(); ++r) {
    const ChartTickRow& row = chart.tick_rows[r];
    const double y0 = kTop + l.plot_h + kBottom + kTickRowPx * static_cast<double>(r);
    svg += fmt::format("<text x=\"{}\" y=\"{}\" class=\"rowlabel\">{}</text>",
                       Num(kLeft - 4),
                       Num(y0 + 11),
                       HtmlEscape(row.label));
    const double lanes = std::max<size_t>(1, row.ticks.size());
    const double lane_h = (kTickRowPx - 4) / lanes;
    for (size_t lane = 0; lane < row.ticks.size(); ++lane) {
      const double top = y0 + 2 + lane_h * static_cast<double>(lane);
      for (double x : row.ticks[lane].x) {
        if (!std::isfinite(x)) continue;
        svg += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"3\" height=\"{}\" fill=\"{}\"/>",
                           Num(l.sx(x) - 1.5),
                           Num(top),
                           Num(std::max(1.5, lane_h - 0.5)),
                           HtmlEscape(row.ticks[lane].colour));
      }
    }
    svg += "\n";
  }
  return svg;
}

}  // namespace

std::string LineChartSvg(const LineChart& chart) {
  Layout l;
  l.width = std::max(200, chart.width_px);
  l.plot_h = std::max(100, chart.height_px) - kTop - kBottom;
  const double height =
      kTop + l.plot_h + kBottom + kTickRowPx * static_cast<double>(chart.tick_rows.size());

  Range xr, yr;
  for (const ChartSeries& s : chart.series) {
    for (double v : s.x) xr.Add(v);
    for (double v : s.y) yr.Add(v);
  }
  for (const ChartVLine& v : chart.vlines) xr.Add(v.x);
  if (std::isfinite(chart.y_min)) yr.lo = chart.y_min;
  if (std::isfinite(chart.y_max) && chart.y_max > yr.lo) yr.hi = chart.y_max;
  xr.Settle();
  yr.Settle();
  // Scatter plots get margins, so that the outermost points and their labels show.
  bool any_points = false;
  for (const ChartSeries& s : chart.series) any_points |= s.points;
  if (any_points) {
    const double pad = 0.04 * (xr.hi - xr.lo);
    xr.lo -= pad;
    xr.hi += pad;
    yr.hi += 0.06 * (yr.hi - yr.lo);  // and headroom for the top point's label
  }
  const std::vector<double> yticks = NiceTicks(yr.lo, yr.hi, 5);
  if (!yticks.empty()) yr.hi = std::max(yr.hi, yticks.back());
  l.sx = Scale{xr.lo, xr.hi, kLeft, l.width - kRight};
  l.sy = Scale{yr.lo, yr.hi, kTop + l.plot_h, kTop};

  std::string svg = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"chart\" width=\"{0}\" height=\"{1}\" "
      "viewBox=\"0 0 {0} {1}\" role=\"img\" aria-label=\"{2}\">\n",
      Num(l.width),
      Num(height),
      HtmlEscape(chart.title));
  svg += fmt::format(
      "<text x=\"{}\" y=\"14\" class=\"title\">{}</text>\n", Num(kLeft), HtmlEscape(chart.title));
  if (chart.legend) svg += LegendSvg(chart);
  svg += AxesSvg(chart, l, NiceTicks(xr.lo, xr.hi, 8), yticks);
  for (const ChartSeries& s : chart.series) svg += SeriesSvg(s, l);
  svg += TickRowsSvg(chart, l);
  svg += "</svg>\n";
  return svg;
}

}  // namespace silmocap
