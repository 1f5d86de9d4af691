"""BRDFs through the bindings: closed-form albedos, the integrators' error contract, and a
user's own BRDF written in Python run through the harness and every integrator. A harness that
cannot fail proves nothing, so the broken models here must be caught."""
import math

import numpy as np
import pytest

METHODS = ["gauss", "adaptive", "nested", "lobe", "peak", "mc-uniform", "mc-cosine", "mc-brdf", "mis",
           "qmc-sobol", "qmc-halton"]


def hemisphere(n, seed):
    rng = np.random.default_rng(seed)
    v = rng.normal(size=(n, 3))
    v[:, 2] = np.abs(v[:, 2]) + 1e-3
    return v / np.linalg.norm(v, axis=1, keepdims=True)


def test_registry_lists_models_with_units(sd):
    names = [m["name"] for m in sd.brdf_models()]
    assert {"lambert", "ggx", "phong-normalized", "mirror"} <= set(names)
    for m in sd.brdf_models():
        for p in m["params"]:
            assert p["unit"] is not None and p["meaning"], (m["name"], p["name"])
    with pytest.raises(ValueError, match="lambert"):  # the message lists the known models
        sd.brdf("no-such-model")
    with pytest.raises(ValueError, match="colour"):
        sd.brdf("ggx", alpha=0.3, colour=2)


@pytest.mark.parametrize("method", METHODS)
def test_lambert_albedo_by_every_method_within_its_error(sd, method):
    # A Lambertian BRDF rho / pi has directional albedo rho exactly.
    b = sd.brdf("lambert", albedo=0.63)
    r = b.albedo(35.0, nm=[500.0, 600.0], method=method, samples=2048)
    assert r["value"].shape == (2,)
    assert np.all(np.abs(r["value"] - 0.63) <= r["error"] + 1e-15), r
    assert r["evaluations"] > 0 and r["error_is_bound"]


def test_eval_shapes_and_reciprocity_of_registry_models(sd):
    wi, wo = hemisphere(64, 1), hemisphere(64, 2)
    for model, params in [("ggx", dict(alpha=0.25, metal="Au")), ("phong-normalized", dict(kd=0.3, ks=0.5, exponent=30)),
                          ("oren-nayar", dict(albedo=0.7, sigma_deg=20))]:
        b = sd.brdf(model, **params)
        f = b.eval(wi, wo, nm=[450.0, 550.0, 650.0])
        assert f.shape == (64, 3) and f.dtype == np.float64
        assert b.eval(wo, wi, nm=[450.0, 550.0, 650.0]) == pytest.approx(f, rel=1e-10), model
    # Below the horizon f is 0 (directions point away from the surface).
    assert sd.brdf("lambert", albedo=0.5).eval([[0, 0, -1]], [0, 0, 1])[0, 0] == 0.0


def test_phong_normalized_matches_lafortune_willems(sd):
    kd, ks, n = 0.2, 0.5, 20.0
    wi, wo = hemisphere(100, 3), hemisphere(100, 4)
    r = wi * [-1, -1, 1]  # mirror of wi about the normal
    want = kd / math.pi + ks * (n + 2) / (2 * math.pi) * np.maximum(0, np.sum(r * wo, 1)) ** n
    got = sd.brdf("phong-normalized", kd=kd, ks=ks, exponent=n).eval(wi, wo)[:, 0]
    assert got == pytest.approx(want, rel=1e-12)


def test_registry_model_passes_its_harness(sd):
    checks = {c["name"]: c for c in sd.brdf("ggx", alpha=0.3).check(chi2_samples=50000)}
    assert checks["chi2"]["passed"] and checks["reciprocity"]["passed"] and checks["furnace"]["passed"]


# ---- the user's own BRDF -----------------------------------------------------------------

def lambert_py(rho):
    return lambda wi, wo, nm: np.full((wi.shape[0], len(nm)), rho / math.pi)


def phong_py(kd, ks, n):
    def f(wi, wo, nm):
        r = wi * np.array([-1.0, -1.0, 1.0])
        v = kd / math.pi + ks * (n + 2) / (2 * math.pi) * np.maximum(0.0, np.sum(r * wo, axis=1)) ** n
        return np.repeat(v[:, None], len(nm), axis=1)
    return f


def phong_lobe_sampler(n):
    """Samples cos^n about the mirror direction of wo (Lafortune & Willems 1994); its pdf."""
    def frame(m):
        t = np.where(np.abs(m[:, :1]) < 0.9, np.array([[1.0, 0, 0]]), np.array([[0, 1.0, 0]]))
        a = np.cross(m, t)
        a /= np.linalg.norm(a, axis=1, keepdims=True)
        return a, np.cross(m, a)

    def sample(wo, u):
        m = wo * np.array([-1.0, -1.0, 1.0])
        a, b = frame(m)
        c = u[:, 0] ** (1 / (n + 1))
        s = np.sqrt(np.maximum(0, 1 - c * c))
        phi = 2 * math.pi * u[:, 1]
        return (c[:, None] * m + (s * np.cos(phi))[:, None] * a + (s * np.sin(phi))[:, None] * b)

    def pdf(wi, wo):
        m = wo * np.array([-1.0, -1.0, 1.0])
        return (n + 1) / (2 * math.pi) * np.maximum(0, np.sum(wi * m, axis=1)) ** n

    return sample, pdf


