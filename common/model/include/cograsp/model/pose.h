#pragma once
/// @file Poses in text, YAML and JSON (DESIGN §3): position [x, y, z] and unit
/// quaternion [qw, qx, qy, qz], or rpy [r, p, y] (radians, R = Rz(y) Ry(p) Rx(r)).

#include <string>

#include <Eigen/Geometry>

namespace YAML {
class Node;
}  // namespace YAML

namespace cograsp {

class ConfigReader;

/// Parses "x y z qw qx qy qz" (the quaternion is normalised; it must not be zero).
/// @throws std::invalid_argument describing the problem.
Eigen::Isometry3d ParsePoseString(const std::string& text);

/// Reads a pose map {position: [..], orientation: [qw, qx, qy, qz]} or
/// {position: [..], rpy: [r, p, y]}; missing keys mean zero / identity.
/// @throws std::runtime_error "FILE: FIELD: problem" with @p file and @p field.
Eigen::Isometry3d ReadPose(const YAML::Node& node, const std::string& file,
                           const std::string& field);

/// Reads a 3-vector [a, b, c] of finite numbers.
/// @throws std::runtime_error "FILE: FIELD: problem".
Eigen::Vector3d ReadVector3(const YAML::Node& node, const std::string& file,
                            const std::string& field);

/// Reads a finite number. @throws std::runtime_error "FILE: FIELD: problem".
double ReadNumber(const YAML::Node& node, const std::string& file, const std::string& field);

/// ReadPose with the reader of the file @p node comes from (its error policy).
Eigen::Isometry3d ReadPose(const ConfigReader& reader, const YAML::Node& node,
                           const std::string& key);

/// ReadVector3 with the reader of the file @p node comes from.
Eigen::Vector3d ReadVector3(const ConfigReader& reader, const YAML::Node& node,
                            const std::string& key);

/// The quaternion [qw, qx, qy, qz] of a pose's rotation, with qw >= 0.
Eigen::Vector4d QuaternionWxyz(const Eigen::Isometry3d& X);

}  // namespace cograsp
