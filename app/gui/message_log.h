#pragma once
/// @file message_log.h
/// The window's messages: notices that scroll away, errors kept until they
/// are dismissed, and keyed status lines (frame recording, a movie being
/// made) that are replaced in place instead of added. A message equal to the
/// newest one is counted, not repeated.

#include <cstdint>
#include <deque>
#include <string>
#include <vector>

namespace sulci {

class MessageLog {
 public:
  struct Entry {
    std::string text;
    bool error = false;
    bool warning = false;  ///< a fault recovered from (a rollback): shown amber, scrolls away
    int repeats = 1;       ///< times this text came in a row
  };

  /// A notice, or an error when it starts with "error" or "paused" (the
  /// worker's wording); a rollback is a warning notice.
  void add(const std::string& text);
  /// Replace (or add, or with an empty text remove) the status line `key`.
  void set_status(const std::string& key, const std::string& text);
  /// Forget the error at `index` of errors().
  void dismiss_error(std::size_t index);
  void dismiss_all_errors() { errors_.clear(); }

  const std::deque<Entry>& notices() const { return notices_; }
  const std::vector<Entry>& errors() const { return errors_; }
  /// Status lines in the order their keys first came.
  std::vector<std::string> status_lines() const;

  /// Every line shown, errors first, as plain text (for the script's report).
  std::vector<std::string> all_lines() const;

  static bool is_error(const std::string& text);

 private:
  static constexpr std::size_t kNotices = 40;  ///< kept for the scrolling part
  static constexpr std::size_t kErrors = 20;
  std::deque<Entry> notices_;
  std::vector<Entry> errors_;
  std::vector<std::pair<std::string, std::string>> status_;
};

/// Draw the log into the current ImGui window: errors in red, each with a
/// dismiss button, the status lines, then the notices, newest last, wrapped.
void draw_message_log(MessageLog& log);

}  // namespace sulci
