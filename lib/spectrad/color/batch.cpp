#include "spectrad/color/batch.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "spectrad/color/detail/color_kernels.h"
#include "spectrad/error.h"
#include "spectrad/numeric/parallel.h"

namespace spectrad {
namespace {

/// Rows per chunk of a threaded batch (a chunk of 471-value spectra is about 2 MB).
constexpr std::size_t kGrainRows = 512;

Spectrum representative(const WavelengthGrid& grid, Extrapolation e) {
  if (grid.size() < 2)
    throw InputError({"nm", 0, "nm"}, "needs at least 2 wavelengths (a spectrum is piecewise linear between them)");
  return {grid, std::vector<double>(grid.size(), 1.0), e, {"values", "", "1", "array"}};
}

std::string row_text(std::size_t r) { return "row " + std::to_string(r); }

/// Pairs per chunk of a threaded colour-difference or coordinate batch.
constexpr std::size_t kGrainPairs = 4096;

}  // namespace

GridTristimulus::GridTristimulus(const WavelengthGrid& grid, const TristimulusWeights& w, Extrapolation e,
                                 std::pair<double, double> range)
    : grid_(grid), W_(3, static_cast<Eigen::Index>(grid.size())), method_(w.method()), range_(range) {
  W_.setZero();
  const auto nodes = w.nodes();
  const auto& M = w.matrix();
  const std::size_t last = grid.size() - 1;
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    const double nm = nodes[k];
    std::size_t i = 0;
    double t = 0.0;
    if (nm <= grid.front() || nm >= grid.back()) {
      const bool inside = nm == grid.front() || nm == grid.back();
      if (!inside && e == Extrapolation::Zero) continue;
      // Clamp (Error never has nodes outside: its range is within the grid).
      i = nm <= grid.front() ? 0 : last - 1;
      t = nm <= grid.front() ? 0.0 : 1.0;
    } else {
      i = grid.segment(nm);
      t = (nm - grid[i]) / (grid[i + 1] - grid[i]);
    }
    const auto ii = static_cast<Eigen::Index>(i);
    const auto kk = static_cast<Eigen::Index>(k);
    W_.col(ii) += (1.0 - t) * M.col(kk);
    W_.col(ii + 1) += t * M.col(kk);
  }
  white_ = w.white();
}

GridTristimulus GridTristimulus::emissive(const WavelengthGrid& grid, const Observer& obs, TristimulusMethod method,
                                          Extrapolation extrapolation, bool bandpass) {
  if (method == TristimulusMethod::AstmE308)
    return {grid,
            TristimulusWeights::astm_e308(nullptr, grid, obs, bandpass),
            Extrapolation::Clamp,
            {obs.min_nm(), obs.max_nm()}};
  const Spectrum rep = representative(grid, extrapolation);
  const auto range = tristimulus_range({&rep}, obs);
  return {grid, TristimulusWeights::emission({&rep}, obs, method), extrapolation, range};
}

GridTristimulus GridTristimulus::reflective(const WavelengthGrid& grid, const Spectrum& illuminant, const Observer& obs,
                                            TristimulusMethod method, Extrapolation extrapolation, bool bandpass) {
  if (method == TristimulusMethod::AstmE308)
    return {grid,
            TristimulusWeights::astm_e308(&illuminant, grid, obs, bandpass),
            Extrapolation::Clamp,
            {obs.min_nm(), obs.max_nm()}};
  const Spectrum rep = representative(grid, extrapolation);
  const auto range = tristimulus_range({&rep, &illuminant}, obs);
  return {grid, TristimulusWeights::reflectance(illuminant, {&rep}, obs, method), extrapolation, range};
}

void GridTristimulus::apply(const double* values, std::size_t rows, std::size_t row_stride, double* out, bool relative,
                            int threads) const {
  const auto L = static_cast<Eigen::Index>(size());
  if (rows > 0 && row_stride < size())
    throw std::invalid_argument("GridTristimulus::apply: row stride below the grid's size");
  // The three dot products of a spectrum with W's rows in one pass over its values
  // (color/detail/color_kernels.h dot3: Eigen's GEMV walks the values three times, at 2.0e6
  // spectra/s on one core for 471 values against 3.2e6 for one pass: docs/performance.md).
  const auto dot3 = color_kernels().dot3;
  const double* w = W_.data();
  const std::size_t grain = std::max<std::size_t>(kGrainRows * 471 / std::max<std::size_t>(size(), 1), 16);
  numeric::parallel_for(
      rows, grain,
      [&](std::size_t b, std::size_t e) {
        for (std::size_t r = b; r < e; ++r) {
          const double* row = values + r * row_stride;
          Eigen::Map<Eigen::Vector3d> o(out + 3 * r);
          dot3(w, size(), row, o.data());
          // A NaN or Inf anywhere in the row reaches the sum (x 0 gives NaN too): one test
          // of the result finds it; the slow path names the first offending column.
          if (!std::isfinite(o[0] + o[1] + o[2])) {
            for (Eigen::Index c = 0; c < L; ++c)
              if (!std::isfinite(row[c]))
                throw InputError({"values", 0, row_text(r) + ", column " + std::to_string(c)},
                                 "is not finite (" + std::to_string(row[c]) + ")");
            throw InputError({"values", 0, row_text(r)}, "its tristimulus values overflow");
          }
          if (relative) {
            if (!(o[1] > 0.0)) throw InputError({"values", 0, row_text(r)}, "emission has no luminance (Y <= 0)");
            o *= 100.0 / o[1];
            o[1] = 100.0;
          }
        }
      },
      threads);
}

