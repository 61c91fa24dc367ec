#pragma once
/// @file movie_command.h
/// `sulci movie DIR --out movie.mp4`: the frames of a run encoded by ffmpeg.

#include <string>

namespace sulci {

/// Returns the exit code: 0 encoded, 2 no frames or no ffmpeg, 4 ffmpeg failed.
int movie_command(const std::string& run_dir, const std::string& out, int fps);

}  // namespace sulci
