#include "spectrad/color/diverge.h"

#include <Eigen/LU>

#include "spectrad/color/color_space.h"
#include "spectrad/color/coordinates.h"
#include "spectrad/color/delta_e.h"
#include "spectrad/color/ocio_pipeline.h"
#include "spectrad/color/rgb_model.h"
#include "spectrad/color/tristimulus.h"
#include "spectrad/numeric/constants.h"
#include "spectrad/spectrum/analytic.h"
#include "spectrad/spectrum/catalog.h"

namespace spectrad {
namespace {

Eigen::Vector3d v3(const XYZ& c) { return {c.X, c.Y, c.Z}; }
XYZ xyz3(const Eigen::Vector3d& v) { return {v[0], v[1], v[2]}; }
XYZ scaled(const XYZ& c, double k) { return {c.X * k, c.Y * k, c.Z * k}; }

}  // namespace

std::vector<Spectrum> default_diverge_samples() {
  const auto& t = cie_test_colour_samples();
  return std::vector<Spectrum>(t.begin(), t.begin() + 14);
}

std::vector<Spectrum> default_diverge_illuminants() {
  std::vector<Spectrum> out;
  for (const char* n : {"D65", "A", "F2", "F7", "F11"}) out.push_back(resolve_spectrum(n));
  return out;
}

DivergeReport diverge(const DivergeOptions& o) {
  const Observer& obs = observer(o.observer);
  const Eigen::Matrix3d N = rgb_to_native_xyz_matrix(o.space);
  const Eigen::Matrix3d Ninv = N.inverse();
  const Spectrum ref = rgb_model_reference_white(o.space);
  const XYZ d65 = interchange_white();

  DivergeReport rep;
  rep.reference_white = ref.name();
  rep.display_transform = o.display ? "ocio:" + o.display->origin() + ":srgb" : "double:srgb";

  // Reflectance RGBs do not depend on the illuminant: compute once per sample.
  std::vector<Eigen::Vector3d> rho;
  for (const Spectrum& R : o.samples) rho.push_back(rgb_model_reflectance(R, o.space, o.observer));

  auto encode = [&](const XYZ& c, const XYZ& white) -> std::array<double, 3> {
    const XYZ a = adapt(c, o.display_adaptation, white, d65);
    if (o.display) return o.display->from_xyz(a, "srgb");
    const RGB lin = xyz_to_rgb(a, RgbSpace::LinRec709);
    return {srgb_encode(lin.r), srgb_encode(lin.g), srgb_encode(lin.b)};
  };

  rep.overall.max = -1.0;
  double overall_sum = 0.0;
  for (const Spectrum& S : o.illuminants) {
    DivergeStats st;
    st.max = -1.0;
    for (std::size_t i = 0; i < o.samples.size(); ++i) {
      DivergeRow row;
      row.sample = o.samples[i].name();
      row.illuminant = S.name();
      // The sample, the white of CIELAB and the light's RGB-model colour by the same weights
      // (one tristimulus method for all three), so a flat reflectance has exactly the white's
      // colour in both models and the table shows only the models' difference.
      const TristimulusWeights w = TristimulusWeights::reflectance(S, {&o.samples[i]}, obs);
      const XYZ white = scaled(w.white(), 0.01);
      const Eigen::Vector3d e = Ninv * v3(white);  // rgb_model_light(S): the light at Y = 1
      row.xyz_spectral = scaled(w.apply(o.samples[i]), 0.01);
      const Eigen::Vector3d c = rho[i].cwiseProduct(e);
      row.xyz_rgb = xyz3(N * c);
      const Eigen::Vector3d cs = Ninv * v3(row.xyz_spectral);
      row.rgb_spectral = {cs[0], cs[1], cs[2], o.space};
      row.rgb_model = {c[0], c[1], c[2], o.space};
      row.lab_spectral = to_Lab(row.xyz_spectral, white);
      row.lab_rgb = to_Lab(row.xyz_rgb, white);
      row.delta_e2000 = delta_e_2000(row.lab_spectral, row.lab_rgb);
      row.srgb_spectral = encode(row.xyz_spectral, white);
      row.srgb_rgb = encode(row.xyz_rgb, white);
      st.mean += row.delta_e2000;
      overall_sum += row.delta_e2000;
      if (row.delta_e2000 > st.max) {
        st.max = row.delta_e2000;
        st.worst = row.sample;
      }
      if (row.delta_e2000 > rep.overall.max) {
        rep.overall.max = row.delta_e2000;
        rep.overall.worst = row.sample + " under " + row.illuminant;
      }
      rep.rows.push_back(std::move(row));
    }
    if (!o.samples.empty()) st.mean /= static_cast<double>(o.samples.size());
    rep.by_illuminant.emplace_back(S.name(), st);
  }
  if (!rep.rows.empty()) rep.overall.mean = overall_sum / static_cast<double>(rep.rows.size());
  return rep;
}

}  // namespace spectrad
