#pragma once
// Low-discrepancy sequences in 1D and 2D with randomisation (so that independent replicas
// give an error estimate): the hemispherical integrators' QMC (integrate/albedo.h) and the
// renderer's Sobol' sampler (numeric/sampler.h).
#include <cstdint>

#include <Eigen/Core>

namespace spectrad::numeric {

/// Sobol' points, dimensions 0 (van der Corput) and 1 (primitive polynomial x + 1,
/// direction numbers m_k = m_{k-1} xor (m_{k-1} << 1)), with Owen scrambling by the
/// hash-based nested uniform scramble of Burley 2020 ("Practical hash-based Owen
/// scrambling", JCGT 9(4)), index shuffled the same way. `seed` selects the scramble.
Eigen::Vector2d sobol_owen(std::uint32_t index, std::uint32_t seed);
/// Point `index` of the same two dimensions, Owen-scrambled by `seed` but not shuffled (the
/// renderer permutes its indices itself, numeric/sampler.h), and its first coordinate alone.
Eigen::Vector2d sobol_scrambled(std::uint32_t index, std::uint32_t seed);
double sobol_scrambled_1d(std::uint32_t index, std::uint32_t seed);
/// Element i of a pseudo-random permutation of [0, n) chosen by `seed`: a bijection of the
/// b-bit integers (2^b >= n; rounds of xor with the seed, multiplication by an odd number
/// and xor-shift, each invertible mod 2^b) applied until the value falls below n ("cycle
/// walking", Black & Rogaway 2002), as Kensler 2013 ("Correlated multi-jittered sampling",
/// Pixar TM 13-01) permutes strata. i < n.
std::uint32_t permutation_element(std::uint32_t i, std::uint32_t n, std::uint32_t seed);
/// A 32-bit integer mix (C. Wellons' "lowbias32", a bijection), for per-dimension seeds.
std::uint32_t mix32(std::uint32_t x);

/// Halton points in bases 2 and 3 with a Cranley-Patterson rotation (shift mod 1) by
/// `shift`.
Eigen::Vector2d halton_rotated(std::uint32_t index, const Eigen::Vector2d& shift);

std::uint32_t reverse_bits(std::uint32_t x);
double radical_inverse(std::uint32_t index, std::uint32_t base);

}  // namespace spectrad::numeric
