"""Each input fix of issue 27, in Python: what the command line refused, Python now refuses with
the same reason; directions follow the one rule (finite, non-zero, normalised). Expected values
are closed forms written out here (Snell's law, Born & Wolf's Fresnel amplitudes, E = h c /
lambda with the SI's exact h and c)."""
import math

import numpy as np
import pytest

H, C = 6.62607015e-34, 299792458.0  # SI 2019, exact


def fresnel_R(n1, n2, cos_i):
    sin_t = n1 / n2 * math.sqrt(1 - cos_i ** 2)
    cos_t = math.sqrt(1 - sin_t ** 2)
    rs = (n1 * cos_i - n2 * cos_t) / (n1 * cos_i + n2 * cos_t)
    rp = (n2 * cos_i - n1 * cos_t) / (n2 * cos_i + n1 * cos_t)
    return 0.5 * (rs * rs + rp * rp)


def test_photon_energy_refuses_a_negative_or_nan_wavelength(sd):
    with pytest.raises(ValueError, match="wavelength_nm.*need > 0"):
        sd.photon_energy(-550.0)
    with pytest.raises(ValueError, match="not a finite number"):
        sd.photon_energy(float("nan"))
    assert sd.photon_energy(550.0) == pytest.approx(H * C / 550e-9, rel=1e-15)


def test_photons_of_a_power_at_one_wavelength(sd):
    assert sd.photons(633.0, 1e-3) == pytest.approx(1e-3 * 633e-9 / (H * C), rel=1e-15)
    with pytest.raises(ValueError, match="power_W"):
        sd.photons(633.0, -1.0)


def test_reflect_refuses_a_zero_normal_and_nan(sd):
    with pytest.raises(ValueError, match="normal.*non-zero"):
        sd.reflect([0.0, 1.0, 1.0], [0.0, 0.0, 0.0])
    with pytest.raises(ValueError, match="finite"):
        sd.reflect([float("nan"), 1.0, 1.0], [0.0, 0.0, 1.0])
    r = sd.reflect([0.0, 2.0, 2.0], [0.0, 0.0, 5.0])  # any lengths: normalised
    np.testing.assert_allclose(r, [0.0, -math.sqrt(0.5), math.sqrt(0.5)], rtol=0, atol=1e-15)


def test_refract_normalises_a_non_unit_direction(sd):
    cos_i = 0.7 / math.sqrt(0.85)
    for wi in ([0.6, 0.0, 0.7], [1.2, 0.0, 1.4]):
        d = sd.refract(wi, [0.0, 0.0, 1.0], 1.0, 1.5)
        assert float(d["R"]) == pytest.approx(fresnel_R(1.0, 1.5, cos_i), rel=1e-13)
        assert float(d["R"]) == pytest.approx(0.0462, abs=5e-5)
        sin_t = math.sqrt(1 - cos_i ** 2) / 1.5
        np.testing.assert_allclose(d["direction"], [-sin_t, 0.0, -math.sqrt(1 - sin_t ** 2)], atol=1e-15)


def test_refract_from_below_turns_the_normal(sd):
    d = sd.refract([0.6, 0.0, -0.7], [0.0, 0.0, 1.0], 1.0, 1.5)
    assert bool(d["normal_flipped"])
    assert float(d["R"]) == pytest.approx(fresnel_R(1.0, 1.5, 0.7 / math.sqrt(0.85)), rel=1e-13)
    with pytest.raises(ValueError, match="non-zero"):
        sd.refract([0.0, 0.0, 0.0], [0.0, 0.0, 1.0], 1.0, 1.5)
    with pytest.raises(ValueError, match="ior_in.*need > 0"):
        sd.refract([0.0, 0.0, 1.0], [0.0, 0.0, 1.0], -1.0, 1.5)


def test_fresnel_conductor_broadcasts_one_wavelength(sd):
    cos = np.array([1.0, 0.5, 0.1])
    one = sd.fresnel_conductor(cos, "Au", nm=550.0)["R"]
    each = sd.fresnel_conductor(cos, "Au", nm=np.full(3, 550.0))["R"]
    np.testing.assert_array_equal(one, each)


def test_a_metal_outside_its_fit_is_refused_with_the_range(sd):
    with pytest.raises(ValueError, match="248-6200 nm"):
        sd.optics_fresnel(material="Au", wavelength_nm=7000.0, angle_deg=0.0)
    # inside the fit, at 2000 nm: the model, not its 830 nm value (Born & Wolf Sec. 14.2)
    r = sd.optics_fresnel(material="Au", wavelength_nm=2000.0, angle_deg=0.0)
    n, k = r["ior"]
    assert r["R"] == pytest.approx(((n - 1) ** 2 + k ** 2) / ((n + 1) ** 2 + k ** 2), rel=1e-13)
    assert r["R"] > 0.975  # 0.962 at 830 nm


def test_jobs_refuse_unknown_keywords_and_wrong_types(sd):
    with pytest.raises(ValueError, match="not a parameter of optics refract"):
        sd.optics_refract(ior_in=1.0, ior_out=1.5, angle_deg=10.0, eta=1.5)
    with pytest.raises(ValueError, match="must be a number"):
        sd.optics_refract(ior_in=[1.0, 2.0], ior_out=1.5, angle_deg=10.0)
