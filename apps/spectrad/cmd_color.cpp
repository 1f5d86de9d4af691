// spectrad color xyz | delta-e | cct | cri | upsample | ocio-config
#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include "cli_common.h"
#include "spectrad/color/adaptation.h"
#include "spectrad/color/batch.h"
#include "spectrad/color/cct.h"
#include "spectrad/color/color_space.h"
#include "spectrad/color/coordinates.h"
#include "spectrad/color/cri.h"
#include "spectrad/color/delta_e.h"
#include "spectrad/color/observer.h"
#include "spectrad/color/tristimulus.h"
#include "spectrad/color/upsample.h"
#include "spectrad/io/numeric_csv.h"
#include "spectrad/numeric/constants.h"
#include "spectrad/spectrum/catalog.h"
#include "spectrad/spectrum/cgats.h"
#include "spectrad/spectrum/csv.h"

namespace spectrad::cli {
namespace {

Lab parse_lab(const std::string& text, const std::string& option) {
  const auto v = parse_numbers(text, 3, option);
  return {v[0], v[1], v[2]};
}

struct XyzOptions {
  CommonOptions common;
  std::string spectrum, illuminant, observer = "cie1931-2", method = "auto", adapt = "none";
  bool absolute = false, relative = false, double_precision = false, as_light = false, csv = false, bandpass = false;
};

// A file of several spectra (a CSV's columns, a CGATS table's rows): every one on the file's
// grid at once (color/batch.h), one row each. Emission or reflectance as for one spectrum.
void run_xyz_batch(const XyzOptions& o, const std::vector<Spectrum>& spectra, const Observer& obs,
                   TristimulusMethod method) {
  const auto t0 = std::chrono::steady_clock::now();
  const WavelengthGrid& grid = spectra.front().grid();
  for (const auto& s : spectra)
    if (!(s.grid() == grid))
      throw InputError({o.spectrum, 0, s.name()}, "is on another wavelength grid than '" + spectra.front().name() +
                                                      "': a batch needs one grid (split the file)");
  const std::string& q = spectra.front().info().quantity;
  const bool reflective = !o.illuminant.empty();
  if (!reflective && !o.as_light && (q == "reflectance" || q == "transmittance"))
    throw InputError({"--illuminant", 0, o.spectrum},
                     "the file's spectra are " + q +
                         "s: their colours need a light; add --illuminant D65 (or A, F11, "
                         "...), or --as-light to read them as emissions");
  if (o.absolute && o.relative) throw InputError({"--absolute", 0, ""}, "--absolute and --relative exclude each other");
  if (o.adapt != "none")
    throw InputError({"--adapt", 0, o.adapt}, "applies to one spectrum's RGB; a batch gives XYZ and CIELAB");
  const bool absolute = !reflective && (o.absolute || (!o.relative && q == "spectral radiance"));
  std::optional<Spectrum> illum;
  if (reflective) illum = resolve_spectrum(o.illuminant, "illuminant", o.common.file_extrapolation());
  const Extrapolation ext = spectra.front().extrapolation();  // the file's: --extrapolate
  const GridTristimulus w = reflective ? GridTristimulus::reflective(grid, *illum, obs, method, ext, o.bandpass)
                                       : GridTristimulus::emissive(grid, obs, method, ext, o.bandpass);
  std::vector<double> values(spectra.size() * grid.size()), xyz(3 * spectra.size());
  for (std::size_t r = 0; r < spectra.size(); ++r)
    std::copy(spectra[r].values().begin(), spectra[r].values().end(), values.begin() + r * grid.size());
  w.apply(values.data(), spectra.size(), grid.size(), xyz.data(), !reflective && !absolute);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const XYZ white = w.white();
  Json rows = Json::array();
  std::ostringstream text;
  if (o.csv) text << (reflective ? "name,X,Y,Z,x,y,L,a,b\n" : "name,X,Y,Z,x,y\n");
  for (std::size_t r = 0; r < spectra.size(); ++r) {
    const XYZ c{xyz[3 * r], xyz[3 * r + 1], xyz[3 * r + 2]};
    const xyY p = to_xyY(c);
    Json j{{"name", spectra[r].name()}, {"X", c.X}, {"Y", c.Y}, {"Z", c.Z}, {"x", p.x}, {"y", p.y}};
    std::optional<Lab> lab;
    if (reflective) {
      lab = to_Lab(c, white);
      j["L"] = lab->L;
      j["a"] = lab->a;
      j["b"] = lab->b;
    }
    rows.push_back(j);
    if (o.csv) {
      text << spectra[r].name() << "," << fmt(c.X, 17) << "," << fmt(c.Y, 17) << "," << fmt(c.Z, 17) << ","
           << fmt(p.x, 17) << "," << fmt(p.y, 17);
      if (lab) text << "," << fmt(lab->L, 17) << "," << fmt(lab->a, 17) << "," << fmt(lab->b, 17);
      text << "\n";
    } else {
      text << "  " << spectra[r].name() << ": X Y Z = " << fmt(c.X) << " " << fmt(c.Y) << " " << fmt(c.Z)
           << ", x y = " << fmt(p.x) << " " << fmt(p.y);
      if (lab) text << ", L* a* b* = " << fmt(lab->L) << " " << fmt(lab->a) << " " << fmt(lab->b);
      text << "\n";
    }
  }
  if (o.common.json) {
    Json j{{"file", o.spectrum},
           {"count", spectra.size()},
           {"observer", obs.name},
           {"mode", reflective ? "reflectance" : "emissive"},
           {"method", to_string(w.method())},
           {"grid", grid.describe()},
           {"range_nm", {w.range().first, w.range().second}},
           {"normalisation", reflective ? "relative: Y = 100 for the perfect diffuser; CIELAB relative to the "
                                          "illuminant's white"
                             : absolute ? "absolute: K_m = 683 lm/W times the integral"
                                        : "relative: Y = 100 per spectrum"},
           {"seconds", seconds},
           {"spectra", rows}};
    if (reflective) {
      j["illuminant"] = illum->name();
      j["white"] = {white.X, white.Y, white.Z};
    }
    return print_json(j);
  }
  if (!o.csv)
    std::cout << spectra.size() << " spectra of " << o.spectrum << " (" << obs.name << ", "
              << (reflective ? "under " + illum->name()
                             : std::string(absolute ? "emissive, absolute" : "emissive, relative Y = 100"))
              << ", " << to_string(w.method()) << ")\n";
  std::cout << text.str();
}

void run_xyz(const XyzOptions& o) {
  const Observer& obs = observer(parse_observer(o.observer));
  TristimulusOptions topt;
  topt.method = parse_tristimulus_method(o.method, "method");
  topt.bandpass = o.bandpass;
  if (o.bandpass && topt.method != TristimulusMethod::AstmE308)
    throw InputError({"--bandpass", 0, o.method}, "is a correction of the ASTM E308 weights: add --method astm-e308");
  const AdaptationMethod adapt = parse_adaptation(o.adapt);
  // A file of several spectra: the batch path (each spectrum of it: file#NAME).
  if (std::error_code ec; std::filesystem::is_regular_file(o.spectrum, ec)) {
    const auto spectra = read_spectra_file(o.spectrum, o.common.file_extrapolation());
    if (spectra.size() > 1) return run_xyz_batch(o, spectra, obs, topt.method);
  }
  if (o.csv) throw InputError({"--csv", 0, o.spectrum}, "is for a file of several spectra (one CSV row each)");
  const Spectrum s = spectrum_by_name(o.spectrum, "spectrum", o.common.file_extrapolation());
  Json j;
  j["spectrum"] = s.name();
  j["observer"] = obs.name;
  // ASTM E308 has its own range rule (the outside added to the end weights).
  const auto range = !o.illuminant.empty()                        ? std::pair<double, double>{}
                     : topt.method == TristimulusMethod::AstmE308 ? std::pair{obs.min_nm(), obs.max_nm()}
                                                                  : tristimulus_range({&s}, obs);
  // A reflectance or transmittance has a colour only under a light: without --illuminant its
  // values would be read as an emission's (TCS12 came out as a pale light, Y = 100).
  const std::string& q = s.info().quantity;
  if (o.illuminant.empty() && !o.as_light && (q == "reflectance" || q == "transmittance"))
    throw InputError({"--illuminant", 0, o.spectrum},
                     "'" + s.name() + "' is a " + q +
                         ": its colour needs a light; add --illuminant D65 (or A, F11, ...), or --as-light to read "
                         "its values as an emission; `spectrad spectrum show " +
                         o.spectrum + "` prints the values");
  if (o.illuminant.empty()) {
    if (o.absolute && o.relative)
      throw InputError({"--absolute", 0, ""}, "--absolute and --relative exclude each other");
    const bool absolute = o.absolute || (!o.relative && s.info().quantity == "spectral radiance");
    const XYZ c = absolute ? emissive_xyz(s, obs, topt) : emission_xyz_relative(s, obs, 100.0, topt);
    const xyY p = to_xyY(c);
    j["X"] = c.X;
    j["Y"] = c.Y;
    j["Z"] = c.Z;
    j["x"] = p.x;
    j["y"] = p.y;
    j["mode"] = "emissive";
    j["method"] = to_string(resolve_method(topt.method, {&s}, obs));
    j["normalisation"] = absolute ? "absolute: K_m = 683 lm/W times the integral; Y in cd/m^2 for W m^-2 sr^-1 nm^-1"
                                  : "relative: Y = 100";
    j["range_nm"] = {range.first, range.second};
    if (o.common.json) return print_json(j);
    std::cout << s.name() << " (" << obs.name << ", emissive, " << (absolute ? "absolute" : "relative Y = 100") << ")\n"
              << "  X Y Z = " << fmt(c.X) << " " << fmt(c.Y) << " " << fmt(c.Z) << "\n"
              << "  x y   = " << fmt(p.x) << " " << fmt(p.y) << "\n";
    return;
  }
  const Spectrum illum = resolve_spectrum(o.illuminant, "illuminant", o.common.file_extrapolation());
  // Sample and white by the same weights: one method for both (a flat reflectance is white).
  const TristimulusWeights weights = TristimulusWeights::reflectance(illum, {&s}, obs, topt.method, 0.0, o.bandpass);
  const XYZ c = weights.apply(s);
  const XYZ w = weights.white();
  const xyY p = to_xyY(c);
  const Lab lab = to_Lab(c, w);
  // Display values: XYZ/100 into the D65 interchange (optionally adapted from the
  // illuminant's white to D65), then through OCIO (or double with --double).
  const XYZ d65 = interchange_white();
  const XYZ rel{c.X / 100.0, c.Y / 100.0, c.Z / 100.0};
  const XYZ wrel{w.X / 100.0, 1.0, w.Z / 100.0};
  const XYZ a = adapt == AdaptationMethod::None ? rel : spectrad::adapt(rel, adapt, wrel, d65);
  std::array<double, 3> lin{}, srgb{};
  std::string transform;
  if (o.double_precision) {
    const RGB r = xyz_to_rgb(a, RgbSpace::LinRec709);
    lin = {r.r, r.g, r.b};
    srgb = {srgb_encode(r.r), srgb_encode(r.g), srgb_encode(r.b)};
    transform = "double";
  } else {
    const OcioPipeline pipe = pipeline_from_environment();
    lin = pipe.from_xyz(a, "lin_rec709");
    srgb = pipe.from_xyz(a, "srgb");
    transform = "ocio:" + pipe.origin();
  }
  j["illuminant"] = illum.name();
  j["X"] = c.X;
  j["Y"] = c.Y;
  j["Z"] = c.Z;
  j["x"] = p.x;
  j["y"] = p.y;
  j["L"] = lab.L;
  j["a"] = lab.a;
  j["b"] = lab.b;
  j["rgb_linear"] = lin;
  j["srgb"] = srgb;
  j["mode"] = "reflectance";
  j["method"] = to_string(weights.method());
  j["normalisation"] = "relative: Y = 100 for the perfect diffuser; CIELAB relative to the illuminant's white";
  j["white"] = {w.X, w.Y, w.Z};
  j["rgb_space"] = "lin_rec709";
  j["adaptation"] = to_string(adapt);
  j["rgb_transform"] = transform;
  if (o.common.json) return print_json(j);
  std::cout << s.name() << " under " << illum.name() << " (" << obs.name << ")\n"
            << "  X Y Z   = " << fmt(c.X) << " " << fmt(c.Y) << " " << fmt(c.Z) << "\n"
            << "  x y     = " << fmt(p.x) << " " << fmt(p.y) << "\n"
            << "  L* a* b* = " << fmt(lab.L) << " " << fmt(lab.a) << " " << fmt(lab.b) << "\n"
            << "  linear Rec.709 = " << fmt(lin[0], 5) << " " << fmt(lin[1], 5) << " " << fmt(lin[2], 5)
            << "   sRGB = " << fmt(srgb[0], 5) << " " << fmt(srgb[1], 5) << " " << fmt(srgb[2], 5)
            << "  (adaptation: " << to_string(adapt) << ")\n";
}

struct DeltaEOptions {
  CommonOptions common;
  std::string lab1, lab2, pairs, formula = "2000";
  double kL = 1.0, kC = 1.0, kH = 1.0;
};

double delta_e(const DeltaEOptions& o, const Lab& a, const Lab& b) {
  if (o.formula == "2000") return delta_e_2000(a, b, {o.kL, o.kC, o.kH});
  if (o.formula == "94") {
    DeltaE94Params p;
    p.kL = o.kL;
    p.kC = o.kC;
    p.kH = o.kH;
    return delta_e_94(a, b, p);
  }
  return delta_e_76(a, b);
}

void run_delta_e(const DeltaEOptions& o) {
  if (o.formula != "2000" && o.formula != "94" && o.formula != "76")
    throw InputError({"--formula", 0, o.formula}, "use 2000, 94 or 76");
  for (double k : {o.kL, o.kC, o.kH})
    if (!(k > 0.0) || !std::isfinite(k)) throw InputError({"--kl/--kc/--kh", 0, ""}, "weights must be finite and > 0");
  Json j;
  j["formula"] = o.formula;
  if (!o.pairs.empty()) {
    if (!o.lab1.empty() || !o.lab2.empty()) throw InputError({"--pairs", 0, ""}, "--pairs excludes --lab1/--lab2");
    const NumericTable t = read_numeric_csv(o.pairs, {"L1", "a1", "b1", "L2", "a2", "b2"});
    std::vector<double> out;
    for (const auto& v : t.rows) out.push_back(delta_e(o, {v[0], v[1], v[2]}, {v[3], v[4], v[5]}));
    j["delta_e"] = out;
    if (o.common.json) return print_json(j);
    for (double d : out) std::cout << fmt(d, 8) << "\n";
    return;
  }
  if (o.lab1.empty() || o.lab2.empty())
    throw InputError({"--lab1", 0, ""}, "give --lab1 and --lab2, or --pairs FILE.csv");
  const double d = delta_e(o, parse_lab(o.lab1, "lab1"), parse_lab(o.lab2, "lab2"));
  j["delta_e"] = d;
  if (o.common.json) return print_json(j);
  std::cout << "Delta E " << o.formula << " = " << fmt(d, 8) << "\n";
}

struct SpectrumOptions {
  CommonOptions common;
  std::string spectrum, method = "ohno2013";
};

void run_cct(const SpectrumOptions& o) {
  const CctMethod m = parse_cct_method(o.method);
  const Spectrum s = spectrum_by_name(o.spectrum, "spectrum", o.common.file_extrapolation());
  const CctResult r = cct_of_spectrum(s, m);
  Json j;
  j["spectrum"] = s.name();
  j["cct_K"] = r.cct_K;
  j["duv"] = r.duv;
  j["method"] = to_string(m);
  j["meaningful"] = r.meaningful;
  if (o.common.json) return print_json(j);
  std::cout << s.name() << ": CCT = " << fmt(r.cct_K, 7) << " K, Duv = " << fmt(r.duv, 4) << " (" << to_string(m) << ")"
            << (r.meaningful ? "" : "  [|Duv| > 0.05: CCT not meaningful, CIE 15:2004 Sec. 9.5]") << "\n";
}

void run_cri(const SpectrumOptions& o) {
  const Spectrum s = spectrum_by_name(o.spectrum, "spectrum", o.common.file_extrapolation());
  const CriResult r = colour_rendering_index(s);
  Json j;
  j["spectrum"] = s.name();
  j["Ra"] = r.Ra;
  j["R"] = r.R;
  j["cct_K"] = r.cct_K;
  j["duv"] = r.duv;
  j["dc"] = r.dc;
  j["dc_ok"] = r.dc_ok;
  j["reference"] = r.daylight_reference ? "CIE daylight" : "Planckian";
  if (o.common.json) return print_json(j);
  std::cout << s.name() << ": Ra = " << fmt(r.Ra, 4) << "  (CCT " << fmt(r.cct_K, 6) << " K, reference "
            << (r.daylight_reference ? "CIE daylight" : "Planckian") << ", DC = " << fmt(r.dc, 3)
            << (r.dc_ok ? "" : " >= 5.4e-3: result not meaningful per CIE 13.3") << ")\n";
  for (int i = 0; i < 14; ++i) std::cout << "  R" << (i + 1) << " = " << fmt(r.R[i], 4) << "\n";
}

struct UpsampleOptions {
  CommonOptions common;
  std::string rgb, method = "smits1999", observer = "cie1931-2";
};

void run_upsample(const UpsampleOptions& o) {
  const UpsampleMethod m = parse_upsample_method(o.method);
  const auto v = parse_numbers(o.rgb, 3, "rgb");
  const Eigen::Vector3d rgb(v[0], v[1], v[2]);
  const ObserverId obs = parse_observer(o.observer);
  std::optional<SigmoidFit> fit;
  if (m == UpsampleMethod::JakobHanika2019) fit = fit_jakob_hanika(rgb, "--rgb");
  const Spectrum s = fit ? sigmoid_polynomial_spectrum(fit->coefficients) : upsample_rgb(rgb, m, "--rgb");
  const UpsampleRoundTrip rt = round_trip(rgb, s, obs);
  // Smits 1999's spectra are constant on 10 bins of 34 nm over 380-720 nm: print each bin.
  // Jakob-Hanika's are smooth: print the coefficients and samples every 10 nm.
  Json bins = Json::array();
  if (m == UpsampleMethod::Smits1999) {
    for (int i = 0; i < 10; ++i) {
      const double lo = 380.0 + 34.0 * i;
      bins.push_back({{"from_nm", lo}, {"to_nm", lo + 34.0}, {"reflectance", s(lo + 17.0)}});
    }
  } else {
    for (int i = 0; i <= 47; ++i) {
      const double nm = 360.0 + 10.0 * i;
      bins.push_back({{"from_nm", nm}, {"to_nm", nm}, {"reflectance", s(nm)}});
    }
  }
  Json j;
  j["method"] = to_string(m);
  j["rgb"] = {rgb.x(), rgb.y(), rgb.z()};
  j["space"] = "lin_rec709";
  j["bins"] = bins;
  if (fit) {
    j["coefficients"] = {fit->coefficients.x(), fit->coefficients.y(), fit->coefficients.z()};
    j["coefficients_variable"] = "t = (lambda_nm - 360) / 470";
    j["fit_delta_e76"] = fit->delta_e76;
  }
  j["round_trip"] = {{"rgb", {rt.output.x(), rt.output.y(), rt.output.z()}},
                     {"max_abs_error", rt.max_abs_error},
                     {"delta_e2000", rt.delta_e2000},
                     {"observer", o.observer},
                     {"reference_white", "D65"}};
  if (o.common.json) return print_json(j);
  std::cout << "Upsampled linear Rec. 709 RGB (" << fmt(rgb.x(), 6) << ", " << fmt(rgb.y(), 6) << ", "
            << fmt(rgb.z(), 6) << ") with " << to_string(m) << " (reflectance per bin):\n";
  for (const auto& b : bins) {
    const double lo = b["from_nm"].get<double>(), hi = b["to_nm"].get<double>();
    std::cout << "  " << fmt(lo, 4) << (hi > lo ? "-" + fmt(hi, 4) : std::string()) << " nm  "
              << fmt(b["reflectance"].get<double>(), 6) << "\n";
  }
  std::cout << "Round trip through the RGB model (D65, " << o.observer << "): (" << fmt(rt.output.x(), 6) << ", "
            << fmt(rt.output.y(), 6) << ", " << fmt(rt.output.z(), 6) << "), max |error| " << fmt(rt.max_abs_error, 4)
            << ", Delta E 2000 " << fmt(rt.delta_e2000, 4) << "\n";
}

struct OcioOptions {
  std::string out;
  bool force = false;
};

void run_ocio_config(const OcioOptions& o) {
  const std::string text = OcioPipeline::builtin().serialize();
  if (o.out.empty()) {
    std::cout << text;
    return;
  }
  write_file_atomically(o.out, text, o.force);
}

}  // namespace

void register_color(CLI::App& app) {
  auto* color = app.add_subcommand("color", "Colorimetry: XYZ, colour differences, CCT, colour rendering");
  color->require_subcommand(1);

  auto xo = std::make_shared<XyzOptions>();
  auto* xyz = color->add_subcommand("xyz", "Spectrum -> CIE XYZ (emissive, or a reflectance under an illuminant)");
  xyz->add_option("--spectrum", xo->spectrum,
                  "Name (D65, A, F1..F12, TCS01.., D<cct>, blackbody:<K>) or file; a file of several spectra gives "
                  "every one (file#NAME picks one)")
      ->required();
  xyz->add_option("--illuminant", xo->illuminant, "Reflectance mode: the illuminant (name or file)");
  xyz->add_option("--observer", xo->observer, "cie1931-2 | cie1964-10 | cie2015-2 | cie2015-10")->capture_default_str();
  xyz->add_option("--method", xo->method,
                  "auto | exact (piecewise-linear product) | cie15-sum (CIE summation at the data's 5 or 1 nm) | "
                  "astm-e308 (ASTM E308 weights for the data's interval, by ASTM E2022)")
      ->capture_default_str();
  xyz->add_flag("--bandpass", xo->bandpass,
                "astm-e308: fold in the triangular-bandpass correction (data not corrected for the instrument's "
                "bandpass, ASTM E308 Sec. 7.4)");
  xyz->add_option("--adapt", xo->adapt, "Adapt to D65 before RGB: none | von-kries | bradford | cat02")
      ->capture_default_str();
  xyz->add_flag("--absolute", xo->absolute, "Emissive: absolute XYZ (K_m = 683 lm/W) whatever the spectrum's unit");
  xyz->add_flag("--as-light", xo->as_light,
                "Read a reflectance's or transmittance's values as an emission (without --illuminant)");
  xyz->add_flag("--relative", xo->relative, "Emissive: normalise to Y = 100");
  xyz->add_flag("--double", xo->double_precision, "RGB through the double-precision path instead of OCIO (float32)");
  xyz->add_flag("--csv", xo->csv,
                "A file of several spectra: print one CSV row per spectrum (name,X,Y,Z,x,y[,L,a,b]) instead of text");
  add_extrapolate_option(*xyz, xo->common);
  add_json_flag(*xyz, xo->common);
  xyz->callback([xo] { run_xyz(*xo); });

  auto de = std::make_shared<DeltaEOptions>();
  auto* dcmd = color->add_subcommand("delta-e", "Colour difference of CIELAB pairs");
  dcmd->add_option("--lab1", de->lab1, "L,a,b (reference for Delta E 94)");
  dcmd->add_option("--lab2", de->lab2, "L,a,b");
  dcmd->add_option("--pairs", de->pairs, "CSV file with header L1,a1,b1,L2,a2,b2");
  dcmd->add_option("--formula", de->formula, "2000 | 94 | 76")->capture_default_str();
  dcmd->add_option("--kl", de->kL, "Lightness weight kL (2000, 94)")->capture_default_str();
  dcmd->add_option("--kc", de->kC, "Chroma weight kC")->capture_default_str();
  dcmd->add_option("--kh", de->kH, "Hue weight kH")->capture_default_str();
  add_json_flag(*dcmd, de->common);
  dcmd->callback([de] { run_delta_e(*de); });

  auto co = std::make_shared<SpectrumOptions>();
  auto* cct = color->add_subcommand("cct", "Correlated colour temperature and Duv of a light");
  cct->add_option("--spectrum", co->spectrum, "Name or file")->required();
  cct->add_option("--method", co->method, "ohno2013 | robertson1968")->capture_default_str();
  add_extrapolate_option(*cct, co->common);
  add_json_flag(*cct, co->common);
  cct->callback([co] { run_cct(*co); });

  auto ro = std::make_shared<SpectrumOptions>();
  auto* cri = color->add_subcommand("cri", "CIE 13.3 colour rendering index (Ra, R1..R14)");
  cri->add_option("--spectrum", ro->spectrum, "Name or file")->required();
  add_extrapolate_option(*cri, ro->common);
  add_json_flag(*cri, ro->common);
  cri->callback([ro] { run_cri(*ro); });

  auto uo = std::make_shared<UpsampleOptions>();
  auto* up = color->add_subcommand(
      "upsample",
      "RGB reflectance -> reflectance spectrum (Smits 1999 or Jakob-Hanika 2019), with its round-trip error");
  up->add_option("--rgb", uo->rgb, "Linear Rec. 709 RGB reflectance r,g,b (each >= 0)")->required();
  up->add_option("--method", uo->method, "smits1999 | jakob-hanika2019")->capture_default_str();
  up->add_option("--observer", uo->observer, "cie1931-2 | cie1964-10 | cie2015-2 | cie2015-10 (round trip)")
      ->capture_default_str();
  add_json_flag(*up, uo->common);
  up->callback([uo] { run_upsample(*uo); });

  auto oo = std::make_shared<OcioOptions>();
  auto* ocio = color->add_subcommand("ocio-config", "Print or write the built-in OpenColorIO config");
  ocio->add_option("-o,--output", oo->out, "Write to this file (atomically)");
  ocio->add_flag("--force", oo->force, "Replace an existing file");
  ocio->callback([oo] { run_ocio_config(*oo); });
}

}  // namespace spectrad::cli