XYZ GridTristimulus::apply(std::span<const double> values) const {
  if (values.size() != size()) throw std::invalid_argument("GridTristimulus::apply: values do not match the grid");
  double o[3];
  apply(values.data(), 1, values.size(), o, false, 1);
  return {o[0], o[1], o[2]};
}

const Vocabulary<DeltaEFormula>& delta_e_formula_names() {
  static constexpr Entry<DeltaEFormula> kTerms[] = {
      {DeltaEFormula::Ciede2000, {"2000", "CIEDE2000 (CIE 142-2001; Sharma, Wu & Dalal 2005)", "ciede2000"}},
      {DeltaEFormula::Cie94, {"94", "CIE 1994 (CIE 116-1995); the first colour is the reference", "cie94"}},
      {DeltaEFormula::Cie76, {"76", "CIE 1976: the Euclidean distance in CIELAB (CIE 15:2004 eq. 8.12)", "cie76"}},
  };
  static constexpr Vocabulary<DeltaEFormula> kVocabulary("delta-e-formula", "a colour-difference formula",
                                                         "colour differences of CIELAB pairs", kTerms);
  return kVocabulary;
}

DeltaEFormula parse_delta_e_formula(std::string_view name, const std::string& field) {
  return delta_e_formula_names().parse(name, "colour difference", field);
}

const char* to_string(DeltaEFormula f) { return delta_e_formula_names().name_of(f); }

void delta_e_batch(const double* lab1, std::size_t stride1, const double* lab2, std::size_t stride2, std::size_t n,
                   double* out, const DeltaEBatchOptions& o) {
  if (o.formula == DeltaEFormula::Ciede2000) {
    const auto kernel = color_kernels().delta_e_2000;
    const double k[3] = {o.ciede2000.kL, o.ciede2000.kC, o.ciede2000.kH};
    numeric::parallel_for(
        n, kGrainPairs,
        [&](std::size_t b, std::size_t e) {
          const std::size_t bad = kernel(lab1 + b * stride1, stride1, lab2 + b * stride2, stride2, e - b, out + b, k);
          if (bad != e - b) throw InputError({"lab", 0, row_text(b + bad)}, "holds a value that is not finite");
        },
        o.threads);
    return;
  }
  numeric::parallel_for(
      n, kGrainPairs,
      [&](std::size_t b, std::size_t e) {
        for (std::size_t i = b; i < e; ++i) {
          const double* p = lab1 + i * stride1;
          const double* q = lab2 + i * stride2;
          const Lab a{p[0], p[1], p[2]}, c{q[0], q[1], q[2]};
          if (!std::isfinite(a.L + a.a + a.b + c.L + c.a + c.b))
            throw InputError({"lab", 0, row_text(i)}, "holds a value that is not finite");
          out[i] = o.formula == DeltaEFormula::Cie76 ? delta_e_76(a, c) : delta_e_94(a, c, o.cie94);
        }
      },
      o.threads);
}

void lab_batch(const double* xyz, std::size_t n, const XYZ& white, double* out, int threads) {
  const auto kernel = color_kernels().lab;
  const double w[3] = {white.X, white.Y, white.Z};
  numeric::parallel_for(
      n, kGrainPairs, [&](std::size_t b, std::size_t e) { kernel(xyz + 3 * b, e - b, w, out + 3 * b); }, threads);
}

void luv_batch(const double* xyz, std::size_t n, const XYZ& white, double* out, int threads) {
  const auto kernel = color_kernels().luv;
  const double w[3] = {white.X, white.Y, white.Z};
  numeric::parallel_for(
      n, kGrainPairs, [&](std::size_t b, std::size_t e) { kernel(xyz + 3 * b, e - b, w, out + 3 * b); }, threads);
}

}  // namespace spectrad
