"""Spectra and colour through the bindings, against published tables and computations done
here in numpy (not values produced by spectrad)."""
import math

import numpy as np
import pytest

from conftest import reference


def test_named_spectrum_has_samples_and_provenance(sd):
    d65 = sd.spectrum("D65")
    assert d65.nm.dtype == np.float64 and d65.values.shape == d65.nm.shape
    assert d65.nm[0] <= 360 and d65.nm[-1] >= 780
    assert "colord" in d65.source or "CIE" in d65.source
    # CIE 15:2004 Table T.1 (relative to 100 at 560 nm; colord scales the table to 1 there):
    # 117.812 at 460 nm, 104.046 at 550 nm.
    v = d65(np.array([460.0, 550.0, 560.0]))
    assert v[:2] / v[2] == pytest.approx([1.17812, 1.04046], abs=1e-9)


def test_spectrum_roundtrip_and_evaluation_shapes(sd):
    nm = np.array([400.0, 500.0, 600.0, 700.0])
    s = sd.Spectrum(nm, [0.1, 0.5, 0.2, 0.9], name="mine", unit="1")
    assert np.array_equal(s.nm, nm)
    # Piecewise linear between samples: the midpoint is the mean of its neighbours.
    assert s(np.array([[450.0, 650.0]])).shape == (1, 2)
    assert s(np.array([450.0, 650.0])) == pytest.approx([0.3, 0.55])
    # The integral of a piecewise-linear table is the trapezoid rule, exactly.
    assert s.integrate() == pytest.approx(np.trapz(s.values, nm), rel=1e-14)
    with pytest.raises(ValueError, match="defined on"):
        s(np.array([300.0]))
    assert s.with_extrapolation("clamp")(np.array([300.0]))[0] == pytest.approx(0.1)


def test_bad_spectra_raise_value_error(sd):
    with pytest.raises(ValueError, match="nm"):
        sd.Spectrum([500.0, 400.0], [1.0, 2.0])
    with pytest.raises(ValueError, match="values"):
        sd.Spectrum([400.0, 500.0], [1.0])
    with pytest.raises(ValueError, match="NOPE|spectrum"):
        sd.spectrum("NOPE")


def test_planck_matches_the_formula(sd):
    # Planck's law with the exact SI constants (SI Brochure 2019).
    h, c, k = 6.62607015e-34, 299792458.0, 1.380649e-23
    lam = np.linspace(300, 2000, 50) * 1e-9
    T = 3000.0
    B = 2 * h * c**2 / lam**5 / np.expm1(h * c / (lam * k * T)) * 1e-9  # per nm
    assert sd.planck(lam * 1e9, T) == pytest.approx(B, rel=1e-12)


def cie15_sum(values, nm, cmf, illuminant=None):
    """CIE 15:2004 eqs. 7.1-7.3 as a 5 nm sum, written here from the CMF table."""
    x = np.interp(nm, cmf["nm"], cmf["x"], left=0, right=0)
    y = np.interp(nm, cmf["nm"], cmf["y"], left=0, right=0)
    z = np.interp(nm, cmf["nm"], cmf["z"], left=0, right=0)
    S = np.ones_like(nm) if illuminant is None else illuminant
    k = 100.0 / np.sum(S * y)
    return k * np.stack([values @ (S * x), values @ (S * y), values @ (S * z)], axis=-1)


def test_xyz_batch_equals_the_cie15_summation(sd):
    cmf = sd.cmf("cie1931-2")
    nm = np.arange(360.0, 831.0, 5.0)
    d65 = sd.spectrum("D65")(nm)
    rng = np.random.default_rng(7)
    R = rng.random((500, nm.size))
    got = sd.xyz(R, nm, illuminant="D65", method="cie15-sum")
    assert got.shape == (500, 3) and got.dtype == np.float64
    assert got == pytest.approx(cie15_sum(R, nm, cmf, d65), rel=1e-12, abs=1e-12)
    # The perfect diffuser is the white, Y = 100 (CIE 15:2004 Sec. 7.1).
    white = sd.xyz(np.ones((1, nm.size)), nm, illuminant="D65", method="cie15-sum")[0]
    assert white[1] == pytest.approx(100.0, abs=1e-12)
    assert white == pytest.approx(sd.white_point("D65", method="cie15-sum"), rel=1e-13)


def test_xyz_exact_integrates_the_piecewise_linear_product(sd):
    # On a 7 nm grid (off the CMF lattice) 'exact' integrates (linear spectrum) x (linear CMF)
    # exactly; a fine trapezoid rule of the same product converges to it as h^2.
    cmf = sd.cmf("cie1931-2")
    nm = np.arange(360.0, 831.0, 7.0)
    nm[-1] = 830.0
    rng = np.random.default_rng(3)
    v = rng.random(nm.size)
    fine = np.linspace(360.0, 830.0, 470 * 200 + 1)
    s = np.interp(fine, nm, v)
    ref = [683.0 * np.trapz(s * np.interp(fine, cmf["nm"], cmf[c]), fine) for c in "xyz"]
    got = sd.xyz(v, nm, method="exact", scale="absolute")
    # K_m: the module uses 683 lm/W (CIE 15:2004 eq. 7.3); the trapezoid's error is below 1e-7.
    assert got == pytest.approx(ref, rel=2e-7)


