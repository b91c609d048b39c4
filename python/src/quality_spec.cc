#include "quality_spec.h"

#include <algorithm>
#include <array>
#include <climits>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string_view>
#include <unordered_map>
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
  PyObject* epsilon = Key("epsilon");
  PyObject* force_closure = Key("force_closure");
  PyObject* tasks = Key("tasks");
  PyObject* rho = Key("rho");
  PyObject* signed_ = Key("signed");
};

// Built by InitDirectSpec() at import (a function-local static built under the GIL can
// deadlock when its initialiser lets the GIL go).
const Keys* keys = nullptr;
PyTypeObject* ndarray_type = nullptr;

const Keys& K() { return *keys; }

// Task names as Python str, kept (with their hash) for the names reports repeat: T1..T6 on
// every call. Used with the GIL held, which guards it; at most kMaxNames are kept.
constexpr std::size_t kMaxNames = 256;
std::unordered_map<std::string, PyObject*>* names = nullptr;

py::object NameObject(const std::string& name) {
  if (const auto it = names->find(name); it != names->end()) {
    return py::reinterpret_borrow<py::object>(it->second);
  }
  PyObject* text = PyUnicode_DecodeUTF8(name.data(), static_cast<Py_ssize_t>(name.size()), nullptr);
  if (text == nullptr) throw py::error_already_set();
  if (names->size() < kMaxNames) {
    Py_INCREF(text);  // the map's reference, never released
    names->emplace(name, text);
  }
  return py::reinterpret_steal<py::object>(text);
}

// A report's tasks in the key order of ToJson's object (by name; equal names in report
// order) with their names' str. The last report's is kept: a report with the same names
// in the same order (every call with the same tasks) needs no sort and no lookup.
struct TaskOrder {
  std::vector<std::string> names;   // the report's task names, in report order
  std::vector<std::size_t> order;   // indices of report.tasks, in key order
  std::vector<py::object> objects;  // the str of each name, in key order
};
TaskOrder* last_order = nullptr;

const TaskOrder& SortedTasks(const QualityReport& report) {
  TaskOrder& kept = *last_order;
  const std::size_t count = report.tasks.size();
  bool same = kept.names.size() == count;
  for (std::size_t t = 0; same && t < count; ++t) same = kept.names[t] == report.tasks[t].first;
  if (same) return kept;
  kept.names.resize(count);
  kept.order.resize(count);
  for (std::size_t t = 0; t < count; ++t) {
    kept.names[t] = report.tasks[t].first;
    kept.order[t] = t;
  }
  std::sort(kept.order.begin(), kept.order.end(), [&](std::size_t a, std::size_t b) {
    const int compared = kept.names[a].compare(kept.names[b]);
    return compared < 0 || (compared == 0 && a < b);
  });
  kept.objects.resize(count);
  try {
    for (std::size_t i = 0; i < count; ++i) {
      kept.objects[i] = NameObject(kept.names[kept.order[i]]);
    }
  } catch (...) {
    kept.names.clear();  // not kept half-made
    throw;
  }
  return kept;
}

// A dict for @p count items, made large enough at once (PyDict_New's table holds five).
PyObject* NewDict(std::size_t count) {
#if PY_VERSION_HEX < 0x030D0000
  return _PyDict_NewPresized(static_cast<Py_ssize_t>(count));
#else
  (void)count;
  return PyDict_New();
#endif
}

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

// The items of a JSON array: a list or a tuple, or what Plain() makes of the value (a
// numpy array's tolist()). Declines anything else.
class Sequence {
 public:
  explicit Sequence(PyObject* raw) : value_(Plain(raw)) {
    if (!PyList_Check(value_.ptr()) && !PyTuple_Check(value_.ptr())) Refuse();
  }
  Py_ssize_t size() const { return PySequence_Fast_GET_SIZE(value_.ptr()); }
  PyObject* operator[](Py_ssize_t i) const { return PySequence_Fast_GET_ITEM(value_.ptr(), i); }

 private:
  py::object value_;
};

