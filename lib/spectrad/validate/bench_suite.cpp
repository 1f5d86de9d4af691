#include "spectrad/validate/bench_suite.h"
#include "spectrad/numeric/constants.h"
#include "spectrad/spectrum/visible.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include "spectrad/brdf/brdf.h"
#include "spectrad/brdf/merl.h"
#include "spectrad/brdf/microfacet.h"
#include "spectrad/color/observer.h"
#include "spectrad/color/xyz_kernel.h"
#include "spectrad/error.h"
#include "spectrad/integrate/albedo.h"
#include "spectrad/numeric/quadrature.h"
#include "spectrad/numeric/random.h"
#include "spectrad/spectrum/analytic.h"
#include "spectrad/spectrum/catalog.h"
#include "spectrad/spectrum/integrate.h"

namespace spectrad::perf {

namespace {

using constants::kPi;
using Clock = std::chrono::steady_clock;

// Breakpoints on [lo, hi] graded geometrically towards `centre` (down to 1e-7 of the span).
std::vector<double> graded(double lo, double hi, double centre) {
  std::set<double> b{lo, hi};
  const double span = hi - lo;
  for (int k = 1; k <= 24; ++k) {
    const double h = span * std::ldexp(1.0, -k);
    for (double x : {centre - h, centre + h})
      if (x > lo && x < hi) b.insert(x);
  }
  if (centre > lo && centre < hi) b.insert(centre);
  return {b.begin(), b.end()};
}

// Product Gauss-Legendre with n nodes per panel over the graded panels.
double graded_rule(const std::function<double(double, double)>& g, double theta_o, int n) {
  const auto tb = graded(0.0, kPi / 2.0, theta_o), pb = graded(0.0, 2.0 * kPi, kPi);
  const auto& r = numeric::gauss_legendre(n);
  std::vector<std::pair<double, double>> tn, pn;  // (node, weight)
  for (std::size_t i = 0; i + 1 < tb.size(); ++i)
    for (int k = 0; k < n; ++k) {
      const double h = 0.5 * (tb[i + 1] - tb[i]);
      tn.emplace_back(tb[i] + h * (r.nodes[static_cast<std::size_t>(k)] + 1.0),
                      h * r.weights[static_cast<std::size_t>(k)]);
    }
  for (std::size_t i = 0; i + 1 < pb.size(); ++i)
    for (int k = 0; k < n; ++k) {
      const double h = 0.5 * (pb[i + 1] - pb[i]);
      pn.emplace_back(pb[i] + h * (r.nodes[static_cast<std::size_t>(k)] + 1.0),
                      h * r.weights[static_cast<std::size_t>(k)]);
    }
  numeric::CompensatedSum sum;
  for (const auto& [t, wt] : tn) {
    const double jac = std::sin(t) * wt;
    for (const auto& [p, wp] : pn) sum.add(g(t, p) * jac * wp);
  }
  return sum.value();
}

struct Timed {
  double seconds;
  integrators::Estimate e;
};

Timed time_albedo(const brdf::Brdf& f, const brdf::Vec3& wo, const integrators::Options& opt, double min_time) {
  const SampledWavelengths l = SampledWavelengths::single(550.0);
  const auto t0 = Clock::now();
  integrators::Estimate e = integrators::directional_albedo(f, wo, l, opt);
  double t = std::chrono::duration<double>(Clock::now() - t0).count();
  int reps = 1;
  if (t < min_time) {
    const int more = std::min(1000, static_cast<int>(std::ceil(min_time / std::max(t, 1e-9))));
    const auto t1 = Clock::now();
    for (int i = 0; i < more; ++i) e = integrators::directional_albedo(f, wo, l, opt);
    t = std::chrono::duration<double>(Clock::now() - t1).count();
    reps = more;
  }
  return {t / reps, e};
}

template <class F>
double time_call(F&& f, double min_time) {
  const auto t0 = Clock::now();
  f();
  double t = std::chrono::duration<double>(Clock::now() - t0).count();
  if (t >= min_time) return t;
  const int more = std::min(100000, static_cast<int>(std::ceil(min_time / std::max(t, 1e-9))));
  const auto t1 = Clock::now();
  for (int i = 0; i < more; ++i) f();
  return std::chrono::duration<double>(Clock::now() - t1).count() / more;
}

bool wanted(const std::vector<std::string>& filter, const std::string& name) {
  return filter.empty() || std::find(filter.begin(), filter.end(), name) != filter.end();
}

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

}  // namespace

std::vector<AlbedoCase> albedo_cases(bool subset) {
  std::vector<AlbedoCase> albedo;
  const std::vector<double> thetas = subset ? std::vector<double>{60.0} : std::vector<double>{0.0, 60.0, 85.0};
  albedo.reserve(10 * thetas.size() + 1);  // per angle: Lambert, 3 Phong, 2 x 3 microfacet; MERL
  for (double t : thetas) albedo.push_back({"lambert_t" + num(t), brdf::make_lambert(constant_spectrum(0.8)), t, 0.8});
  for (double n : subset ? std::vector<double>{100.0} : std::vector<double>{10.0, 100.0, 1e4})
    for (double t : thetas)
      albedo.push_back({"phong_n" + num(n) + "_t" + num(t),
                        brdf::make_phong_normalized(constant_spectrum(0.0), constant_spectrum(1.0), n), t,
                        t == 0.0 ? std::optional<double>(1.0) : std::nullopt});
  for (const auto dist : {brdf::Distribution::GGX, brdf::Distribution::Beckmann}) {
    const char* dn = dist == brdf::Distribution::GGX ? "ggx" : "beckmann";
    const std::vector<double> alphas =
        subset ? (dist == brdf::Distribution::GGX ? std::vector<double>{0.1, 0.01} : std::vector<double>{})
               : std::vector<double>{0.5, 0.1, 0.01};
    for (double a : alphas)
      for (double t : thetas) {
        brdf::MicrofacetParams p;
        p.distribution = dist;
        p.alpha_x = p.alpha_y = a;
        albedo.push_back({std::string(dn) + "_a" + num(a) + "_t" + num(t), brdf::make_microfacet(p), t, std::nullopt});
      }
  }
  return albedo;
}

double reference_albedo(const std::function<double(double, double)>& g, double theta_o, double* error) {
  const double a = graded_rule(g, theta_o, 24), b = graded_rule(g, theta_o, 12);
  if (error) *error = std::abs(a - b);
  return a;
}

BenchCaseInfo case_reference(const AlbedoCase& c) {
  const double to = c.theta_o_deg * constants::kDegree;
  const brdf::Vec3 wo(std::sin(to), 0.0, std::cos(to));
  BenchCaseInfo info{c.name, 0.0, 0.0, ""};
  if (c.closed_form) {
    info.reference = *c.closed_form;
    info.reference_source = "closed form";
    return info;
  }
  const SampledWavelengths l = SampledWavelengths::single(550.0);
  info.reference = reference_albedo(
      [&](double t, double p) {
        const brdf::Vec3 wi(std::sin(t) * std::cos(p), std::sin(t) * std::sin(p), std::cos(t));
        return c.f->eval(wi, wo, l)[0] * wi.z();
      },
      to, &info.reference_error);
  info.reference_source = "graded quadrature";
  const bool measured = c.name.rfind("merl", 0) == 0;  // piecewise constant: slower convergence
  if (!measured && info.reference_error > 1e-6 * std::abs(info.reference))
    throw Error("bench: the reference for " + c.name + " did not converge (" + num(info.reference_error) + ")");
  return info;
}

SuiteResult run_integral_suite(const SuiteOptions& o) {
  SuiteResult res;
  // ---- cases ---------------------------------------------------------------------------
  // --quick shrinks the default set; cases named explicitly come from the full set.
  const bool subset = o.quick && o.cases.empty();
  std::vector<AlbedoCase> albedo = albedo_cases(subset);
  std::string merl_path;
  if (!subset && wanted(o.cases, "merl_ggx_a0.2_t60")) {
    brdf::MicrofacetParams p;
    p.alpha_x = p.alpha_y = 0.2;
    merl_path =
        (std::filesystem::temp_directory_path() / ("spectrad-bench-" + std::to_string(o.seed) + ".binary")).string();
    brdf::write_merl(*brdf::make_microfacet(p), merl_path);
    albedo.push_back({"merl_ggx_a0.2_t60", brdf::make_merl(merl_path), 60.0, std::nullopt});
  }

  struct Method {
    integrators::Method m;
    std::string kind;
    std::vector<double> budgets;
  };
  const bool q = o.quick;
  const std::vector<Method> methods = {
      {integrators::Method::Gauss, "nodes", q ? std::vector<double>{8, 32, 64} : std::vector<double>{4, 8, 16, 32, 64}},
      {integrators::Method::Lobe, "nodes", q ? std::vector<double>{8, 32, 64} : std::vector<double>{4, 8, 16, 32, 64}},
      {integrators::Method::Peak, "nodes",
       q ? std::vector<double>{8, 32, 64} : std::vector<double>{8, 16, 24, 32, 48, 64}},
      {integrators::Method::Adaptive, "tolerance",
       q ? std::vector<double>{1e-3, 1e-6} : std::vector<double>{1e-2, 1e-4, 1e-6, 1e-8}},
      {integrators::Method::Nested, "tolerance",
       q ? std::vector<double>{1e-3, 1e-6} : std::vector<double>{1e-2, 1e-4, 1e-6, 1e-8}},
      {integrators::Method::McUniform, "samples",
       q ? std::vector<double>{256, 4096} : std::vector<double>{64, 256, 1024, 4096, 16384, 65536}},
      {integrators::Method::McCosine, "samples",
       q ? std::vector<double>{256, 4096} : std::vector<double>{64, 256, 1024, 4096, 16384, 65536}},
      {integrators::Method::McBrdf, "samples",
       q ? std::vector<double>{256, 4096} : std::vector<double>{64, 256, 1024, 4096, 16384, 65536}},
      {integrators::Method::Mis, "samples", q ? std::vector<double>{4096} : std::vector<double>{256, 4096, 65536}},
      {integrators::Method::QmcSobol, "samples",
       q ? std::vector<double>{256, 4096} : std::vector<double>{64, 256, 1024, 4096, 16384}},
      {integrators::Method::QmcHalton, "samples",
       q ? std::vector<double>{} : std::vector<double>{64, 256, 1024, 4096, 16384}},
  };
  {
    std::vector<std::string> known_cases{"merl_ggx_a0.2_t60", "xyz_smooth", "xyz_f11"};
    for (const auto& c : albedo) known_cases.push_back(c.name);
    std::vector<std::string> known_methods{"cie-sum", "trapezoid", "mc-uniform", "mc-stratified"};
    for (const auto& m : methods) known_methods.push_back(integrators::to_string(m.m));
    auto check = [](const std::vector<std::string>& asked, const std::vector<std::string>& known, const char* what) {
      for (const auto& a : asked)
        if (std::find(known.begin(), known.end(), a) == known.end()) {
          std::string list;
          for (const auto& k : known) {
            if (!list.empty()) list += ", ";
            list += k;
          }
          std::string msg = "unknown ";
          msg.append(what).append(" '").append(a).append("'; known: ").append(list);
          throw InputError({"bench", 0, what}, msg);
        }
    };
    check(o.cases, known_cases, "case");
    check(o.methods, known_methods, "method");
  }
  int total = 0, done = 0;
  for (const auto& c : albedo)
    if (wanted(o.cases, c.name))
      for (const auto& m : methods)
        if (wanted(o.methods, integrators::to_string(m.m))) total += static_cast<int>(m.budgets.size());

  for (const auto& c : albedo) {
    if (!wanted(o.cases, c.name)) continue;
    const double to = c.theta_o_deg * constants::kDegree;
    const brdf::Vec3 wo(std::sin(to), 0.0, std::cos(to));
    const BenchCaseInfo info = case_reference(c);
    res.cases.push_back(info);
    for (const auto& m : methods) {
      if (!wanted(o.methods, integrators::to_string(m.m))) continue;
      for (double b : m.budgets) {
        integrators::Options opt;
        opt.method = m.m;
        opt.seed = o.seed;
        opt.sampling_check = false;  // time the method alone; its own error estimate is reported
        if (m.kind == "nodes")
          opt.gauss_n = static_cast<int>(b);
        else if (m.kind == "samples")
          opt.samples = static_cast<int>(b);
        else
          opt.tolerance = b;
        const Timed t = time_albedo(*c.f, wo, opt, o.min_time_s);
        BenchRow r;
        r.case_name = c.name;
        r.method = integrators::to_string(m.m);
        r.budget = b;
        r.budget_kind = m.kind;
        r.time_s = t.seconds;
        r.value = t.e.value[0];
        r.reference = info.reference;
        r.error = std::abs(r.value - info.reference) / std::abs(info.reference);
        r.error_estimate = t.e.error.size() ? t.e.error[0] / std::abs(info.reference) : 0.0;
        r.evaluations = t.e.evaluations;
        res.rows.push_back(r);
        if (o.progress) o.progress(++done, total);
      }
    }
  }
  if (!merl_path.empty()) std::filesystem::remove(merl_path);

  // ---- spectrum -> XYZ (relative Y of TCS09 under D65 and F11) --------------------------
  const Observer& obs = observer(ObserverId::Cie1931_2);
  const Spectrum R = resolve_spectrum("TCS09");
  for (const auto& case_illum :
       std::vector<std::pair<std::string, std::string>>{{"xyz_smooth", "D65"}, {"xyz_f11", "F11"}}) {
    // Named copies, not structured bindings: lambdas below capture them (clang < 16).
    const std::string& cname = case_illum.first;
    const std::string& illum = case_illum.second;
    if (!wanted(o.cases, cname)) continue;
    const Spectrum S = resolve_spectrum(illum);
    // The CMF table's range; tables shorter than it are held at their ends (Extrapolation::Clamp,
    // CIE 15:2004 Sec. 7.2.2.1), as the library's colorimetry does.
    const double lo = kVisibleMinNm, hi = kVisibleMaxNm;
    const Spectrum* num_f[] = {&S, &R, &obs.y};
    const Spectrum* den_f[] = {&S, &obs.y};
    const double den = integrate_product(den_f, lo, hi);
    BenchCaseInfo info{cname, 100.0 * integrate_product(num_f, lo, hi) / den, 0.0, "exact integral"};
    {
      // Cross-check: a 0.01 nm trapezoid of the same product.
      numeric::CompensatedSum a, d;
      const int n = static_cast<int>(std::round((hi - lo) / 0.01));
      for (int i = 0; i <= n; ++i) {
        const double x = lo + (hi - lo) * i / n, w = (i == 0 || i == n) ? 0.5 : 1.0;
        a.add(w * S(x) * R(x) * obs.y(x));
        d.add(w * S(x) * obs.y(x));
      }
      info.reference_error = std::abs(100.0 * a.value() / d.value() - info.reference);
    }
    res.cases.push_back(info);
    auto add_row = [&](const std::string& method, const std::string& kind, double budget, double t, double v,
                       double est, long evals) {
      BenchRow r{
          cname, method, budget,        kind, t, std::abs(v - info.reference) / info.reference, est / info.reference,
          evals, v,      info.reference};
      res.rows.push_back(r);
    };
    // Summation / trapezoid on a regular grid through the precomputed weight matrix (the
    // grid's values are linear interpolations of the tables).
    for (const auto& [method, rule] : std::vector<std::pair<std::string, TristimulusWeights::Rule>>{
             {"cie-sum", TristimulusWeights::Rule::Cie15Sum}, {"trapezoid", TristimulusWeights::Rule::Trapezoid}})
      if (wanted(o.methods, method))
        for (double h : q ? std::vector<double>{10.0, 5.0, 1.0} : std::vector<double>{20.0, 10.0, 5.0, 2.0, 1.0, 0.5}) {
          const WavelengthGrid g = WavelengthGrid::regular(lo, hi, h);
          const TristimulusWeights W = TristimulusWeights::reflective(g, S, obs, rule);
          std::vector<double> v(g.size());
          for (std::size_t i = 0; i < g.size(); ++i) v[i] = R(g[i]);
          double Y = 0.0;
          const double t = time_call([&] { Y = W.apply(v).Y; }, o.min_time_s);
          // The method's own estimate: the difference to the same rule at twice the step.
          const WavelengthGrid g2 = WavelengthGrid::regular(lo, hi, 2.0 * h);
          const TristimulusWeights W2 = TristimulusWeights::reflective(g2, S, obs, rule);
          std::vector<double> v2(g2.size());
          for (std::size_t i = 0; i < g2.size(); ++i) v2[i] = R(g2[i]);
          add_row(method, "step_nm", h, t, Y, std::abs(Y - W2.apply(v2).Y), static_cast<long>(g.size()));
        }
    // Monte Carlo: uniform in lambda, and stratified with the visible-wavelength density
    // (the renderer's hero estimator), 8 replicas for the error.
    for (const std::string method : {"mc-uniform", "mc-stratified"}) {
      if (!wanted(o.methods, method)) continue;
      for (double nb : q ? std::vector<double>{64, 1024} : std::vector<double>{16, 64, 256, 1024, 4096, 16384}) {
        const int n = static_cast<int>(nb);
        numeric::Rng rng(o.seed);
        auto estimate = [&]() {
          numeric::CompensatedSum acc;
          const double u0 = rng.uniform();
          for (int i = 0; i < n; ++i) {
            const double u = method == "mc-uniform" ? rng.uniform() : std::fmod(u0 + static_cast<double>(i) / n, 1.0);
            const double x = lo + u * (hi - lo);
            acc.add(S(x) * R(x) * obs.y(x) * (hi - lo));
          }
          return 100.0 * acc.value() / n / den;
        };
        std::vector<double> reps(8);
        const double t = time_call([&] { reps[0] = estimate(); }, o.min_time_s);
        for (std::size_t k = 1; k < reps.size(); ++k) reps[k] = estimate();
        double m = 0.0, s2 = 0.0;
        for (double v : reps) m += v / 8.0;
        for (double v : reps) s2 += (v - m) * (v - m) / 7.0;
        // Error of one estimate: 3 standard deviations of the replicas.
        add_row(method, "samples", nb, t, reps[0], 3.0 * std::sqrt(s2), n);
      }
    }
  }
  return res;
}

std::vector<std::size_t> pareto_front(const std::vector<BenchRow>& rows) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    bool dominated = false;
    for (std::size_t j = 0; j < rows.size() && !dominated; ++j)
      if (j != i && rows[j].time_s <= rows[i].time_s && rows[j].error <= rows[i].error &&
          (rows[j].time_s < rows[i].time_s || rows[j].error < rows[i].error))
        dominated = true;
    if (!dominated) out.push_back(i);
  }
  return out;
}

