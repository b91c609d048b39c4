#include "convert.h"

#include <cmath>
#include <string>

#include <pybind11/numpy.h>

namespace py = pybind11;

namespace cograsp {

namespace {

[[noreturn]] void Fail(const std::string& name, const std::string& problem) {
  throw py::value_error(name + ": " + problem);
}

std::string ShapeText(const py::array& array) {
  std::string text = "(";
  for (py::ssize_t d = 0; d < array.ndim(); ++d) {
    if (d > 0) text += ", ";
    text += std::to_string(array.shape(d));
  }
  return text + (array.ndim() == 1 ? ",)" : ")");
}

// numpy.asarray(value) with an integer or floating dtype, as C-contiguous doubles.
py::array_t<double, py::array::c_style> AsDoubles(py::handle value, const std::string& name) {
  py::array array;
  try {
    array = py::module_::import("numpy").attr("asarray")(value);
  } catch (const py::error_already_set& e) {
    Fail(name, "expected an array of numbers");
  }
  const char kind = array.dtype().kind();
  if (kind != 'i' && kind != 'u' && kind != 'f') {
    Fail(name, "expected real numbers, got dtype " + py::str(array.dtype()).cast<std::string>());
  }
  return py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(array);
}

}  // namespace

namespace {

// Where a value sits in the document ("spec.contacts[2].normal"), spelt out only for an
// error message, so that converting a valid document builds no strings.
struct JsonPath {
  const JsonPath* parent;
  const char* key;    // a dict key, or nullptr for a list index
  std::size_t index;

