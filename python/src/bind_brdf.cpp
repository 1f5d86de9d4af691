// BRDFs: the registry's models, evaluation on arrays of direction pairs, albedo by every
// integrator with its error estimate, the consistency harness, and a user's own BRDF written
// in Python and run through the same harness and integrators.
#include <algorithm>
#include <cmath>

#include <pybind11/functional.h>
#include <pybind11/stl.h>

#include "common.h"
#include "spectrad/api/brdf_jobs.h"
#include "spectrad/api/brdf_model.h"
#include "spectrad/brdf/brdf.h"
#include "spectrad/brdf/registry.h"
#include "spectrad/integrate/albedo.h"
#include "spectrad/numeric/constants.h"
#include "spectrad/numeric/warp.h"
#include "spectrad/spectrum/sampled.h"
#include "spectrad/validate/brdf_check.h"

namespace spectrad::python {
namespace {

using brdf::Brdf;
using brdf::BrdfPtr;
using brdf::Vec2;
using brdf::Vec3;

SampledWavelengths wavelengths_of(const Array& nm) {
  if (nm.ndim() > 1) value_error("nm", "must be a number or a 1-D array of wavelengths [nm]");
  if (nm.size() < 1 || nm.size() > kMaxWavelengths)
    value_error("nm", "needs 1 to " + std::to_string(kMaxWavelengths) + " wavelengths");
  for (py::ssize_t i = 0; i < nm.size(); ++i)
    if (!(nm.data()[i] > 0.0) || !std::isfinite(nm.data()[i])) value_error("nm", "wavelengths must be positive [nm]");
  return SampledWavelengths::at(std::span<const double>(nm.data(), static_cast<std::size_t>(nm.size())));
}

/// A BRDF as a Python object: the model, what it was built from, and its wavelengths.
struct PyBrdf {
  BrdfPtr f;
  std::string description;
};

/// f(wi, wo, nm) -> values [1/sr] written in Python, vectorised over rows of directions;
/// optionally its own sampler sample(wo, u) -> wi and density pdf(wi, wo) [1/sr, w.r.t. solid
/// angle]. Every call holds the GIL; the integrators' fixed rules, sampled checks and the harness pass
/// whole sets of directions (Brdf::eval_many, pdf_many, sample_many), one call each.
class PythonBrdf final : public Brdf {
 public:
  PythonBrdf(py::function f, py::object sample, py::object pdf, std::string name, unsigned flags,
             std::vector<double> breaks)
      : f_(std::move(f)),
        sample_(std::move(sample)),
        pdf_(std::move(pdf)),
        name_(std::move(name)),
        flags_(flags),
        breaks_(std::move(breaks)) {}
  ~PythonBrdf() override {
    // Releases the Python callables under the GIL; a failure at interpreter teardown must not
    // escape a destructor (it would terminate), and there is nothing left to release then.
    try {
      py::gil_scoped_acquire acquire;
      f_ = py::function();
      sample_ = py::object();
      pdf_ = py::object();
    } catch (...) {  // NOLINT(bugprone-empty-catch): see above
    }
  }
  std::string name() const override { return name_; }
  unsigned flags() const override { return flags_; }
  std::vector<double> sample_breaks() const override { return breaks_; }

  SampledSpectrum eval(const Vec3& wi, const Vec3& wo, const SampledWavelengths& l) const override {
    SampledSpectrum out(static_cast<Eigen::Index>(l.size()));
    eval_many(std::span<const Vec3>(&wi, 1), wo, l, std::span<double>(out.data(), l.size()));
    return out;
  }

  double pdf(const Vec3& wi, const Vec3& wo) const override {
    if (pdf_.is_none()) return Brdf::pdf(wi, wo);  // cosine-weighted
    double p = 0.0;
    pdf_many(std::span<const Vec3>(&wi, 1), wo, std::span<double>(&p, 1));
    return p;
  }

  brdf::Sample sample(const Vec3& wo, const Vec2& u, const SampledWavelengths& l) const override {
    brdf::SampleBatch b;
    sample_many(wo, std::span<const Vec2>(&u, 1), l, b);
    brdf::Sample s;
    s.wi = b.wi[0];
    s.pdf = b.pdf[0];
    s.valid = b.valid[0] != 0;
    s.weight = Eigen::Map<const SampledSpectrum>(b.weight.data(), static_cast<Eigen::Index>(l.size()));
    return s;
  }

