#pragma once
/// @file widgets.h
/// Small Dear ImGui 1.86 helpers shared by the window's panels.

#include <string>
#include <utility>
#include <vector>

namespace sulci {

/// Seconds the mouse rests on an item before its tooltip shows: tooltips
/// that pop up at once cover the neighbouring controls.
inline constexpr double kTooltipDelay = 0.6;

/// A tooltip on the last item once the mouse has rested on it kTooltipDelay.
void tip(const char* text);

/// Names and units of a plot's axes.
struct PlotAxes {
  const char* x = "";
  const char* y = "";
};

/// An x-y line plot drawn with ImGui's draw list (1.86 has no 2-D plot):
/// a frame with ticks and their values on both axes, and the axes' names.
/// A flat line (all y equal) is drawn flat in the middle, its range padded.
void xy_plot(const char* title, const PlotAxes& axes,
             const std::vector<std::pair<float, float>>& points, float height);

/// The range a plot spans: the data's, each axis padded to at least 1e-3
/// of its magnitude (and at least 1e-3), so that a flat line, or one that
/// varies by float rounding only, lies flat in the middle.
struct PlotRange {
  double x0 = 0, x1 = 1, y0 = 0, y1 = 1;
};
PlotRange plot_range(const std::vector<std::pair<float, float>>& points);

/// Ticks for [lo, hi] at 1, 2 or 5 times a power of ten, about `count` of them.
std::vector<double> nice_ticks(double lo, double hi, int count);

}  // namespace sulci
