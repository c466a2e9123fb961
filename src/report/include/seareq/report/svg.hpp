#pragma once
// Small SVG helpers for the report's figures: number formatting, tick choice, linear scales, the viridis
// colour map, and a plot frame (axes with ticks, tick labels and axis titles). Everything returns strings
// of SVG markup; there is no DOM and no state beyond the values passed in.

#include <array>
#include <string>
#include <string_view>
#include <vector>

namespace seareq::report {

// Escapes &, <, >, " and ' for text and attribute values.
std::string escape(std::string_view text);

// A number for display: up to `digits` significant digits, no trailing zeros, "−" as the minus sign.
std::string label(double value, int digits = 4);
// A number for an attribute or coordinate: shortest round-trip, ASCII.
std::string attr(double value);

// "Nice" tick values (steps of 1, 2, 2.5 or 5 × 10^k) covering [lo, hi] with about `target` ticks; every
// returned tick lies inside [lo, hi] (up to rounding). lo == hi gives {lo}. Requires finite lo <= hi.
std::vector<double> nice_ticks(double lo, double hi, int target = 5);
// [lo, hi] widened outward to the nearest multiples of the nice step (for data axes that start at a tick).
std::array<double, 2> nice_range(double lo, double hi, int target = 5);

// Maps [d0, d1] linearly onto [r0, r1] (pixels). A degenerate domain maps to the middle of the range.
struct Scale {
  double d0, d1, r0, r1;
  double operator()(double v) const;
};

// Viridis, t in [0, 1] (clamped): dark purple #440154 at 0, yellow #fde725 at 1. Returns "#rrggbb".
std::string viridis(double t);

// A plot area at (left, top) of size width × height inside an SVG, with the data ranges of both axes.
struct Frame {
  double left, top, width, height;
  Scale x, y;  // y's range runs bottom → top
};
Frame make_frame(double left, double top, double width, double height, std::array<double, 2> x_range,
                 std::array<double, 2> y_range);

// Axes of a frame: a box, ticks and tick labels on the bottom and left, the axis titles (with units), and
// light grid lines when `grid`. Tick positions are given (e.g. grid values of a heatmap) or nice_ticks.
std::string axes(const Frame& frame, const std::vector<double>& x_ticks, const std::vector<double>& y_ticks,
                 std::string_view x_title, std::string_view y_title, bool grid = true);

// An <svg> element with a viewBox of width × height, id and class, wrapping body.
std::string svg_element(std::string_view id, std::string_view css_class, double width, double height,
                        const std::string& body, std::string_view aria_label);

// <line> and <rect> with a class; extra is raw attribute text (e.g. data-* and fill) or empty.
std::string line(std::string_view css_class, double x1, double y1, double x2, double y2);
std::string rect(std::string_view css_class, double x, double y, double w, double h, std::string_view extra);

// <text> at (x, y) with the given anchor (start|middle|end) and class.
std::string text(double x, double y, std::string_view content, std::string_view anchor = "start",
                 std::string_view css_class = "");

}  // namespace seareq::report
