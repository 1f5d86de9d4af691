#pragma once
// `spectrad bench`: run time against error for the project's integrals.
//
// Cases (names are the contract, e.g. "ggx_a0.1_t60"):
//   lambert_t{0,60,85}                  directional albedo of Lambert (rho = 0.8; closed form)
//   phong_n{10,100,10000}_t{0,60,85}    normalised Phong (k_s = 1; closed form 1 at t0, else
//                                       the graded reference quadrature)
//   ggx_a{0.5,0.1,0.01}_t{0,60,85}      GGX (height-correlated Smith, no Fresnel)
//   beckmann_a{0.5,0.1,0.01}_t{...}     Beckmann
//   merl_ggx_a0.2_t60                   a MERL-format table written from GGX (piecewise constant)
//   xyz_smooth, xyz_f11                 Y of TCS09 under D65 and under F11 (CIE 1931), relative
// Reference for the albedo cases without a closed form: a product Gauss-Legendre rule on
// (theta_i, phi_i) with panels graded geometrically towards the mirror direction
// (theta_o, phi_o + pi) down to 1e-7 rad, 24 nodes per panel; its error is the difference
// to the same panels with 12 nodes, an upper bound for the 24-node rule (reported per case;
// typically < 1e-12, up to 1.5e-7 for the needle lobes; the suite refuses a reference whose
// estimate exceeds 1e-6 relative, and a row's error below its case's reference error is
// not resolved). Reference for the XYZ cases: the exact integral of the product of
// the piecewise-linear tables (spectrum/integrate), cross-checked by a 0.01 nm trapezoid.
//
// Each row: one method at one budget on one case: time per call [s] (best of repeats
// filling >= 20 ms), true relative error |v - ref| / |ref|, the method's own error estimate
// (relative), and the evaluations it used.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "spectrad/brdf/brdf.h"

namespace spectrad::perf {

struct BenchRow {
  std::string case_name, method;
  double budget = 0;  ///< nodes, samples, tolerance or step, per method (see `budget_kind`)
  std::string budget_kind;
  double time_s = 0, error = 0, error_estimate = 0;
  long evaluations = 0;
  double value = 0, reference = 0;
};

/// One directional-albedo case of the suite (the MERL case, which writes a file, is added by
/// run_integral_suite itself).
struct AlbedoCase {
  std::string name;
  brdf::BrdfPtr f;
  double theta_o_deg;
  std::optional<double> closed_form;
};

/// The suite's analytic albedo cases (header comment); `subset`: the --quick set.
std::vector<AlbedoCase> albedo_cases(bool subset);

struct BenchCaseInfo {
  std::string name;
  double reference = 0, reference_error = 0;
  std::string reference_source;  ///< "closed form", "graded quadrature", "exact integral"
};

struct SuiteOptions {
  bool quick = false;
  std::vector<std::string> cases;    ///< empty: all (of the quick or full set)
  std::vector<std::string> methods;  ///< empty: all
  std::uint64_t seed = 1;
  double min_time_s = 0.02;  ///< repeat each row until this much time has passed
  std::function<void(int, int)> progress;
};

struct SuiteResult {
  std::vector<BenchCaseInfo> cases;
  std::vector<BenchRow> rows;
};

SuiteResult run_integral_suite(const SuiteOptions& o);

/// A case's reference: its closed form, or reference_albedo at 550 nm (throws Error when that
/// has not converged to 1e-6 relative, except for a measured table).
BenchCaseInfo case_reference(const AlbedoCase& c);

/// The graded reference quadrature of a directional albedo (header comment); `error`
/// receives |I(24) - I(12)|.
double reference_albedo(const std::function<double(double theta_i, double phi_i)>& integrand_without_jacobian,
                        double theta_o, double* error = nullptr);

/// Indices of the rows of one case on the Pareto front of (time, error): no other row is
/// both faster and at least as accurate.
std::vector<std::size_t> pareto_front(const std::vector<BenchRow>& rows);

/// Log-log SVG plot of error against time for one case: one polyline per method, the
/// Pareto front circled.
std::string error_time_svg(const std::string& case_name, const std::vector<BenchRow>& rows);

}  // namespace spectrad::perf