  std::string Text() const {
    if (parent == nullptr) return key;
    return parent->Text() + (key ? std::string(".") + key : "[" + std::to_string(index) + "]");
  }
};

nlohmann::json ToJson(PyObject* value, const JsonPath& path) {
  // The exact built-in types first, through the C API: they are all a spec holds.
  if (PyFloat_CheckExact(value)) return PyFloat_AS_DOUBLE(value);
  if (value == Py_None) return nullptr;
  if (PyBool_Check(value)) return value == Py_True;
  if (PyLong_Check(value)) {
    int overflow = 0;
    const long long number = PyLong_AsLongLongAndOverflow(value, &overflow);
    if (overflow != 0) Fail(path.Text(), "integer out of range");
    return number;
  }
  if (PyFloat_Check(value)) return PyFloat_AsDouble(value);
  if (PyUnicode_Check(value)) {
    Py_ssize_t size = 0;
    const char* text = PyUnicode_AsUTF8AndSize(value, &size);
    if (text == nullptr) throw py::error_already_set();
    return std::string(text, static_cast<std::size_t>(size));
  }
  if (PyList_Check(value) || PyTuple_Check(value)) {
    const bool list = PyList_Check(value);
    const Py_ssize_t size = list ? PyList_GET_SIZE(value) : PyTuple_GET_SIZE(value);
    nlohmann::json array = nlohmann::json::array();
    array.get_ref<nlohmann::json::array_t&>().reserve(static_cast<std::size_t>(size));
    for (Py_ssize_t i = 0; i < size; ++i) {
      PyObject* item = list ? PyList_GET_ITEM(value, i) : PyTuple_GET_ITEM(value, i);
      array.push_back(ToJson(item, JsonPath{&path, nullptr, static_cast<std::size_t>(i)}));
    }
    return array;
  }
  if (PyDict_Check(value)) {
    nlohmann::json object = nlohmann::json::object();
    PyObject* key = nullptr;
    PyObject* item = nullptr;
    Py_ssize_t position = 0;
    while (PyDict_Next(value, &position, &key, &item)) {
      if (!PyUnicode_Check(key)) Fail(path.Text(), "keys must be strings");
      const char* text = PyUnicode_AsUTF8(key);
      if (text == nullptr) throw py::error_already_set();
      object[text] = ToJson(item, JsonPath{&path, text, 0});
    }
    return object;
  }
  // numpy arrays and scalars (np.int64, np.bool_, ...) become lists and Python scalars.
  const py::handle handle(value);
  if (py::hasattr(handle, "dtype") && py::hasattr(handle, "tolist")) {
    const py::object plain = handle.attr("tolist")();
    return ToJson(plain.ptr(), path);
  }
  Fail(path.Text(), "cannot be converted to JSON (" +
                        py::str(py::type::handle_of(handle).attr("__name__")).cast<std::string>() +
                        ")");
}

}  // namespace

nlohmann::json JsonFromPython(py::handle value, const std::string& name) {
  return ToJson(value.ptr(), JsonPath{nullptr, name.c_str(), 0});
}

py::object PythonFromJson(const nlohmann::json& json) {
  switch (json.type()) {
    case nlohmann::json::value_t::null:
      return py::none();
    case nlohmann::json::value_t::boolean:
      return py::bool_(json.get<bool>());
    case nlohmann::json::value_t::number_integer:
      return py::int_(json.get<long long>());
    case nlohmann::json::value_t::number_unsigned:
      return py::int_(json.get<unsigned long long>());
    case nlohmann::json::value_t::number_float:
      return py::float_(json.get<double>());
    case nlohmann::json::value_t::string:
      return py::str(json.get_ref<const std::string&>());
    case nlohmann::json::value_t::array: {
      py::list list(json.size());
      for (std::size_t i = 0; i < json.size(); ++i) list[i] = PythonFromJson(json[i]);
      return std::move(list);
    }
    case nlohmann::json::value_t::object: {
      py::dict dict;
      for (const auto& [key, item] : json.items()) dict[py::str(key)] = PythonFromJson(item);
      return std::move(dict);
    }
    default:
      throw py::value_error("unsupported JSON value");
  }
}

RowMatrix RowsArgument(py::handle value, const std::string& name, int cols) {
  const auto array = AsDoubles(value, name);
  if (array.ndim() != 2 || array.shape(1) != cols) {
    Fail(name, "expected shape (n, " + std::to_string(cols) + "), got " + ShapeText(array));
  }
  RowMatrix rows = Eigen::Map<const RowMatrix>(array.data(), array.shape(0), cols);
  for (Eigen::Index i = 0; i < rows.rows(); ++i) {
    for (Eigen::Index j = 0; j < cols; ++j) {
      if (!std::isfinite(rows(i, j))) {
        Fail(name + "[" + std::to_string(i) + ", " + std::to_string(j) + "]",
             "not a finite number");
      }
    }
  }
  return rows;
}

Eigen::VectorXd VectorArgument(py::handle value, const std::string& name, int size) {
  const auto array = AsDoubles(value, name);
  if (array.ndim() != 1 || array.shape(0) != size) {
    Fail(name, "expected shape (" + std::to_string(size) + ",), got " + ShapeText(array));
  }
  Eigen::VectorXd vector = Eigen::Map<const Eigen::VectorXd>(array.data(), size);
  for (int i = 0; i < size; ++i) {
    if (!std::isfinite(vector(i))) Fail(name + "[" + std::to_string(i) + "]", "not a finite number");
  }
  return vector;
}

double NumberArgument(py::handle value, const std::string& name) {
  bool number = !py::isinstance<py::bool_>(value) &&
                (py::isinstance<py::int_>(value) || py::isinstance<py::float_>(value));
  if (!number && py::hasattr(value, "dtype")) {  // a numpy scalar or 0-d array
    const py::array array = py::module_::import("numpy").attr("asarray")(value);
    const char kind = array.dtype().kind();
    number = array.ndim() == 0 && (kind == 'i' || kind == 'u' || kind == 'f');
  }
  if (!number) Fail(name, "expected a number");
  const double result = value.attr("__float__")().cast<double>();
  if (!std::isfinite(result)) Fail(name, "not a finite number");
  return result;
}

py::object WrenchRows(const Eigen::Matrix<double, 6, Eigen::Dynamic>& wrenches) {
  py::array_t<double> rows({static_cast<py::ssize_t>(wrenches.cols()), py::ssize_t{6}});
  auto view = rows.mutable_unchecked<2>();
  for (Eigen::Index i = 0; i < wrenches.cols(); ++i) {
    for (int j = 0; j < 6; ++j) view(i, j) = wrenches(j, i);
  }
  return std::move(rows);
}

}  // namespace cograsp