def test_xyz_of_a_spectrum_object_and_of_its_samples_agree(sd):
    tcs = sd.spectrum("TCS05")
    one = sd.xyz(tcs, illuminant="A")
    batch = sd.xyz(tcs.values[None, :], tcs.nm, illuminant="A")
    assert batch.shape == (1, 3)
    assert batch[0] == pytest.approx(one, rel=1e-13)


def test_xyz_leading_dimensions_and_linearity(sd):
    nm = np.arange(380.0, 781.0, 10.0)
    rng = np.random.default_rng(11)
    R = rng.random((4, 5, nm.size))
    X = sd.xyz(R, nm, illuminant="D65")
    assert X.shape == (4, 5, 3)
    # Reflective XYZ is linear in the reflectance.
    mix = sd.xyz(0.3 * R[0, 0] + 0.7 * R[1, 2], nm, illuminant="D65")
    assert mix == pytest.approx(0.3 * X[0, 0] + 0.7 * X[1, 2], rel=1e-12)


def test_whites_reproduce_cie15_table_t3(sd):
    for row in reference("cie15_whites.csv"):
        w = sd.white_point(row["illuminant"], observer=row["observer"])
        x, y, _ = sd.xyY(w)
        # Published to 5 decimals from 1 nm tables; the 5 nm tables move them by up to 3e-5
        # (the same allowance as tests/color/tristimulus_test.cpp).
        assert x == pytest.approx(float(row["x"]), abs=3.5e-5), row
        assert y == pytest.approx(float(row["y"]), abs=3.5e-5), row


def test_xyz_errors_name_row_and_column(sd):
    nm = np.arange(380.0, 781.0, 10.0)
    R = np.full((3, nm.size), 0.5)
    R[2, 4] = np.nan
    with pytest.raises(ValueError, match=r"row 2, column 4"):
        sd.xyz(R, nm, illuminant="D65")
    with pytest.raises(ValueError, match="last axis"):
        sd.xyz(R[:, :-1], nm, illuminant="D65")
    short = np.arange(400.0, 701.0, 10.0)
    with pytest.raises(ValueError, match="380"):
        sd.xyz(np.ones(short.size), short, illuminant="D65")
    # The opt-in extrapolation of CIE 15:2004 Sec. 7.2.2.1 makes the same data usable.
    assert sd.xyz(np.ones(short.size), short, illuminant="D65", extrapolation="clamp")[1] == pytest.approx(100.0)
    with pytest.raises(ValueError, match="luminance"):
        sd.xyz(np.zeros(nm.size), nm)


def test_lab_luv_and_xyy_against_the_cie_formulas(sd):
    white = np.array([95.047, 100.0, 108.883])
    rng = np.random.default_rng(5)
    X = rng.random((200, 3)) * white
    f = lambda t: np.where(t > (6 / 29) ** 3, np.cbrt(t), t / (3 * (6 / 29) ** 2) + 4 / 29)
    fx, fy, fz = (f(X[:, i] / white[i]) for i in range(3))
    lab = np.stack([116 * fy - 16, 500 * (fx - fy), 200 * (fy - fz)], axis=-1)  # CIE 15:2004 eqs. 8.1-8.6
    assert sd.Lab(X, white) == pytest.approx(lab, rel=1e-12, abs=1e-12)
    assert sd.Lab_to_XYZ(sd.Lab(X, white), white) == pytest.approx(X, rel=1e-12)
    s = X.sum(axis=1)
    assert sd.xyY(X)[:, :2] == pytest.approx(np.stack([X[:, 0] / s, X[:, 1] / s], -1), rel=1e-14)
    d = X[:, 0] + 15 * X[:, 1] + 3 * X[:, 2]
    assert sd.uv1976(X) == pytest.approx(np.stack([4 * X[:, 0] / d, 9 * X[:, 1] / d], -1), rel=1e-14)
    luv = sd.Luv(X, white)
    dw = white[0] + 15 * white[1] + 3 * white[2]
    up, vp = 4 * X[:, 0] / d, 9 * X[:, 1] / d
    assert luv[:, 1] == pytest.approx(13 * luv[:, 0] * (up - 4 * white[0] / dw), rel=1e-11, abs=1e-11)
    assert luv[:, 2] == pytest.approx(13 * luv[:, 0] * (vp - 9 * white[1] / dw), rel=1e-11, abs=1e-11)


