#include "app/gui/widgets.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace sulci {

void tip(const char* text) {
  if (!ImGui::IsItemHovered()) return;
  // One item is hovered at a time: time how long it has been this one,
  // starting again when the mouse moves to another or comes back.
  static ImVec2 item(-1.0f, -1.0f);
  static double since = 0.0;
  static int last_frame = -1;
  const ImVec2 corner = ImGui::GetItemRectMin();
  const int frame = ImGui::GetFrameCount();
  const double now = ImGui::GetTime();
  if (corner.x != item.x || corner.y != item.y || frame > last_frame + 1) {
    item = corner;
    since = now;
  }
  last_frame = frame;
  if (now - since >= kTooltipDelay) {
    ImGui::BeginTooltip();
    ImGui::PushTextWrapPos(ImGui::GetFontSize() * 28.0f);
    ImGui::TextUnformatted(text);
    ImGui::PopTextWrapPos();
    ImGui::EndTooltip();
  }
}

std::vector<double> nice_ticks(double lo, double hi, int count) {
  std::vector<double> out;
  if (!(hi > lo) || count < 1) return out;
  const double raw = (hi - lo) / count, mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (double f : {1.0, 2.0, 5.0, 10.0})
    if (f * mag >= raw) {
      step = f * mag;
      break;
    }
  for (double t = std::ceil(lo / step - 1e-9) * step; t <= hi + 1e-9 * step; t += step)
    out.push_back(std::abs(t) < 1e-12 * step ? 0.0 : t);
  return out;
}

namespace {

std::string tick_label(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", v);
  return text;
}

}  // namespace

PlotRange plot_range(const std::vector<std::pair<float, float>>& points) {
  double x0 = 0, x1 = 1, y0 = 0, y1 = 1;
  if (!points.empty()) {
    x0 = x1 = points[0].first;
    y0 = y1 = points[0].second;
    for (auto [x, y] : points) {
      x0 = std::min(x0, double(x));
      x1 = std::max(x1, double(x));
      y0 = std::min(y0, double(y));
      y1 = std::max(y1, double(y));
    }
  }
  // A flat range gets room around it, so the line lies flat in the middle
  // instead of spanning float rounding noise.
  auto pad = [](double& lo, double& hi) {
    const double mid = 0.5 * (lo + hi), least = 1e-3 * std::max(1.0, std::abs(mid));
    if (hi - lo < least) {
      lo = mid - 0.5 * least;
      hi = mid + 0.5 * least;
    }
  };
  pad(x0, x1);
  pad(y0, y1);
  return {x0, x1, y0, y1};
}

void xy_plot(const char* title, const PlotAxes& axes,
             const std::vector<std::pair<float, float>>& points, float height) {
  ImGui::TextUnformatted(title);
  const PlotRange r = plot_range(points);
  const double x0 = r.x0, x1 = r.x1, y0 = r.y0, y1 = r.y1;
  const std::vector<double> yt = nice_ticks(y0, y1, 3), xt = nice_ticks(x0, x1, 4);
  float label_w = 0.0f;
  for (double t : yt) label_w = std::max(label_w, ImGui::CalcTextSize(tick_label(t).c_str()).x);
  const float line = ImGui::GetTextLineHeight();
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const float width = ImGui::GetContentRegionAvail().x;
  ImGui::InvisibleButton(title, ImVec2(width, height + 2.2f * line));
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const ImU32 frame = IM_COL32(120, 120, 120, 255), text = IM_COL32(190, 190, 190, 255);
  // The plotting area: right of the y labels, above the x labels and name.
  const float left = origin.x + label_w + 8.0f, right = origin.x + width - 4.0f;
  const float top = origin.y + 2.0f, bottom = origin.y + height;
  draw->AddRect(ImVec2(left, top), ImVec2(right, bottom), frame);
  auto px = [&](double x) { return float(left + (right - left) * (x - x0) / (x1 - x0)); };
  auto py = [&](double y) { return float(bottom - (bottom - top) * (y - y0) / (y1 - y0)); };
  for (double t : yt) {
    const float y = py(t);
    draw->AddLine(ImVec2(left - 4.0f, y), ImVec2(left, y), frame);
    const std::string s = tick_label(t);
    draw->AddText(ImVec2(left - 6.0f - ImGui::CalcTextSize(s.c_str()).x, y - 0.5f * line), text,
                  s.c_str());
  }
  for (double t : xt) {
    const float x = px(t);
    draw->AddLine(ImVec2(x, bottom), ImVec2(x, bottom + 4.0f), frame);
    const std::string s = tick_label(t);
    const float w = ImGui::CalcTextSize(s.c_str()).x;
    draw->AddText(ImVec2(std::clamp(x - 0.5f * w, left, right - w), bottom + 4.0f), text,
                  s.c_str());
  }
  // The axes' names: y in the top-left corner inside the frame, x centred below.
  draw->AddText(ImVec2(left + 4.0f, top + 2.0f), text, axes.y);
  const float xw = ImGui::CalcTextSize(axes.x).x;
  draw->AddText(ImVec2(0.5f * (left + right - xw), bottom + 4.0f + 1.1f * line), text, axes.x);
  if (points.size() < 2) return;
  draw->PushClipRect(ImVec2(left, top), ImVec2(right, bottom), true);
  for (std::size_t i = 1; i < points.size(); ++i)
    draw->AddLine(ImVec2(px(points[i - 1].first), py(points[i - 1].second)),
                  ImVec2(px(points[i].first), py(points[i].second)), IM_COL32(240, 200, 90, 255),
                  1.5f);
  draw->PopClipRect();
}

}  // namespace sulci
