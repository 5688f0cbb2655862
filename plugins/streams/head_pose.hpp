// Head rotation <-> the head AUs 51-56, at the full-scale angles of the
// bundled head (assets/face/profile.json): AU51/52 turn left/right 45 deg,
// AU53/54 up 25 / down 30 deg, AU55/56 tilt left/right 25 deg.
// Angles in degrees: yaw > 0 turns left, pitch > 0 looks up, roll > 0 tilts
// left. Quaternions: q = Ry(yaw) * Rx(-pitch) * Rz(-roll), the axes the
// profile rotates the head node about.
#pragma once

#include <glm/gtc/quaternion.hpp>
#include <vector>

#include "core/au_controller.hpp"

namespace facsrig::plugins::streams {

struct HeadAngles {
  double yaw = 0, pitch = 0, roll = 0;
};

// AU51-56, all six (the unused side of each pair at 0), clamped to 0-5.
std::vector<core::AuValue> headAus(const HeadAngles& a);
// From channel intensities (FaceState::output).
HeadAngles headAngles(const std::vector<double>& intensities);

glm::quat headQuat(const HeadAngles& a);
HeadAngles headAngles(const glm::quat& q);

}  // namespace facsrig::plugins::streams
