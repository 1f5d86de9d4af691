"""Radiometry and optics through the bindings, against closed forms and physical constants."""
import math

import numpy as np
import pytest

H, C, KB = 6.62607015e-34, 299792458.0, 1.380649e-23  # exact SI (SI Brochure, 9th ed., 2019)


def test_solid_angles_closed_forms(sd):
    a = np.array([0.1, 0.5, 1.0, math.pi / 2])
    assert sd.solid_angle_cone(a) == pytest.approx(2 * math.pi * (1 - np.cos(a)), rel=1e-14)
    d = np.array([1.5, 2.0, 10.0])
    pts = np.stack([np.zeros(3), np.zeros(3), d], -1)
    R = 1.0
    assert sd.solid_angle_sphere([0, 0, 0], R, pts) == pytest.approx(2 * math.pi * (1 - np.sqrt(1 - (R / d) ** 2)),
                                                                     rel=1e-12)
    # On the axis of a disk: 2 pi (1 - h / sqrt(h^2 + R^2)).
    h = np.array([0.5, 1.0, 3.0])
    on_axis = np.stack([np.zeros(3), np.zeros(3), h], -1)
    assert sd.solid_angle_disk([0, 0, 0], [0, 0, 1], 1.0, on_axis) == pytest.approx(
        2 * math.pi * (1 - h / np.sqrt(h**2 + 1)), rel=1e-12)
    # A unit square seen from its centre's normal at height 1/2: one sixth of the sphere (a cube face).
    sq = np.array([[-0.5, -0.5, 0], [0.5, -0.5, 0], [0.5, 0.5, 0], [-0.5, 0.5, 0]])
    assert sd.solid_angle_polygon(sq, [[0, 0, 0.5]])[0] == pytest.approx(4 * math.pi / 6, rel=1e-13)


def test_irradiance_closed_forms(sd):
    # Point source: I cos / r^2.
    p = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, 0.0]])
    E = sd.irradiance_point(10.0, [0, 0, 2], p, [0, 0, 1])
    r2 = np.array([5.0, 4.0])
    assert E == pytest.approx(10.0 * (2 / np.sqrt(r2)) / r2, rel=1e-13)
    # A disk of radiance L on its axis: pi L R^2 / (R^2 + h^2) (e.g. McCluney Sec. 2.8).
    L, R, h = 3.0, 0.5, 2.0
    Ed = sd.irradiance_disk(L, [0, 0, h], [0, 0, -1], R, [[0, 0, 0]], [0, 0, 1])[0]
    assert Ed == pytest.approx(math.pi * L * R**2 / (R**2 + h**2), rel=1e-12)
    # A sphere overhead: pi L (R/d)^2.
    Es = sd.irradiance_sphere(L, [0, 0, 5], 1.0, [[0, 0, 0]], [0, 0, 1])[0]
    assert Es == pytest.approx(math.pi * L / 25.0, rel=1e-12)


def test_flux_between_coaxial_disks_is_howell_c41(sd):
    r1, r2, h = 0.7, 1.2, 0.9
    R1, R2 = r1 / h, r2 / h
    X = 1 + (1 + R2**2) / R1**2
    F = 0.5 * (X - math.sqrt(X**2 - 4 * (R2 / R1) ** 2))  # Howell C-41
    src = {"kind": "disk", "position": [0, 0, h], "normal": [0, 0, -1], "radius": r1}
    det = {"kind": "disk", "radius": r2}
    for method in ("auto", "irradiance-quadrature", "double-quadrature"):  # the last was CLI-only
        r = sd.flux(src, det, method=method)
        assert r["G"] == pytest.approx(math.pi * math.pi * r1**2 * F, rel=1e-9), method
        assert abs(r["G"] - math.pi * math.pi * r1**2 * F) <= max(r["error"], 1e-12)
    assert sd.flux(src, det)["method"] == "closed-form"
    with pytest.raises(ValueError, match="kind"):
        sd.flux({"kind": "laser"}, det)
    with pytest.raises(ValueError, match="unknown key"):
        sd.flux(src, {"kind": "disk", "radius": 1, "colour": 3})


