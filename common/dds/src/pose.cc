#include "cograsp/dds/pose.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace cograsp {
namespace dds {

msg::Pose ToMsg(const Eigen::Isometry3d& X_AB) {
  const Eigen::Vector3d p = X_AB.translation();
  Eigen::Quaterniond q(X_AB.rotation());
  q.normalize();
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  msg::Pose pose;
  pose.position({p.x(), p.y(), p.z()});
  pose.orientation({q.w(), q.x(), q.y(), q.z()});
  return pose;
}

msg::Pose ToMsg(const Eigen::Matrix<double, 7, 1>& v) {
  msg::Pose pose;
  pose.position({v[0], v[1], v[2]});
  pose.orientation({v[3], v[4], v[5], v[6]});
  return pose;
}

Eigen::Matrix<double, 7, 1> ToPoseVector7(const msg::Pose& pose) {
  Eigen::Matrix<double, 7, 1> v;
  v << pose.position()[0], pose.position()[1], pose.position()[2], pose.orientation()[0],
      pose.orientation()[1], pose.orientation()[2], pose.orientation()[3];
  return v;
}

Eigen::Isometry3d FromMsg(const msg::Pose& pose, const char* field) {
  for (double value : pose.position()) {
    if (!std::isfinite(value)) {
      throw std::invalid_argument(std::string(field) + ".position: not finite");
    }
  }
  const auto& o = pose.orientation();
  Eigen::Quaterniond q(o[0], o[1], o[2], o[3]);
  const double norm = q.norm();
  if (!std::isfinite(norm) || std::abs(norm - 1.0) > 1e-3) {
    throw std::invalid_argument(std::string(field) +
                                ".orientation: not a unit quaternion [qw,qx,qy,qz]");
  }
  q.normalize();
  Eigen::Isometry3d X_AB = Eigen::Isometry3d::Identity();
  X_AB.linear() = q.toRotationMatrix();
  X_AB.translation() = Eigen::Vector3d(pose.position()[0], pose.position()[1], pose.position()[2]);
  return X_AB;
}

}  // namespace dds
}  // namespace cograsp
