// Links the installed spectrad, through <spectrad/spectrad.h> and the installed headers alone
// (every public header; none may include a detail/ header, which is not installed), and checks
// published or closed-form values across the library:
//   - the CIE 1931 white point of illuminant D65 (CIE 15:2004 Table T.3: x = 0.31272, y = 0.32903);
//   - a Lambertian BRDF's directional albedo, its reflectance rho (Lambert's law), by an
//     integrator that reports its own error;
//   - a disk's solid angle on axis, 2 pi (1 - h / sqrt(h^2 + r^2)), and the inverse-square law;
//   - a job run by name, as the command line and Python run it;
// and that the library's public layout is the one this program sees (a SPECTRAD_NATIVE build
// must not change it).
#include <spectrad/spectrad.h>

#include <cmath>
#include <cstdio>

int main() {
  using namespace spectrad;
  // The library's public layout as compiled, against this program's view of the same headers.
  const AbiLayout lib = abi_layout(), here = abi_layout_here();
  std::printf("SampledSpectrum: library %zu bytes / align %zu, consumer %zu / %zu\n", lib.sampled_spectrum_size,
              lib.sampled_spectrum_align, here.sampled_spectrum_size, here.sampled_spectrum_align);
  if (lib.sampled_spectrum_size != here.sampled_spectrum_size ||
      lib.sampled_spectrum_align != here.sampled_spectrum_align)
    return 2;
  const XYZ w = white_point(resolve_spectrum("D65"), observer(ObserverId::Cie1931_2));
  const xyY p = to_xyY(w);
  std::printf("D65: x = %.5f, y = %.5f\n", p.x, p.y);
  if (!(std::abs(p.x - 0.31272) < 5e-5 && std::abs(p.y - 0.32903) < 5e-5)) return 1;

  const brdf::BuiltModel m = brdf::build_from_values(brdf::model("lambert"), {{"albedo", 0.5}}, false);
  const integrators::Estimate e =
      integrators::directional_albedo(*m.outside, {0.0, 0.0, 1.0}, SampledWavelengths::single(550.0), {});
  std::printf("Lambert albedo: %.12f +- %.2g (%s)\n", e.value[0], e.error[0], e.method.c_str());
  if (!(std::abs(e.value[0] - 0.5) <= e.error[0] + 1e-15)) return 3;

  const double h = 1.0, r = 0.5;
  const double omega = solid_angle_disk({0, 0, h}, {0, 0, -1}, r, {0, 0, 0});
  const double E = irradiance_point(10.0, {0, 0, 2}, {0, 0, 0}, {0, 0, 1});
  std::printf("disk: %.12f sr, point at 2 m: %.12f W/m^2\n", omega, E);
  if (!(std::abs(omega - 2 * constants::kPi * (1 - h / std::sqrt(h * h + r * r))) < 1e-12)) return 4;
  if (!(std::abs(E - 2.5) < 1e-15)) return 5;

  const api::Report j = api::job("radiometry photons").run({{"wavelength_nm", 500.0}});
  const double eV = j["photon_energy_eV"].get<double>();
  std::printf("photon at 500 nm: %.9f eV (spectrad %s)\n", eV, api::version());
  return std::abs(eV - 1239.84198 / 500.0) < 1e-6 ? 0 : 6;  // h c / e = 1239.84198 eV nm (SI 2019)
}
