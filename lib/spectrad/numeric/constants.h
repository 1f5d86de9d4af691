#pragma once
// Physical constants, in one place.
//
// Exact SI values (SI Brochure, 9th edition, 2019; CODATA 2018 recommended values,
// E. Tiesinga et al., Rev. Mod. Phys. 93, 025010 (2021)). Since the 2019 SI redefinition
// h, c, k_B and K_cd are exact, so every derived value below is computed, not pasted.
namespace spectrad::constants {

inline constexpr double kPi = 3.14159265358979323846264338327950288;
/// One degree in radians, pi / 180.
inline constexpr double kDegree = kPi / 180.0;

/// Planck constant h [J s] (exact, SI 2019).
inline constexpr double kPlanck = 6.62607015e-34;
/// Speed of light in vacuum c [m/s] (exact).
inline constexpr double kSpeedOfLight = 299792458.0;
/// Boltzmann constant k_B [J/K] (exact).
inline constexpr double kBoltzmann = 1.380649e-23;
/// Elementary charge e [C] (exact): 1 eV = e J.
inline constexpr double kElementaryCharge = 1.602176634e-19;
/// Avogadro constant N_A [1/mol] (exact): a mole of photons (an einstein) is N_A photons.
inline constexpr double kAvogadro = 6.02214076e23;

/// First radiation constant for spectral radiance, c1L = 2 h c^2 [W m^2 sr^-1].
inline constexpr double kC1L = 2.0 * kPlanck * kSpeedOfLight * kSpeedOfLight;
/// Second radiation constant c2 = h c / k_B [m K] (= 1.438776877... e-2).
inline constexpr double kC2 = kPlanck * kSpeedOfLight / kBoltzmann;

/// Luminous efficacy of monochromatic radiation of frequency 540e12 Hz,
/// K_cd = 683 lm/W (exact, SI definition of the candela). spectrad uses K_m = 683 lm/W
/// with the CIE 1931 y-bar (= V(lambda)) as CIE 15:2004 Sec. 7.1 does; the CIE's
/// 683.002 lm/W at 555 nm (CIE 018:2019) differs by 3e-6 relative and is not used.
inline constexpr double kKm = 683.0;

/// c2 that CIE colorimetry uses for the Planckian radiator, illuminant A and
/// correlated colour temperature: 1.4388e-2 m K (ITS-90; CIE 15:2004 Sec. 3.1 and 9.5).
/// It differs from the exact h c / k_B by 1.6e-5 relative (0.05 K at 2856 K).
inline constexpr double kC2Cie = 1.4388e-2;

/// c2 in force when the CIE daylight illuminants were defined (1967): 1.4380e-2 m K.
/// Their nominal CCTs are on that scale: D65 = 6500 K * kC2Cie / kC2Daylight1967
/// = 6504 K today (CIE 15:2004 Sec. 3.1, note 2).
inline constexpr double kC2Daylight1967 = 1.4380e-2;

}  // namespace spectrad::constants
