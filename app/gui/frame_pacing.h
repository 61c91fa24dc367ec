#pragma once
/// @file frame_pacing.h
/// How often the window draws. Software GL (Xvfb, llvmpipe) spends about
/// 20 ms of CPU on a frame, which the simulation shares two cores with: the
/// window draws at full rate only while someone works its controls, and
/// otherwise about as often as new snapshots come (about 8 a second).

namespace sulci {

/// What the last frame saw of the person at the window.
struct FrameActivity {
  bool input = false;         ///< the mouse moved or a key, button or wheel was used
  bool must_be_busy = false;  ///< frames are recorded: every new picture counts
};

class FramePacer {
 public:
  static constexpr double kBusyInterval = 1.0 / 30;  ///< while the controls are used
  static constexpr double kIdleInterval = 1.0 / 10;  ///< otherwise
  static constexpr double kLinger = 1.0;  ///< seconds after the last input that count as use

  /// The seconds from this frame's start to the next one's, given the frame
  /// started at `now` (seconds on any steady clock).
  double interval(double now, const FrameActivity& a) {
    if (a.input) last_input_ = now;
    const bool busy = a.must_be_busy || (last_input_ >= 0.0 && now - last_input_ < kLinger);
    return busy ? kBusyInterval : kIdleInterval;
  }

 private:
  double last_input_ = -1.0;
};

}  // namespace sulci
