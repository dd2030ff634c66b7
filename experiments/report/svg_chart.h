// Line and scatter charts as standalone SVG text, written by C++ so that every plot of the HTML
// pages (report.html, review.html, index.html) comes from the same code path as the data it
// shows, with no Python or plotting library at run time (docs/decisions.md, "One plot path").
#pragma once

#include <string>
#include <vector>

namespace silmocap {

// One series: points (x[i], y[i]); a non-finite y breaks the line there.
struct ChartSeries {
  std::string name;
  std::string colour;  // any CSS colour, e.g. "#1f77b4"
  std::vector<double> x;
  std::vector<double> y;
  std::vector<std::string> point_labels;  // optional, one per point (drawn beside it)
  bool lines = true;                      // join consecutive finite points
  bool points = false;                    // a dot per finite point
};

// A vertical line across the plot at `x` (e.g. a key frame).
struct ChartVLine {
  double x = 0.0;
  std::string colour = "#bbbbbb";
};

// A row of ticks under the plot: one tick at each x (e.g. the frames where a user gave inputs
// of one kind); `lane` shifts a series of ticks within the row so that several share it.
struct ChartTickRow {
  std::string label;  // drawn left of the row
  struct Ticks {
    std::string colour;
    std::vector<double> x;
  };
  std::vector<Ticks> ticks;
};

struct LineChart {
  std::string title;
  std::string x_label;
  std::string y_label;
  int width_px = 760;   // whole SVG, > 200
  int height_px = 240;  // plot area plus axes, > 100 (tick rows add below)
  double y_min = 0.0;   // NaN = from the data
  double y_max = 0.0;   // NaN or <= y_min = from the data
  std::vector<ChartSeries> series;
  std::vector<ChartVLine> vlines;
  std::vector<ChartTickRow> tick_rows;
  bool legend = true;  // series names with their colours, above the plot
};

// The chart as an <svg> element (no XML prologue, for inlining in HTML). Text is escaped.
std::string LineChartSvg(const LineChart& chart);

// One entry of a chart's legend.
struct LegendEntry {
  std::string name;
  std::string colour;
};

// A legend row from x = `left_px` with its text's baseline at y = 30: per entry a swatch
// `swatch_height_px` tall from y = `swatch_y_px` (a line's stroke, a bar's block) and the name
// beside it. Text is escaped. Shared by the line and the bar charts, which differ only in the
// swatch.
std::string LegendRowSvg(const std::vector<LegendEntry>& entries,
                         double left_px,
                         double swatch_y_px,
                         double swatch_height_px);

// Tick positions for [lo, hi]: about `count` round values (1, 2 or 5 times a power of ten).
std::vector<double> NiceTicks(double lo, double hi, int count);

}  // namespace silmocap
