#pragma once
// Shared pieces of the Python extension selfmodel._core: array checks that raise the Python
// exception users expect (TypeError for a wrong kind of value, ValueError for a wrong shape or
// value), options from JSON text, and numpy views of C++-owned buffers.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "selfmodel/core/config.hpp"

namespace selfmodel::python {

namespace py = pybind11;

/// "(8, 3)" for a shape.
std::string shape_text(const std::vector<py::ssize_t>& shape);

/// `value` as a C-contiguous float64 array of shape (rows, cols) (rows < 0: any), or of shape
/// (cols,) when `allow_1d` (then returned as (1, cols)). A float64 C-contiguous numpy array is
/// returned as is (no copy); float32 or strided arrays are converted. TypeError for a value that
/// is not an array of real numbers (naming its dtype), ValueError for a wrong shape or, when
/// `finite`, a NaN or infinite entry (naming its row and column). `what` names the argument.
py::array_t<double, py::array::c_style> as_matrix(const py::handle& value, const std::string& what,
                                                  py::ssize_t rows, py::ssize_t cols,
                                                  bool finite, bool allow_1d = false);

/// Column-major view (cols × rows) of a C-contiguous (rows, cols) float64 array: the layout of
/// selfmodel's batches (one column per environment or sample), without a copy.
inline Eigen::Map<const Eigen::MatrixXd> columns_of(const py::array_t<double, py::array::c_style>& a) {
  return {a.data(), static_cast<Eigen::Index>(a.shape(1)), static_cast<Eigen::Index>(a.shape(0))};
}
/// Writable column-major view of a fresh C-contiguous (rows, cols) array.
inline Eigen::Map<Eigen::MatrixXd> columns_of(py::array_t<double, py::array::c_style>& a) {
  return {a.mutable_data(), static_cast<Eigen::Index>(a.shape(1)), static_cast<Eigen::Index>(a.shape(0))};
}

/// A numpy array viewing `data` (C order, `shape`), kept alive by `owner`.
template <class T>
py::array view(const T* data, std::vector<py::ssize_t> shape, const py::handle& owner) {
  return py::array(py::dtype::of<T>(), std::move(shape), data, owner);
}

/// A capsule that owns a copy of `p`: numpy views created with it as base keep *p alive.
template <class T>
py::capsule owner_of(const std::shared_ptr<T>& p) {
  return py::capsule(new std::shared_ptr<T>(p),
                     [](void* q) { delete static_cast<std::shared_ptr<T>*>(q); });
}

/// Options of type T from JSON text (JSON is YAML), through the same loader as the apps' config
/// files: unknown keys, wrong types and out-of-range values raise ConfigError naming the key.
/// `source` names the argument in messages. Empty text: the defaults.
template <class T>
T options_from_json(const std::string& json_text, const std::string& source) {
  T opts;
  if (!json_text.empty()) load_options(Config::from_string(json_text, source), "", opts);
  return opts;
}

void bind_env(py::module_& m);
void bind_model(py::module_& m);

}  // namespace selfmodel::python
