#include "spectrad/api/photons_job.h"

#include <algorithm>
#include <cmath>

#include "spectrad/error.h"
#include "spectrad/numeric/constants.h"
#include "spectrad/optics/metals.h"
#include "spectrad/radiometry/photometry.h"

namespace spectrad::api {
namespace {

constexpr const char* kJob = "radiometry photons";

const std::vector<ParamSpec>& photons_params() {
  static const std::vector<ParamSpec> p = [] {
    ParamSpec nm = param("wavelength_nm", Kind::Number, "nm", "vacuum wavelength: the photon energy (J, eV)");
    nm.range = Range::positive();
    ParamSpec power = param("power_W", Kind::Number, "W",
                            "radiant power: at wavelength_nm, the photon rate; with spectrum, the total a relative "
                            "SPD is scaled to");
    power.range = Range::non_negative();
    ParamSpec spectrum = param("spectrum", Kind::Text, "",
                               "a spectrum (name or file) as spectral power [W/nm], or a relative SPD with power_W");
    ParamSpec range =
        param("range_nm", Kind::Numbers, "nm", "lo,hi: the band to integrate over (default: the spectrum's domain)");
    range.count = 2;
    range.range = Range::positive();
    ParamSpec step = param("step_nm", Kind::Number, "nm", "step of the per-nm table for an analytic spectrum");
    step.range = Range::positive();
    step.default_value = 5.0;
    return std::vector<ParamSpec>{nm, power, spectrum, range, step};
  }();
  return p;
}

const ParamSpec& spec_of(std::string_view name) { return find_param(photons_params(), name); }

}  // namespace

double photon_energy_J_checked(double wavelength_nm) {
  return photon_energy_J(check_number(spec_of("wavelength_nm"), wavelength_nm, kJob));
}

PhotonsReport photons(const PhotonsRequest& q) {
  using constants::kAvogadro;
  using constants::kElementaryCharge;
  if (q.spectrum.has_value() == q.wavelength_nm.has_value())
    throw InputError({kJob, 0, "wavelength_nm"}, "give exactly one of `wavelength_nm` and `spectrum`");
  if (q.power_W) check_number(spec_of("power_W"), *q.power_W, kJob);
  PhotonsReport r;
  if (q.wavelength_nm) {
    const double e = photon_energy_J_checked(*q.wavelength_nm);
    r.wavelength_nm = *q.wavelength_nm;
    r.frequency_THz = constants::kSpeedOfLight / (*q.wavelength_nm * 1e-9) * 1e-12;
    r.photon_energy_J = e;
    r.photon_energy_eV = e / kElementaryCharge;
    if (q.power_W) {
      r.power_W = *q.power_W;
      r.photons_per_s = *q.power_W / e;
      r.micromol_photons_per_s = *q.power_W / e / kAvogadro * 1e6;
    }
    return r;
  }
  const Spectrum s = spectrum_or_metal(*q.spectrum, "spectrum");
  double lo = s.domain_min(), hi = s.domain_max();
  if (q.range_nm) {
    check_numbers(spec_of("range_nm"), *q.range_nm, kJob);
    lo = (*q.range_nm)[0];
    hi = (*q.range_nm)[1];
    if (!(hi > lo)) throw InputError({kJob, 0, "range_nm"}, "need lo < hi [nm]");
  } else if (!s.is_tabulated()) {
    throw InputError({kJob, 0, "range_nm"}, "an analytic spectrum needs the band: give range_nm lo,hi");
  }
  const double step = check_number(spec_of("step_nm"), q.step_nm, kJob);
  if (!s.is_tabulated() && (hi - lo) / step > 1e5)
    throw InputError({kJob, 0, "step_nm"}, "more than 1e5 rows: a larger step or a narrower band");
  // The spectrum as spectral power [W/nm]; with power_W, a relative SPD scaled to that total.
  double scale = 1.0;
  const double raw = radiometric_total(s, lo, hi);
  if (q.power_W) {
    if (!(raw > 0.0)) throw InputError({kJob, 0, "spectrum"}, "integrates to 0 over the range: nothing to scale");
    scale = *q.power_W / raw;
  }
  const double power = raw * scale, n = photon_total(s, lo, hi) * scale;
  r.spectrum = s.name();
  r.lo_nm = lo;
  r.hi_nm = hi;
  r.units = q.power_W ? "relative SPD scaled to power_W over the range: W/nm"
                      : "the spectrum's values taken as spectral power: W/nm";
  r.power_W = power;
  r.photons_per_s = n;
  r.micromol_photons_per_s = n / kAvogadro * 1e6;
  if (n > 0.0) r.mean_photon_energy_eV = power / n / kElementaryCharge;
  // Per nm: at the table's own wavelengths in the range, else every step_nm.
  std::vector<double> at;
  if (s.is_tabulated()) {
    for (double nm : s.grid().nm())
      if (nm >= lo && nm <= hi) at.push_back(nm);
  } else {
    for (double nm = lo; nm <= hi + 1e-9 * step; nm += step) at.push_back(std::min(nm, hi));
  }
  for (double nm : at) {
    const double w = s(nm) * scale;
    r.per_nm.push_back({nm, w, w / photon_energy_J(nm)});
  }
  return r;
}

Report to_json(const PhotonsReport& r) {
  Report j;
  if (r.wavelength_nm) {
    j["wavelength_nm"] = *r.wavelength_nm;
    j["frequency_THz"] = *r.frequency_THz;
    j["photon_energy_J"] = *r.photon_energy_J;
    j["photon_energy_eV"] = *r.photon_energy_eV;
    if (r.power_W) {
      j["power_W"] = *r.power_W;
      j["photons_per_s"] = *r.photons_per_s;
      j["micromol_photons_per_s"] = *r.micromol_photons_per_s;
    }
    return j;
  }
  j["spectrum"] = r.spectrum;
  j["range_nm"] = {r.lo_nm, r.hi_nm};
  j["units"] = r.units;
  j["power_W"] = *r.power_W;
  j["photons_per_s"] = *r.photons_per_s;
  j["micromol_photons_per_s"] = *r.micromol_photons_per_s;
  if (r.mean_photon_energy_eV) j["mean_photon_energy_eV"] = *r.mean_photon_energy_eV;
  Report rows = Report::array();
  for (const PhotonsPerNm& p : r.per_nm)
    rows.push_back({{"wavelength_nm", p.wavelength_nm},
                    {"W_per_nm", p.W_per_nm},
                    {"photons_per_s_per_nm", p.photons_per_s_per_nm}});
  j["per_nm"] = rows;
  return j;
}

Job make_radiometry_photons_job() {
  using Numbers = std::vector<double>;
  return {kJob,
          "Photon energy E = hc/lambda, and photon rates of a power or a spectrum",
          photons_params(),
          [](const Bound& b) {
            return to_json(photons({b.number("wavelength_nm"), b.text("spectrum"), b.number("power_W"),
                                    b.numbers("range_nm"), *b.number("step_nm")}));
          },
          {{{"wavelength_nm", 532.0}, {"power_W", 0.005}},
           {{"wavelength_nm", 633.0}},
           {{"spectrum", std::string("D65")}, {"power_W", 1.0}, {"range_nm", Numbers{400.0, 700.0}}},
           {{"spectrum", std::string("blackbody:3000")}, {"range_nm", Numbers{380.0, 780.0}}, {"step_nm", 20.0}}}};
}

}  // namespace spectrad::api
