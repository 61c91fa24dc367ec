#include "render/orbit_camera.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace sulci {

namespace {
constexpr float kDeg = 3.14159265358979f / 180.0f;
}

bool parse_camera_preset(const std::string& name, CameraPreset* preset) {
  if (name == "oblique")
    *preset = CameraPreset::kOblique;
  else if (name == "top")
    *preset = CameraPreset::kTop;
  else
    return false;
  return true;
}

OrbitCamera OrbitCamera::framing(CameraPreset preset, float w, float d, float z) {
  OrbitCamera c;
  c.target = {0.5f * w, 0.5f * d, z};
  const float half_extent = 0.5f * std::sqrt(w * w + d * d);
  if (preset == CameraPreset::kTop) {
    c.yaw_deg = -90.0f;
    c.pitch_deg = 90.0f;
    c.distance = 0.5f * std::max(w, d) / std::tan(0.5f * c.fov_deg * kDeg) * 1.2f;
  } else {
    c.distance = half_extent / std::tan(0.5f * c.fov_deg * kDeg) * 0.82f;
  }
  return c;
}

OrbitCamera OrbitCamera::framing_whole_block(CameraPreset preset, float w, float d, float z) {
  OrbitCamera c = framing(preset, w, d, z);
  if (preset == CameraPreset::kOblique) {
    c.target.z() = 0.4f * z;
    c.distance *= 1.3f;
  }
  return c;
}

Eigen::Vector3f OrbitCamera::eye() const {
  const float cy = std::cos(yaw_deg * kDeg), sy = std::sin(yaw_deg * kDeg);
  const float cp = std::cos(pitch_deg * kDeg), sp = std::sin(pitch_deg * kDeg);
  return target + distance * Eigen::Vector3f(cp * cy, cp * sy, sp);
}

Eigen::Matrix4f OrbitCamera::view() const {
  const Eigen::Vector3f e = eye();
  const Eigen::Vector3f f = (target - e).normalized();
  // Straight down, "up" on screen is the direction the camera faces in yaw.
  Eigen::Vector3f up(0, 0, 1);
  if (std::abs(f.z()) > 0.999f)
    up = -Eigen::Vector3f(std::cos(yaw_deg * kDeg), std::sin(yaw_deg * kDeg), 0);
  const Eigen::Vector3f s = f.cross(up).normalized();
  const Eigen::Vector3f u = s.cross(f);
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(e);
  m(1, 3) = -u.dot(e);
  m(2, 3) = f.dot(e);
  return m;
}

Eigen::Matrix4f OrbitCamera::projection(float aspect) const {
  const float n = 0.01f * distance, fa = 10.0f * distance;
  const float t = 1.0f / std::tan(0.5f * fov_deg * kDeg);
  Eigen::Matrix4f p = Eigen::Matrix4f::Zero();
  // Fit the field of view to the narrower side so framing holds in portrait too.
  p(0, 0) = aspect >= 1.0f ? t / aspect : t;
  p(1, 1) = aspect >= 1.0f ? t : t * aspect;
  p(2, 2) = (fa + n) / (n - fa);
  p(2, 3) = 2.0f * fa * n / (n - fa);
  p(3, 2) = -1.0f;
  return p;
}

void OrbitCamera::orbit(float dyaw, float dpitch) {
  yaw_deg += dyaw;
  pitch_deg = std::clamp(pitch_deg + dpitch, -89.0f, 90.0f);
}

void OrbitCamera::zoom(float factor) {
  distance = std::max(1e-3f, distance * factor);
}

}  // namespace sulci
