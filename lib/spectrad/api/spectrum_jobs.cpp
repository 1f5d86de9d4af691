#include "spectrad/api/spectrum_jobs.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>

#include "spectrad/api/diverge_image.h"
#include "spectrad/api/vocabularies.h"
#include "spectrad/color/diverge.h"
#include "spectrad/color/ocio_pipeline.h"
#include "spectrad/color/rgb_model.h"
#include "spectrad/error.h"
#include "spectrad/io/text.h"
#include "spectrad/optics/metals.h"
#include "spectrad/spectrum/catalog.h"
#include "spectrad/spectrum/visible.h"
#include "spectrad/texture/image.h"
#include "spectrad/texture/texture.h"

namespace spectrad::api {
namespace {

constexpr const char* kShow = "spectrum show";
constexpr const char* kDiverge = "diverge";

const std::vector<ParamSpec>& show_params() {
  static const std::vector<ParamSpec> p = [] {
    ParamSpec spectra =
        param("spectra", Kind::Names, "", "catalogue names (D65, F11, TCS09, blackbody:3000, Au, ...) or files");
    spectra.required = true;
    spectra.positional = true;
    ParamSpec range = param("range_nm", Kind::Numbers, "nm",
                            "lo,hi: the wavelengths to show (default: each table's own; 360-830 nm for analytic "
                            "spectra)");
    range.count = 2;
    range.range = Range::positive();
    ParamSpec step = param("step_nm", Kind::Number, "nm", "step for analytic spectra");
    step.range = Range::positive();
    step.default_value = 5.0;
    return std::vector<ParamSpec>{
        spectra, range, step,
        param("normalise", Kind::Flag, "", "divide each spectrum by its peak (to compare shapes)")};
  }();
  return p;
}

const std::vector<ParamSpec>& diverge_params() {
  static const std::vector<ParamSpec> p = {
      param("illuminant", Kind::Names, "", "illuminants (names or files); default D65, A, F2, F7, F11"),
      param("samples", Kind::Names, "", "reflectances (names or files: all spectra of a file); default TCS01..TCS14"),
      param("chart", Kind::Text, "",
            "instead of samples: colorchecker (its 24 measured patches) or a spectral OpenEXR of a 6 x 4 chart"),
      param("image", Kind::Text, "",
            "instead of samples: every pixel of a spectral OpenEXR (T.<nm>nm channels): Delta E maps and their "
            "statistics"),
      choice_param("image_rgb", texture::spectral_rgb_names(), "with image: what the RGB model sees of each pixel",
                   texture::SpectralRgb::Spectra),
      param("output", Kind::Text, "", "with image: an OpenEXR of the XYZ images and Delta E maps per illuminant"),
      param("force", Kind::Flag, "", "replace an existing output"),
      choice_param("space", rgb_space_names(), "the RGB model's working space", RgbSpace::LinRec709),
      choice_param("observer", observer_names(), "the colour-matching functions", ObserverId::Cie1931_2),
      choice_param("adapt", adaptation_names(), "the display colours' adaptation to D65", AdaptationMethod::None),
      param("double", Kind::Flag, "", "display colours by the double-precision path instead of OpenColorIO"),
      param("ocio_config", Kind::Text, "", "an OpenColorIO config for the display colours (default: built-in)"),
      choice_param("extrapolate", file_extrapolation_names(), "a measured file that does not cover the range",
                   Extrapolation::Error),
  };
  return p;
}

// Names or files; a file of several spectra gives all of them.
std::vector<Spectrum> load(const std::vector<std::string>& names, const std::string& field, Extrapolation files) {
  std::vector<Spectrum> out;
  for (const std::string& n : names) {
    std::error_code ec;
    if (std::filesystem::is_regular_file(n, ec)) {
      for (Spectrum& s : read_spectra_file(n, files)) out.push_back(std::move(s));
    } else {
      out.push_back(spectrum_or_metal(n, field, files));
    }
  }
  return out;
}

Report triple(const Lab& c) { return {c.L, c.a, c.b}; }
Report triple(const RGB& c) { return {c.r, c.g, c.b}; }
Report stats(const DivergeStats& s) { return {{"mean", s.mean}, {"max", s.max}, {"worst", s.worst}}; }

}  // namespace

Report spectrum_show(const SpectrumShowRequest& q) {
  const auto& params = show_params();
  if (q.spectra.empty()) throw InputError({kShow, 0, "spectra"}, "give one or more spectra (names or files)");
  const double step = check_number(find_param(params, "step_nm"), q.step_nm, kShow);
  double lo = 0.0, hi = 0.0;
  if (q.range_nm) {
    check_numbers(find_param(params, "range_nm"), *q.range_nm, kShow);
    lo = (*q.range_nm)[0];
    hi = (*q.range_nm)[1];
    if (!(hi > lo)) throw InputError({kShow, 0, "range_nm"}, "need lo < hi [nm]");
  }
  Report arr = Report::array();
  std::vector<const SpectrumInfo*> infos;
  std::vector<Spectrum> kept;
  kept.reserve(q.spectra.size());
  for (const std::string& name : q.spectra) {
    kept.push_back(spectrum_or_metal(name, "spectra"));
    const Spectrum& s = kept.back();
    double a = q.range_nm ? lo : s.domain_min(), b = q.range_nm ? hi : s.domain_max();
    if (!s.is_tabulated() && !q.range_nm) {
      a = std::max(a, kVisibleMinNm);  // an analytic spectrum's domain is unbounded: the visible range
      b = std::min(b, kVisibleMaxNm);
    }
    std::vector<double> nm, v;
    if (s.is_tabulated()) {
      for (double x : s.grid().nm())
        if (x >= a && x <= b) nm.push_back(x);
    } else {
      if ((b - a) / step > 1e5) throw InputError({kShow, 0, "step_nm"}, "more than 1e5 values: a larger step");
      for (double x = a; x <= b + 1e-9 * step; x += step) nm.push_back(std::min(x, b));
    }
    if (nm.empty()) throw InputError({kShow, 0, "range_nm"}, "'" + name + "' has no sample inside the range");
    for (double x : nm) v.push_back(s(x));
    if (q.normalise) {
      const double peak =
          *std::max_element(v.begin(), v.end(), [](double x, double y) { return std::abs(x) < std::abs(y); });
      if (peak != 0.0)
        for (double& x : v) x /= std::abs(peak);
    }
    const auto [mn, mx] = std::minmax_element(v.begin(), v.end());
    Report values = Report::array();
    for (std::size_t i = 0; i < nm.size(); ++i) values.push_back({nm[i], v[i]});
    arr.push_back(
        {{"name", s.name()},
         {"quantity", s.info().quantity},
         {"unit", q.normalise ? std::string("1 (normalised to peak 1)") : s.info().unit},
         {"source", s.info().source},
         {"domain_nm", {s.domain_min(), s.domain_max()}},
         {"tabulated", s.is_tabulated()},
         {"sampling", s.is_tabulated() ? s.grid().describe() : "analytic; shown every " + short_number(step) + " nm"},
         {"extrapolation", to_string(s.extrapolation())},
         {"min", {{"wavelength_nm", nm[static_cast<std::size_t>(mn - v.begin())]}, {"value", *mn}}},
         {"max", {{"wavelength_nm", nm[static_cast<std::size_t>(mx - v.begin())]}, {"value", *mx}}},
         {"values", values}});
  }
  // The y axis names the quantity when all share it.
  std::string y_label = "normalised to peak 1";
  if (!q.normalise) {
    const SpectrumInfo& i0 = kept.front().info();
    const bool same = std::all_of(kept.begin(), kept.end(), [&](const Spectrum& s) {
      return s.info().quantity == i0.quantity && s.info().unit == i0.unit;
    });
    y_label = same ? (i0.quantity.empty() ? "value" : i0.quantity) + (i0.unit.empty() ? "" : " [" + i0.unit + "]")
                   : "value (the spectra's own units)";
  }
  return {{"spectra", arr}, {"y_label", y_label}};
}

namespace {
// The image request of a diverge request that names an image (its illuminants loaded).
DivergeImageRequest image_request(const DivergeRequest& q, std::vector<Spectrum> illuminants) {
  DivergeImageRequest r;
  r.path = q.image;
  r.illuminants = std::move(illuminants);
  r.space = q.space;
  r.observer = q.observer;
  r.rgb = q.image_rgb;
  r.output = q.output;
  r.force = q.force;
  return r;
}
}  // namespace

Report diverge(const DivergeRequest& q) {
  if (q.extrapolate != Extrapolation::Error && q.extrapolate != Extrapolation::Clamp)
    throw InputError({kDiverge, 0, "extrapolate"}, "files are read with error or nearest");
  DivergeOptions d;
  d.space = q.space;
  d.observer = q.observer;
  d.display_adaptation = q.adapt;
  d.illuminants = q.illuminants ? load(*q.illuminants, "illuminant", q.extrapolate) : default_diverge_illuminants();
  if (q.image) {
    if (q.chart || q.samples)
      throw InputError({kDiverge, 0, "image"}, "takes the place of `samples` and `chart`: give one of them");
    return diverge_image(image_request(q, d.illuminants)).report;
  }
  if (q.output) throw InputError({kDiverge, 0, "output"}, "is for image: the samples' table is the report");
  if (q.chart && q.samples) throw InputError({kDiverge, 0, "chart"}, "takes the place of `samples`: give one of them");
  if (q.chart) {
    if (*q.chart == "colorchecker") {
      d.samples = colorchecker_spectra();
    } else {
      const InputLocation where{kDiverge, 0, "chart"};
      d.samples = texture::chart_patch_spectra(texture::read_image(*q.chart, where), where);
    }
  } else {
    d.samples = q.samples ? load(*q.samples, "samples", q.extrapolate) : default_diverge_samples();
  }
  std::unique_ptr<OcioPipeline> pipe;
  if (q.double_precision) {
    if (q.ocio_config) throw InputError({kDiverge, 0, "ocio_config"}, "is for the OpenColorIO path, not double");
  } else {
    pipe = std::make_unique<OcioPipeline>(q.ocio_config ? OcioPipeline::from_file(*q.ocio_config)
                                                        : OcioPipeline::builtin());
    d.display = pipe.get();
  }
  const DivergeReport r = spectrad::diverge(d);
  Report j;
  j["rgb_model"] = rgb_model_definition(d.space);
  j["space"] = to_string(d.space);
  j["observer"] = observer_names().name_of(q.observer);
  j["reference_white"] = r.reference_white;
  j["lab_white"] = "each illuminant's own white";
  j["display_adaptation"] = to_string(d.display_adaptation);
  j["display_transform"] = r.display_transform;
  Report rows = Report::array();
  for (const DivergeRow& row : r.rows)
    rows.push_back({{"sample", row.sample},
                    {"illuminant", row.illuminant},
                    {"delta_e2000", row.delta_e2000},
                    {"srgb_spectral", row.srgb_spectral},
                    {"srgb_rgb", row.srgb_rgb},
                    {"lab_spectral", triple(row.lab_spectral)},
                    {"lab_rgb", triple(row.lab_rgb)},
                    {"rgb_linear_spectral", triple(row.rgb_spectral)},
                    {"rgb_linear_rgb", triple(row.rgb_model)}});
  j["rows"] = rows;
  Report by = Report::object();
  for (const auto& [name, st] : r.by_illuminant) by[name] = stats(st);
  j["by_illuminant"] = by;
  j["overall"] = stats(r.overall);
  return j;
}

Job make_spectrum_show_job() {
  using N = std::vector<double>;
  using S = std::vector<std::string>;
  return {
      kShow,
      "A spectrum's values, quantity, unit, sampling and provenance (catalogue names or files)",
      show_params(),
      [](const Bound& b) {
        return spectrum_show({*b.names("spectra"), b.numbers("range_nm"), *b.number("step_nm"), b.flag("normalise")});
      },
      {{{"spectra", S{"D65"}}},
       {{"spectra", S{"A", "F11"}}, {"range_nm", N{400, 700}}, {"normalise", true}},
       {{"spectra", S{"blackbody:3000"}}, {"step_nm", 50.0}}}};
}

namespace {
// The job's request from its bound arguments (one reading for the job and for
// diverge_image_request).
DivergeRequest diverge_request(const Bound& b) {
  DivergeRequest q;
  q.illuminants = b.names("illuminant");
  q.samples = b.names("samples");
  q.chart = b.text("chart");
  q.image = b.text("image");
  q.image_rgb = texture::spectral_rgb_names().parse(*b.choice("image_rgb"), kDiverge, "image_rgb");
  q.output = b.text("output");
  q.force = b.flag("force");
  q.space = rgb_space_names().parse(*b.choice("space"), kDiverge, "space");
  q.observer = observer_names().parse(*b.choice("observer"), kDiverge, "observer");
  q.adapt = adaptation_names().parse(*b.choice("adapt"), kDiverge, "adapt");
  q.double_precision = b.flag("double");
  q.ocio_config = b.text("ocio_config");
  q.extrapolate = file_extrapolation_names().parse(*b.choice("extrapolate"), kDiverge, "extrapolate");
  return q;
}
}  // namespace

DivergeImageRequest diverge_image_request(const Bound& b) {
  const DivergeRequest q = diverge_request(b);
  if (q.samples || q.chart)
    throw InputError({kDiverge, 0, "image"}, "takes the place of `samples` and `chart`: give one of them");
  return image_request(
      q, q.illuminants ? load(*q.illuminants, "illuminant", q.extrapolate) : default_diverge_illuminants());
}

Job make_diverge_job() {
  using S = std::vector<std::string>;
  return {kDiverge,
          "RGB vs spectral: Delta E 2000 for samples x illuminants",
          diverge_params(),
          [](const Bound& b) { return diverge(diverge_request(b)); },
          {{{"illuminant", S{"F11"}}, {"samples", S{"TCS09", "TCS12"}}, {"double", true}},
           {{"illuminant", S{"A", "D65"}}, {"samples", S{"TCS01"}}, {"space", std::string("acescg")}},
           {{"illuminant", S{"A", "F11", "LED-B3"}}, {"chart", std::string("colorchecker")}}}};
}

}  // namespace spectrad::api
