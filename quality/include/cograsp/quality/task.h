#pragma once
/// @file Task wrench sets Q (DESIGN §4.4): standard tasks T1..T6 and custom tasks.

#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "cograsp/quality/contact.h"

namespace cograsp {

/// A task: a convex polytope Q in wrench space with 0 in its interior,
/// given by its vertices (columns). Background vertices +-delta e_i are included.
struct Task {
  std::string name;      ///< e.g. "T3" or a custom name.
  WrenchMatrix vertices; ///< 6 x K vertices q_k of Q.
};

/// Parameters of a standard task (DESIGN §4.4).
struct StandardTaskSpec {
  Eigen::Matrix<double, 6, 1> force = (Eigen::Matrix<double, 6, 1>() << 0, 1, 0, 0, 0, 0).finished();
  std::vector<int> torque_axes;  ///< indices 3, 4, 5 for tau_x, tau_y, tau_z.
  double torque = 1.0;           ///< tau, in scaled torque units.
  double background = 0.2;       ///< delta > 0.
};

/// Q = co({+-delta e_i} U {f + sum_a s_a tau e_a : s in {-1,1}^|A|}).
Task MakeStandardTask(const std::string& name, const StandardTaskSpec& spec);

/// A custom task: the given vertices plus the background vertices +-delta e_i.
Task MakeCustomTask(const std::string& name, const WrenchMatrix& wrenches, double background);

/// Named tasks in file order.
using TaskLibrary = std::vector<Task>;

/// Loads tasks from a YAML file such as config/tasks.yaml.
/// @throws ConfigError (a std::runtime_error) "FILE: key: problem" on any error.
TaskLibrary LoadTaskLibrary(const std::string& path);

/// The shipped task library, relative to a config search folder.
inline constexpr const char* kTaskLibraryFile = "config/tasks.yaml";

/// The default task library: $COGRASP_TASKS when set, else kTaskLibraryFile found
/// through the config search path (cograsp/config/config_path.h), else
/// kTaskLibraryFile as a relative path.
std::string DefaultTaskLibraryPath();

/// Finds a task by name. @throws std::out_of_range naming the task.
const Task& FindTask(const TaskLibrary& library, const std::string& name);

}  // namespace cograsp
