#pragma once
/// @file gui_app.h
/// The interactive window: the live layer drawn by the renderer, Dear ImGui
/// controls, and a simulation thread behind them.

#include <string>

namespace sulci {

struct GuiOptions {
  std::string scenario_path;     ///< empty: the built-in interactive scenario
  std::string script;            ///< see gui_script.h
  double benchmark_seconds = 0;  ///< > 0: measure frames per second, print, exit
  /// > 0: print the seconds from launch until the window first counts a
  /// sulcus, then exit (giving up after this many seconds).
  double benchmark_sulci_seconds = 0;
  int width = 0, height = 0;  ///< 0: the primary monitor's work area (at most 1920 x 1200)
  double font_scale = 1.0;    ///< letters and widgets, 0.5 to 4 (--font-scale)
  bool presentation = false;  ///< start in presentation mode (large letters, wider panel)
  int threads = 0;            ///< simulation threads (0: all cores but one)
};

/// Open the window and run until it is closed. Returns the exit code.
int run_gui(const GuiOptions& options);

}  // namespace sulci