  void eval_many(std::span<const Vec3> wi, const Vec3& wo, const SampledWavelengths& l,
                 std::span<double> out) const override {
    const std::vector<Vec3> wos(wi.size(), wo);
    eval_pairs(wi, wos, l, out);
  }

  // One call of the user's function for the whole set: the pairs with both directions above
  // the horizon go in as (N, 3) arrays; the others are 0 (as for every model).
  void eval_pairs(std::span<const Vec3> wi, std::span<const Vec3> wo, const SampledWavelengths& l,
                  std::span<double> out) const override {
    const std::size_t k = l.size();
    std::fill(out.begin(), out.end(), 0.0);
    std::vector<std::size_t> idx;
    for (std::size_t i = 0; i < wi.size(); ++i)
      if (!brdf::below_horizon(wi[i]) && !brdf::below_horizon(wo[i])) idx.push_back(i);
    if (idx.empty()) return;
    py::gil_scoped_acquire acquire;
    const auto nm = l.nm();
    const Array a = call(f_, "f", rows(wi, idx), rows(wo, idx), to_array(nm.data(), nm.size()));
    const std::size_t n = idx.size(), got = static_cast<std::size_t>(a.size());
    const double* v = a.data();
    const bool scalar = got == 1, per_nm = got == k && a.ndim() <= 1, full = got == n * k;
    if (!scalar && !per_nm && !full)
      value_error(name_, "f(wi, wo, nm) returned " + std::to_string(got) + " values for " + std::to_string(n) +
                             " direction pairs and " + std::to_string(k) +
                             " wavelengths (expected (N, L), (L,) or a scalar)");
    for (std::size_t r = 0; r < n; ++r)
      for (std::size_t j = 0; j < k; ++j) {
        const double x = scalar ? v[0] : per_nm ? v[j] : v[r * k + j];
        if (!std::isfinite(x)) value_error(name_, "f(wi, wo, nm) returned a value that is not finite");
        out[idx[r] * k + j] = x;
      }
  }

  void pdf_many(std::span<const Vec3> wi, const Vec3& wo, std::span<double> out) const override {
    if (pdf_.is_none()) return Brdf::pdf_many(wi, wo, out);
    std::fill(out.begin(), out.end(), 0.0);
    if (brdf::below_horizon(wo)) return;
    std::vector<std::size_t> idx;
    for (std::size_t i = 0; i < wi.size(); ++i)
      if (!brdf::below_horizon(wi[i])) idx.push_back(i);
    if (idx.empty()) return;
    py::gil_scoped_acquire acquire;
    const Array a = call(pdf_, "pdf", rows(wi, idx), rows(wo, idx.size()));
    if (static_cast<std::size_t>(a.size()) != idx.size())
      value_error(name_, "pdf(wi, wo) must return one density per direction pair");
    for (std::size_t r = 0; r < idx.size(); ++r) {
      const double p = a.data()[r];
      if (!(p >= 0.0) || !std::isfinite(p)) value_error(name_, "pdf(wi, wo) returned a negative or non-finite density");
      out[idx[r]] = p;
    }
  }

  void sample_many(const Vec3& wo, std::span<const Vec2> u, const SampledWavelengths& l,
                   brdf::SampleBatch& b) const override {
    const std::size_t n = u.size(), k = l.size();
    b.reset(n, k);
    if (brdf::below_horizon(wo) || n == 0) return;
    if (sample_.is_none()) {
      for (std::size_t i = 0; i < n; ++i) b.wi[i] = warp::cosine_hemisphere(u[i]);  // Brdf's default sampler
    } else {
      py::gil_scoped_acquire acquire;
      Array uu(std::vector<py::ssize_t>{static_cast<py::ssize_t>(n), 2});
      for (std::size_t i = 0; i < n; ++i) uu.mutable_data()[2 * i] = u[i][0], uu.mutable_data()[2 * i + 1] = u[i][1];
      const Array a = call(sample_, "sample", rows(wo, n), uu);
      if (static_cast<std::size_t>(a.size()) != 3 * n)
        value_error(name_, "sample(wo, u) must return an (N, 3) array of directions, one per row of u");
      for (std::size_t i = 0; i < n; ++i) b.wi[i] = Vec3(a.data()[3 * i], a.data()[3 * i + 1], a.data()[3 * i + 2]);
    }
    // Directions below the horizon (or not finite) are no sample; the rest are normalised and
    // weighted by f cos / pdf from one pdf and one f call for the set.
    std::vector<Vec3> kept;
    std::vector<std::size_t> at;
    for (std::size_t i = 0; i < n; ++i)
      if (b.wi[i].allFinite() && !brdf::below_horizon(b.wi[i])) {
        b.wi[i].normalize();
        kept.push_back(b.wi[i]);
        at.push_back(i);
      }
    std::vector<double> p(kept.size()), fv(kept.size() * k);
    pdf_many(kept, wo, p);
    eval_many(kept, wo, l, fv);
    for (std::size_t r = 0; r < kept.size(); ++r) {
      const std::size_t i = at[r];
      b.pdf[i] = p[r];
      if (!(p[r] > 0.0)) continue;
      b.valid[i] = 1;
      for (std::size_t j = 0; j < k; ++j) b.weight[i * k + j] = fv[r * k + j] * (kept[r].z() / p[r]);
    }
  }

