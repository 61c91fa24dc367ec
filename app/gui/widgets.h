#pragma once
/// @file widgets.h
/// Small Dear ImGui 1.86 helpers shared by the window's panels.

#include <string>
#include <utility>
#include <vector>

namespace sulci {

/// A tooltip on the last item while the mouse is over it.
void tip(const char* text);

/// A small x-y line plot drawn with ImGui's draw list (1.86 has no 2-D plot).
void xy_plot(const char* label, const std::vector<std::pair<float, float>>& points, float height);

}  // namespace sulci
