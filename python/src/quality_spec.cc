#include "quality_spec.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstring>
#include <initializer_list>
#include <stdexcept>
#include <string_view>
#include <utility>

#include "convert.h"

namespace py = pybind11;

namespace cograsp {

namespace {

// Thrown inside the direct converter to hand the spec over to the JSON route.
struct Decline {};

[[noreturn]] void Refuse() { throw Decline{}; }

// Keys interned once (module lifetime; the module is never unloaded).
PyObject* Key(const char* text) {
  PyObject* key = PyUnicode_InternFromString(text);
  if (key == nullptr) throw py::error_already_set();
  return key;
}

struct Keys {
  PyObject* friction = Key("friction");
  PyObject* cone_edges = Key("cone_edges");
  PyObject* max_radius = Key("max_radius");
  PyObject* center = Key("center");
  PyObject* contacts = Key("contacts");
  PyObject* tasks = Key("tasks");
  PyObject* position = Key("position");
  PyObject* normal = Key("normal");
  PyObject* tangent = Key("tangent");
  PyObject* background = Key("background");
  PyObject* wrenches = Key("wrenches");
  PyObject* epsilon = Key("epsilon");
  PyObject* force_closure = Key("force_closure");
  PyObject* rho = Key("rho");
  PyObject* signed_ = Key("signed");
};

// Built by InitDirectSpec() at import (a function-local static built under the GIL can
// deadlock when its initialiser lets the GIL go).
const Keys* keys = nullptr;
PyTypeObject* ndarray_type = nullptr;

const Keys& K() { return *keys; }

// The value as the JSON route's converter (ToJson in convert.cc) sees it: one of the
// built-in JSON types, or a numpy array or scalar replaced by its tolist(). The order of
// the checks is the converter's, so both routes classify every value alike.
py::object Plain(PyObject* value) {
  if (PyList_CheckExact(value) || PyDict_CheckExact(value) || PyLong_CheckExact(value) ||
      PyUnicode_CheckExact(value) || PyTuple_CheckExact(value) ||  // the usual, quickly
      PyFloat_Check(value) || value == Py_None || PyBool_Check(value) || PyLong_Check(value) ||
      PyUnicode_Check(value) || PyList_Check(value) || PyTuple_Check(value) ||
      PyDict_Check(value)) {
    return py::reinterpret_borrow<py::object>(value);
  }
  const py::handle handle(value);
  if (py::hasattr(handle, "dtype") && py::hasattr(handle, "tolist")) {
    const py::object plain = handle.attr("tolist")();
    return Plain(plain.ptr());
  }
  Refuse();  // the JSON route raises "cannot be converted to JSON"
}

// A JSON number (ReadNumber): finite, from an int or a float (bool is not a number).
double Number(PyObject* raw) {
  if (PyFloat_CheckExact(raw)) {
    const double number = PyFloat_AS_DOUBLE(raw);
    if (!std::isfinite(number)) Refuse();
    return number;
  }
  if (PyLong_CheckExact(raw)) {  // (not a bool: bool is a subclass)
    int overflow = 0;
    const long long integer = PyLong_AsLongLongAndOverflow(raw, &overflow);
    if (overflow != 0 || (integer == -1 && PyErr_Occurred())) {
      PyErr_Clear();
      Refuse();
    }
    return static_cast<double>(integer);  // as json::get<double>() of an integer
  }
  const py::object value = Plain(raw);
  PyObject* v = value.ptr();
  double number = 0.0;
  if (PyFloat_Check(v)) {
    number = PyFloat_AS_DOUBLE(v);
  } else if (PyLong_Check(v) && !PyBool_Check(v)) {
    int overflow = 0;
    const long long integer = PyLong_AsLongLongAndOverflow(v, &overflow);
    if (overflow != 0 || (integer == -1 && PyErr_Occurred())) {
      PyErr_Clear();
      Refuse();
    }
    number = static_cast<double>(integer);  // as json::get<double>() of an integer
  } else {
    Refuse();
  }
  if (!std::isfinite(number)) Refuse();
  return number;
}

// A JSON integer between 1 and 1000 (ReadInteger).
int Integer(PyObject* raw) {
  const py::object value = Plain(raw);
  PyObject* v = value.ptr();
  if (!PyLong_Check(v) || PyBool_Check(v)) Refuse();
  int overflow = 0;
  const long long integer = PyLong_AsLongLongAndOverflow(v, &overflow);
  if (overflow != 0 || (integer == -1 && PyErr_Occurred())) {
    PyErr_Clear();
    Refuse();
  }
  if (integer < 1 || integer > 1000) Refuse();
  return static_cast<int>(integer);
}

// An exact numpy ndarray (not a subclass such as a masked array, whose tolist() differs
// from its buffer) with a native-order integer or floating item the converter would turn
// into Python ints below 2^63 or floats: read straight from its buffer.
bool IsPlainNdarray(PyObject* value) {
  return ndarray_type != nullptr && Py_TYPE(value) == ndarray_type;
}

template <typename T>
double Item(const char* base, Py_ssize_t offset) {
  T item;
  std::memcpy(&item, base + offset, sizeof(T));
  return static_cast<double>(item);
}

// Reads a buffer of @p ndim dimensions with shape[ndim - 1] == cols into @p out (row-major)
// Returns false (nothing read) when the format is not one handled here.
class NumberBuffer {
 public:
  explicit NumberBuffer(PyObject* array) {
    if (PyObject_GetBuffer(array, &view_, PyBUF_STRIDES | PyBUF_FORMAT) != 0) {
      PyErr_Clear();
      Refuse();
    }
  }
  ~NumberBuffer() { PyBuffer_Release(&view_); }
  NumberBuffer(const NumberBuffer&) = delete;
  NumberBuffer& operator=(const NumberBuffer&) = delete;

