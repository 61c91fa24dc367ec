#include "app/gui/widgets.h"

#include <imgui.h>

#include <algorithm>
#include <cstdio>

namespace sulci {

void tip(const char* text) {
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", text);
}

void xy_plot(const char* label, const std::vector<std::pair<float, float>>& points, float height) {
  ImGui::TextUnformatted(label);
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const float width = ImGui::GetContentRegionAvail().x;
  ImGui::InvisibleButton(label, ImVec2(width, height));
  ImDrawList* draw = ImGui::GetWindowDrawList();
  draw->AddRect(origin, ImVec2(origin.x + width, origin.y + height), IM_COL32(120, 120, 120, 255));
  if (points.size() < 2) return;
  float x0 = points[0].first, x1 = x0, y0 = points[0].second, y1 = y0;
  for (auto [x, y] : points) {
    x0 = std::min(x0, x);
    x1 = std::max(x1, x);
    y0 = std::min(y0, y);
    y1 = std::max(y1, y);
  }
  if (x1 - x0 < 1e-9f) x1 = x0 + 1e-9f;
  if (y1 - y0 < 1e-9f) y1 = y0 + 1e-9f;
  auto at = [&](std::pair<float, float> p) {
    return ImVec2(origin.x + 4 + (width - 8) * (p.first - x0) / (x1 - x0),
                  origin.y + height - 4 - (height - 8) * (p.second - y0) / (y1 - y0));
  };
  for (std::size_t i = 1; i < points.size(); ++i)
    draw->AddLine(at(points[i - 1]), at(points[i]), IM_COL32(240, 200, 90, 255), 1.5f);
  char text[96];
  std::snprintf(text, sizeof text, "y %.4g .. %.4g   x %.4g .. %.4g", double(y0), double(y1),
                double(x0), double(x1));
  ImGui::TextDisabled("%s", text);
}

}  // namespace sulci
