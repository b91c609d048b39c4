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

nlohmann::json JsonFromPython(py::handle value, const std::string& name) {
  if (value.is_none()) return nullptr;
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>();
  if (py::isinstance<py::int_>(value)) {
    try {
      return value.cast<long long>();
    } catch (const py::cast_error&) {
      Fail(name, "integer out of range");
    }
  }
  if (py::isinstance<py::float_>(value)) return value.cast<double>();
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  if (py::isinstance<py::dict>(value)) {
    nlohmann::json object = nlohmann::json::object();
    for (const auto& [key, item] : value.cast<py::dict>()) {
      if (!py::isinstance<py::str>(key)) Fail(name, "keys must be strings");
      const std::string text = key.cast<std::string>();
      object[text] = JsonFromPython(item, name + "." + text);
    }
    return object;
  }
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    nlohmann::json array = nlohmann::json::array();
    std::size_t i = 0;
    for (const py::handle item : value) {
      array.push_back(JsonFromPython(item, name + "[" + std::to_string(i++) + "]"));
    }
    return array;
  }
  // numpy arrays and scalars (np.int64, np.bool_, ...) become lists and Python scalars.
  if (py::isinstance<py::array>(value) || py::hasattr(value, "dtype")) {
    return JsonFromPython(value.attr("tolist")(), name);
  }
  Fail(name, "cannot be converted to JSON (" +
                 py::str(py::type::handle_of(value).attr("__name__")).cast<std::string>() + ")");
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
