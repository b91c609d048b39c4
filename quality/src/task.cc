#include "cograsp/quality/task.h"

#include <cmath>
#include <cstdlib>
#include <set>
#include <stdexcept>
#include <utility>

#include <yaml-cpp/yaml.h>

#include "cograsp/config/config_path.h"
#include "cograsp/config/config_reader.h"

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

Eigen::Matrix<double, 6, 1> ReadWrench(const ConfigReader& r, const YAML::Node& node,
                                       const std::string& key) {
  const std::vector<double> values = r.Numbers(node, key, 6);
  return Eigen::Map<const Eigen::Matrix<double, 6, 1>>(values.data());
}

// Rows of tau_x, tau_y and tau_z in a wrench.
const std::vector<std::pair<std::string, int>> kTorqueAxes = {
    {"tau_x", 3}, {"tau_y", 4}, {"tau_z", 5}};

double ReadBackground(const ConfigReader& r, const YAML::Node& entry, const std::string& key) {
  return r.Number(entry["background"], JoinKey(key, "background"), Range::Above(0.0));
}

Task ReadStandardTask(const ConfigReader& r, const YAML::Node& entry, const std::string& name,
                      const std::string& key) {
  StandardTaskSpec spec;
  spec.force = ReadWrench(r, entry["force"], JoinKey(key, "force"));
  const YAML::Node axes = entry["torque_axes"];
  if (!axes.IsSequence()) r.Fail(JoinKey(key, "torque_axes"), "expected a list");
  std::set<int> seen;
  for (std::size_t a = 0; a < axes.size(); ++a) {
    const std::string axis_key = IndexKey(JoinKey(key, "torque_axes"), a);
    const int axis = r.Enum(axes[a], axis_key, "torque axis", kTorqueAxes);
    if (!seen.insert(axis).second) r.Fail(axis_key, "repeated axis");
    spec.torque_axes.push_back(axis);
  }
  spec.torque = r.Number(entry["torque"], JoinKey(key, "torque"));
  spec.background = ReadBackground(r, entry, key);
  return MakeStandardTask(name, spec);
}

Task ReadCustomTask(const ConfigReader& r, const YAML::Node& entry, const std::string& name,
                    const std::string& key) {
  const YAML::Node list = entry["vertices"];
  if (!list.IsSequence()) r.Fail(JoinKey(key, "vertices"), "expected a list of 6-vectors");
  WrenchMatrix vertices(6, static_cast<Eigen::Index>(list.size()));
  for (std::size_t k = 0; k < list.size(); ++k) {
    vertices.col(k) = ReadWrench(r, list[k], IndexKey(JoinKey(key, "vertices"), k));
  }
  return MakeCustomTask(name, vertices, ReadBackground(r, entry, key));
}

Task ReadTask(const ConfigReader& r, const YAML::Node& entry, const std::string& key) {
  r.CheckKeys(entry, key,
              {"name", "force", "torque_axes", "torque", "background", "vertices", "description"});
  const std::string name = r.Scalar<std::string>(entry["name"], JoinKey(key, "name"));
  if (name.empty()) r.Fail(JoinKey(key, "name"), "empty");
  return entry["vertices"] ? ReadCustomTask(r, entry, name, key)
                           : ReadStandardTask(r, entry, name, key);
}

}  // namespace

TaskLibrary LoadTaskLibrary(const std::string& path) {
  const ConfigReader r(path);
  const YAML::Node root = r.Load();
  const YAML::Node tasks = root["tasks"];
  if (!tasks || !tasks.IsSequence()) r.Fail("tasks", "expected a list of tasks");
  TaskLibrary library;
  std::set<std::string> names;
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    const std::string key = IndexKey("tasks", i);
    library.push_back(ReadTask(r, tasks[i], key));
    const std::string& name = library.back().name;
    if (!names.insert(name).second) {
      r.Fail(JoinKey(key, "name"), "duplicate task '" + name + "'");
    }
  }
  return library;
}

std::string DefaultTaskLibraryPath() {
  const char* from_env = std::getenv("COGRASP_TASKS");
  if (from_env != nullptr && from_env[0] != '\0') return from_env;
  const std::string found = FindConfigFile(kTaskLibraryFile);
  return found.empty() ? kTaskLibraryFile : found;
}

const Task& FindTask(const TaskLibrary& library, const std::string& name) {
  for (const Task& task : library) {
    if (task.name == name) return task;
  }
  throw std::out_of_range("unknown task '" + name + "'");
}

}  // namespace cograsp
