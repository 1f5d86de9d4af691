// Colour: XYZ of arrays of spectra, coordinates, colour differences, CCT, CRI, RGB.
#include <cmath>
#include <optional>
#include <variant>

#include <pybind11/stl.h>

#include "common.h"
#include "spectrad/api/color_jobs.h"
#include "spectrad/color/batch.h"
#include "spectrad/color/cct.h"
#include "spectrad/color/color_space.h"
#include "spectrad/color/coordinates.h"
#include "spectrad/color/cri.h"
#include "spectrad/color/ocio_pipeline.h"
#include "spectrad/color/tristimulus.h"
#include "spectrad/color/upsample.h"

namespace spectrad::python {
namespace {

using SpectrumArg = std::variant<Spectrum, std::string>;

Spectrum spectrum_arg(const SpectrumArg& a, const std::string& what) {
  if (const auto* s = std::get_if<Spectrum>(&a)) return *s;
  return named_spectrum(std::get<std::string>(a), what);
}

TristimulusMethod parse_method(const std::string& m) { return parse_tristimulus_method(m, "method"); }

/// A function of one colour per row, (..., in) -> (..., out).
template <std::size_t In, std::size_t Out, class F>
Array map_rows(const Array& a, const char* what, F f) {
  const Rows r = rows_of(a, In, what);
  Array out = make_array(r.lead, {static_cast<py::ssize_t>(Out)});
  const double* p = a.data();
  double* o = out.mutable_data();
  {
    py::gil_scoped_release release;
    for (std::size_t i = 0; i < r.n; ++i) f(p + In * i, o + Out * i);
  }
  return out;
}

XYZ xyz_of(const Array& a, const char* what) {
  const auto v = vec3(a, what);
  return {v[0], v[1], v[2]};
}

/// (..., 3) XYZ -> (..., 3) coordinates by a batch function of color/batch.h.
Array coordinate_rows(const Array& a, const Array& white, int threads,
                      void (*batch)(const double*, std::size_t, const XYZ&, double*, int)) {
  const XYZ w = xyz_of(white, "white");
  const Rows r = rows_of(a, 3, "XYZ");
  Array out = make_array(r.lead, {3});
  const double* p = a.data();
  double* o = out.mutable_data();
  {
    py::gil_scoped_release release;
    batch(p, r.n, w, o, threads);
  }
  return out;
}

Array xyz_arrays(const Array& values, const Array& nm, const std::optional<SpectrumArg>& illuminant,
                 const std::string& obs_name, const std::string& method, const std::string& scale,
                 const std::string& extrapolation, int threads, bool bandpass) {
  const Observer& obs = observer(parse_observer(obs_name));
  const WavelengthGrid grid = grid_of(nm);
  const Rows r = rows_of(values, grid.size(), "values");
  if (scale != "relative" && scale != "absolute") value_error("scale", "'" + scale + "': use relative or absolute");
  if (illuminant && scale == "absolute")
    value_error("scale", "a reflectance under an illuminant is relative (Y = 100 for the perfect diffuser)");
  const TristimulusMethod m = parse_method(method);
  const Extrapolation e = parse_extrapolation(extrapolation);
  const GridTristimulus w =
      illuminant ? GridTristimulus::reflective(grid, spectrum_arg(*illuminant, "illuminant"), obs, m, e, bandpass)
                 : GridTristimulus::emissive(grid, obs, m, e, bandpass);
  Array out = make_array(r.lead, {3});
  const double* p = values.data();
  double* o = out.mutable_data();
  const bool relative = !illuminant && scale == "relative";
  {
    py::gil_scoped_release release;
    w.apply(p, r.n, grid.size(), o, relative, threads);
  }
  return out;
}

Array xyz_spectrum(const Spectrum& s, const std::optional<SpectrumArg>& illuminant, const std::string& obs_name,
                   const std::string& method, const std::string& scale, bool bandpass) {
  const Observer& obs = observer(parse_observer(obs_name));
  TristimulusOptions opt{parse_method(method)};
  opt.bandpass = bandpass;
  XYZ c;
  if (illuminant) {
    const Spectrum il = spectrum_arg(*illuminant, "illuminant");
    c = reflectance_xyz(s, il, obs, opt);
  } else if (scale == "absolute") {
    c = emissive_xyz(s, obs, opt);
  } else if (scale == "relative") {
    c = emission_xyz_relative(s, obs, 100.0, opt);
  } else {
    value_error("scale", "'" + scale + "': use relative or absolute");
  }
  Array out(3);
  out.mutable_data()[0] = c.X;
  out.mutable_data()[1] = c.Y;
  out.mutable_data()[2] = c.Z;
  return out;
}

// A Spectrum object's CCT and CRI have the jobs' reports (a name goes through the job itself).
py::object cct_report(const SpectrumArg& s, const std::string& method) {
  if (const auto* name = std::get_if<std::string>(&s))
    return to_python(api::job("color cct").run({{"spectrum", *name}, {"method", method}}));
  const CctMethod cm = parse_cct_method(method);
  const CctResult r = cct_of_spectrum(std::get<Spectrum>(s), cm);
  return to_python(
      api::to_json(api::CctReport{std::get<Spectrum>(s).name(), to_string(cm), r.cct_K, r.duv, r.meaningful}));
}

// R1..R14 stay a numpy array, as cri() has always returned them.
py::object cri_report(const SpectrumArg& s) {
  api::Report j;
  if (const auto* name = std::get_if<std::string>(&s)) {
    j = api::job("color cri").run({{"spectrum", *name}});
  } else {
    const Spectrum& sp = std::get<Spectrum>(s);
    const CriResult r = colour_rendering_index(sp);
    j = api::to_json(api::CriReport{sp.name(), r.daylight_reference ? "CIE daylight" : "Planckian", r.Ra, r.cct_K,
                                    r.duv, r.dc, r.R, r.dc_ok});
  }
  py::dict d = to_python(j);
  const std::vector<double> R = j["R"].get<std::vector<double>>();
  d["R"] = to_array(R.data(), R.size());
  return d;
}

}  // namespace

void bind_colour(py::module_& m) {
  m.def(
      "xyz",
      [](const py::object& values, const std::optional<Array>& nm, const std::optional<SpectrumArg>& illuminant,
         const std::string& obs, const std::string& method, const std::string& scale, const std::string& extrapolation,
         int threads, bool bandpass) -> Array {
        if (bandpass && method != "astm-e308")
          value_error("bandpass", "is a correction of the ASTM E308 weights: use method='astm-e308'");
        if (py::isinstance<Spectrum>(values)) {
          if (nm) value_error("nm", "a Spectrum carries its own wavelengths: leave nm out");
          return xyz_spectrum(values.cast<Spectrum>(), illuminant, obs, method, scale, bandpass);
        }
        if (!nm) value_error("nm", "is needed with an array of values (the wavelengths of its last axis)");
        return xyz_arrays(values.cast<Array>(), *nm, illuminant, obs, method, scale, extrapolation, threads, bandpass);
      },
      py::arg("values"), py::arg("nm") = py::none(), py::arg("illuminant") = py::none(),
      py::arg("observer") = "cie1931-2", py::arg("method") = "auto", py::arg("scale") = "relative",
      py::arg("extrapolation") = "error", py::arg("threads") = 0, py::arg("bandpass") = false,
      R"(CIE XYZ of spectra: an (..., L) array of values at the wavelengths nm (L of them, nm), or a Spectrum.

Without an illuminant the values are an emission: scale='relative' gives Y = 100 per spectrum,
'absolute' K_m = 683 lm/W times the integral (W m^-2 sr^-1 nm^-1 in gives cd m^-2; CIE 15:2004
eq. 7.3). With an illuminant (a name or Spectrum) they are reflectances: Y = 100 for the perfect
diffuser (CIE 15:2004 eqs. 7.1-7.2). Each spectrum is piecewise linear between its samples.
method: 'auto' (the CIE summation at 5 or 1 nm when the grid lies on the CMF tables' 5 or 1 nm
lattice, else exact), 'exact' (the piecewise-linear product integrated exactly), 'cie15-sum', or
'astm-e308' (the ASTM E308 weights of the grid's own interval, by ASTM E2022; bandpass=True folds
in the triangular-bandpass correction of E308 Sec. 7.4; the range outside the data is added to
its end weights, E308 Sec. 7.3). extrapolation: 'error' (the grid must cover 380-780 nm),
'clamp' (end values, CIE 15:2004 Sec. 7.2.2.1) or 'zero'.
Threaded (threads=0: all cores) with the GIL released. Returns (..., 3).)");
  m.def(
      "white_point",
      [](const SpectrumArg& il, const std::string& obs, const std::string& method) {
        const XYZ w =
            white_point(spectrum_arg(il, "illuminant"), observer(parse_observer(obs)), {parse_method(method)});
        Array out(3);
        out.mutable_data()[0] = w.X;
        out.mutable_data()[1] = w.Y;
        out.mutable_data()[2] = w.Z;
        return out;
      },
      py::arg("illuminant"), py::arg("observer") = "cie1931-2", py::arg("method") = "auto",
      "The illuminant's white: XYZ of the perfect diffuser under it, Y = 100.");
  m.def(
      "cmf",
      [](const std::string& obs_name) {
        const Observer& o = observer(parse_observer(obs_name));
        const auto nm = o.y.grid().nm();
        py::dict d;
        d["nm"] = to_array(nm.data(), nm.size());
        d["x"] = to_array(o.x.values().data(), nm.size());
        d["y"] = to_array(o.y.values().data(), nm.size());
        d["z"] = to_array(o.z.values().data(), nm.size());
        d["name"] = o.name;
        return d;
      },
      py::arg("observer") = "cie1931-2", "The observer's colour-matching functions as tabulated (dimensionless).");

  m.def(
      "xyY",
      [](const Array& a) {
        return map_rows<3, 3>(a, "XYZ", [](const double* p, double* o) {
          const xyY c = to_xyY({p[0], p[1], p[2]});
          o[0] = c.x, o[1] = c.y, o[2] = c.Y;
        });
      },
      py::arg("XYZ"), "(..., 3) XYZ -> (x, y, Y) (CIE 15:2004 eq. 7.4); black gives x = y = NaN.");
  m.def(
      "xyY_to_XYZ",
      [](const Array& a) {
        return map_rows<3, 3>(a, "xyY", [](const double* p, double* o) {
          const XYZ c = to_XYZ(xyY{p[0], p[1], p[2]});
          o[0] = c.X, o[1] = c.Y, o[2] = c.Z;
        });
      },
      py::arg("xyY"));
  m.def(
      "uv1960",
      [](const Array& a) {
        return map_rows<3, 2>(a, "XYZ", [](const double* p, double* o) {
          const UV1960 c = to_uv1960(XYZ{p[0], p[1], p[2]});
          o[0] = c.u, o[1] = c.v;
        });
      },
      py::arg("XYZ"), "(..., 3) XYZ -> CIE 1960 UCS (u, v) (CIE 15:2004 Sec. 7.3).");
  m.def(
      "uv1976",
      [](const Array& a) {
        return map_rows<3, 2>(a, "XYZ", [](const double* p, double* o) {
          const UV1976 c = to_uv1976(XYZ{p[0], p[1], p[2]});
          o[0] = c.u, o[1] = c.v;
        });
      },
      py::arg("XYZ"), "(..., 3) XYZ -> CIE 1976 UCS (u', v') (CIE 15:2004 eq. 8.8).");
  m.def(
      "Lab",
      [](const Array& a, const Array& white, int threads) { return coordinate_rows(a, white, threads, lab_batch); },
      py::arg("XYZ"), py::arg("white"), py::arg("threads") = 0,
      "(..., 3) XYZ -> CIELAB relative to `white` (CIE 15:2004 eqs. 8.1-8.6). Vectorised and threaded\n"
      "(threads=0: all cores) with the GIL released.");
  m.def(
      "Lab_to_XYZ",
      [](const Array& a, const Array& white) {
        const XYZ w = xyz_of(white, "white");
        return map_rows<3, 3>(a, "Lab", [w](const double* p, double* o) {
          const XYZ c = Lab_to_XYZ({p[0], p[1], p[2]}, w);
          o[0] = c.X, o[1] = c.Y, o[2] = c.Z;
        });
      },
      py::arg("Lab"), py::arg("white"));
  m.def(
      "Luv",
      [](const Array& a, const Array& white, int threads) { return coordinate_rows(a, white, threads, luv_batch); },
      py::arg("XYZ"), py::arg("white"), py::arg("threads") = 0,
      "(..., 3) XYZ -> CIELUV relative to `white` (CIE 15:2004 eqs. 8.9-8.11). Vectorised and threaded\n"
      "(threads=0: all cores) with the GIL released.");
  m.def(
      "LCh",
      [](const Array& a) {
        return map_rows<3, 3>(a, "Lab", [](const double* p, double* o) {
          const LCh c = to_LCh(Lab{p[0], p[1], p[2]});
          o[0] = c.L, o[1] = c.C, o[2] = c.h;
        });
      },
      py::arg("Lab"), "(..., 3) Lab (or Luv) -> (L, C, h), h in degrees [0, 360).");

  m.def(
      "delta_e",
      [](const Array& lab1, const Array& lab2, const std::string& formula, double kL, double kC, double kH, double K1,
         double K2, int threads) {
        const Rows a = rows_of(lab1, 3, "lab1");
        const Rows b = rows_of(lab2, 3, "lab2");
        const bool one = b.n == 1 && b.lead.size() <= 1;
        if (!one && a.lead != b.lead)
          value_error("lab2", "must have lab1's shape or be one colour (3,) to compare every row with");
        DeltaEBatchOptions o;
        o.formula = parse_delta_e_formula(formula);
        o.cie94 = {kL, kC, kH, K1, K2};
        o.ciede2000 = {kL, kC, kH};
        o.threads = threads;
        Array out(a.lead);
        const double* p = lab1.data();
        const double* q = lab2.data();
        double* r = out.mutable_data();
        {
          py::gil_scoped_release release;
          delta_e_batch(p, 3, q, one ? 0 : 3, a.n, r, o);
        }
        return out;
      },
      py::arg("lab1"), py::arg("lab2"), py::arg("formula") = "2000", py::arg("kL") = 1.0, py::arg("kC") = 1.0,
      py::arg("kH") = 1.0, py::arg("K1") = 0.045, py::arg("K2") = 0.015, py::arg("threads") = 0,
      R"(Colour differences of (..., 3) CIELAB arrays, row by row (lab2 may be one colour).

formula: '76' (CIE 15:2004 eq. 8.12), '94' (CIE 116-1995; lab1 is the reference; K1, K2 its
weights, graphic arts by default) or '2000' (CIE 142-2001, as Sharma, Wu & Dalal 2005 give it).
Threaded (threads=0: all cores) with the GIL released. Returns (...).)");

  m.def(
      "cct", [](const SpectrumArg& s, const std::string& method) { return cct_report(s, method); }, py::arg("spectrum"),
      py::arg("method") = "ohno2013",
      "Correlated colour temperature [K] and Duv of a light (CIE 1931 2 deg, CIE 15:2004 Sec. 9.5): "
      "Ohno 2013 or Robertson 1968. meaningful is |Duv| <= 0.05.");
  m.def(
      "cct_from_uv",
      [](const Array& uv, const std::string& method) {
        const CctMethod cm = parse_cct_method(method);
        return map_rows<2, 2>(uv, "uv", [cm](const double* p, double* o) {
          const CctResult r = cct_from_uv({p[0], p[1]}, cm);
          o[0] = r.cct_K, o[1] = r.duv;
        });
      },
      py::arg("uv"), py::arg("method") = "ohno2013", "(..., 2) CIE 1960 (u, v) -> (..., 2) (CCT [K], Duv).");
  m.def(
      "planckian_uv",
      [](const Array& T) {
        Array out = make_array(std::vector<py::ssize_t>(T.shape(), T.shape() + T.ndim()), {2});
        for (py::ssize_t i = 0; i < T.size(); ++i) {
          const UV1960 c = planckian_uv(T.data()[i]);
          out.mutable_data()[2 * i] = c.u;
          out.mutable_data()[2 * i + 1] = c.v;
        }
        return out;
      },
      py::arg("T"), "CIE 1960 (u, v) of the Planckian radiator at T [K] (Planck's law against the 1931 CMFs).");
  m.def(
      "cri", [](const SpectrumArg& s) { return cri_report(s); }, py::arg("spectrum"),
      "CIE 13.3-1995 colour rendering: Ra, R1..R14 (R[0] is R1), the CCT, DC (< 5.4e-3 for a valid index).");

  m.def(
      "rgb",
      [](const Array& xyz, const std::string& space, const std::string& transform, const std::string& config) {
        const Rows r = rows_of(xyz, 3, "XYZ");
        Array out = make_array(r.lead, {3});
        if (transform == "double") {
          const Eigen::Matrix3d M = xyz_to_rgb_matrix(parse_rgb_space(space));
          const double* p = xyz.data();
          double* o = out.mutable_data();
          for (std::size_t i = 0; i < r.n; ++i)
            Eigen::Map<Eigen::Vector3d>(o + 3 * i) = M * Eigen::Map<const Eigen::Vector3d>(p + 3 * i);
          return out;
        }
        if (transform != "ocio") value_error("transform", "'" + transform + "': use ocio or double");
        const OcioPipeline pipe = config.empty() ? OcioPipeline::builtin() : OcioPipeline::from_file(config);
        if (!pipe.has_color_space(space))
          value_error("space", "'" + space + "' is not a colour space of " + pipe.origin());
        std::vector<float> px(3 * r.n);
        for (std::size_t i = 0; i < 3 * r.n; ++i) px[i] = static_cast<float>(xyz.data()[i]);
        pipe.convert(px, pipe.xyz_space(), space);
        for (std::size_t i = 0; i < 3 * r.n; ++i) out.mutable_data()[i] = px[i];
        return out;
      },
      py::arg("XYZ"), py::arg("space") = "lin_rec709", py::arg("transform") = "ocio", py::arg("config") = "",
      R"((..., 3) XYZ in the D65 interchange space (Y = 1 for the white) -> RGB of `space`.

transform 'ocio': through OpenColorIO (float32, about 1e-4 relative; the project's built-in config
or `config`, a .ocio file), spaces lin_rec709, acescg, lin_rec2020, lin_p3d65, srgb, display_p3;
'double': the same matrices in double precision (scene-linear spaces; SMPTE RP 177-1993).)");
  m.def(
      "srgb_encode",
      [](const Array& a) {
        Array out(std::vector<py::ssize_t>(a.shape(), a.shape() + a.ndim()));
        for (py::ssize_t i = 0; i < a.size(); ++i) out.mutable_data()[i] = srgb_encode(a.data()[i]);
        return out;
      },
      py::arg("linear"), "The sRGB transfer function (IEC 61966-2-1:1999 Sec. 5.2), linear below 0.0031308.");
  m.def(
      "upsample",
      [](const Array& rgb, const std::string& method) {
        return upsample_rgb(vec3(rgb, "rgb"), parse_upsample_method(method));
      },
      py::arg("rgb"), py::arg("method") = "smits1999",
      "A reflectance spectrum for a linear Rec. 709 RGB reflectance: smits1999 (Smits 1999) or "
      "jakob-hanika2019 (Jakob & Hanika 2019's sigmoid polynomial).");
}

}  // namespace spectrad::python
