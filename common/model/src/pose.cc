#include "cograsp/model/pose.h"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace cograsp {
namespace {

std::runtime_error FieldError(const std::string& file, const std::string& field,
                              const std::string& problem) {
  return std::runtime_error(file + ": " + field + ": " + problem);
}

}  // namespace

Eigen::Isometry3d ParsePoseString(const std::string& text) {
  std::istringstream in(text);
  std::vector<double> values;
  std::string token;
  while (in >> token) {
    size_t used = 0;
    double value = 0.0;
    try {
      value = std::stod(token, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != token.size() || !std::isfinite(value)) {
      throw std::invalid_argument("pose: '" + token + "' is not a finite number");
    }
    values.push_back(value);
  }
  if (values.size() != 7) {
    throw std::invalid_argument("pose: expected 7 numbers \"x y z qw qx qy qz\", got " +
                                std::to_string(values.size()));
  }
  Eigen::Quaterniond q(values[3], values[4], values[5], values[6]);
  if (q.norm() < 1e-9) throw std::invalid_argument("pose: quaternion is zero");
  q.normalize();
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = q.toRotationMatrix();
  X.translation() = Eigen::Vector3d(values[0], values[1], values[2]);
  return X;
}

double ReadNumber(const YAML::Node& node, const std::string& file, const std::string& field) {
  if (!node || !node.IsScalar()) throw FieldError(file, field, "expected a number");
  double value = 0.0;
  try {
    value = node.as<double>();
  } catch (const YAML::Exception&) {
    throw FieldError(file, field, "'" + node.Scalar() + "' is not a number");
  }
  if (!std::isfinite(value)) throw FieldError(file, field, "must be finite");
  return value;
}

Eigen::Vector3d ReadVector3(const YAML::Node& node, const std::string& file,
                            const std::string& field) {
  if (!node || !node.IsSequence() || node.size() != 3) {
    throw FieldError(file, field, "expected a list of 3 numbers");
  }
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i) v[i] = ReadNumber(node[i], file, field);
  return v;
}

Eigen::Isometry3d ReadPose(const YAML::Node& node, const std::string& file,
                           const std::string& field) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  if (!node) return X;
  if (!node.IsMap()) throw FieldError(file, field, "expected {position, orientation|rpy}");
  if (node["position"]) X.translation() = ReadVector3(node["position"], file, field + ".position");
  if (node["orientation"] && node["rpy"]) {
    throw FieldError(file, field, "give orientation or rpy, not both");
  }
  if (const YAML::Node o = node["orientation"]) {
    if (!o.IsSequence() || o.size() != 4) {
      throw FieldError(file, field + ".orientation", "expected [qw, qx, qy, qz]");
    }
    const std::string f = field + ".orientation";
    Eigen::Quaterniond q(ReadNumber(o[0], file, f), ReadNumber(o[1], file, f),
                         ReadNumber(o[2], file, f), ReadNumber(o[3], file, f));
    if (q.norm() < 1e-9) throw FieldError(file, f, "quaternion is zero");
    X.linear() = q.normalized().toRotationMatrix();
  }
  if (const YAML::Node r = node["rpy"]) {
    const Eigen::Vector3d rpy = ReadVector3(r, file, field + ".rpy");
    X.linear() = (Eigen::AngleAxisd(rpy[2], Eigen::Vector3d::UnitZ()) *
                  Eigen::AngleAxisd(rpy[1], Eigen::Vector3d::UnitY()) *
                  Eigen::AngleAxisd(rpy[0], Eigen::Vector3d::UnitX()))
                     .toRotationMatrix();
  }
  return X;
}

Eigen::Vector4d QuaternionWxyz(const Eigen::Isometry3d& X) {
  Eigen::Quaterniond q(X.rotation());
  q.normalize();
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  return Eigen::Vector4d(q.w(), q.x(), q.y(), q.z());
}

}  // namespace cograsp
