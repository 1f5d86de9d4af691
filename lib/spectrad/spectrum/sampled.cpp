#include "spectrad/spectrum/sampled.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <stdexcept>
#include <string>

#include "spectrad/error.h"

namespace spectrad {

SampledWavelengths SampledWavelengths::rgb() {
  SampledWavelengths s;
  s.rgb_ = true;
  return s;
}

SampledWavelengths SampledWavelengths::at(std::span<const double> nm) {
  SampledWavelengths s;
  s.nm_.assign(nm.begin(), nm.end());
  s.weight_.assign(nm.size(), 1.0);
  s.line_.assign(nm.size(), 0);
  s.id_ = fresh_identity();
  return s;
}

SampledWavelengths SampledWavelengths::at(std::initializer_list<double> nm) {
  return at(std::span<const double>(nm.begin(), nm.size()));
}

double SampledWavelengths::nm(std::size_t i) const {
  if (rgb_) throw std::logic_error("SampledWavelengths::nm: an RGB-model channel is not a wavelength");
  return nm_[i];
}

std::span<const double> SampledWavelengths::nm() const {
  if (rgb_) throw std::logic_error("SampledWavelengths::nm: an RGB-model channel set has no wavelengths");
  return nm_;
}

void SampledWavelengths::set_hero(std::size_t i) {
  if (i >= size()) throw std::logic_error("SampledWavelengths::set_hero: slot out of range");
  hero_ = i;
}

SampledSpectrum SampledWavelengths::terminate_secondary() {
  if (rgb_) throw std::logic_error("SampledWavelengths::terminate_secondary: the RGB model has no dispersion");
  const auto n = static_cast<Eigen::Index>(size());
  if (terminated_) return SampledSpectrum::Ones(n);
  terminated_ = true;
  SampledSpectrum keep = SampledSpectrum::Zero(n);
  keep[static_cast<Eigen::Index>(hero_)] = static_cast<double>(n);
  return keep;
}

void SampledWavelengths::clear() {
  rgb_ = false;
  nm_.clear();
  weight_.clear();
  line_.clear();
  lines_ = hero_ = 0;
  terminated_ = false;
  id_ = fresh_identity();
}

void SampledWavelengths::assign(std::span<const double> nm, std::span<const double> weight_nm) {
  if (nm.size() != weight_nm.size()) throw std::logic_error("SampledWavelengths::assign: sizes differ");
  rgb_ = false;
  nm_.assign(nm.begin(), nm.end());
  weight_.assign(weight_nm.begin(), weight_nm.end());
  line_.assign(nm.size(), 0);
  lines_ = hero_ = 0;
  terminated_ = false;
  id_ = fresh_identity();
}

void SampledWavelengths::add(double nm, double weight_nm, bool line) {
  if (rgb_) throw std::logic_error("SampledWavelengths::add: an RGB-model set holds its three channels only");
  nm_.push_back(nm);
  weight_.push_back(weight_nm);
  line_.push_back(line ? 1 : 0);
  if (line) ++lines_;
  id_ = fresh_identity();
}

void SampledWavelengths::check_size(const char* what) const {
  if (empty() || size() > static_cast<std::size_t>(kMaxWavelengths))
    throw InputError({what, 0, "wavelengths"}, std::to_string(size()) + " wavelengths; 1 to " +
                                                   std::to_string(kMaxWavelengths) + " are supported");
}

namespace {

std::atomic<std::uint64_t> g_identity_blocks{0};
std::atomic<bool> g_memo_on{true};

// Direct-mapped by the content key's low bits: content keys are handed out consecutively
// while a scene loads, so up to kMemoEntries parameters and emissions each keep their own
// entry, however many of them a path meets (a round robin of 8 would evict a scene's lights
// once its paths met more than 8 spectra; the default scene's do not). An entry holds at most
// kMemoSlots values: larger sets are not memoised. 32 (not 16): at 24 and 32 wavelengths the
// memo saves 3.4 % and 4.4 % of the default scene's spectral render (docs/performance.md).
constexpr std::size_t kMemoEntries = 64;
constexpr Eigen::Index kMemoSlots = 32;
struct MemoEntry {
  std::uint64_t key = 0, id = 0;
  Eigen::Index n = 0;
  std::array<double, kMemoSlots> v{};
};
struct Memo {
  std::array<MemoEntry, kMemoEntries> entries;
};
Memo& memo() {
  thread_local Memo m;
  return m;
}
MemoEntry& entry(std::uint64_t key) { return memo().entries[key % kMemoEntries]; }

}  // namespace

std::uint64_t fresh_identity() {
  constexpr std::uint64_t kBlock = std::uint64_t{1} << 20;
  thread_local std::uint64_t next = 0, end = 0;
  if (next == end) {
    next = (g_identity_blocks.fetch_add(1) + 1) * kBlock;
    end = next + kBlock;
  }
  return next++;
}

bool memo_find(std::uint64_t key, const SampledWavelengths& l, SampledSpectrum& out) {
  const std::uint64_t id = l.id();
  if (id == 0 || !g_memo_on.load(std::memory_order_relaxed)) return false;
  const MemoEntry& e = entry(key);
  if (e.id != id || e.key != key) return false;
  out.resize(e.n);
  std::copy_n(e.v.begin(), e.n, out.data());
  return true;
}

void memo_store(std::uint64_t key, const SampledWavelengths& l, const SampledSpectrum& v) {
  const std::uint64_t id = l.id();
  if (id == 0 || v.size() > kMemoSlots) return;
  MemoEntry& e = entry(key);
  e.key = key;
  e.id = id;
  e.n = v.size();
  std::copy_n(v.data(), v.size(), e.v.begin());
}

void set_spectral_memo(bool on) { g_memo_on.store(on); }

AbiLayout abi_layout() { return abi_layout_here(); }

}  // namespace spectrad
