#include "spectrad/color/diverge.h"

#include <Eigen/LU>

#include "spectrad/color/batch.h"
#include "spectrad/color/color_space.h"
#include "spectrad/color/coordinates.h"
#include "spectrad/color/delta_e.h"
#include "spectrad/color/ocio_pipeline.h"
#include "spectrad/color/rgb_model.h"
#include "spectrad/color/tristimulus.h"
#include "spectrad/numeric/constants.h"
#include "spectrad/numeric/parallel.h"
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

PixelDivergence diverge_pixels(const float* values, std::size_t pixels, const std::vector<double>& nm,
                               const Spectrum& illuminant, RgbSpace space, ObserverId obs, const float* stored_rgb) {
  const WavelengthGrid grid = WavelengthGrid::irregular(nm);
  // The table's method (Auto, resolved for the grid and the light: the CIE summation on the CMF
  // tables' lattice, else exact), so a pixel gets the numbers diverge() gives its spectrum.
  const GridTristimulus gt =
      GridTristimulus::reflective(grid, illuminant, observer(obs), TristimulusMethod::Auto, Extrapolation::Clamp);
  const auto A = gt.matrix() * 0.01;  // Y = 1 for the perfect diffuser
  const std::size_t L = nm.size();
  Eigen::Matrix<double, 3, Eigen::Dynamic> M(3, static_cast<Eigen::Index>(L));
  if (!stored_rgb)
    for (std::size_t k = 0; k < L; ++k) {
      std::vector<double> hat(L, 0.0);
      hat[k] = 1.0;
      M.col(static_cast<Eigen::Index>(k)) =
          rgb_model_reflectance(Spectrum(grid, hat, Extrapolation::Clamp, {"hat", "reflectance", "1", ""}), space, obs);
    }
  const Eigen::Matrix3d N = rgb_to_native_xyz_matrix(space);
  PixelDivergence out;
  out.white = scaled(gt.white(), 0.01);
  const Eigen::Vector3d e = N.inverse() * v3(out.white);  // the light's RGB-model value at Y = 1
  out.spectral.resize(pixels);
  out.rgb.resize(pixels);
  out.delta_e2000.resize(pixels);
  numeric::parallel_for(pixels, 4096, [&](std::size_t b, std::size_t end) {
    Eigen::VectorXd v(static_cast<Eigen::Index>(L));
    for (std::size_t i = b; i < end; ++i) {
      for (std::size_t k = 0; k < L; ++k) v[static_cast<Eigen::Index>(k)] = values[i * L + k];
      out.spectral[i] = xyz3(A * v);
      const Eigen::Vector3d rho = stored_rgb
                                      ? Eigen::Vector3d(stored_rgb[3 * i], stored_rgb[3 * i + 1], stored_rgb[3 * i + 2])
                                      : Eigen::Vector3d(M * v);
      out.rgb[i] = xyz3(N * rho.cwiseProduct(e));
      out.delta_e2000[i] = delta_e_2000(to_Lab(out.spectral[i], out.white), to_Lab(out.rgb[i], out.white));
    }
  });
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
