#pragma once
/// @file
/// Conversions between Eigen poses and msg::Pose ([x,y,z] + [qw,qx,qy,qz]).

#include <Eigen/Geometry>

#include <cograsp/msg/Common.h>

namespace cograsp {
namespace dds {

/// The message form of pose `X_AB`: position and unit quaternion (qw first,
/// normalised, sign chosen so that qw >= 0) — the same seven numbers, bit for
/// bit, as the planning library's canonical pose vector.
msg::Pose ToMsg(const Eigen::Isometry3d& X_AB);

/// The message holding the seven numbers [x, y, z, qw, qx, qy, qz] as they are
/// (bit-exact copy, no normalisation): send planning's PoseVector with this.
msg::Pose ToMsg(const Eigen::Matrix<double, 7, 1>& pose_vector);

/// The seven numbers [x, y, z, qw, qx, qy, qz] of a message, copied as they are.
Eigen::Matrix<double, 7, 1> ToPoseVector7(const msg::Pose& pose);

/// The pose a message holds; the quaternion is normalised. Throws
/// std::invalid_argument (naming `field`) if a value is not finite or the
/// quaternion's norm is not within 1e-3 of 1.
Eigen::Isometry3d FromMsg(const msg::Pose& pose, const char* field = "pose");

}  // namespace dds
}  // namespace cograsp
