#pragma once
// Shared helpers of the Python bindings: numpy arrays in and out, vectorised over leading
// dimensions (an (..., 3) array of directions is N = prod(...) directions; the result keeps
// the leading shape).
#include <atomic>
#include <cstddef>
#include <string>
#include <variant>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include "spectrad/api/job.h"
#include "spectrad/api/params.h"
#include "spectrad/spectrum/spectrum.h"
#include "spectrad/spectrum/wavelength_grid.h"

namespace spectrad::python {

namespace py = pybind11;

/// A job's report (spectrad/api/job.h, JSON) as Python objects: dicts in the report's key
/// order, lists, floats, ints, bools, strings, None.
py::object to_python(const nlohmann::ordered_json& report);

/// A keyword's value as the library's api::Value (the library converts and checks it):
/// None, bools, numbers, text, sequences of numbers; InputError naming `job` and `name` else.
api::Value to_value(const py::handle& o, const std::string& job, const std::string& name);

/// A long job's context in Python: Ctrl-C (checked between tiles, with the GIL taken) sets
/// `cancel`; `progress`, when not None, is called as progress(done, total) (each stage from 0 again).
api::RunContext interruptible(std::atomic<bool>& cancel, const py::object& progress = py::none());

/// A job's parameters for a docstring: one line each (name, kind, unit, help, range, choices, default).
std::string job_params_doc(const api::Job& job);

/// DeprecationWarnings for the deprecated spellings a call used (api::Bound::warnings).
void warn_deprecated(const std::string& job, const std::vector<std::string>& warnings);

/// A C-contiguous float64 view of whatever the user passed (lists, ints, float32 arrays are
/// converted; a float64 C array is used in place).
using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

/// The leading shape of `a` when its last axis has `last` entries (last = 0: any last axis,
/// for values on a wavelength grid); ValueError naming `what` otherwise.
struct Rows {
  std::vector<py::ssize_t> lead;  ///< the leading dimensions
  std::size_t n = 0;              ///< their product
  std::size_t width = 0;          ///< the last axis
};
Rows rows_of(const Array& a, std::size_t last, const char* what);

/// A new float64 array of shape lead + tail.
Array make_array(const std::vector<py::ssize_t>& lead, std::initializer_list<py::ssize_t> tail);

/// A 1-D float64 array copied from a span.
Array to_array(const double* data, std::size_t n);

/// A 3-vector from a sequence of 3 numbers (ValueError naming `what`).
Eigen::Vector3d vec3(const Array& a, const char* what);

/// "error" | "clamp" (also "nearest": CIE 15:2004 Sec. 7.2.2.1) | "zero"; ValueError otherwise.
Extrapolation parse_extrapolation(const std::string& s);

/// A strictly increasing 1-D array of wavelengths [nm] as a grid (ValueError naming `nm`).
WavelengthGrid grid_of(const Array& nm);

/// A named spectrum: a metal's normal-incidence reflectance (optics/metals.h) or the catalogue's
/// name or file (spectrum/catalog.h); `what` names the argument in errors.
Spectrum named_spectrum(const std::string& name, const std::string& what);

/// ValueError with spectrad's message format (what: the argument).
[[noreturn]] void value_error(const std::string& what, const std::string& message);

void bind_spectrum(py::module_& m);
void bind_colour(py::module_& m);
void bind_radiometry(py::module_& m);
void bind_brdf(py::module_& m);
void bind_render(py::module_& m);
void bind_jobs(py::module_& m);

}  // namespace spectrad::python
