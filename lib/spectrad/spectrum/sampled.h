#pragma once
// The wavelengths one path or one BRDF call is evaluated at, and the values there.
//
// SampledWavelengths holds either
//   - real wavelengths [nm] (the spectral and bands colour models, or any evaluation at
//     chosen wavelengths), or
//   - the RGB model's three channels R, G, B of the working space (docs/conventions.md,
//     "The RGB model"): not wavelengths, and nothing can read them as such: nm() of an RGB
//     set throws std::logic_error.
// A material parameter (spectrum/param.h) is evaluated for either kind through one call.
// The model of the idea is pbrt-v4's SampledWavelengths / SampledSpectrum
// (src/pbrt/util/spectrum.h); the RGB kind is spectrad's own, because its RGB-vs-spectral
// comparison runs both colour models through the same transport code.
//
// Every slot carries an estimator weight w_j [nm], so that an integral over wavelength of
// the quantity the path measures is  integral g(lambda) f(lambda) d lambda  ~=  sum_j w_j g_j f_j:
//   hero sampling (Wilkie et al. 2014)  w_j = 1 / (N p(lambda_j)), p the density [1/nm] the
//                                       j-th of N sampled wavelengths was drawn from;
//   fixed bands                         w_j = the band's width [nm];
//   an emission line                    w_j = 1 [nm]: the slot's emission is the line's
//                                       integral over wavelength already (the Dirac's weight);
//   plain evaluation (at(...))          w_j = 1 (no integral is formed);
//   RGB channels                        w_j = 1 (the channels are the result).
// terminate_secondary() keeps only the hero slot from here on (pbrt-v4's TerminateSecondary):
// it returns the factor the path's throughput is multiplied by, 0 for the other slots and the
// number of slots for the hero, which keeps the estimator unbiased when the hero is chosen
// uniformly among the slots (set_hero). Unlike pbrt-v4, which divides the secondaries' pdf and
// so also discards what they collected before the dispersive vertex, the weights stay: light
// gathered earlier on the path still counts at every wavelength (lower variance, same mean).
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <span>
#include <vector>

#include <Eigen/Core>

namespace spectrad {

/// The most slots one set holds. SampledSpectrum keeps its storage inline (a dynamic size
/// with this fixed capacity), so evaluating a BRDF or a parameter per path vertex allocates
/// nothing on the heap; every entry point that builds a set from input checks its size.
inline constexpr int kMaxWavelengths = 1024;

/// SampledSpectrum at the slots of a SampledWavelengths set (per wavelength or per RGB channel).
using SampledSpectrum = Eigen::Array<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxWavelengths, 1>;

/// The layout of the public Eigen-backed types as the library was compiled: a consumer built
/// with other instruction-set flags must see the same (Eigen's static alignment follows the
/// widest SIMD enabled: 16 bytes for SSE2, 32 for AVX, 64 for AVX-512). A SPECTRAD_NATIVE
/// build therefore fixes EIGEN_MAX_STATIC_ALIGN_BYTES=16 in its public interface (CMake
/// package and spectrad.pc), keeping the wide instructions inside the library; tests/consumer
/// compares this with its own layout.
struct AbiLayout {
  std::size_t sampled_spectrum_size = 0, sampled_spectrum_align = 0;
};
AbiLayout abi_layout();
inline AbiLayout abi_layout_here() { return {sizeof(SampledSpectrum), alignof(SampledSpectrum)}; }

class SampledWavelengths {
 public:
  /// An empty set of wavelengths (add() fills it).
  SampledWavelengths() = default;
  /// The RGB model's three channels (weights 1, hero 0).
  static SampledWavelengths rgb();
  /// Plain evaluation at these wavelengths [nm] (weights 1, hero 0).
  static SampledWavelengths at(std::span<const double> nm);
  static SampledWavelengths at(std::initializer_list<double> nm);
  static SampledWavelengths single(double nm) { return at({nm}); }

  bool is_rgb() const noexcept { return rgb_; }
  std::size_t size() const noexcept { return rgb_ ? 3 : nm_.size(); }
  bool empty() const noexcept { return size() == 0; }

  /// Wavelength of slot i [nm]. std::logic_error for an RGB set: a channel is not a wavelength.
  double nm(std::size_t i) const;
  /// All wavelengths [nm] (std::logic_error for an RGB set).
  std::span<const double> nm() const;
  /// Estimator weight of slot i [nm] (header comment).
  double weight(std::size_t i) const { return rgb_ ? 1.0 : weight_[i]; }
  /// True for a slot that holds an emission line (its emission is an integral, not a density).
  bool is_line(std::size_t i) const { return !rgb_ && line_[i] != 0; }
  bool has_lines() const noexcept { return lines_ > 0; }

  /// The slot whose wavelength decides a wavelength-dependent direction (a dispersive
  /// refraction). 0 unless set_hero() chose another.
  std::size_t hero() const noexcept { return hero_; }
  void set_hero(std::size_t i);
  /// Keeps only the hero slot from here on: returns the per-slot factor the caller multiplies
  /// its throughput by (size() for the hero, 0 for the others; header comment). A second
  /// call changes nothing (all factors 1). std::logic_error for an RGB set (the RGB model
  /// has no dispersion).
  SampledSpectrum terminate_secondary();
  bool secondary_terminated() const noexcept { return terminated_; }

  // Building a wavelength set (the renderer's samplers reuse one per thread).
  void clear();
  /// Appends a wavelength slot with its estimator weight [nm]; `line` marks an emission line.
  void add(double nm, double weight_nm, bool line = false);
  /// clear() and then the sampled (non-line) slots nm[i] with weights weight_nm[i] at once, one
  /// new identity for them (the renderer's per-sample draw).
  void assign(std::span<const double> nm, std::span<const double> weight_nm);

  /// std::invalid_argument naming `what` unless 1 <= size() <= kMaxWavelengths.
  void check_size(const char* what) const;

  /// An identity of the wavelengths and line flags: new after every add() and clear(), kept by
  /// copies (equal ids, equal wavelengths); 0 for an RGB set (memo_find).
  std::uint64_t id() const noexcept { return rgb_ ? 0 : id_; }

 private:
  bool rgb_ = false;
  std::vector<double> nm_, weight_;
  std::vector<unsigned char> line_;
  std::size_t lines_ = 0, hero_ = 0;
  bool terminated_ = false;
  std::uint64_t id_ = 0;
};

/// A number never handed out before in this process (from 1 on; thread-safe, one atomic per
/// thread and 2^20 numbers).
std::uint64_t fresh_identity();

/// A per-thread memo of values at a wavelength set: a material parameter or an emission
/// spectrum is then evaluated once per camera sample's wavelengths rather than at every use
/// (each light's next-event estimate, each BRDF evaluation and sample at every vertex
/// evaluate the same spectra at the same wavelengths). `key` names the immutable content
/// (a fresh_identity() the object takes when constructed, which copies keep). memo_find sets
/// `out` to the stored values of (key, l.id()) and returns true, or returns false; memo_store
/// keeps one set's values per key (direct-mapped, 64 entries per thread; sets of up to 16
/// slots). Disabled (find always misses) by set_spectral_memo(false), for benchmarks.
bool memo_find(std::uint64_t key, const SampledWavelengths& l, SampledSpectrum& out);
void memo_store(std::uint64_t key, const SampledWavelengths& l, const SampledSpectrum& v);
void set_spectral_memo(bool on);

}  // namespace spectrad
