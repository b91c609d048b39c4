#pragma once
/// @file Conversions between Python values and the C++ types of the bindings: JSON
/// documents (dicts, lists, numbers, numpy arrays) and numpy arrays of real numbers.
/// Every function here needs the GIL; each bad value raises ValueError naming the argument.

#include <string>

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <pybind11/pybind11.h>

namespace cograsp {

/// A Python value as JSON: None, bool, int, float, str, dict (str keys), list, tuple,
/// and numpy arrays and scalars (by their tolist()). @p name prefixes the error message.
nlohmann::json JsonFromPython(pybind11::handle value, const std::string& name);

/// A JSON document as Python dicts, lists, str, int, float, bool and None.
pybind11::object PythonFromJson(const nlohmann::json& json);

/// Row-major rows x cols matrix of doubles.
using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/// An array-like (numpy array or nested lists) of shape (n, @p cols) with integer or
/// floating dtype, as doubles. Errors: "NAME: expected real numbers, got dtype D",
/// "NAME: expected shape (n, COLS), got (..)", "NAME[i, j]: not a finite number".
RowMatrix RowsArgument(pybind11::handle value, const std::string& name, int cols);

/// An array-like of shape (@p size,), as doubles, with the same errors as RowsArgument.
Eigen::VectorXd VectorArgument(pybind11::handle value, const std::string& name, int size);

/// A finite real number (int, float or a numpy scalar; not bool):
/// "NAME: expected a number" / "NAME: not a finite number".
double NumberArgument(pybind11::handle value, const std::string& name);

/// A (n, 6) float64 numpy array, one wrench per row, from a 6 x n wrench matrix.
pybind11::object WrenchRows(const Eigen::Matrix<double, 6, Eigen::Dynamic>& wrenches);

}  // namespace cograsp