  const Py_buffer& view() const { return view_; }

  // Element at byte offset, or Decline for a format the converter would not map to a
  // finite double the same way (big unsigned, bool, complex, half, byte-swapped, ...).
  double At(Py_ssize_t offset) const {
    const char* base = static_cast<const char*>(view_.buf);
    const char* format = view_.format;
    if (format == nullptr || format[0] == '\0' || format[1] != '\0') Refuse();
    double number = 0.0;
    switch (format[0]) {
      case 'd': number = Item<double>(base, offset); break;
      case 'f': number = Item<float>(base, offset); break;
      case 'b': number = Item<signed char>(base, offset); break;
      case 'B': number = Item<unsigned char>(base, offset); break;
      case 'h': number = Item<short>(base, offset); break;
      case 'H': number = Item<unsigned short>(base, offset); break;
      case 'i': number = Item<int>(base, offset); break;
      case 'I': number = Item<unsigned int>(base, offset); break;
      case 'l': number = Item<long>(base, offset); break;
      case 'q': number = Item<long long>(base, offset); break;
      default: Refuse();
    }
    if (!std::isfinite(number)) Refuse();
    return number;
  }

 private:
  Py_buffer view_{};
};

// A list of @p size numbers (ReadVector) into out[0..size).
void Vector(PyObject* raw, int size, double* out) {
  if (IsPlainNdarray(raw)) {
    const NumberBuffer buffer(raw);
    const Py_buffer& view = buffer.view();
    if (view.ndim != 1 || view.shape[0] != size) Refuse();
    for (int i = 0; i < size; ++i) out[i] = buffer.At(i * view.strides[0]);
    return;
  }
  if (PyList_CheckExact(raw) && PyList_GET_SIZE(raw) == size) {  // the usual, quickly
    for (int i = 0; i < size; ++i) out[i] = Number(PyList_GET_ITEM(raw, i));
    return;
  }
  const py::object value = Plain(raw);
  PyObject* v = value.ptr();
  const bool list = PyList_Check(v);
  if (!list && !PyTuple_Check(v)) Refuse();
  const Py_ssize_t length = list ? PyList_GET_SIZE(v) : PyTuple_GET_SIZE(v);
  if (length != size) Refuse();
  for (int i = 0; i < size; ++i) {
    out[i] = Number(list ? PyList_GET_ITEM(v, i) : PyTuple_GET_ITEM(v, i));
  }
}

Eigen::Vector3d Vector3(PyObject* raw) {
  Eigen::Vector3d vector;
  Vector(raw, 3, vector.data());
  return vector;
}

// A str key without NUL (the converter cuts keys at NUL), as UTF-8.
std::string_view KeyView(PyObject* key) {  // valid while the key lives
  if (!PyUnicode_Check(key)) Refuse();
  Py_ssize_t size = 0;
  const char* text = PyUnicode_AsUTF8AndSize(key, &size);
  if (text == nullptr) {
    PyErr_Clear();
    Refuse();
  }
  if (std::memchr(text, '\0', static_cast<std::size_t>(size)) != nullptr) Refuse();
  return std::string_view(text, static_cast<std::size_t>(size));
}

std::string KeyText(PyObject* key) { return std::string(KeyView(key)); }

PyObject* Get(PyObject* dict, PyObject* key, int& found) {
  PyObject* item = PyDict_GetItemWithError(dict, key);  // borrowed
  if (item == nullptr && PyErr_Occurred()) {
    PyErr_Clear();
    Refuse();
  }
  if (item != nullptr) ++found;
  return item;
}

// Whether the JSON route's converter takes @p value: scalars and strings here, anything
// else by converting it (a comment string or a number costs no nlohmann::json).
bool Convertible(PyObject* value) {
  if (PyFloat_Check(value) || value == Py_None || PyBool_Check(value)) return true;
  if (PyLong_Check(value)) {
    int overflow = 0;
    const long long integer = PyLong_AsLongLongAndOverflow(value, &overflow);
    if (integer == -1 && PyErr_Occurred()) {
      PyErr_Clear();
      return false;
    }
    return overflow == 0;
  }
  if (PyUnicode_Check(value)) {
    if (PyUnicode_AsUTF8AndSize(value, nullptr) != nullptr) return true;
    PyErr_Clear();
    return false;
  }
  try {
    (void)JsonFromPython(value, "spec");
    return true;
  } catch (...) {
    PyErr_Clear();
    return false;
  }
}

// Keys the parser does not read (@p known, found @p found of them) must still convert to
// JSON, since the JSON route converts the whole document first.
void CheckOtherKeys(PyObject* dict, int found, std::initializer_list<const char*> known) {
  if (PyDict_GET_SIZE(dict) == found) return;
  PyObject* key = nullptr;
  PyObject* item = nullptr;
  Py_ssize_t position = 0;
  while (PyDict_Next(dict, &position, &key, &item)) {
    const std::string_view text = KeyView(key);
    bool read = false;
    for (const char* name : known) read = read || text == name;
    if (!read && !Convertible(item)) Refuse();
  }
}

Contact ReadContact(PyObject* raw, const Contact& defaults) {
  const py::object value = Plain(raw);
  PyObject* dict = value.ptr();
  if (!PyDict_Check(dict)) Refuse();
  const Keys& k = K();
  int found = 0;
  PyObject* position = Get(dict, k.position, found);
  PyObject* normal = Get(dict, k.normal, found);
  PyObject* friction = Get(dict, k.friction, found);
  PyObject* cone_edges = Get(dict, k.cone_edges, found);
  PyObject* tangent = Get(dict, k.tangent, found);
  if (position == nullptr || normal == nullptr) Refuse();
  Contact contact = defaults;
  contact.position = Vector3(position);
  const Eigen::Vector3d n = Vector3(normal);
  if (!(n.norm() > 1e-12)) Refuse();
  contact.normal = n.normalized();
  if (friction != nullptr) {
    contact.friction = Number(friction);
    if (contact.friction < 0.0) Refuse();
  }
  if (cone_edges != nullptr) contact.cone_edges = Integer(cone_edges);
  if (tangent != nullptr) {
    const Eigen::Vector3d t = Vector3(tangent);
    if (!((t - t.dot(contact.normal) * contact.normal).norm() > 1e-9)) Refuse();
    contact.tangent = t;
  }
  CheckOtherKeys(dict, found, {"position", "normal", "friction", "cone_edges", "tangent"});
  return contact;
}

WrenchMatrix Wrenches(PyObject* raw) {
  if (IsPlainNdarray(raw)) {
    const NumberBuffer buffer(raw);
    const Py_buffer& view = buffer.view();
    if (view.ndim != 2 || view.shape[1] != 6) Refuse();
    WrenchMatrix wrenches(6, view.shape[0]);
    for (Py_ssize_t r = 0; r < view.shape[0]; ++r) {
      for (int j = 0; j < 6; ++j) wrenches(j, r) = buffer.At(r * view.strides[0] + j * view.strides[1]);
    }
    return wrenches;
  }
  const py::object value = Plain(raw);
  PyObject* v = value.ptr();
  const bool list = PyList_Check(v);
  if (!list && !PyTuple_Check(v)) Refuse();
  const Py_ssize_t count = list ? PyList_GET_SIZE(v) : PyTuple_GET_SIZE(v);
  WrenchMatrix wrenches(6, count);
  for (Py_ssize_t r = 0; r < count; ++r) {
    Vector(list ? PyList_GET_ITEM(v, r) : PyTuple_GET_ITEM(v, r), 6, wrenches.col(r).data());
  }
  return wrenches;
}

Task ReadCustomTask(const std::string& name, PyObject* raw) {
  const py::object value = Plain(raw);
  PyObject* dict = value.ptr();
  if (!PyDict_Check(dict)) Refuse();
  const Keys& k = K();
  int found = 0;
  PyObject* background = Get(dict, k.background, found);
  PyObject* wrenches = Get(dict, k.wrenches, found);
  if (background == nullptr || wrenches == nullptr) Refuse();
  const double delta = Number(background);
  if (delta <= 0.0) Refuse();
  const WrenchMatrix matrix = Wrenches(wrenches);
  CheckOtherKeys(dict, found, {"background", "wrenches"});
  return MakeCustomTask(name, matrix, delta);
}

void ReadTasks(PyObject* raw, DirectSpec& spec) {
  if (raw == nullptr) {
    spec.library_tasks = spec.all_library_tasks = true;
    return;
  }
  const py::object value = Plain(raw);
  PyObject* v = value.ptr();
  if (PyList_Check(v) || PyTuple_Check(v)) {
    const bool list = PyList_Check(v);
    const Py_ssize_t count = list ? PyList_GET_SIZE(v) : PyTuple_GET_SIZE(v);
    if (count == 0) Refuse();
    spec.library_tasks = true;
    spec.task_names.reserve(static_cast<std::size_t>(count));
    for (Py_ssize_t i = 0; i < count; ++i) {
      const py::object name = Plain(list ? PyList_GET_ITEM(v, i) : PyTuple_GET_ITEM(v, i));
      if (!PyUnicode_Check(name.ptr())) Refuse();
      Py_ssize_t size = 0;
      const char* text = PyUnicode_AsUTF8AndSize(name.ptr(), &size);
      if (text == nullptr) {
        PyErr_Clear();
        Refuse();
      }
      spec.task_names.emplace_back(text, static_cast<std::size_t>(size));
    }
  } else if (PyDict_Check(v)) {
    if (PyDict_GET_SIZE(v) == 0) Refuse();
    // nlohmann::json objects are std::maps: the parser meets custom tasks by name order.
    std::vector<std::pair<std::string, PyObject*>> tasks;
    PyObject* key = nullptr;
    PyObject* item = nullptr;
    Py_ssize_t position = 0;
    while (PyDict_Next(v, &position, &key, &item)) tasks.emplace_back(KeyText(key), item);
    std::sort(tasks.begin(), tasks.end(),
              [](const auto& a, const auto& b) { return a.first < b.first; });
    for (const auto& [name, task] : tasks) spec.input.tasks.push_back(ReadCustomTask(name, task));
  } else {
    Refuse();
  }
}

DirectSpec Read(PyObject* dict) {
  if (!PyDict_Check(dict)) Refuse();
  const Keys& k = K();
  int found = 0;
  PyObject* friction = Get(dict, k.friction, found);
  PyObject* cone_edges = Get(dict, k.cone_edges, found);
  PyObject* max_radius = Get(dict, k.max_radius, found);
  PyObject* center = Get(dict, k.center, found);
  PyObject* contacts = Get(dict, k.contacts, found);
  PyObject* tasks = Get(dict, k.tasks, found);
  if (friction == nullptr || cone_edges == nullptr || max_radius == nullptr ||
      contacts == nullptr) {
    Refuse();
  }
  DirectSpec spec;
  Contact defaults;
  defaults.friction = Number(friction);
  if (defaults.friction < 0.0) Refuse();
  defaults.cone_edges = Integer(cone_edges);
  spec.input.frame.max_radius = Number(max_radius);
  if (spec.input.frame.max_radius <= 0.0) Refuse();
  if (center != nullptr) spec.input.frame.center = Vector3(center);
  const py::object list = Plain(contacts);
  PyObject* c = list.ptr();
  const bool is_list = PyList_Check(c);
  if (!is_list && !PyTuple_Check(c)) Refuse();
  const Py_ssize_t count = is_list ? PyList_GET_SIZE(c) : PyTuple_GET_SIZE(c);
  if (count == 0) Refuse();
  spec.input.contacts.reserve(static_cast<std::size_t>(count));
  for (Py_ssize_t i = 0; i < count; ++i) {
    spec.input.contacts.push_back(
        ReadContact(is_list ? PyList_GET_ITEM(c, i) : PyTuple_GET_ITEM(c, i), defaults));
  }
  ReadTasks(tasks, spec);
  CheckOtherKeys(dict, found,
                 {"friction", "cone_edges", "max_radius", "center", "contacts", "tasks"});
  return spec;
}

}  // namespace

void InitDirectSpec() {
  if (keys == nullptr) keys = new Keys();  // never freed: the module is never unloaded
  if (ndarray_type == nullptr) {
    try {  // without numpy there are no arrays to read
      py::object type = py::module_::import("numpy").attr("ndarray");
      ndarray_type = reinterpret_cast<PyTypeObject*>(type.release().ptr());
    } catch (const py::error_already_set&) {
    }
  }
}

std::optional<DirectSpec> DirectSpecFromPython(py::handle spec) {
  try {
    return Read(spec.ptr());
  } catch (const Decline&) {
    return std::nullopt;
  } catch (const py::error_already_set&) {  // a tolist() that raised: the JSON route says so
    return std::nullopt;
  }
}

bool ResolveLibraryTasks(DirectSpec& spec, const TaskLibrary& library) {
  if (!spec.library_tasks) return true;
  if (spec.all_library_tasks) {
    spec.input.tasks = library;
    return true;
  }
  spec.input.tasks.reserve(spec.task_names.size());
  for (const std::string& name : spec.task_names) {
    try {
      spec.input.tasks.push_back(FindTask(library, name));
    } catch (const std::out_of_range&) {
      return false;
    }
  }
  return true;
}

py::object PythonFromReport(const QualityReport& report) {
  const Keys& k = K();
  auto check = [](PyObject* object) {
    if (object == nullptr) throw py::error_already_set();
    return py::reinterpret_steal<py::object>(object);
  };
  auto set = [](const py::object& dict, PyObject* key, const py::object& value) {
    if (PyDict_SetItem(dict.ptr(), key, value.ptr()) != 0) throw py::error_already_set();
  };
  // ToJson writes into nlohmann::json objects, whose keys iterate in name order.
  std::vector<std::size_t> order(report.tasks.size());
  for (std::size_t t = 0; t < order.size(); ++t) order[t] = t;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return report.tasks[a].first < report.tasks[b].first;
  });
  const py::object tasks = check(PyDict_New());
  for (std::size_t t : order) {
    const auto& [name, quality] = report.tasks[t];
    const py::object entry = check(PyDict_New());
    set(entry, k.rho, check(PyFloat_FromDouble(quality.rho)));
    set(entry, k.signed_, check(PyFloat_FromDouble(quality.signed_quality)));
    const py::object key =
        check(PyUnicode_DecodeUTF8(name.data(), static_cast<Py_ssize_t>(name.size()), nullptr));
    // The last of equal names wins, as in ToJson (the first keeps its place, as there).
    if (PyDict_SetItem(tasks.ptr(), key.ptr(), entry.ptr()) != 0) throw py::error_already_set();
  }
  const py::object result = check(PyDict_New());
  set(result, k.epsilon, check(PyFloat_FromDouble(report.epsilon.epsilon)));
  set(result, k.force_closure, py::bool_(report.epsilon.force_closure));
  set(result, k.tasks, tasks);
  return result;
}

}  // namespace cograsp
