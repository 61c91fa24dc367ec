#pragma once
/// @file frame_options_cli.h
/// The command-line options that choose how frames look, shared by
/// `sulci render` and `sulci run --frames`.

#include <CLI/CLI.hpp>
#include <string>

#include "app/frame_renderer.h"

namespace sulci {

/// Raw option text as typed, checked by resolve().
struct FrameOptionsCli {
  int width = 1280, height = 720;
  std::string view = "oblique", field = "stress", range;
  bool tile = false, no_color_bar = false, no_caption = false, no_sides = false;

  /// Register the options on a (sub)command.
  void add_to(CLI::App* app);
  /// Check and convert; on error returns false with a message naming the option.
  bool resolve(FrameOptions* out, std::string* error) const;
};

}  // namespace sulci
