// The spectrad Python module (the compiled part, spectrad._core; python/spectrad/__init__.py
// re-exports it). docs/python.md is its guide.
#include <stdexcept>
#include <string>
#include <vector>

#include <pybind11/stl.h>

#include "common.h"
#include "spectrad/error.h"
#include "spectrad/numeric/simd.h"
#include "spectrad/optics/metals.h"
#include "spectrad/spectrum/catalog.h"
#include "spectrad/spectrum/spectrum.h"

namespace spectrad::python {

Rows rows_of(const Array& a, std::size_t last, const char* what) {
  if (a.ndim() < 1) value_error(what, "must be an array with at least one axis");
  Rows r;
  r.width = static_cast<std::size_t>(a.shape(a.ndim() - 1));
  if (last > 0 && r.width != last)
    value_error(what, "its last axis must have " + std::to_string(last) + " entries, not " + std::to_string(r.width));
  r.n = 1;
  for (py::ssize_t i = 0; i + 1 < a.ndim(); ++i) {
    r.lead.push_back(a.shape(i));
    r.n *= static_cast<std::size_t>(a.shape(i));
  }
  return r;
}

Array make_array(const std::vector<py::ssize_t>& lead, std::initializer_list<py::ssize_t> tail) {
  std::vector<py::ssize_t> shape = lead;
  shape.insert(shape.end(), tail.begin(), tail.end());
  return Array(shape);
}

Array to_array(const double* data, std::size_t n) {
  Array out(static_cast<py::ssize_t>(n));
  std::copy(data, data + n, out.mutable_data());
  return out;
}

Eigen::Vector3d vec3(const Array& a, const char* what) {
  if (a.size() != 3) value_error(what, "must hold 3 numbers, not " + std::to_string(a.size()));
  const double* p = a.data();
  return {p[0], p[1], p[2]};
}

Extrapolation parse_extrapolation(const std::string& s) {
  if (s == "error") return Extrapolation::Error;
  if (s == "clamp" || s == "nearest") return Extrapolation::Clamp;
  if (s == "zero") return Extrapolation::Zero;
  value_error("extrapolation", "'" + s + "': use error, clamp (nearest: CIE 15:2004 Sec. 7.2.2.1) or zero");
}

WavelengthGrid grid_of(const Array& nm) {
  if (nm.ndim() != 1) value_error("nm", "must be a 1-D array of wavelengths [nm]");
  try {
    return WavelengthGrid::irregular(std::vector<double>(nm.data(), nm.data() + nm.size()));
  } catch (const std::invalid_argument& e) {
    value_error("nm", e.what());
  }
}

Spectrum named_spectrum(const std::string& name, const std::string& what) { return spectrum_or_metal(name, what); }

void value_error(const std::string& what, const std::string& message) { throw InputError({what, 0, ""}, message); }

}  // namespace spectrad::python

PYBIND11_MODULE(_core, m) {
  namespace py = pybind11;
  using namespace spectrad::python;
  m.doc() =
      "spectrad: spectral radiometry, colour and BRDFs from first principles (the compiled core; "
      "see docs/python.md). Wavelengths in nm; every spectral density is per nm; directions point "
      "away from the surface.";
  // Bad input is a ValueError with the library's message (file, line, field); a spectrum
  // evaluated outside its domain too (RangeError is an input error of the caller).
  // (By value: pybind11's ExceptionTranslator is void (*)(std::exception_ptr).)
  py::register_exception_translator([](std::exception_ptr p) {  // NOLINT(performance-unnecessary-value-param)
    try {
      if (p) std::rethrow_exception(p);
    } catch (const spectrad::InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const spectrad::RangeError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
  bind_spectrum(m);
  bind_colour(m);
  bind_radiometry(m);
  bind_brdf(m);
  bind_render(m);
  bind_jobs(m);
  m.def(
      "simd_path", [] { return std::string(spectrad::simd::to_string(spectrad::simd::active_isa())); },
      "The instruction-set path the vectorised kernels take here: 'portable', 'avx2' or 'avx512' (the widest\n"
      "this CPU runs, capped by the environment variable SPECTRAD_SIMD; every path gives the same results).");
  m.def(
      "simd_paths",
      [] {
        std::vector<std::string> out;
        for (auto i : spectrad::simd::supported_isas()) out.emplace_back(spectrad::simd::to_string(i));
        return out;
      },
      "The instruction-set paths this CPU and build run, narrowest first.");
}