def test_photons_and_blackbody_constants(sd):
    nm = np.array([400.0, 555.0, 700.0])
    assert sd.photon_energy(nm) == pytest.approx(H * C / (nm * 1e-9), rel=1e-14)
    sigma = 2 * math.pi**5 * KB**4 / (15 * H**3 * C**2)
    T = np.array([300.0, 3000.0, 5778.0])
    assert sd.blackbody_exitance(T) == pytest.approx(sigma * T**4, rel=1e-12)
    # CODATA 2018 Wien displacement constant b = 2.897771955e-3 m K.
    assert sd.blackbody_peak_nm(T) == pytest.approx(2.897771955e-3 / T * 1e9, rel=1e-9)
    # A flat 1 W m^-2 nm^-1 over 500-600 nm: N = integral lambda / (h c) d lambda.
    flat = sd.Spectrum([500.0, 600.0], [1.0, 1.0])
    want = (0.5 * (600e-9**2 - 500e-9**2)) / (H * C) * 1e9
    assert sd.photons(flat, 500.0, 600.0) == pytest.approx(want, rel=1e-12)


def test_reflect_and_refract_follow_the_laws(sd):
    rng = np.random.default_rng(4)
    v = rng.normal(size=(100, 3))
    v[:, 2] = np.abs(v[:, 2])
    v /= np.linalg.norm(v, axis=1, keepdims=True)
    n = np.array([0.0, 0.0, 1.0])
    R = sd.reflect(v, n)
    assert R == pytest.approx(2 * (v @ n)[:, None] * n - v, abs=1e-15)
    t = sd.refract(v, n, 1.0, 1.5)
    d = t["direction"]
    assert not t["total_internal_reflection"].any()
    # Snell: eta_i sin(theta_i) = eta_t sin(theta_t); the transmitted ray goes below.
    sin_i = np.hypot(v[:, 0], v[:, 1])
    sin_t = np.hypot(d[:, 0], d[:, 1])
    assert 1.0 * sin_i == pytest.approx(1.5 * sin_t, abs=1e-14)
    assert (d[:, 2] < 0).all()
    assert t["R"] + t["T"] == pytest.approx(np.ones(100), abs=1e-14)
    # From glass beyond the critical angle: total internal reflection.
    crit = sd.critical_angle(1.5, 1.0)
    assert crit == pytest.approx(math.asin(1 / 1.5))
    th = crit + 0.05
    out = sd.refract(np.array([[math.sin(th), 0, math.cos(th)]]), n, 1.5, 1.0)
    assert out["total_internal_reflection"][0] and np.isnan(out["direction"]).all()
    assert out["R"][0] == pytest.approx(1.0)


def test_fresnel_dielectric_and_conductor(sd):
    f = sd.fresnel_dielectric(np.array([1.0]), 1.0, 1.5)
    assert f["R"][0] == pytest.approx(((1.5 - 1) / (1.5 + 1)) ** 2, rel=1e-14)
    b = sd.brewster_angle(1.0, 1.5)
    assert b == pytest.approx(math.atan(1.5))
    fb = sd.fresnel_dielectric(np.array([math.cos(b)]), 1.0, 1.5)
    assert fb["Rp"][0] == pytest.approx(0.0, abs=1e-15)
    # A conductor with k = 0 is a dielectric; at normal incidence |(n - 1 + ik) / (n + 1 + ik)|^2.
    cos = np.linspace(0.05, 1.0, 20)
    assert sd.fresnel_conductor(cos, 1.5 + 0j)["R"] == pytest.approx(sd.fresnel_dielectric(cos, 1.0, 1.5)["R"],
                                                                     rel=1e-12)
    eta = 0.2 + 3.0j
    assert sd.fresnel_conductor(np.array([1.0]), eta)["R"][0] == pytest.approx(abs((eta - 1) / (eta + 1)) ** 2,
                                                                              rel=1e-12)
    with pytest.raises(ValueError, match="nm"):
        sd.fresnel_conductor(np.array([1.0]), "Au")
