#pragma once
/// @file orbit_camera.h
/// A camera that orbits a target point: yaw about the vertical z axis,
/// pitch above the horizon, and distance; perspective projection.

#include <Eigen/Core>
#include <string>

namespace sulci {

enum class CameraPreset {
  kOblique,  ///< looking down at the layer from the side, as in the paper's Fig. 1
  kTop,      ///< straight down onto the surface
};

/// Parse "oblique" or "top"; false if unknown.
bool parse_camera_preset(const std::string& name, CameraPreset* preset);

struct OrbitCamera {
  Eigen::Vector3f target{0, 0, 0};
  float yaw_deg = -55.0f;   ///< azimuth, from +x towards +y
  float pitch_deg = 40.0f;  ///< elevation above the x-y plane
  float distance = 10.0f;
  float fov_deg = 30.0f;

  /// Frame a box of lateral size (w, d) whose surface is at height z, from a preset.
  static OrbitCamera framing(CameraPreset preset, float w, float d, float z);
  /// The same for a view that draws the block's cut sides: the oblique view
  /// aims lower and stands farther back, so the base shows too (the top
  /// view is framing's).
  static OrbitCamera framing_whole_block(CameraPreset preset, float w, float d, float z);

  Eigen::Vector3f eye() const;
  Eigen::Matrix4f view() const;
  Eigen::Matrix4f projection(float aspect) const;

  /// Orbit by mouse-style increments (degrees), keeping pitch in (-89, 90].
  void orbit(float dyaw, float dpitch);
  /// Move closer (factor < 1) or farther.
  void zoom(float factor);
};

}  // namespace sulci