 private:
  /// The directions wi[idx] as an (N, 3) array.
  static Array rows(std::span<const Vec3> wi, const std::vector<std::size_t>& idx) {
    Array a(std::vector<py::ssize_t>{static_cast<py::ssize_t>(idx.size()), 3});
    for (std::size_t r = 0; r < idx.size(); ++r) Eigen::Map<Vec3>(a.mutable_data() + 3 * r) = wi[idx[r]];
    return a;
  }
  /// wo repeated n times, (n, 3).
  static Array rows(const Vec3& wo, std::size_t n) {
    Array a(std::vector<py::ssize_t>{static_cast<py::ssize_t>(n), 3});
    for (std::size_t r = 0; r < n; ++r) Eigen::Map<Vec3>(a.mutable_data() + 3 * r) = wo;
    return a;
  }
  template <class... A>
  Array call(const py::object& fn, const char* what, A&&... args) const {
    py::object r = fn(std::forward<A>(args)...);
    try {
      return r.cast<Array>();
    } catch (const py::cast_error&) {
      value_error(name_, std::string(what) + " must return numbers (a numpy array)");
    }
  }
  py::function f_;
  py::object sample_, pdf_;
  std::string name_;
  unsigned flags_;
  std::vector<double> breaks_;
};

Vec3 direction_of(const py::object& wo) {
  if (py::isinstance<py::float_>(wo) || py::isinstance<py::int_>(wo)) {
    const double t = wo.cast<double>() * constants::kDegree;
    return {std::sin(t), 0.0, std::cos(t)};
  }
  const Vec3 v = vec3(wo.cast<Array>(), "wo");
  if (!(v.norm() > 0.0)) value_error("wo", "a direction needs a non-zero length");
  return v.normalized();
}

// The estimate as the brdf albedo job reports it (api::estimate_json: albedo, error_estimate,
// the counters, ...; arrays, one entry per wavelength), with `value` and `error` as numpy arrays
// as before (deprecated: CHANGELOG.md).
py::object estimate_dict(const integrators::Estimate& e) {
  py::dict d = to_python(api::estimate_json(e, false));
  d["method"] = e.method;
  d["value"] = to_array(e.value.data(), static_cast<std::size_t>(e.value.size()));
  d["error"] = to_array(e.error.data(), static_cast<std::size_t>(e.error.size()));
  if (!d.contains("variance")) d["variance"] = py::none();
  if (!d.contains("effective_samples")) d["effective_samples"] = e.effective_samples;
  return d;
}

integrators::Options options_of(const std::string& method, int samples, int n, double tolerance, std::uint64_t seed,
                                long max_evaluations) {
  integrators::Options o;
  o.method = integrators::parse_method(method);
  o.samples = samples;
  o.gauss_n = n;
  o.tolerance = tolerance;
  o.seed = seed;
  o.max_evaluations = max_evaluations;
  if (samples < 1) value_error("samples", "must be >= 1");
  if (!(tolerance > 0.0)) value_error("tolerance", "must be > 0");
  return o;
}

py::list model_list() {
  py::list out;
  for (const auto& spec : brdf::models()) {
    py::dict d;
    d["name"] = spec.name;
    d["summary"] = spec.summary;
    py::list params;
    for (const auto& p : spec.params) {
      py::dict q;
      q["name"] = p.name;
      q["kind"] = brdf::to_string(p.kind);
      q["unit"] = p.unit;
      q["meaning"] = p.meaning;
      q["default"] = p.default_value ? py::cast(*p.default_value) : py::none();
      q["min"] = p.min;
      q["max"] = p.max;
      if (!p.choices.empty()) q["choices"] = p.choices;
      params.append(q);
    }
    d["params"] = params;
    d["measured"] = spec.measured;
    out.append(d);
  }
  return out;
}

}  // namespace

void bind_brdf(py::module_& m) {
  py::class_<PyBrdf>(m, "Brdf",
                     "A BRDF f_r(wi, wo, lambda) [1/sr] in the local frame (normal +z); wi towards the light, wo "
                     "towards the viewer, both pointing away from the surface.")
      .def_property_readonly("name", [](const PyBrdf& b) { return b.f->name(); })
      .def_property_readonly("flags", [](const PyBrdf& b) { return brdf::describe_flags(b.f->flags()); })
      .def_property_readonly("delta", [](const PyBrdf& b) { return (b.f->flags() & brdf::kDelta) != 0; })
      .def_property_readonly("description", [](const PyBrdf& b) { return b.description; })
      .def(
          "eval",
          [](const PyBrdf& b, const Array& wi, const Array& wo, const Array& nm) {
            const Rows ri = rows_of(wi, 3, "wi"), ro = rows_of(wo, 3, "wo");
            const bool one = ro.n == 1 && ro.lead.size() <= 1;
            if (!one && ro.lead != ri.lead) value_error("wo", "must be one direction (3,) or one per wi");
            const SampledWavelengths l = wavelengths_of(nm);
            Array out = make_array(ri.lead, {static_cast<py::ssize_t>(l.size())});
            const double* pi = wi.data();
            const double* po = wo.data();
            double* o = out.mutable_data();
            const auto eval_all = [&] {
              for (std::size_t i = 0; i < ri.n; ++i) {
                const SampledSpectrum v =
                    b.f->eval(Eigen::Map<const Vec3>(pi + 3 * i), Eigen::Map<const Vec3>(po + (one ? 0 : 3 * i)), l);
                std::copy(v.data(), v.data() + v.size(), o + l.size() * i);
              }
            };
            if (dynamic_cast<const PythonBrdf*>(b.f.get())) {
              eval_all();
            } else {
              py::gil_scoped_release release;
              eval_all();
            }
            return out;
          },
          py::arg("wi"), py::arg("wo"), py::arg("nm") = 550.0,
          "f_r [1/sr] for (..., 3) unit directions wi and wo (wo may be one direction) at wavelengths nm: "
          "(..., L). 0 below the horizon; delta components are not included.")
      .def(
          "pdf",
          [](const PyBrdf& b, const Array& wi, const Array& wo) {
            const Rows ri = rows_of(wi, 3, "wi"), ro = rows_of(wo, 3, "wo");
            const bool one = ro.n == 1 && ro.lead.size() <= 1;
            if (!one && ro.lead != ri.lead) value_error("wo", "must be one direction (3,) or one per wi");
            Array out(ri.lead);
            for (std::size_t i = 0; i < ri.n; ++i)
              out.mutable_data()[i] = b.f->pdf(Eigen::Map<const Vec3>(wi.data() + 3 * i),
                                               Eigen::Map<const Vec3>(wo.data() + (one ? 0 : 3 * i)));
            return out;
          },
          py::arg("wi"), py::arg("wo"), "The sampler's density of wi given wo [1/sr, w.r.t. solid angle].")
      .def(
          "sample",
          [](const PyBrdf& b, const Array& wo, const Array& u, const Array& nm) {
            const Rows ru = rows_of(u, 2, "u"), ro = rows_of(wo, 3, "wo");
            const bool one = ro.n == 1 && ro.lead.size() <= 1;
            if (!one && ro.lead != ru.lead) value_error("wo", "must be one direction (3,) or one per row of u");
            const SampledWavelengths l = wavelengths_of(nm);
            Array wi = make_array(ru.lead, {3}), weight = make_array(ru.lead, {static_cast<py::ssize_t>(l.size())});
            Array pdf(ru.lead);
            py::array_t<bool> valid(ru.lead), delta(ru.lead);
            for (std::size_t i = 0; i < ru.n; ++i) {
              const brdf::Sample s = b.f->sample(Eigen::Map<const Vec3>(wo.data() + (one ? 0 : 3 * i)),
                                                 Vec2(u.data()[2 * i], u.data()[2 * i + 1]), l);
              Eigen::Map<Vec3>(wi.mutable_data() + 3 * i) = s.wi;
              pdf.mutable_data()[i] = s.pdf;
              valid.mutable_data()[i] = s.valid;
              delta.mutable_data()[i] = s.delta;
              for (std::size_t j = 0; j < l.size(); ++j)
                weight.mutable_data()[l.size() * i + j] =
                    s.valid && s.weight.size() > 0 ? s.weight[static_cast<Eigen::Index>(j)] : 0.0;
            }
            py::dict d;
            d["wi"] = wi;
            d["pdf"] = pdf;
            d["weight"] = weight;
            d["valid"] = valid;
            d["delta"] = delta;
            return d;
          },
          py::arg("wo"), py::arg("u"), py::arg("nm") = 550.0,
          "Draws wi for each row of u in [0, 1)^2: dict wi, pdf [1/sr], weight f cos / pdf (..., L), valid, delta.")
      .def(
          "albedo",
          [](const PyBrdf& b, const py::object& wo, const Array& nm, const std::string& method, int samples, int n,
             double tolerance, std::uint64_t seed, long max_evaluations) {
            const Vec3 w = direction_of(wo);
            const SampledWavelengths l = wavelengths_of(nm);
            const auto o = options_of(method, samples, n, tolerance, seed, max_evaluations);
            integrators::Estimate e;
            if (dynamic_cast<const PythonBrdf*>(b.f.get())) {
              e = integrators::directional_albedo(*b.f, w, l, o);
            } else {
              py::gil_scoped_release release;
              e = integrators::directional_albedo(*b.f, w, l, o);
            }
            return estimate_dict(e);
          },
          py::arg("wo") = 0.0, py::arg("nm") = 550.0, py::arg("method") = "gauss", py::arg("samples") = 4096,
          py::arg("n") = 64, py::arg("tolerance") = 1e-6, py::arg("seed") = 1, py::arg("max_evaluations") = 4000000,
          R"(Directional albedo rho(wo) = integral f_r cos(theta_i) d wi over the hemisphere, per wavelength.

wo: the viewing angle theta_o [deg] (in the x-z plane) or a direction. method: gauss, adaptive, nested,
lobe, peak, mc-uniform, mc-cosine, mc-brdf, mis, qmc-sobol, qmc-halton (integrate/albedo.h). Returns
dict value, error (the method's own estimate; error_basis says what it rests on), variance (MC),
evaluations, effective_samples.)")
      .def(
          "hemispherical_albedo",
          [](const PyBrdf& b, const Array& nm, const std::string& method, int samples, int n, double tolerance,
             std::uint64_t seed) {
            const SampledWavelengths l = wavelengths_of(nm);
            const auto o = options_of(method, samples, n, tolerance, seed, 4000000);
            integrators::Estimate e;
            if (dynamic_cast<const PythonBrdf*>(b.f.get())) {
              e = integrators::hemispherical_albedo(*b.f, l, o);
            } else {
              py::gil_scoped_release release;
              e = integrators::hemispherical_albedo(*b.f, l, o);
            }
            return estimate_dict(e);
          },
          py::arg("nm") = 550.0, py::arg("method") = "gauss", py::arg("samples") = 4096, py::arg("n") = 64,
          py::arg("tolerance") = 1e-6, py::arg("seed") = 1,
          "rho_hh = (1/pi) integral rho(wo) cos(theta_o) d wo, with its error estimate.")
      .def(
          "check",
          [](const PyBrdf& b, std::uint64_t seed, int chi2_samples, std::vector<double> theta_o_deg,
             double wavelength_nm) {
            brdf::CheckOptions o;
            o.seed = seed;
            o.chi2_samples = chi2_samples;
            o.theta_o_deg = std::move(theta_o_deg);
            o.wavelength_nm = wavelength_nm;
            std::vector<brdf::CheckResult> r;
            if (dynamic_cast<const PythonBrdf*>(b.f.get())) {
              r = brdf::check_brdf(*b.f, o);
            } else {
              py::gil_scoped_release release;
              r = brdf::check_brdf(*b.f, o);
            }
            py::list out;
            for (const auto& c : r) {
              py::dict d;
              d["name"] = c.name;
              d["passed"] = c.passed;
              d["expected"] = c.expected;
              d["figure"] = c.figure;
              d["detail"] = c.detail;
              out.append(d);
            }
            return out;
          },
          py::arg("seed") = 12345, py::arg("chi2_samples") = 200000,
          py::arg("theta_o_deg") = std::vector<double>{0.0, 30.0, 60.0, 80.0}, py::arg("wavelength_nm") = 550.0,
          R"(The consistency harness (validate/brdf_check.h): chi2 of sample() against pdf() (fixed seed), the
weight identity, reciprocity, energy (max albedo <= 1) and, for microfacet models, the white furnace.
`expected` is False where the model does not claim the property (a failure there is reported, not hidden).)")
      .def("__repr__", [](const PyBrdf& b) { return "<spectrad.Brdf " + b.description + ">"; });

  m.def("brdf_models", &model_list, "The registry's models and their parameters (name, kind, unit, default, range).");
  m.def(
      "brdf",
      [](const std::string& model, bool rgb, const py::kwargs& params) {
        // The library's model request (api/brdf_model.h), as the command line's brdf jobs use
        // it: the same parameters, shorthands (ior, material, f0), Fresnel inference and checks.
        static const std::vector<api::ParamSpec> specs = api::brdf_model_params();
        api::Args args{{"model", model}};
        std::string desc = model;
        for (const auto& [k, v] : params) {
          const std::string name = k.cast<std::string>();
          args.push_back({name, to_value(v, "brdf", name)});
          desc += " " + name + "=" + py::str(v).cast<std::string>();
        }
        const api::Bound bound("brdf", specs, args);
        for (const std::string& w : bound.warnings())
          if (PyErr_WarnEx(PyExc_DeprecationWarning, ("brdf: " + w).c_str(), 1) != 0) throw py::error_already_set();
        const brdf::BuiltModel built = api::build(api::resolve(api::brdf_model_request(bound), "brdf"), rgb);
        return PyBrdf{built.outside, desc};
      },
      py::arg("model"), py::arg("rgb") = false,
      "A model of the registry (spectrad.brdf_models()) with its parameters as keywords, e.g. "
      "brdf('ggx', alpha=0.2, metal='Au'); colours as numbers, spectrum names or files; rgb=True builds the "
      "3-sample RGB model's instance (then nm is ignored: the slots are R, G, B).");
  m.def(
      "user_brdf",
      [](py::function f, py::object sample, py::object pdf, const std::string& name, bool reciprocal,
         bool energy_conserving, std::vector<double> breaks) {
        if (sample.is_none() != pdf.is_none())
          value_error("sample", "give sample and pdf together (the integrators weight samples by f cos / pdf)");
        for (double b : breaks)
          if (!(b > 0.0 && b < 1.0)) value_error("breaks", "values of u[0] strictly inside (0, 1)");
        if (!breaks.empty() && sample.is_none()) value_error("breaks", "belong to a sampler: give sample and pdf");
        std::sort(breaks.begin(), breaks.end());
        unsigned flags = 0;
        if (reciprocal) flags |= brdf::kReciprocal;
        if (energy_conserving) flags |= brdf::kEnergyConserving;
        return PyBrdf{std::make_shared<PythonBrdf>(std::move(f), std::move(sample), std::move(pdf), name, flags,
                                                   std::move(breaks)),
                      name + " (python)"};
      },
      py::arg("f"), py::arg("sample") = py::none(), py::arg("pdf") = py::none(), py::arg("name") = "python",
      py::arg("reciprocal") = false, py::arg("energy_conserving") = false, py::arg("breaks") = std::vector<double>{},
      R"(Your own BRDF, written in Python, as a spectrad.Brdf: the harness (check()) and every albedo
integrator run on it with their error estimates.

f(wi, wo, nm) -> values [1/sr]: wi, wo are (N, 3) unit directions in the local frame (normal +z,
both pointing away from the surface), nm the (L,) wavelengths [nm]; return (N, L), (L,) or a
scalar. Optionally sample(wo, u) -> wi (N, 3) for u in [0, 1)^2 (N, 2), with pdf(wi, wo) -> (N,)
its density w.r.t. solid angle [1/sr]; without them cosine-weighted sampling is used. breaks: the
values of u[0] where the sampler switches between lobes (a mixture's selection probabilities), at
which the lobe quadrature splits its rule (the map is discontinuous there). reciprocal
and energy_conserving state what the model claims (the harness then expects those checks to
pass). The integrators call f one direction pair at a time, holding the GIL.)");
}

}  // namespace spectrad::python
