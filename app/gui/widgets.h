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

/// Ticks for [lo, hi] at 1, 2 or 5 times a power of ten, about `count` of them.
std::vector<double> nice_ticks(double lo, double hi, int count);

}  // namespace sulci
