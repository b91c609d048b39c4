#include "cograsp/model/pose.h"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "cograsp/config/config_reader.h"

namespace cograsp {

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
  return ConfigReader(file).Number(node, field);
}

Eigen::Vector3d ReadVector3(const YAML::Node& node, const std::string& file,
                            const std::string& field) {
  return ReadVector3(ConfigReader(file), node, field);
}

Eigen::Isometry3d ReadPose(const YAML::Node& node, const std::string& file,
                           const std::string& field) {
  return ReadPose(ConfigReader(file), node, field);
}

Eigen::Vector3d ReadVector3(const ConfigReader& reader, const YAML::Node& node,
                            const std::string& key) {
  const std::vector<double> v = reader.Numbers(node, key, 3);
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

Eigen::Isometry3d ReadPose(const ConfigReader& reader, const YAML::Node& node,
                           const std::string& key) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  if (!node) return X;
  reader.CheckKeys(node, key, {"position", "orientation", "rpy"});
  if (node["position"]) X.translation() = ReadVector3(reader, node["position"], key + ".position");
  if (node["orientation"] && node["rpy"]) reader.Fail(key, "give orientation or rpy, not both");
  if (const YAML::Node o = node["orientation"]) {
    const std::string o_key = key + ".orientation";
    if (!o.IsSequence() || o.size() != 4) reader.Fail(o_key, "expected [qw, qx, qy, qz]");
    const std::vector<double> q = reader.Numbers(o, o_key, 4);
    const Eigen::Quaterniond wxyz(q[0], q[1], q[2], q[3]);
    if (wxyz.norm() < 1e-9) reader.Fail(o_key, "quaternion is zero");
    X.linear() = wxyz.normalized().toRotationMatrix();
  }
  if (const YAML::Node r = node["rpy"]) {
    const Eigen::Vector3d rpy = ReadVector3(reader, r, key + ".rpy");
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
