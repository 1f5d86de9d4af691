// The vectorised conductor Fresnel (optics/detail/fresnel_kernels.h): on every instruction-set
// path, for any number of wavelengths, fresnel_conductor_reflectance's bits (so renders do not
// change with the path or with the kernel's introduction), and through a BRDF's Fresnel factor.
#include <catch2/catch.hpp>

#include <cstring>
#include <random>
#include <vector>

#include "spectrad/brdf/fresnel.h"
#include "spectrad/numeric/simd.h"
#include "spectrad/optics/detail/fresnel_kernels.h"
#include "spectrad/optics/fresnel.h"
#include "spectrad/optics/metals.h"
#include "spectrad/spectrum/sampled.h"

using namespace spectrad;

TEST_CASE("conductor Fresnel kernel: the scalar function's bits on every path and length", "[optics][simd]") {
  std::mt19937_64 g(1998);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  long long values = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    const std::size_t n = 1 + static_cast<std::size_t>(trial % 17);
    std::vector<double> eta(n), kappa(n), want(n);
    // Angles from normal to grazing (0 and 1 exactly too); indices from 0.05 to 5 (metals in
    // the visible: 0.1-3), extinction 0-10, and the index-1 medium (eta 1, kappa 0), whose
    // grazing limit is the kernel's R = 1 branch.
    const double c = trial % 50 == 0 ? 0.0 : trial % 50 == 1 ? 1.0 : u(g);
    for (std::size_t j = 0; j < n; ++j) {
      const bool unit = (trial + static_cast<int>(j)) % 23 == 0;
      eta[j] = unit ? 1.0 : 0.05 + 5.0 * u(g) * u(g);
      kappa[j] = unit ? 0.0 : (j % 5 == 0 ? 0.0 : 10.0 * u(g));
      want[j] = fresnel_conductor_reflectance(c, eta[j], kappa[j]);
    }
    for (simd::Isa isa : simd::supported_isas()) {
      INFO("path " << simd::to_string(isa) << ", " << n << " wavelengths, cos " << c);
      std::vector<double> out(n, -1.0);
      fresnel_kernels(isa).conductor_reflectance(c, eta.data(), kappa.data(), n, out.data());
      CHECK(std::memcmp(out.data(), want.data(), n * sizeof(double)) == 0);
      values += static_cast<long long>(n);
    }
  }
  CHECK(values >= 4000 * 9);
}

TEST_CASE("a BRDF's conductor Fresnel factor is the per-wavelength formula for gold", "[optics][simd][brdf]") {
  const auto [n_au, k_au] = metal("Au").index_spectra(WavelengthGrid::regular(380.0, 780.0, 5.0));
  const auto spec = brdf::FresnelSpec::conductor(n_au.with_extrapolation(Extrapolation::Clamp),
                                                 k_au.with_extrapolation(Extrapolation::Clamp), 1.33);
  for (int nw : {3, 4, 8, 16}) {
    SampledWavelengths l;
    for (int j = 0; j < nw; ++j) l.add(390.0 + 380.0 * j / nw, 1.0);
    for (double c : {0.0, 0.05, 0.5, 0.999, 1.0}) {
      const SampledSpectrum f = spec.eval(c, l);
      for (int j = 0; j < nw; ++j) {
        const double nm = l.nm(static_cast<std::size_t>(j));
        const double inv = 1.0 / 1.33;  // the relative index, as FresnelSpec::eval forms it
        CHECK(f[j] == fresnel_conductor_reflectance(c, n_au(nm) * inv, k_au(nm) * inv));
      }
    }
  }
}
