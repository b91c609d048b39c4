#pragma once
/// @file
/// Conversions between Eigen poses and msg::Pose ([x,y,z] + [qw,qx,qy,qz]).

#include <Eigen/Geometry>

#include <cograsp/msg/Common.h>

namespace cograsp {
namespace dds {

/// The message form of pose `X_AB`: position and unit quaternion (qw first).
msg::Pose ToMsg(const Eigen::Isometry3d& X_AB);

/// The pose a message holds; the quaternion is normalised. Throws
/// std::invalid_argument (naming `field`) if a value is not finite or the
/// quaternion's norm is not within 1e-3 of 1.
Eigen::Isometry3d FromMsg(const msg::Pose& pose, const char* field = "pose");

}  // namespace dds
}  // namespace cograsp