def test_user_lambert_albedo_and_harness(sd):
    b = sd.user_brdf(lambert_py(0.4), name="my-lambert", reciprocal=True, energy_conserving=True)
    assert b.name == "my-lambert"
    for method in ("gauss", "adaptive", "mc-cosine", "qmc-sobol"):
        r = b.albedo(50.0, nm=[550.0], method=method, samples=1024)
        assert abs(r["value"][0] - 0.4) <= r["error"][0] + 1e-15, (method, r)
    checks = {c["name"]: c for c in b.check(chi2_samples=20000, theta_o_deg=[0.0, 60.0])}
    assert all(c["passed"] for c in checks.values()), checks


def test_user_phong_equals_the_builtin_and_its_sampler_passes_chi2(sd):
    kd, ks, n = 0.1, 0.6, 15.0
    sample, pdf = phong_lobe_sampler(n)
    mine = sd.user_brdf(phong_py(kd, ks, n), sample=sample, pdf=pdf, reciprocal=True)
    builtin = sd.brdf("phong-normalized", kd=kd, ks=ks, exponent=n)
    wi, wo = hemisphere(50, 5), hemisphere(50, 6)
    assert mine.eval(wi, wo) == pytest.approx(builtin.eval(wi, wo), rel=1e-12)
    a = mine.albedo(20.0, method="gauss")
    ref = builtin.albedo(20.0, method="adaptive", tolerance=1e-9)
    assert abs(a["value"][0] - ref["value"][0]) <= a["error"][0] + ref["error"][0]
    chi2 = [c for c in mine.check(chi2_samples=20000, theta_o_deg=[10.0, 45.0]) if c["name"] == "chi2"][0]
    assert chi2["passed"], chi2
    # Its own sampler: importance sampling the lobe beats cosine sampling in variance.
    own = mine.albedo(20.0, method="mc-brdf", samples=4096)
    cos = mine.albedo(20.0, method="mc-cosine", samples=4096)
    assert own["variance"][0] < cos["variance"][0]


def test_the_harness_catches_a_wrong_pdf(sd):
    sample, pdf = phong_lobe_sampler(15.0)
    wrong = lambda wi, wo: 1.3 * pdf(wi, wo)  # not the density the sampler draws from
    b = sd.user_brdf(phong_py(0.1, 0.6, 15.0), sample=sample, pdf=wrong)
    chi2 = [c for c in b.check(chi2_samples=20000, theta_o_deg=[10.0, 45.0]) if c["name"] == "chi2"][0]
    assert not chi2["passed"], chi2


def test_the_harness_catches_broken_claims(sd):
    # The lecture's Phong divides by cos(theta_i): not reciprocal; claiming it must fail.
    def classic(wi, wo, nm):
        r = wi * np.array([-1.0, -1.0, 1.0])
        v = 0.2 / math.pi + 0.5 * np.maximum(0, np.sum(r * wo, 1)) ** 10 / (math.pi * wi[:, 2])
        return np.repeat(v[:, None], len(nm), axis=1)
    checks = {c["name"]: c for c in sd.user_brdf(classic, reciprocal=True).check(chi2_samples=5000)}
    assert not checks["reciprocity"]["passed"] and checks["reciprocity"]["expected"]
    # A Lambertian albedo of 1.2 claimed energy-conserving.
    checks = {c["name"]: c for c in sd.user_brdf(lambert_py(1.2), energy_conserving=True).check(chi2_samples=5000)}
    assert not checks["energy"]["passed"] and checks["energy"]["figure"] == pytest.approx(1.2, rel=1e-6)


def test_user_brdf_errors_reach_python(sd):
    bad_shape = sd.user_brdf(lambda wi, wo, nm: np.ones((wi.shape[0], len(nm) + 1)), name="bad")
    with pytest.raises(ValueError, match="bad"):
        bad_shape.albedo(0.0, nm=[500.0, 600.0])
    nan = sd.user_brdf(lambda wi, wo, nm: np.full((1, len(nm)), np.nan), name="nan")
    with pytest.raises(ValueError, match="not finite"):
        nan.eval([[0, 0, 1]], [0, 0, 1])

    def raising(wi, wo, nm):
        raise ZeroDivisionError("from the user's code")
    with pytest.raises(ZeroDivisionError, match="user's code"):
        sd.user_brdf(raising).albedo(0.0)
    with pytest.raises(ValueError, match="together"):
        sd.user_brdf(lambert_py(0.5), sample=lambda wo, u: wo)