// Every item of the JSON array @p raw, each read by @p read, in array order.
template <typename Read>
auto ReadArray(PyObject* raw, Read read) {
  const Sequence items(raw);
  std::vector<decltype(read(raw))> values;
  values.reserve(static_cast<std::size_t>(items.size()));
  for (Py_ssize_t i = 0; i < items.size(); ++i) values.push_back(read(items[i]));
  return values;
}

// A JSON number (ReadNumber): finite, from an int or a float (bool is not a number).
double Number(PyObject* raw) {
  if (PyFloat_CheckExact(raw)) {
    const double number = PyFloat_AS_DOUBLE(raw);
    if (!std::isfinite(number)) Refuse();
    return number;
  }
  if (PyLong_CheckExact(raw)) {  // (not a bool: bool is a subclass)
    // Below 2^53 in magnitude the double is the integer itself, so it equals the
    // long long conversion below; PyLong_AsDouble reads a small int without a loop.
    const double number = PyLong_AsDouble(raw);
    if (std::fabs(number) < 9007199254740992.0) return number;
    PyErr_Clear();  // (an OverflowError beyond the doubles; the conversion below refuses it)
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
double Item(const char* address) {
  T item;
  std::memcpy(&item, address, sizeof(T));
  return static_cast<double>(item);
}

// The reader of one item of a buffer of struct-module format @p format, or nullptr for a
// format the converter would not map to a double the same way (64-bit unsigned, bool,
// complex, half, byte-swapped, ...).
using ItemReader = double (*)(const char*);

ItemReader ReaderOf(const char* format) {
  if (format == nullptr || format[0] == '\0' || format[1] != '\0') return nullptr;
  switch (format[0]) {
    case 'd':
      return &Item<double>;
    case 'f':
      return &Item<float>;
    case 'b':
      return &Item<signed char>;
    case 'B':
      return &Item<unsigned char>;
    case 'h':
      return &Item<short>;
    case 'H':
      return &Item<unsigned short>;
    case 'i':
      return &Item<int>;
    case 'I':
      return &Item<unsigned int>;
    case 'l':
      return &Item<long>;
    case 'q':
      return &Item<long long>;
    default:
      return nullptr;
  }
}

// A numpy array's buffer, read in place (no copy): its shape and strides, and each item
// as a finite double. Declines a format ReaderOf does not read.
class NumberBuffer {
 public:
  explicit NumberBuffer(PyObject* array) {
    if (PyObject_GetBuffer(array, &view_, PyBUF_STRIDES | PyBUF_FORMAT) != 0) {
      PyErr_Clear();
      Refuse();
    }
    read_ = ReaderOf(view_.format);
    if (read_ == nullptr) {
      PyBuffer_Release(&view_);
      Refuse();
    }
  }
  ~NumberBuffer() { PyBuffer_Release(&view_); }
  NumberBuffer(const NumberBuffer&) = delete;
  NumberBuffer& operator=(const NumberBuffer&) = delete;

  const Py_buffer& view() const { return view_; }

  // The item at byte offset @p offset; declines a NaN or an infinity.
  double At(Py_ssize_t offset) const {
    const double number = read_(static_cast<const char*>(view_.buf) + offset);
    if (!std::isfinite(number)) Refuse();
    return number;
  }

 private:
  Py_buffer view_{};
  ItemReader read_ = nullptr;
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
  const Sequence items(raw);
  if (items.size() != size) Refuse();
  for (int i = 0; i < size; ++i) out[i] = Number(items[i]);
}

Eigen::Vector3d Vector3(PyObject* raw) {
  Eigen::Vector3d vector;
  Vector(raw, 3, vector.data());
  return vector;
}

// A str key as UTF-8 (valid while the key lives); declines any other key.
std::string_view Utf8(PyObject* key) {
  if (!PyUnicode_Check(key)) Refuse();
  Py_ssize_t size = 0;
  const char* text = PyUnicode_AsUTF8AndSize(key, &size);
  if (text == nullptr) {
    PyErr_Clear();
    Refuse();
  }
  return std::string_view(text, static_cast<std::size_t>(size));
}

// A str key without NUL (the converter cuts keys at NUL), as UTF-8.
std::string_view KeyView(PyObject* key) {
  const std::string_view text = Utf8(key);
  if (text.find('\0') != std::string_view::npos) Refuse();
  return text;
}

std::string KeyText(PyObject* key) { return std::string(KeyView(key)); }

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

// The names of a JSON object's fields.
template <std::size_t N>
struct FieldNames {
  std::array<std::string_view, N> text;

  // The index of @p key's name, N when it names no field; declines a key that is not a
  // str. (The first character is compared before the rest: most keys differ there.)
  std::size_t IndexOf(PyObject* key) const {
    const std::string_view key_text = Utf8(key);
    for (std::size_t i = 0; i < N; ++i) {
      if (key_text.size() == text[i].size() && !key_text.empty() && key_text[0] == text[i][0] &&
          key_text == text[i]) {
        return i;
      }
    }
    return N;
  }
};

FieldNames<6> spec_fields{{"friction", "cone_edges", "max_radius", "center", "contacts", "tasks"}};
FieldNames<5> contact_fields{{"position", "normal", "friction", "cone_edges", "tangent"}};
FieldNames<2> custom_task_fields{{"background", "wrenches"}};

// The values of the fields @p names of the JSON object @p dict (nullptr where absent),
// found in one pass over its items. Every other key must still convert to JSON, since the
// JSON route converts the whole document before its parser ignores them.
template <std::size_t N>
std::array<PyObject*, N> Fields(PyObject* dict, const FieldNames<N>& names) {
  std::array<PyObject*, N> values{};
  PyObject* key = nullptr;
  PyObject* item = nullptr;
  Py_ssize_t position = 0;
  while (PyDict_Next(dict, &position, &key, &item)) {
    const std::size_t i = names.IndexOf(key);
    if (i < N) {
      values[i] = item;  // (a name has no NUL, so neither has this key)
    } else {
      (void)KeyView(key);  // declines a key with a NUL
      if (!Convertible(item)) Refuse();
    }
  }
  return values;
}

Contact ReadContact(PyObject* raw, const Contact& defaults) {
  const py::object value = Plain(raw);
  PyObject* dict = value.ptr();
  if (!PyDict_Check(dict)) Refuse();
  const auto [position, normal, friction, cone_edges, tangent] = Fields(dict, contact_fields);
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
  return contact;
}

WrenchMatrix Wrenches(PyObject* raw) {
  if (IsPlainNdarray(raw)) {
    const NumberBuffer buffer(raw);
    const Py_buffer& view = buffer.view();
    if (view.ndim != 2 || view.shape[1] != 6) Refuse();
    WrenchMatrix wrenches(6, view.shape[0]);
    for (Py_ssize_t r = 0; r < view.shape[0]; ++r) {
      for (int j = 0; j < 6; ++j)
        wrenches(j, r) = buffer.At(r * view.strides[0] + j * view.strides[1]);
    }
    return wrenches;
  }
  const Sequence rows(raw);
  WrenchMatrix wrenches(6, rows.size());
  for (Py_ssize_t r = 0; r < rows.size(); ++r) Vector(rows[r], 6, wrenches.col(r).data());
  return wrenches;
}

Task ReadCustomTask(const std::string& name, PyObject* raw) {
  const py::object value = Plain(raw);
  PyObject* dict = value.ptr();
  if (!PyDict_Check(dict)) Refuse();
  const auto [background, wrenches] = Fields(dict, custom_task_fields);
  if (background == nullptr || wrenches == nullptr) Refuse();
  const double delta = Number(background);
  if (delta <= 0.0) Refuse();
  const WrenchMatrix matrix = Wrenches(wrenches);
  return MakeCustomTask(name, matrix, delta);
}

// A task name: a str (or what Plain() makes a str of), as UTF-8.
std::string TaskName(PyObject* raw) {
  const py::object value = Plain(raw);
  if (!PyUnicode_Check(value.ptr())) Refuse();
  Py_ssize_t size = 0;
  const char* text = PyUnicode_AsUTF8AndSize(value.ptr(), &size);
  if (text == nullptr) {
    PyErr_Clear();
    Refuse();
  }
  return std::string(text, static_cast<std::size_t>(size));
}

void ReadTasks(PyObject* raw, DirectSpec& spec) {
  if (raw == nullptr) {
    spec.library_tasks = spec.all_library_tasks = true;
    return;
  }
  const py::object value = Plain(raw);
  PyObject* v = value.ptr();
  if (PyDict_Check(v)) {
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
    return;
  }
  spec.task_names = ReadArray(v, TaskName);  // declines what is not an array
  if (spec.task_names.empty()) Refuse();
  spec.library_tasks = true;
}

DirectSpec Read(PyObject* dict) {
  if (!PyDict_Check(dict)) Refuse();
  const auto [friction, cone_edges, max_radius, center, contacts, tasks] =
      Fields(dict, spec_fields);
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
  spec.input.contacts = ReadArray(
      contacts, [&defaults](PyObject* contact) { return ReadContact(contact, defaults); });
  if (spec.input.contacts.empty()) Refuse();
  ReadTasks(tasks, spec);
  return spec;
}

}  // namespace

void InitDirectSpec() {
  if (keys == nullptr) {
    keys = new Keys();  // never freed: the module is never unloaded
  }
  if (names == nullptr) names = new std::unordered_map<std::string, PyObject*>();
  if (last_order == nullptr) last_order = new TaskOrder();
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
  auto set = [](PyObject* dict, PyObject* key, PyObject* value) {
    if (PyDict_SetItem(dict, key, value) != 0) throw py::error_already_set();
  };
  // The tasks in key order with their names' str, copied from the kept order before any
  // dict is made: SortedTasks makes and frees only str objects (no garbage collection, no
  // Python code, so no other thread can run and change the kept order meanwhile).
  const std::size_t count = report.tasks.size();
  constexpr std::size_t kLocal = 16;
  std::array<std::size_t, kLocal> local_order;
  std::array<PyObject*, kLocal> local_names;
  std::vector<std::size_t> heap_order;
  std::vector<PyObject*> heap_names;
  std::size_t* order = local_order.data();
  PyObject** name_objects = local_names.data();
  if (count > kLocal) {
    heap_order.resize(count);
    heap_names.resize(count);
    order = heap_order.data();
    name_objects = heap_names.data();
  }
  const TaskOrder& sorted = SortedTasks(report);
  for (std::size_t i = 0; i < count; ++i) {
    order[i] = sorted.order[i];
    name_objects[i] = sorted.objects[i].ptr();
    Py_INCREF(name_objects[i]);
  }
  struct Release {  // the references taken above
    PyObject** objects;
    std::size_t count;
    ~Release() {
      for (std::size_t i = 0; i < count; ++i) Py_DECREF(objects[i]);
    }
  } release{name_objects, count};

  const py::object tasks = check(NewDict(count));
  for (std::size_t i = 0; i < count; ++i) {
    const TaskQuality& quality = report.tasks[order[i]].second;
    const py::object entry = check(PyDict_New());
    set(entry.ptr(), k.rho, check(PyFloat_FromDouble(quality.rho)).ptr());
    set(entry.ptr(), k.signed_, check(PyFloat_FromDouble(quality.signed_quality)).ptr());
    // The last of equal names wins, as in ToJson (the first keeps its place, as there).
    set(tasks.ptr(), name_objects[i], entry.ptr());
  }
  const py::object result = check(PyDict_New());
  set(result.ptr(), k.epsilon, check(PyFloat_FromDouble(report.epsilon.epsilon)).ptr());
  set(result.ptr(), k.force_closure, report.epsilon.force_closure ? Py_True : Py_False);
  set(result.ptr(), k.tasks, tasks.ptr());
  return result;
}

}  // namespace cograsp
