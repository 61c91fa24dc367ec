#include "app/gui/message_log.h"

#include <imgui.h>

namespace sulci {

bool MessageLog::is_error(const std::string& text) {
  return text.rfind("error", 0) == 0 || text.rfind("paused", 0) == 0;
}

void MessageLog::add(const std::string& text) {
  if (text.empty()) return;
  if (is_error(text)) {
    // The same error again (a stuck fault) counts; it does not pile up.
    for (Entry& e : errors_)
      if (e.text == text) {
        ++e.repeats;
        return;
      }
    errors_.push_back({text, true, false, 1});
    if (errors_.size() > kErrors) errors_.erase(errors_.begin());
    return;
  }
  if (!notices_.empty() && notices_.back().text == text) {
    ++notices_.back().repeats;
    return;
  }
  notices_.push_back({text, false, text.find("rolled back") != std::string::npos, 1});
  while (notices_.size() > kNotices) notices_.pop_front();
}

void MessageLog::set_status(const std::string& key, const std::string& text) {
  for (auto it = status_.begin(); it != status_.end(); ++it)
    if (it->first == key) {
      if (text.empty())
        status_.erase(it);
      else
        it->second = text;
      return;
    }
  if (!text.empty()) status_.push_back({key, text});
}

void MessageLog::dismiss_error(std::size_t index) {
  if (index < errors_.size()) errors_.erase(errors_.begin() + std::ptrdiff_t(index));
}

std::vector<std::string> MessageLog::status_lines() const {
  std::vector<std::string> out;
  for (const auto& s : status_) out.push_back(s.second);
  return out;
}

std::vector<std::string> MessageLog::all_lines() const {
  std::vector<std::string> out;
  auto counted = [](const Entry& e) {
    return e.repeats > 1 ? e.text + " (x" + std::to_string(e.repeats) + ")" : e.text;
  };
  for (const Entry& e : errors_) out.push_back(counted(e));
  for (const std::string& s : status_lines()) out.push_back(s);
  for (const Entry& e : notices_) out.push_back(counted(e));
  return out;
}

void draw_message_log(MessageLog& log) {
  const ImVec4 red(1.0f, 0.45f, 0.4f, 1.0f), amber(1.0f, 0.85f, 0.45f, 1.0f);
  std::size_t dismiss = log.errors().size();
  for (std::size_t k = 0; k < log.errors().size(); ++k) {
    const MessageLog::Entry& e = log.errors()[k];
    ImGui::PushID(int(k));
    if (ImGui::SmallButton("x")) dismiss = k;
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Dismiss this message");
    ImGui::SameLine();
    ImGui::PushStyleColor(ImGuiCol_Text, red);
    if (e.repeats > 1)
      ImGui::TextWrapped("%s (%d times)", e.text.c_str(), e.repeats);
    else
      ImGui::TextWrapped("%s", e.text.c_str());
    ImGui::PopStyleColor();
    ImGui::PopID();
  }
  if (dismiss < log.errors().size()) log.dismiss_error(dismiss);
  if (log.errors().size() > 1 && ImGui::SmallButton("dismiss all")) log.dismiss_all_errors();
  for (const std::string& s : log.status_lines()) {
    ImGui::PushStyleColor(ImGuiCol_Text, amber);
    ImGui::TextWrapped("%s", s.c_str());
    ImGui::PopStyleColor();
  }
  // Notices scroll in their own child, newest at the bottom.
  ImGui::BeginChild("notices", ImVec2(0, 0), false);
  const bool at_bottom = ImGui::GetScrollY() >= ImGui::GetScrollMaxY() - 1.0f;
  for (const MessageLog::Entry& e : log.notices()) {
    ImGui::PushStyleColor(ImGuiCol_Text,
                          e.warning ? amber : ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    if (e.repeats > 1)
      ImGui::TextWrapped("%s (%d times)", e.text.c_str(), e.repeats);
    else
      ImGui::TextWrapped("%s", e.text.c_str());
    ImGui::PopStyleColor();
  }
  if (at_bottom) ImGui::SetScrollHereY(1.0f);
  ImGui::EndChild();
}

}  // namespace sulci