def test_delta_e_reproduces_sharma_2005(sd):
    t = reference("ciede2000_sharma2005.csv")
    lab1 = np.array([[float(r[k]) for k in ("L1", "a1", "b1")] for r in t])
    lab2 = np.array([[float(r[k]) for k in ("L2", "a2", "b2")] for r in t])
    want = np.array([float(r["dE00"]) for r in t])
    got = sd.delta_e(lab1, lab2)
    assert got.shape == (34,)
    assert np.max(np.abs(got - want)) < 5e-5  # published to 4 decimals
    assert sd.delta_e(lab2, lab1) == pytest.approx(got, abs=1e-12)
    # Threads do not change results.
    assert np.array_equal(sd.delta_e(lab1, lab2, threads=1), sd.delta_e(lab1, lab2, threads=2))


def test_delta_e_76_and_94_formulas(sd):
    rng = np.random.default_rng(9)
    a = rng.random((1000, 3)) * [100, 100, 100] - [0, 50, 50]
    b = a + rng.normal(size=a.shape)
    assert sd.delta_e(a, b, formula="76") == pytest.approx(np.linalg.norm(a - b, axis=1), rel=1e-13)
    # CIE 116-1995 with graphic-arts weights, lab1 the reference.
    C1, C2 = np.hypot(a[:, 1], a[:, 2]), np.hypot(b[:, 1], b[:, 2])
    dL, dC = a[:, 0] - b[:, 0], C1 - C2
    dH2 = np.maximum(np.sum((a[:, 1:] - b[:, 1:]) ** 2, axis=1) - dC**2, 0)
    de94 = np.sqrt(dL**2 + (dC / (1 + 0.045 * C1)) ** 2 + dH2 / (1 + 0.015 * C1) ** 2)
    assert sd.delta_e(a, b, formula="94") == pytest.approx(de94, rel=1e-10)
    # One reference against many.
    assert sd.delta_e(a, a[0], formula="76")[5] == pytest.approx(np.linalg.norm(a[5] - a[0]))
    with pytest.raises(ValueError, match="2000"):
        sd.delta_e(a, b, formula="99")
    bad = a.copy()
    bad[7, 1] = np.inf
    with pytest.raises(ValueError, match="row 7"):
        sd.delta_e(bad, b)


def test_cct_and_cri_of_the_cie_fluorescents(sd):
    for row in reference("cie15_fluorescent.csv"):
        r = sd.cri(row["illuminant"])
        assert r["Ra"] == pytest.approx(float(row["Ra"]), abs=0.5), row  # published as integers
        assert r["R"].shape == (14,)
        c = sd.cct(row["illuminant"])
        # Published to 10 K: the C++ test's allowance (tests/color/cct_test.cpp).
        assert c["cct_K"] == pytest.approx(float(row["cct_K"]), abs=7.5), row


def test_cct_of_planckian_points_is_their_temperature(sd):
    T = np.array([2000.0, 2856.0, 4000.0, 6500.0, 10000.0])
    got = sd.cct_from_uv(sd.planckian_uv(T))
    assert got[:, 0] == pytest.approx(T, rel=1e-4)
    assert np.abs(got[:, 1]).max() < 1e-6
    bb = sd.cct(sd.blackbody(3000.0))
    assert bb["cct_K"] == pytest.approx(3000.0, rel=1e-4) and abs(bb["duv"]) < 1e-5


def test_rgb_ocio_and_double_agree(sd):
    rng = np.random.default_rng(2)
    X = rng.random((100, 3))
    ocio = sd.rgb(X, "lin_rec709")
    dbl = sd.rgb(X, "lin_rec709", transform="double")
    assert ocio == pytest.approx(dbl, abs=1e-4)  # OCIO's CPU path is float32
    # The D65 white (Rec. 709: x, y = 0.3127, 0.3290, Y = 1) maps to RGB (1, 1, 1).
    w = np.array([0.3127 / 0.3290, 1.0, (1 - 0.3127 - 0.3290) / 0.3290])
    assert sd.rgb(w, "lin_rec709", transform="double") == pytest.approx([1, 1, 1], abs=1e-12)
    # IEC 61966-2-1: 1.055 x^(1/2.4) - 0.055 above 0.0031308, 12.92 x below.
    x = np.array([0.001, 0.2, 0.9])
    want = np.where(x <= 0.0031308, 12.92 * x, 1.055 * x ** (1 / 2.4) - 0.055)
    assert sd.srgb_encode(x) == pytest.approx(want, rel=1e-12)


def test_upsampled_rgb_comes_back(sd):
    s = sd.upsample([0.2, 0.5, 0.3], method="jakob-hanika2019")
    X = sd.xyz(s, illuminant="D65")
    rgb = sd.rgb(X / 100.0, transform="double")  # Rec. 709's white is D65: no adaptation
    # Jakob & Hanika 2019's fit reproduces its RGB (Smits 1999 does not: 0.188 for 0.2 here).
    assert rgb == pytest.approx([0.2, 0.5, 0.3], abs=2e-3)
