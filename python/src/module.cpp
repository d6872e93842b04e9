// selfmodel._core: the compiled half of the Python package (python/selfmodel/__init__.py is the
// other). Maps selfmodel's exceptions to Python ones and defines the shared array checks.
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "bindings.hpp"
#include "selfmodel/core/error.hpp"
#include "selfmodel/core/version.hpp"

namespace selfmodel::python {

std::string shape_text(const std::vector<py::ssize_t>& shape) {
  std::ostringstream s;
  s << '(';
  for (std::size_t i = 0; i < shape.size(); ++i) s << (i ? ", " : "") << shape[i];
  if (shape.size() == 1) s << ',';
  s << ')';
  return s.str();
}

py::array_t<double, py::array::c_style> as_matrix(const py::handle& value, const std::string& what,
                                                  py::ssize_t rows, py::ssize_t cols,
                                                  bool finite, bool allow_1d) {
  py::array arr;
  if (py::isinstance<py::array>(value)) {
    arr = py::reinterpret_borrow<py::array>(value);
  } else {
    try {
      arr = py::array::ensure(value);
    } catch (const py::error_already_set&) {
    }
    if (!arr) throw py::type_error(what + ": expected a numpy array of floats, found " +
                                   std::string(py::str(py::type::of(value).attr("__name__"))));
  }
  const char kind = arr.dtype().kind();
  if (kind != 'f') {
    throw py::type_error(what + ": expected a float array (float64 or float32), found dtype " +
                         std::string(py::str(arr.dtype())));
  }
  std::vector<py::ssize_t> shape(arr.shape(), arr.shape() + arr.ndim());
  const bool one_d = allow_1d && arr.ndim() == 1;
  const bool ok = one_d ? (shape[0] == cols)
                        : (arr.ndim() == 2 && (rows < 0 || shape[0] == rows) && shape[1] == cols);
  if (!ok) {
    const std::string r = rows < 0 ? "B" : std::to_string(rows);
    throw py::value_error(what + ": expected shape (" + r + ", " + std::to_string(cols) + ")" +
                          (allow_1d ? " or (" + std::to_string(cols) + ",)" : "") + ", found " +
                          shape_text(shape));
  }
  auto out = py::array_t<double, py::array::c_style>::ensure(arr);  // no copy for C-order f8
  if (one_d) out = out.reshape({py::ssize_t{1}, cols});
  if (finite) {
    const double* p = out.data();
    const py::ssize_t n = out.shape(0), c = out.shape(1);
    for (py::ssize_t i = 0; i < n * c; ++i) {
      if (!std::isfinite(p[i])) {
        std::ostringstream s;
        s << what << ": expected finite values, found " << p[i] << " at [" << i / c << ", " << i % c << "]";
        throw py::value_error(s.str());
      }
    }
  }
  return out;
}

}  // namespace selfmodel::python

PYBIND11_MODULE(_core, m) {
  namespace py = pybind11;
  m.doc() = "selfmodel's C++ core: Bullet robots, tasks, self-models and datasets";
  // Python subclasses of ValueError / OSError, so `except ValueError` catches every bad input.
  static py::exception<selfmodel::ConfigError> config_error(m, "ConfigError", PyExc_ValueError);
  static py::exception<selfmodel::RobotError> robot_error(m, "RobotError", PyExc_ValueError);
  static py::exception<selfmodel::FormatError> format_error(m, "FormatError", PyExc_ValueError);
  static py::exception<selfmodel::IoError> io_error(m, "IoError", PyExc_OSError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const selfmodel::ConfigError& e) {
      config_error(e.what());
    } catch (const selfmodel::RobotError& e) {
      robot_error(e.what());
    } catch (const selfmodel::FormatError& e) {
      format_error(e.what());
    } catch (const selfmodel::IoError& e) {
      io_error(e.what());
    } catch (const std::invalid_argument& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
  m.attr("__version__") = selfmodel::version();
  selfmodel::python::bind_env(m);
  selfmodel::python::bind_model(m);
}
