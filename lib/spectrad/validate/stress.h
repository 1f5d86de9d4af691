#pragma once
// The numerical stability sweep behind `spectrad stress` (issue 7).
//
// Each family drives one part of the library to its edges -- grazing and slightly negative
// cosines, denormals, sample values 0 and 1 - 2^-53, mirror-sharp lobes (Phong exponents to
// 1e6, microfacet alpha to 1e-5 and exactly 0), indices of refraction from 1 + 1e-9 to 10,
// the total-internal-reflection boundary +- 1e-12, wavelengths at and outside the tables'
// ranges, radiance from 1e-30 to 1e30 -- and checks every result against properties that do
// not come from the code under test: finiteness, ranges ([0, 1] for reflectances), unit
// length, closed forms (normal-incidence Fresnel, Lambert and normalised-Phong albedos),
// reciprocity (BRDFs and Stokes' relation for Fresnel), linearity of colour integrals,
// round trips, and an integrator's error estimate covering a closed-form reference.
//
// A case fails when it produces a NaN or an infinity (unless the input was NaN), leaves its
// documented range, or misses its reference by more than the family's stated tolerance. An
// energy violation the model documents (the lecture's Phong, brdf flags) is counted but is
// not a failure; a thrown spectrad::Error for input outside a routine's domain is a clear
// error, not a failure.
#include <cstdint>
#include <string>
#include <vector>

namespace spectrad::stress {

struct Family {
  std::string name;
  long cases = 0;
  long failures = 0;
  long nan = 0, inf = 0;
  long energy_violations = 0;             ///< beyond the model's documented ones (failures)
  long documented_energy_violations = 0;  ///< models that do not claim energy conservation
  long reciprocity_errors = 0;
  long integrator_failures = 0;       ///< error estimate not covering the reference
  long clear_errors = 0;              ///< out-of-domain input refused with a spectrad::Error
  double worst_rel_error = 0.0;       ///< against the family's references
  std::string tolerance;              ///< what "failure" means for the references
  std::vector<std::string> examples;  ///< the first few failures, for the report
};

struct Report {
  long cases = 0, failures = 0, nan = 0, inf = 0;
  std::vector<Family> families;
  double seconds = 0.0;
};

struct Options {
  bool quick = true;              ///< the CI sweep (>= 1e4 cases, seconds); false: the full grids
  std::string family;             ///< run only families whose name starts with this ("" = all)
  std::uint64_t seed = 20261214;  ///< for the random direction pairs (reported)
};

/// The family names (for --family and the documentation).
std::vector<std::string> family_names();

/// Runs the sweep. Throws InputError for an unknown family prefix.
Report run(const Options& o);

}  // namespace spectrad::stress
