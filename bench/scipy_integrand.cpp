// A C interface to the albedo cases of `spectrad bench` for bench/scipy_side_by_side.py, which
// integrates them with scipy's nested adaptive quadrature (scipy.integrate.nquad, QUADPACK)
// through a scipy.LowLevelCallable: the same BRDF code, called from C, so the comparison is of
// the quadrature algorithms at equal cost per evaluation, not of Python against C++.
//
// Handles are indices into the suite's analytic cases (validate/bench_suite.h). The integrand
// is f_r(wi, wo) cos(theta_i) at 550 nm over (mu, phi) = (cos theta_i, phi_i) in
// [0, 1] x [0, 2 pi), where d omega = d mu d phi, so its integral is the directional albedo.
#include <chrono>
#include <cmath>
#include <cstring>
#include <exception>
#include <vector>

#include "spectrad/integrate/albedo.h"
#include "spectrad/numeric/constants.h"
#include "spectrad/validate/bench_suite.h"

namespace {

using namespace spectrad;

struct Handle {
  perf::AlbedoCase c;
  brdf::Vec3 wo;
  SampledWavelengths l = SampledWavelengths::single(550.0);
  long evaluations = 0;
};

std::vector<Handle>& handles() {
  static std::vector<Handle> h = [] {
    std::vector<Handle> out;
    for (auto& c : perf::albedo_cases(false)) {
      const double to = c.theta_o_deg * spectrad::constants::kDegree;
      out.push_back({std::move(c), brdf::Vec3(std::sin(to), 0.0, std::cos(to))});
    }
    return out;
  }();
  return h;
}

}  // namespace

extern "C" {

/// The number of cases; names and viewing angles by index.
int sd_case_count() { return static_cast<int>(handles().size()); }
const char* sd_case_name(int i) { return handles().at(static_cast<std::size_t>(i)).c.name.c_str(); }

/// The case's handle, the user_data of sd_integrand.
void* sd_case_handle(int i) { return &handles().at(static_cast<std::size_t>(i)); }

/// The reference (closed form or the graded quadrature) and its own error; NaN on failure.
double sd_case_reference(int i, double* error) {
  try {
    const perf::BenchCaseInfo info = perf::case_reference(handles().at(static_cast<std::size_t>(i)).c);
    if (error) *error = info.reference_error;
    return info.reference;
  } catch (const std::exception&) {
    return std::nan("");
  }
}

/// scipy.LowLevelCallable signature double(int n, double* x, void* user_data). nquad passes
/// the inner variable first: x[0] = mu, x[1] = phi.
double sd_integrand(int n, double* x, void* user) {
  auto* h = static_cast<Handle*>(user);
  if (n < 2) return std::nan("");
  const double mu = x[0], phi = x[1], s = std::sqrt(std::max(0.0, 1.0 - mu * mu));
  ++h->evaluations;
  return h->c.f->eval(brdf::Vec3(s * std::cos(phi), s * std::sin(phi), mu), h->wo, h->l)[0] * mu;
}

long sd_evaluations(void* user) { return static_cast<Handle*>(user)->evaluations; }
void sd_reset_evaluations(void* user) { static_cast<Handle*>(user)->evaluations = 0; }

/// spectrad's own method on the case, timed here (repeated until min_time_s has passed, as
/// spectrad bench does, without the sampling cross-check): returns 0 and fills value, the
/// method's error estimate, evaluations and seconds per call, or -1 for an unknown method.
int sd_spectrad(int i, const char* method, double budget, double min_time_s, double* value, double* estimate,
                long* evaluations, double* seconds) {
  try {
    const Handle& h = handles().at(static_cast<std::size_t>(i));
    integrators::Options o;
    o.method = integrators::parse_method(method);
    o.sampling_check = false;
    if (o.method == integrators::Method::Adaptive || o.method == integrators::Method::Nested)
      o.tolerance = budget;
    else if (o.method == integrators::Method::Gauss || o.method == integrators::Method::Lobe ||
             o.method == integrators::Method::Peak)
      o.gauss_n = static_cast<int>(budget);
    else
      o.samples = static_cast<int>(budget);
    using Clock = std::chrono::steady_clock;
    integrators::Estimate e;
    int reps = 0;
    const auto t0 = Clock::now();
    double t = 0.0;
    do {
      e = integrators::directional_albedo(*h.c.f, h.wo, h.l, o);
      ++reps;
      t = std::chrono::duration<double>(Clock::now() - t0).count();
    } while (t < min_time_s && reps < 100000);
    *value = e.value[0];
    *estimate = e.error[0];
    *evaluations = e.evaluations;
    *seconds = t / reps;
    return 0;
  } catch (const std::exception&) {
    return -1;
  }
}

}  // extern "C"
