#include "cograsp/quality/task.h"

#include <cmath>
#include <cstdlib>
#include <set>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

#ifndef COGRASP_SOURCE_DIR
#define COGRASP_SOURCE_DIR "."
#endif

namespace cograsp {

namespace {

// The 12 background vertices +-delta e_i.
WrenchMatrix BackgroundVertices(double background) {
  WrenchMatrix vertices(6, 12);
  vertices.setZero();
  for (int i = 0; i < 6; ++i) {
    vertices(i, 2 * i) = background;
    vertices(i, 2 * i + 1) = -background;
  }
  return vertices;
}

}  // namespace

Task MakeStandardTask(const std::string& name, const StandardTaskSpec& spec) {
  const int num_axes = static_cast<int>(spec.torque_axes.size());
  const int num_signs = 1 << num_axes;
  WrenchMatrix load(6, num_signs);
  for (int s = 0; s < num_signs; ++s) {
    load.col(s) = spec.force;
    for (int a = 0; a < num_axes; ++a) {
      const double sign = (s >> a) & 1 ? -1.0 : 1.0;
      load(spec.torque_axes[a], s) += sign * spec.torque;
    }
  }
  return MakeCustomTask(name, load, spec.background);
}

Task MakeCustomTask(const std::string& name, const WrenchMatrix& wrenches, double background) {
  Task task;
  task.name = name;
  task.vertices = UniteWrenches(BackgroundVertices(background), wrenches);
  return task;
}

namespace {

// Error "FILE: field: problem".
[[noreturn]] void Fail(const std::string& file, const std::string& field,
                       const std::string& problem) {
  throw std::runtime_error(file + ": " + field + ": " + problem);
}

double ReadFinite(const YAML::Node& node, const std::string& file, const std::string& field) {
  if (!node || !node.IsScalar()) Fail(file, field, "expected a number");
  double value = 0.0;
  try {
    value = node.as<double>();
  } catch (const YAML::Exception&) {
    Fail(file, field, "not a number: '" + node.Scalar() + "'");
  }
  if (!std::isfinite(value)) Fail(file, field, "not finite");
  return value;
}

Eigen::Matrix<double, 6, 1> ReadWrench(const YAML::Node& node, const std::string& file,
                                       const std::string& field) {
  if (!node.IsSequence() || node.size() != 6) Fail(file, field, "expected a list of 6 numbers");
  Eigen::Matrix<double, 6, 1> wrench;
  for (int i = 0; i < 6; ++i) {
    wrench(i) = ReadFinite(node[i], file, field + "[" + std::to_string(i) + "]");
  }
  return wrench;
}

int ReadTorqueAxis(const YAML::Node& node, const std::string& file, const std::string& field) {
  const std::string axis = node.IsScalar() ? node.Scalar() : "";
  if (axis == "tau_x") return 3;
  if (axis == "tau_y") return 4;
  if (axis == "tau_z") return 5;
  Fail(file, field, "unknown torque axis '" + axis + "' (expected tau_x, tau_y or tau_z)");
}

double ReadBackground(const YAML::Node& entry, const std::string& file, const std::string& field) {
  const double background = ReadFinite(entry["background"], file, field + ".background");
  if (background <= 0.0) Fail(file, field + ".background", "must be > 0");
  return background;
}

Task ReadStandardTask(const YAML::Node& entry, const std::string& name, const std::string& file,
                      const std::string& field) {
  StandardTaskSpec spec;
  spec.force = ReadWrench(entry["force"], file, field + ".force");
  const YAML::Node axes = entry["torque_axes"];
  if (!axes.IsSequence()) Fail(file, field + ".torque_axes", "expected a list");
  std::set<int> seen;
  for (std::size_t a = 0; a < axes.size(); ++a) {
    const std::string axis_field = field + ".torque_axes[" + std::to_string(a) + "]";
    const int axis = ReadTorqueAxis(axes[a], file, axis_field);
    if (!seen.insert(axis).second) Fail(file, axis_field, "repeated axis");
    spec.torque_axes.push_back(axis);
  }
  spec.torque = ReadFinite(entry["torque"], file, field + ".torque");
  spec.background = ReadBackground(entry, file, field);
  return MakeStandardTask(name, spec);
}

Task ReadCustomTask(const YAML::Node& entry, const std::string& name, const std::string& file,
                    const std::string& field) {
  const YAML::Node list = entry["vertices"];
  if (!list.IsSequence()) Fail(file, field + ".vertices", "expected a list of 6-vectors");
  WrenchMatrix vertices(6, static_cast<Eigen::Index>(list.size()));
  for (std::size_t k = 0; k < list.size(); ++k) {
    vertices.col(k) = ReadWrench(list[k], file, field + ".vertices[" + std::to_string(k) + "]");
  }
  return MakeCustomTask(name, vertices, ReadBackground(entry, file, field));
}

}  // namespace

TaskLibrary LoadTaskLibrary(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    Fail(path, "file", "cannot be read");
  } catch (const YAML::Exception& e) {
    Fail(path, "yaml", e.what());
  }
  const YAML::Node tasks = root["tasks"];
  if (!tasks || !tasks.IsSequence()) Fail(path, "tasks", "expected a list of tasks");
  TaskLibrary library;
  std::set<std::string> names;
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    const std::string field = "tasks[" + std::to_string(i) + "]";
    const YAML::Node entry = tasks[i];
    if (!entry.IsMap()) Fail(path, field, "expected a map");
    if (!entry["name"] || !entry["name"].IsScalar() || entry["name"].Scalar().empty()) {
      Fail(path, field + ".name", "missing task name");
    }
    const std::string name = entry["name"].Scalar();
    if (!names.insert(name).second) Fail(path, field + ".name", "duplicate task '" + name + "'");
    const bool custom = static_cast<bool>(entry["vertices"]);
    library.push_back(custom ? ReadCustomTask(entry, name, path, field)
                             : ReadStandardTask(entry, name, path, field));
  }
  return library;
}

std::string DefaultTaskLibraryPath() {
  const char* from_env = std::getenv("COGRASP_TASKS");
  if (from_env != nullptr && from_env[0] != '\0') return from_env;
  return std::string(COGRASP_SOURCE_DIR) + "/config/tasks.yaml";
}

const Task& FindTask(const TaskLibrary& library, const std::string& name) {
  for (const Task& task : library) {
    if (task.name == name) return task;
  }
  throw std::out_of_range("unknown task '" + name + "'");
}

}  // namespace cograsp
