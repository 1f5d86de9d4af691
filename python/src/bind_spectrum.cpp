// spectrad.Spectrum, the named catalogue, Planck and daylight.
#include <pybind11/stl.h>

#include "common.h"
#include "spectrad/spectrum/analytic.h"
#include "spectrad/spectrum/catalog.h"
#include "spectrad/spectrum/integrate.h"
#include "spectrad/spectrum/spectrum.h"

namespace spectrad::python {
namespace {

Spectrum make_spectrum(const Array& nm, const Array& values, const std::string& extrapolation, const std::string& name,
                       const std::string& quantity, const std::string& unit, const std::string& source) {
  const WavelengthGrid g = grid_of(nm);
  if (values.ndim() != 1 || static_cast<std::size_t>(values.size()) != g.size())
    value_error("values", "must be a 1-D array of " + std::to_string(g.size()) + " values (one per wavelength)");
  try {
    return {g,
            std::vector<double>(values.data(), values.data() + values.size()),
            parse_extrapolation(extrapolation),
            {name, quantity, unit, source.empty() ? std::string("python") : source}};
  } catch (const std::invalid_argument& e) {
    value_error("values", e.what());
  }
}

Array evaluate(const Spectrum& s, const Array& nm) {
  Array out(std::vector<py::ssize_t>(nm.shape(), nm.shape() + nm.ndim()));
  const std::span<const double> in(nm.data(), static_cast<std::size_t>(nm.size()));
  double* o = out.mutable_data();
  {
    py::gil_scoped_release release;
    s.evaluate(in, o);
  }
  return out;
}

}  // namespace

void bind_spectrum(py::module_& m) {
  py::class_<Spectrum>(m, "Spectrum",
                       "A function of wavelength [nm]: tabulated (piecewise linear between its samples, CIE "
                       "15:2004 Sec. 7.2.1) or analytic. Outside its domain it follows its extrapolation: "
                       "'error' (ValueError), 'clamp' (the end values, CIE 15:2004 Sec. 7.2.2.1) or 'zero'.")
      .def(py::init(&make_spectrum), py::arg("nm"), py::arg("values"), py::arg("extrapolation") = "error",
           py::arg("name") = "", py::arg("quantity") = "", py::arg("unit") = "1", py::arg("source") = "",
           "A tabulated spectrum: `values` at the strictly increasing wavelengths `nm` [nm]. `unit` says "
           "per what (e.g. 'W m^-2 sr^-1 nm^-1' for spectral radiance).")
      .def("__call__", &evaluate, py::arg("nm"), "The values at wavelengths `nm` [nm] (any shape).")
      .def_property_readonly(
          "nm",
          [](const Spectrum& s) {
            if (!s.is_tabulated()) value_error(s.name(), "is analytic: it has no samples; evaluate it at wavelengths");
            return to_array(s.grid().nm().data(), s.grid().size());
          },
          "The sample wavelengths [nm] (tabulated spectra).")
      .def_property_readonly(
          "values",
          [](const Spectrum& s) {
            if (!s.is_tabulated()) value_error(s.name(), "is analytic: it has no samples; evaluate it at wavelengths");
            return to_array(s.values().data(), s.values().size());
          },
          "The sample values (in `unit`).")
      .def_property_readonly("name", [](const Spectrum& s) { return s.info().name; })
      .def_property_readonly("quantity", [](const Spectrum& s) { return s.info().quantity; })
      .def_property_readonly("unit", [](const Spectrum& s) { return s.info().unit; })
      .def_property_readonly(
          "source", [](const Spectrum& s) { return s.info().source; }, "Where the values came from (file or citation).")
      .def_property_readonly("extrapolation",
                             [](const Spectrum& s) { return std::string(to_string(s.extrapolation())); })
      .def_property_readonly(
          "domain",
          [](const Spectrum& s) {
            return std::pair{s.domain_min(), s.domain_max()};
          },
          "(min, max) wavelength [nm] of the table or the analytic definition.")
      .def_property_readonly("is_tabulated", &Spectrum::is_tabulated)
      .def(
          "resampled", [](const Spectrum& s, const Array& nm) { return s.resampled(grid_of(nm)); }, py::arg("nm"),
          "Resampled to `nm`: the mean over each target cell where it coarsens (the integral kept), the "
          "interpolated value where it refines.")
      .def(
          "sampled", [](const Spectrum& s, const Array& nm) { return s.sampled(grid_of(nm)); }, py::arg("nm"),
          "Point samples at `nm` (interpolation), as a tabulated spectrum.")
      .def("scaled", &Spectrum::scaled, py::arg("factor"))
      .def(
          "with_extrapolation",
          [](const Spectrum& s, const std::string& e) { return s.with_extrapolation(parse_extrapolation(e)); },
          py::arg("extrapolation"))
      .def(
          "integrate",
          [](const Spectrum& s, std::optional<double> lo, std::optional<double> hi) {
            return integrate(s, lo.value_or(s.domain_min()), hi.value_or(s.domain_max()));
          },
          py::arg("lo") = py::none(), py::arg("hi") = py::none(),
          "The integral over [lo, hi] nm (default: the domain), exact for a table (piecewise linear); "
          "in `unit` times nm.")
      .def("__repr__", [](const Spectrum& s) {
        std::string r = "<spectrad.Spectrum '" + s.name() + "'";
        if (!s.info().quantity.empty()) r += ", " + s.info().quantity;
        if (s.is_tabulated()) r += ", " + s.grid().describe();
        r += ", " + std::string(to_string(s.extrapolation())) + " outside>";
        return r;
      });

  m.def(
      "spectrum",
      [](const std::string& name, const std::string& extrapolate) {
        const Extrapolation e = parse_file_extrapolation(extrapolate, "extrapolate");
        if (e == Extrapolation::Error) return named_spectrum(name, "name");
        return resolve_spectrum(name, "name", e);
      },
      py::arg("name"), py::arg("extrapolate") = "error",
      "A named spectrum: A, C, D50, D55, D65, D75, E, F1..F12 (FL1..FL12), the CIE 15:2018 FL3.1..FL3.15, "
      "HP1..HP5, LED-B1..B5, LED-BH1, LED-RGB1, LED-V1, LED-V2, D<cct> (4000-25000 K), blackbody:<K>, "
      "TCS01..TCS15, a metal's normal-incidence reflectance (Au, Ag, Cu, Al, ...), or a file: spectrad or "
      "colour-science CSV, CGATS (SPEC_, SPECTRAL_NM or NM fields), two-column .spd (path#NAME for one of "
      "several). extrapolate='nearest' carries a file's end values outwards (CIE 15:2004 Sec. 7.2.2.1) where "
      "'error' refuses a measurement that does not cover the range. Provenance in .source.");
  m.def("spectrum_names", &builtin_spectrum_names, "The built-in spectrum names.");
  m.def(
      "planck",
      [](const Array& nm, double T) {
        Array out(std::vector<py::ssize_t>(nm.shape(), nm.shape() + nm.ndim()));
        for (py::ssize_t i = 0; i < nm.size(); ++i) out.mutable_data()[i] = planck_radiance_per_nm(nm.data()[i], T);
        return out;
      },
      py::arg("nm"), py::arg("T"),
      "Planck's spectral radiance B(lambda, T) [W m^-2 sr^-1 nm^-1] at wavelengths `nm` [nm] in vacuum, T [K] "
      "(Planck 1901; the constants of numeric/constants.h).");
  m.def("blackbody", py::overload_cast<double>(&blackbody_spectrum), py::arg("T"),
        "A blackbody's spectral radiance [W m^-2 sr^-1 nm^-1] at T [K], as an analytic Spectrum.");
  m.def("daylight", &daylight_spectrum, py::arg("cct"), py::arg("round_m") = true,
        "CIE daylight at `cct` K (4000-25000; CIE 15:2004 eq. 3.5), relative (100 at 560 nm for S0); "
        "round_m rounds M1, M2 to 3 decimals as CIE 15 prescribes.");
}

}  // namespace spectrad::python
