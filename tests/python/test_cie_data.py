"""The CIE tables, observers, CIE 15:2018 illuminants, ASTM E308 weights and instrument files
through the bindings (issue 17), against published values and numpy computations."""
import numpy as np
import pytest

from conftest import reference


def test_1nm_observers_and_the_cie_2015_observers(sd):
    for name, first in [("cie1931-2", 360.0), ("cie1964-10", 360.0), ("cie2015-2", 390.0), ("cie2015-10", 390.0)]:
        c = sd.cmf(name)
        assert c["name"] == name and c["nm"].shape == (int(830 - first) + 1,), name
        assert c["nm"][0] == first and np.all(np.diff(c["nm"]) == 1.0)
    # The 1 nm summation of a 1 nm reflectance under E, written out in numpy.
    c = sd.cmf("cie2015-10")
    t = np.column_stack([c["nm"], c["x"], c["y"], c["z"]])
    r = 0.3 + 0.4 * np.sin(t[:, 0] / 40.0) ** 2
    ours = sd.xyz(r, t[:, 0], illuminant="E", observer="cie2015-10")
    e = sd.spectrum("E")(t[:, 0])
    w = (e[:, None] * t[:, 1:]).sum(axis=0)
    want = 100.0 * ((e * r)[:, None] * t[:, 1:]).sum(axis=0) / w[1]
    assert ours == pytest.approx(want, rel=1e-13)


def test_cie_15_2018_illuminants_reproduce_their_published_chromaticities(sd):
    names = sd.spectrum_names()
    for row in reference("cie15_2018_illuminants.csv"):
        assert row["illuminant"] in names
        X = sd.xyz(sd.spectrum(row["illuminant"]))
        xy = X[:2] / X.sum()
        # 4 decimals plus the unstated range of the CIE's sums (tests/spectrum/cie_tables_test.cpp)
        assert xy == pytest.approx([float(row["x"]), float(row["y"])], abs=8e-5), row


def test_f10_from_the_cie_table(sd):
    X = sd.xyz(sd.spectrum("FL10"))
    assert X[:2] / X.sum() == pytest.approx([0.3458, 0.3588], abs=5e-5)  # CIE 15:2004 Table T.7


def test_astm_e308_weights_of_a_10nm_batch(sd):
    nm = np.arange(380.0, 731.0, 10.0)
    grey = np.full((4, nm.size), 0.5)
    grey[1] = np.linspace(0.1, 0.9, nm.size)
    got = sd.xyz(grey, nm, illuminant="D65", method="astm-e308")
    white = sd.white_point("D65", method="astm-e308")  # the 1 nm sum of D65 times the CMFs
    assert got[0] == pytest.approx(0.5 * white, rel=1e-13)  # the range rule keeps a grey grey
    # Row by row through Spectrum objects: the same weights.
    s = sd.Spectrum(nm, grey[1])
    assert sd.xyz(s, illuminant="D65", method="astm-e308") == pytest.approx(got[1], rel=1e-13)
    bp = sd.xyz(grey, nm, illuminant="D65", method="astm-e308", bandpass=True)
    assert bp[0] == pytest.approx(got[0], rel=1e-13)  # the correction keeps the white
    assert not np.allclose(bp[1], got[1], rtol=1e-6)
    with pytest.raises(ValueError, match="astm-e308"):
        sd.xyz(grey, nm, illuminant="D65", bandpass=True)
    with pytest.raises(ValueError, match="astm-e308"):
        sd.xyz(grey, nm, illuminant="D65", method="astm")


def test_instrument_file_needs_extrapolate_nearest(sd, tmp_path):
    p = tmp_path / "m.csv"
    nm = np.arange(380, 731, 10)
    p.write_text("wavelength,grey\n" + "".join(f"{l},0.5\n" for l in nm))  # colour-science layout
    s = sd.spectrum(str(p))
    with pytest.raises(ValueError, match="extrapolate"):
        sd.xyz(s, illuminant="D65")
    near = sd.spectrum(str(p), extrapolate="nearest")
    assert sd.xyz(near, illuminant="D65")[1] == pytest.approx(50.0, rel=1e-13)
    with pytest.raises(ValueError, match="nearest"):
        sd.spectrum(str(p), extrapolate="clamp")
