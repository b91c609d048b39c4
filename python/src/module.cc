/// @file cograsp._core: the bindings behind `import cograsp` (see python/README.md).
/// Each call converts its Python arguments with the GIL held, then releases the GIL for
/// the C++ work (parsing, wrenches, hulls, LPs, grasp simulation, trials).

#include <chrono>
#include <cstdlib>
#include <ctime>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <sys/stat.h>

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "cograsp/model/grasp.h"
#include "cograsp/model/hand.h"
#include "cograsp/model/object.h"
#include "cograsp/model/pose.h"
#include "cograsp/quality/contact.h"
#include "cograsp/quality/input.h"
#include "cograsp/quality/quality.h"
#include "cograsp/quality/report.h"
#include "cograsp/quality/task.h"
#include "convert.h"
#include "grasp_report.h"
#include "quality_spec.h"
#include "trial_runner.h"

namespace py = pybind11;

namespace cograsp {

namespace {

// Seconds on CLOCK_MONOTONIC_COARSE: a clock read of a few nanoseconds (the tick is a few
// milliseconds, fine for checks once a second).
double CoarseSeconds() {
  timespec now{};
  clock_gettime(CLOCK_MONOTONIC_COARSE, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

// How often the tasks files in use and the default path's environment are checked again.
constexpr double kTasksCheckSeconds = 1.0;

// What tells a changed tasks file: its stat's identity, size and times.
struct FileStamp {
  dev_t device = 0;
  ino_t inode = 0;
  off_t size = 0;
  timespec modified{};
  timespec changed{};

  bool operator==(const FileStamp& other) const {
    return device == other.device && inode == other.inode && size == other.size &&
           modified.tv_sec == other.modified.tv_sec && modified.tv_nsec == other.modified.tv_nsec &&
           changed.tv_sec == other.changed.tv_sec && changed.tv_nsec == other.changed.tv_nsec;
  }
};

std::optional<FileStamp> StampOf(const std::string& path) {
  struct stat status {};
  if (::stat(path.c_str(), &status) != 0) return std::nullopt;
  return FileStamp{status.st_dev, status.st_ino, status.st_size, status.st_mtim, status.st_ctim};
}

// Task libraries by path, so that evaluate() does not parse config/tasks.yaml on every call.
// The rule (python/README.md, *Tasks*): a file is read on first use; the first call at
// least kTasksCheckSeconds after its last check stats it again and re-reads it if its stat
// changed (inode, size, modification or change time); Clear() (reload_tasks()) forgets
// every file. A file that cannot be read is not kept: each call tries it again.
class TaskLibraryCache {
 public:
  // The library of @p path if it is kept and was checked less than kTasksCheckSeconds
  // ago, else null: then Get() checks it. Cheap (no system call), for the GIL-held path.
  std::shared_ptr<const TaskLibrary> Fresh(const std::string& path) {
    const double now = CoarseSeconds();
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = entries_.find(path);
    if (it == entries_.end() || now - it->second.checked >= kTasksCheckSeconds) return nullptr;
    return it->second.library;
  }

  // The library of @p path by the rule above. Throws the library's error for a bad file.
  std::shared_ptr<const TaskLibrary> Get(const std::string& path) {
    if (auto library = Fresh(path)) return library;
    const double now = CoarseSeconds();
    const std::optional<FileStamp> stamp = StampOf(path);
    if (stamp) {
      std::lock_guard<std::mutex> lock(mutex_);
      const auto it = entries_.find(path);
      if (it != entries_.end() && it->second.stamp == *stamp) {
        it->second.checked = now;
        return it->second.library;
      }
    }
    auto library = std::make_shared<const TaskLibrary>(LoadTaskLibrary(path));  // may throw
    if (stamp) {
      std::lock_guard<std::mutex> lock(mutex_);
      entries_[path] = Entry{library, *stamp, now};
    }
    return library;
  }

  void Clear() {
    std::lock_guard<std::mutex> lock(mutex_);
    entries_.clear();
  }

 private:
  struct Entry {
    std::shared_ptr<const TaskLibrary> library;
    FileStamp stamp;
    double checked = 0.0;  // CoarseSeconds() of the last stat
  };
  std::mutex mutex_;
  std::map<std::string, Entry> entries_;
};

TaskLibraryCache& TaskLibraries() {
  static TaskLibraryCache cache;
  return cache;
}

// DefaultTaskLibraryPath() searches the config path (a readlink of /proc/self/exe and a
// stat per ancestor of the interpreter's folder): tens of microseconds, more than the rest
// of a small evaluate(). It is searched on first use, as a tool does once per run; the
// first call at least kTasksCheckSeconds after the last check reads $COGRASP_TASKS and
// $COGRASP_CONFIG_PATH again and searches again if either changed; Clear() forgets it.
class DefaultTasksPath {
 public:
  std::shared_ptr<const std::string> Get() {
    const double now = CoarseSeconds();
    std::lock_guard<std::mutex> lock(mutex_);
    if (path_ && now - checked_ < kTasksCheckSeconds) return path_;
    std::string environment = "T";  // both variables, told apart when unset or empty
    for (const char* name : {"COGRASP_TASKS", "COGRASP_CONFIG_PATH"}) {
      const char* value = std::getenv(name);
      environment += value == nullptr ? std::string("\n-") : std::string("\n=") + value;
    }
    if (!path_ || environment != environment_) {
      path_ = std::make_shared<const std::string>(DefaultTaskLibraryPath());
      environment_ = std::move(environment);
    }
    checked_ = now;
    return path_;
  }

  void Clear() {
    std::lock_guard<std::mutex> lock(mutex_);
    path_.reset();
  }

 private:
  std::mutex mutex_;
  std::shared_ptr<const std::string> path_;
  std::string environment_;
  double checked_ = 0.0;
};

DefaultTasksPath& DefaultTasks() {
  static DefaultTasksPath path;
  return path;
}

// The tasks file of a call: tasks_file= or the default.
std::shared_ptr<const std::string> TasksPath(const std::optional<std::string>& tasks_file) {
  return tasks_file ? std::make_shared<const std::string>(*tasks_file) : DefaultTasks().Get();
}

// The library's tasks file errors ("FILE: field: problem") are bad input too.
std::shared_ptr<const TaskLibrary> LoadTasks(const std::string& path) {
  try {
    return TaskLibraries().Get(path);
  } catch (const std::exception& e) {
    throw py::value_error(e.what());
  }
}

void ReloadTasks() {
  TaskLibraries().Clear();
  DefaultTasks().Clear();
}

// cograsp-quality's work on a parsed JSON input: the C++ call that evaluate() wraps.
// Bad input raises ValueError with the tool's message (without "cograsp-quality: FILE: ").
nlohmann::json EvaluateSpec(const nlohmann::json& spec, const std::string& tasks_path) {
  QualityInput input;
  try {
    input = ParseQualityInput(spec, [&] { return *TaskLibraries().Get(tasks_path); });
  } catch (const std::exception& e) {
    throw py::value_error(e.what());
  }
  const WrenchMatrix wrenches = PrimitiveWrenches(input.contacts, input.frame);
  return ToJson(EvaluateGrasp(wrenches, input.tasks));
}

// evaluate() through nlohmann::json: the whole spec converted by JsonFromPython, parsed
// by the library's ParseQualityInput, the report written by ToJson and converted back.
// It is the reference the direct route must equal, and the route of every spec the direct
// converter declines, so that a bad spec raises the library's own message.
py::object EvaluateJsonRoute(py::handle spec, const std::string& tasks_path) {
  const nlohmann::json input = JsonFromPython(spec, "spec");
  nlohmann::json output;
  {
    py::gil_scoped_release release;
    output = EvaluateSpec(input, tasks_path);
  }
  return PythonFromJson(output);
}

// The library of @p tasks_path: from the cache with the GIL held when it is fresh, else
// checked or read with the GIL released. ValueError with the library's message.
std::shared_ptr<const TaskLibrary> LibraryOf(const std::string& tasks_path) {
  if (auto library = TaskLibraries().Fresh(tasks_path)) return library;
  py::gil_scoped_release release;
  return LoadTasks(tasks_path);
}

// The spec converted straight into a QualityInput with its tasks, or nullopt when the
// JSON route must take it.
std::optional<QualityInput> DirectInput(py::handle spec, const std::string& tasks_path) {
  std::optional<DirectSpec> direct = DirectSpecFromPython(spec);
  if (!direct) return std::nullopt;
  if (direct->library_tasks && !ResolveLibraryTasks(*direct, *LibraryOf(tasks_path))) {
    return std::nullopt;
  }
  return std::move(direct->input);
}

py::object Evaluate(py::handle spec, const std::optional<std::string>& tasks_file) {
  const auto tasks_path = TasksPath(tasks_file);
  std::optional<DirectSpec> direct = DirectSpecFromPython(spec);
  if (!direct) return EvaluateJsonRoute(spec, *tasks_path);
  std::shared_ptr<const TaskLibrary> library;
  const std::vector<Task>* tasks = &direct->input.tasks;
  if (direct->library_tasks) {
    library = LibraryOf(*tasks_path);
    if (direct->all_library_tasks) {
      tasks = library.get();  // no copy of the library ("tasks" absent: all of them)
    } else if (!ResolveLibraryTasks(*direct, *library)) {
      return EvaluateJsonRoute(spec, *tasks_path);  // an unknown task: its route words it
    }
  }
  QualityReport report;
  {
    py::gil_scoped_release release;
    const QualityInput& input = direct->input;
    report = EvaluateGrasp(PrimitiveWrenches(input.contacts, input.frame), *tasks);
  }
  return PythonFromReport(report);
}

// A C++ exception as the Python error pybind11's dispatcher would raise for it (its
// registered translators: ValueError for py::value_error, RuntimeError for other
// std::exceptions, ...). Call inside a catch block.
void SetPythonError() {
  if (py::detail::apply_exception_translators(
          py::detail::get_local_internals().registered_exception_translators) ||
      py::detail::apply_exception_translators(
          py::detail::get_internals().registered_exception_translators)) {
    return;
  }
  PyErr_SetString(PyExc_SystemError, "evaluate: an exception escaped the translators");
}

// evaluate(spec, *, tasks_file=None) as a plain METH_FASTCALL | METH_KEYWORDS function:
// pybind11's dispatcher (argument records, casters, the keyword pass) would add about a
// microsecond to every call (docs/python.md, *Overhead of evaluate*).
PyObject* EvaluateFunction(PyObject* /*module*/, PyObject* const* args, Py_ssize_t nargs,
                           PyObject* kwnames) {
  try {
    if (nargs > 1) {
      throw py::type_error("evaluate() takes 1 positional argument but " + std::to_string(nargs) +
                           " were given");
    }
    PyObject* spec = nargs == 1 ? args[0] : nullptr;
    PyObject* tasks_file = nullptr;
    const Py_ssize_t keywords = kwnames == nullptr ? 0 : PyTuple_GET_SIZE(kwnames);
    for (Py_ssize_t k = 0; k < keywords; ++k) {
      PyObject* name = PyTuple_GET_ITEM(kwnames, k);
      PyObject** slot = nullptr;
      if (PyUnicode_CompareWithASCIIString(name, "tasks_file") == 0) {
        slot = &tasks_file;
      } else if (PyUnicode_CompareWithASCIIString(name, "spec") == 0) {
        slot = &spec;
      } else {
        throw py::type_error("evaluate() got an unexpected keyword argument '" +
                             py::str(name).cast<std::string>() + "'");
      }
      if (*slot != nullptr) {
        throw py::type_error("evaluate() got multiple values for argument '" +
                             py::str(name).cast<std::string>() + "'");
      }
      *slot = args[nargs + k];
    }
    if (spec == nullptr) throw py::type_error("evaluate() missing required argument 'spec'");
    std::optional<std::string> file;
    if (tasks_file != nullptr && tasks_file != Py_None) {
      if (!PyUnicode_Check(tasks_file)) {
        throw py::type_error("evaluate(): tasks_file: expected a str or None");
      }
      file = py::reinterpret_borrow<py::str>(tasks_file).cast<std::string>();
    }
    return Evaluate(spec, file).release().ptr();
  } catch (...) {
    SetPythonError();
    return nullptr;
  }
}

// The benchmark's C++ side (python/bench/bench_evaluate.py): seconds of each of @p repeats
// C++ evaluations of @p spec, converted once beforehand. route "direct": PrimitiveWrenches
// and EvaluateGrasp on the QualityInput (what a C++ caller holding the input runs);
// route "json": cograsp-quality's work on the parsed JSON document (ParseQualityInput,
// PrimitiveWrenches, EvaluateGrasp, ToJson), the C++ side of the JSON route.
std::vector<double> EvaluateSeconds(py::handle spec, int repeats, const std::string& route,
                                    const std::optional<std::string>& tasks_file) {
  using Clock = std::chrono::steady_clock;
  const auto tasks_path = TasksPath(tasks_file);
  std::vector<double> seconds;
  if (route == "json") {
    const nlohmann::json input = JsonFromPython(spec, "spec");
    py::gil_scoped_release release;
    for (int r = 0; r < repeats; ++r) {
      const auto start = Clock::now();
      const nlohmann::json output = EvaluateSpec(input, *tasks_path);
      seconds.push_back(std::chrono::duration<double>(Clock::now() - start).count());
    }
    return seconds;
  }
  if (route != "direct") throw py::value_error("route: expected 'direct' or 'json'");
  const std::optional<QualityInput> input = DirectInput(spec, *tasks_path);
  if (!input) throw py::value_error("spec: declined by the direct converter");
  py::gil_scoped_release release;
  for (int r = 0; r < repeats; ++r) {
    const auto start = Clock::now();
    const QualityReport report =
        EvaluateGrasp(PrimitiveWrenches(input->contacts, input->frame), input->tasks);
    seconds.push_back(std::chrono::duration<double>(Clock::now() - start).count());
  }
  return seconds;
}

bool IsNumber(py::handle value) {
  return !py::isinstance<py::bool_>(value) &&
         (py::isinstance<py::int_>(value) || py::isinstance<py::float_>(value) ||
          (py::hasattr(value, "dtype") && py::hasattr(value, "ndim") &&
           value.attr("ndim").cast<int>() == 0));
}

int ConeEdgesArgument(py::handle value) {
  const bool integer =
      !py::isinstance<py::bool_>(value) &&
      (py::isinstance<py::int_>(value) ||
       (py::hasattr(value, "dtype") && py::hasattr(value, "ndim") &&
        value.attr("ndim").cast<int>() == 0 &&
        std::string("iu").find(value.attr("dtype").attr("kind").cast<std::string>()) !=
            std::string::npos));
  if (!integer) throw py::value_error("cone_edges: expected an integer");
  const long long edges = value.attr("__int__")().cast<long long>();
  if (edges < 1 || edges > 1000) throw py::value_error("cone_edges: must be between 1 and 1000");
  return static_cast<int>(edges);
}

py::object PrimitiveWrenchesRows(py::handle positions, py::handle normals, py::handle friction,
                                 py::handle cone_edges, py::handle center, py::handle max_radius) {
  const RowMatrix p = RowsArgument(positions, "positions", 3);
  const RowMatrix n = RowsArgument(normals, "normals", 3);
  const Eigen::Index count = p.rows();
  if (count == 0) throw py::value_error("positions: no contacts");
  if (n.rows() != count) {
    throw py::value_error("normals: expected shape (" + std::to_string(count) +
                          ", 3) like positions, got (" + std::to_string(n.rows()) + ", 3)");
  }
  Eigen::VectorXd mu(count);
  if (IsNumber(friction)) {
    mu.setConstant(NumberArgument(friction, "friction"));
    if (mu(0) < 0.0) throw py::value_error("friction: must be >= 0");
  } else {
    mu = VectorArgument(friction, "friction", static_cast<int>(count));
    for (Eigen::Index i = 0; i < count; ++i) {
      if (mu(i) < 0.0) throw py::value_error("friction[" + std::to_string(i) + "]: must be >= 0");
    }
  }
  const int edges = ConeEdgesArgument(cone_edges);
  WrenchFrame frame;  // centre at the origin, R_max = 1 unless given
  if (!center.is_none()) frame.center = VectorArgument(center, "center", 3);
  if (!max_radius.is_none()) {
    frame.max_radius = NumberArgument(max_radius, "max_radius");
    if (frame.max_radius <= 0.0) throw py::value_error("max_radius: must be > 0");
  }
  std::vector<Contact> contacts(count);
  for (Eigen::Index i = 0; i < count; ++i) {
    const Eigen::Vector3d normal = n.row(i).transpose();
    if (!(normal.norm() > 1e-12)) {
      throw py::value_error("normals[" + std::to_string(i) + "]: zero vector");
    }
    contacts[i].position = p.row(i).transpose();
    contacts[i].normal = normal.normalized();
    contacts[i].friction = mu(i);
    contacts[i].cone_edges = edges;
  }
  return WrenchRows(PrimitiveWrenches(contacts, frame));
}

WrenchMatrix WrenchArgument(py::handle W) { return RowsArgument(W, "W", 6).transpose(); }

py::dict Epsilon(py::handle W) {
  const WrenchMatrix wrenches = WrenchArgument(W);
  QualityReport report;
  {
    py::gil_scoped_release release;
    report = EvaluateGrasp(wrenches, {});
  }
  py::dict result;
  result["force_closure"] = report.epsilon.force_closure;
  result["epsilon"] = report.epsilon.epsilon;
  return result;
}

// A task by name (from the tasks file) or {"wrenches": (k, 6), "background": delta}.
Task TaskArgument(py::handle task, const std::optional<std::string>& tasks_file) {
  if (py::isinstance<py::str>(task)) {
    const std::string name = task.cast<std::string>();
    const auto library = LoadTasks(*TasksPath(tasks_file));
    try {
      return FindTask(*library, name);
    } catch (const std::out_of_range&) {
      throw py::value_error("task: unknown task '" + name + "'");
    }
  }
  if (!py::isinstance<py::dict>(task)) {
    throw py::value_error("task: expected a task name or {\"wrenches\": ..., \"background\": ...}");
  }
  const py::dict custom = task.cast<py::dict>();
  for (const char* key : {"wrenches", "background"}) {
    if (!custom.contains(key)) throw py::value_error(std::string("task.") + key + ": missing");
  }
  const double background = NumberArgument(custom["background"], "task.background");
  if (background <= 0.0) throw py::value_error("task.background: must be > 0");
  const WrenchMatrix wrenches = RowsArgument(custom["wrenches"], "task.wrenches", 6).transpose();
  const std::string name =
      custom.contains("name") ? py::str(custom["name"]).cast<std::string>() : "custom";
  return MakeCustomTask(name, wrenches, background);
}

py::dict QDistance(py::handle W, py::handle task, const std::optional<std::string>& tasks_file) {
  const WrenchMatrix wrenches = WrenchArgument(W);
  const Task parsed = TaskArgument(task, tasks_file);
  QualityReport report;
  {
    py::gil_scoped_release release;
    report = EvaluateGrasp(wrenches, {parsed});
  }
  py::dict result;
  result["rho"] = report.tasks[0].second.rho;
  result["signed"] = report.tasks[0].second.signed_quality;
  return result;
}

// Loaders: the file's "FILE: field: problem" errors become ValueError.
template <typename T, typename Load>
std::shared_ptr<T> LoadModel(const std::string& path, Load load) {
  py::gil_scoped_release release;
  try {
    return std::make_shared<T>(load(path));
  } catch (const std::exception& e) {
    throw py::value_error(e.what());
  }
}

// A palm pose: "x y z qw qx qy qz" or seven numbers, parsed as cograsp-grasp --pose does.
Eigen::Isometry3d PoseArgument(py::handle pose) {
  std::string text;
  if (py::isinstance<py::str>(pose)) {
    text = pose.cast<std::string>();
  } else {
    const Eigen::VectorXd numbers = VectorArgument(pose, "pose", 7);
    std::ostringstream out;
    out.precision(17);
    for (int i = 0; i < 7; ++i) out << (i ? " " : "") << numbers(i);
    text = out.str();
  }
  try {
    return ParsePoseString(text);
  } catch (const std::invalid_argument& e) {
    throw py::value_error(std::string("pose: ") + e.what());
  }
}

py::object Grasp(const std::shared_ptr<const Object>& object,
                 const std::shared_ptr<const Hand>& hand, py::handle pose, bool approach,
                 const std::string& preshape, const std::optional<std::string>& task,
                 const std::optional<std::string>& tasks_file) {
  if (!object) throw py::value_error("obj: expected an object from load_object()");
  if (!hand) throw py::value_error("hand: expected a hand from load_hand()");
  const Eigen::Isometry3d X_OP = PoseArgument(pose);
  const auto tasks_path = TasksPath(tasks_file);
  nlohmann::json json;
  {
    py::gil_scoped_release release;
    std::vector<Task> tasks;
    try {
      hand->PreshapeDofs(preshape);  // throws for an unknown preshape
      const auto library = TaskLibraries().Get(*tasks_path);
      if (task) {
        tasks.push_back(FindTask(*library, *task));
      } else {
        tasks = *library;
      }
    } catch (const std::exception& e) {
      throw py::value_error(e.what());
    }
    GraspOptions options;
    options.preshape = preshape;
    const GraspResult grasp = approach ? ApproachAndGrasp(*hand, *object, X_OP, options)
                                       : AutoGrasp(*hand, *object, X_OP, options);
    json = GraspJson(grasp, *hand, *object, tasks);
  }
  return PythonFromJson(json);
}

py::object Plan(const std::string& trial_path, const std::optional<int>& threads) {
  const int count = threads.value_or(0);
  if (count < 0) throw py::value_error("threads: must be >= 0");
  nlohmann::json json;
  {
    py::gil_scoped_release release;
    TrialRecord record;
    try {
      record = RunTrialFile(trial_path, count);
    } catch (const std::invalid_argument& e) {
      throw py::value_error(e.what());
    }
    json = ToJson(record);
  }
  return PythonFromJson(json);
}

py::object Vector3(const Eigen::Vector3d& v) { return py::make_tuple(v.x(), v.y(), v.z()); }

}  // namespace

}  // namespace cograsp

PYBIND11_MODULE(_core, m) {
  using namespace cograsp;
  m.doc() = "cograsp bindings; use the `cograsp` package (python/README.md).";
  InitDirectSpec();

  py::class_<Object, std::shared_ptr<Object>>(m, "Object",
                                              "An object loaded by load_object (immutable).")
      .def_property_readonly("name", &Object::name)
      .def_property_readonly(
          "center", [](const Object& o) { return Vector3(o.frame().center); },
          "volume centroid c, object frame (m)")
      .def_property_readonly(
          "max_radius", [](const Object& o) { return o.frame().max_radius; }, "R_max (m)")
      .def_property_readonly("friction", &Object::friction,
                             "friction coefficient overriding the hand's, or None")
      .def("__repr__", [](const Object& o) { return "<cograsp.Object '" + o.name() + "'>"; });

  py::class_<Hand, std::shared_ptr<Hand>>(m, "Hand", "A hand loaded by load_hand (immutable).")
      .def_property_readonly("name", &Hand::name)
      .def_property_readonly("friction", &Hand::friction, "Coulomb friction of the fingers")
      .def_property_readonly("joints",
                             [](const Hand& h) {
                               std::vector<std::string> names;
                               for (const HandJoint& joint : h.joints())
                                 names.push_back(joint.name);
                               return names;
                             })
      .def_property_readonly("preshapes",
                             [](const Hand& h) {
                               std::vector<std::string> names;
                               for (const auto& entry : h.preshapes()) names.push_back(entry.first);
                               return names;
                             })
      .def("__repr__", [](const Hand& h) { return "<cograsp.Hand '" + h.name() + "'>"; });

  static PyMethodDef evaluate_method = {
      "evaluate", reinterpret_cast<PyCFunction>(reinterpret_cast<void (*)()>(&EvaluateFunction)),
      METH_FASTCALL | METH_KEYWORDS,
      "evaluate(spec, *, tasks_file=None)\n--\n\n"
      "cograsp-quality on a dict of its input schema; returns its output as a dict."};
  PyObject* evaluate = PyCFunction_NewEx(&evaluate_method, nullptr, m.attr("__name__").ptr());
  if (evaluate == nullptr) throw py::error_already_set();
  m.add_object("evaluate", py::reinterpret_steal<py::object>(evaluate));
  m.def("_evaluate_seconds", &EvaluateSeconds, py::arg("spec"), py::arg("repeats"),
        py::arg("route") = "direct", py::kw_only(), py::arg("tasks_file") = py::none(),
        "Seconds of each of `repeats` C++ evaluations of `spec` (benchmark helper); route "
        "'direct' (from the QualityInput) or 'json' (cograsp-quality's work on the JSON).");
  m.def(
      "_evaluate_json",
      [](py::handle spec, const std::optional<std::string>& tasks_file) {
        return EvaluateJsonRoute(spec, *TasksPath(tasks_file));
      },
      py::arg("spec"), py::kw_only(), py::arg("tasks_file") = py::none(),
      "evaluate() through nlohmann::json (the reference of the direct route; tests, bench).");
  m.def("reload_tasks", &ReloadTasks,
        "Forgets every tasks file read and the default path searched: the next call that "
        "uses tasks reads them afresh (otherwise they are checked about once a second).");
  m.def(
      "_noop", [] {}, "Does nothing: the cost of an empty binding call (benchmark).");
  m.def(
      "_direct_accepts", [](py::handle spec) { return DirectSpecFromPython(spec).has_value(); },
      py::arg("spec"), "Whether evaluate() converts `spec` directly (tests).");
  m.def(
      "primitive_wrenches",
      [](py::handle positions, py::handle normals, py::handle friction, py::handle cone_edges,
         py::handle center, py::handle max_radius) {
        return PrimitiveWrenchesRows(positions, normals, friction, cone_edges, center, max_radius);
      },
      py::arg("positions"), py::arg("normals"), py::arg("friction") = 0.5,
      py::arg("cone_edges") = 8, py::arg("center") = py::none(), py::arg("max_radius") = py::none(),
      "(n*cone_edges, 6) primitive wrenches [f; tau/R_max] of n contacts (rows, contact order).");
  m.def("epsilon", &Epsilon, py::arg("W"),
        "{'force_closure', 'epsilon'} of the wrench set W, one wrench per row.");
  m.def("q_distance", &QDistance, py::arg("W"), py::arg("task"), py::kw_only(),
        py::arg("tasks_file") = py::none(),
        "{'rho', 'signed'} of W for a task name or {'wrenches', 'background'}.");
  m.def(
      "load_object", [](const std::string& path) { return LoadModel<Object>(path, LoadObject); },
      py::arg("path"), "Loads an object YAML or a bare mesh file.");
  m.def(
      "load_hand", [](const std::string& path) { return LoadModel<Hand>(path, LoadHand); },
      py::arg("path"), "Loads a hand YAML.");
  m.def(
      "grasp",
      [](const std::shared_ptr<Object>& obj, const std::shared_ptr<Hand>& hand, py::handle pose,
         bool approach, const std::string& preshape, const std::optional<std::string>& task,
         const std::optional<std::string>& tasks_file) {
        return Grasp(obj, hand, pose, approach, preshape, task, tasks_file);
      },
      py::arg("obj"), py::arg("hand"), py::arg("pose"), py::arg("approach") = false,
      py::arg("preshape") = "open", py::kw_only(), py::arg("task") = py::none(),
      py::arg("tasks_file") = py::none(),
      "cograsp-grasp: closes `hand` on `obj` at palm pose 'x y z qw qx qy qz' (or 7 numbers).");
  m.def("plan", &Plan, py::arg("trial_yaml_path"), py::arg("threads") = py::none(),
        "cograsp-plan's result.json record of the trial, run in this process.");
}