std::string error_time_svg(const std::string& case_name, const std::vector<BenchRow>& rows) {
  const double W = 640, H = 420, ml = 70, mr = 150, mt = 30, mb = 50;
  double tmin = 1e300, tmax = 0, emin = 1e300, emax = 0;
  const double efloor = 1e-16;
  for (const auto& r : rows) {
    tmin = std::min(tmin, r.time_s);
    tmax = std::max(tmax, r.time_s);
    emin = std::min(emin, std::max(r.error, efloor));
    emax = std::max(emax, std::max(r.error, efloor));
  }
  if (rows.empty()) tmin = 1e-6, tmax = 1, emin = 1e-6, emax = 1;
  const double lt0 = std::floor(std::log10(tmin)), lt1 = std::max(lt0 + 1, std::ceil(std::log10(tmax)));
  const double le0 = std::floor(std::log10(emin)), le1 = std::max(le0 + 1, std::ceil(std::log10(emax)));
  auto X = [&](double t) { return ml + (std::log10(t) - lt0) / (lt1 - lt0) * (W - ml - mr); };
  auto Y = [&](double e) { return H - mb - (std::log10(std::max(e, efloor)) - le0) / (le1 - le0) * (H - mt - mb); };
  static const char* colours[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd",
                                  "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};
  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H
    << "\" font-family=\"sans-serif\" font-size=\"11\">\n";
  s << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  s << "<text x=\"" << ml << "\" y=\"18\" font-size=\"14\">" << case_name
    << ": relative error against time per call</text>\n";
  for (double k = lt0; k <= lt1; ++k)
    s << "<line x1=\"" << X(std::pow(10, k)) << "\" y1=\"" << mt << "\" x2=\"" << X(std::pow(10, k)) << "\" y2=\""
      << H - mb << "\" stroke=\"#ddd\"/><text x=\"" << X(std::pow(10, k)) - 12 << "\" y=\"" << H - mb + 16 << "\">1e"
      << k << "</text>\n";
  for (double k = le0; k <= le1; ++k)
    s << "<line x1=\"" << ml << "\" y1=\"" << Y(std::pow(10, k)) << "\" x2=\"" << W - mr << "\" y2=\""
      << Y(std::pow(10, k)) << "\" stroke=\"#ddd\"/><text x=\"" << ml - 40 << "\" y=\"" << Y(std::pow(10, k)) + 4
      << "\">1e" << k << "</text>\n";
  s << "<text x=\"" << (ml + W - mr) / 2 - 30 << "\" y=\"" << H - 12 << "\">time [s]</text>\n";
  s << "<text x=\"14\" y=\"" << (mt + H - mb) / 2 << "\" transform=\"rotate(-90 14 " << (mt + H - mb) / 2
    << ")\">relative error</text>\n";
  std::map<std::string, std::vector<const BenchRow*>> by;
  std::vector<std::string> order;
  for (const auto& r : rows) {
    if (!by.count(r.method)) order.push_back(r.method);
    by[r.method].push_back(&r);
  }
  int ci = 0;
  for (const auto& m : order) {
    const char* col = colours[ci % 10];
    s << "<polyline fill=\"none\" stroke=\"" << col << "\" stroke-width=\"1.5\" points=\"";
    for (const BenchRow* r : by[m]) s << X(r->time_s) << "," << Y(r->error) << " ";
    s << "\"/>\n";
    for (const BenchRow* r : by[m])
      s << "<circle cx=\"" << X(r->time_s) << "\" cy=\"" << Y(r->error) << "\" r=\"2.5\" fill=\"" << col << "\"/>\n";
    s << "<text x=\"" << W - mr + 10 << "\" y=\"" << mt + 14 * ci + 10 << "\" fill=\"" << col << "\">" << m
      << "</text>\n";
    ++ci;
  }
  for (std::size_t i : pareto_front(rows))
    s << "<circle cx=\"" << X(rows[i].time_s) << "\" cy=\"" << Y(rows[i].error)
      << "\" r=\"6\" fill=\"none\" stroke=\"black\"/>\n";
  s << "<text x=\"" << W - mr + 10 << "\" y=\"" << mt + 14 * ci + 16 << "\">&#9675; Pareto front</text>\n";
  s << "</svg>\n";
  return s.str();
}

}  // namespace spectrad::perf
