"""The renderer and the per-vertex Phong job through the bindings."""
import math

import numpy as np
import pytest


@pytest.fixture(scope="module")
def default_render(sd):
    return sd.render(None, size="40x30", spp=16, threads=2)


def test_render_returns_images_and_a_summary(default_render):
    r = default_render
    h, w = r["height"], r["width"]
    assert (w, h) == (40, 30)
    for key in ("spectral_xyz", "spectral_rgb", "rgb", "rgb_xyz"):
        assert r[key].shape == (h, w, 3) and r[key].dtype == np.float64, key
        assert np.isfinite(r[key]).all(), key
    for key in ("delta_e2000", "noise", "significance", "spp_spectral", "spp_rgb", "objects"):
        assert r[key].shape == (h, w), key
    assert r["significant"].dtype == bool
    assert (r["spp_spectral"] == 16).all() and (r["spp_rgb"] == 16).all()
    s = r["summary"]
    assert s["delta_e2000"]["pixels"] == w * h
    assert len(s["per_material"]) >= 1 and len(s["white"]) == 3


def test_delta_e_map_is_ciede2000_of_the_two_images(sd, default_render):
    # The map is CIEDE2000 between the renders' XYZ in CIELAB relative to the summary's white.
    r = default_render
    white = np.array(r["summary"]["white"])
    lab_s = sd.Lab(r["spectral_xyz"].reshape(-1, 3), white)
    lab_r = sd.Lab(r["rgb_xyz"].reshape(-1, 3), white)
    de = sd.delta_e(lab_s, lab_r).reshape(r["height"], r["width"])
    assert r["delta_e2000"] == pytest.approx(de, abs=1e-4)  # the map is stored in float32
    assert r["summary"]["delta_e2000"]["mean"] == pytest.approx(de.mean(), rel=1e-5)


def test_rgb_model_image_is_its_xyz_in_the_working_space(sd, default_render):
    # rgb_xyz = N rgb with N the working space's RGB -> XYZ matrix (SMPTE RP 177 from the
    # Rec. 709 primaries and D65), computed here from the published chromaticities.
    xy = np.array([[0.64, 0.33], [0.30, 0.60], [0.15, 0.06]])
    P = np.stack([xy[:, 0] / xy[:, 1], np.ones(3), (1 - xy.sum(1)) / xy[:, 1]])
    W = np.array([0.3127 / 0.3290, 1.0, (1 - 0.3127 - 0.3290) / 0.3290])
    N = P * np.linalg.solve(P, W)
    r = default_render
    assert r["space"] == "lin_rec709"
    got = r["rgb"].reshape(-1, 3) @ N.T
    assert got == pytest.approx(r["rgb_xyz"].reshape(-1, 3), rel=1e-9, abs=1e-9)


def test_render_modes_and_errors(sd):
    only = sd.render(None, size="8x6", spp=4, mode="rgb")
    assert "rgb" in only and "spectral_xyz" not in only and "delta_e2000" not in only
    with pytest.raises(ValueError, match="mode"):
        sd.render(None, size="8x6", mode="fast")
    # One size rule with the command line (api/render_request.h): "8.5x6" is refused, not read as 8 x 6.
    with pytest.raises(ValueError, match="size"):
        sd.render(None, size="8.5x6", spp=1, mode="rgb")
    with pytest.raises(ValueError, match="size"):
        sd.render(None, size="0x6")
    with pytest.raises(ValueError, match="camera|materials|field"):
        sd.render({"camera": "nope"})
    calls = []
    sd.render(None, size="16x16", spp=2, mode="rgb", progress=lambda d, t: calls.append((d, t)))
    assert calls and calls[-1][0] == calls[-1][1]


def phong_numpy(v, view, lights, ka, kd, ks, s, A=1.0):
    """The lecture's equation written out: A ka + sum_l E_l (kd max(0, n.l) + ks max(0, e.r)^s)."""
    p, n = v[:, :3], v[:, 3:] / np.linalg.norm(v[:, 3:], axis=1, keepdims=True)
    e = np.asarray(view, float) / np.linalg.norm(view)
    out = np.tile(A * np.asarray(ka, float), (len(v), 1))
    for light in lights:
        if "direction" in light:
            l = np.tile(np.asarray(light["direction"], float) / np.linalg.norm(light["direction"]), (len(v), 1))
            E = np.ones(len(v))
        else:
            d = np.asarray(light["position"], float) - p
            r = np.linalg.norm(d, axis=1)
            l = d / r[:, None]
            a, b, c = light.get("attenuation", (1, 0, 0))
            E = 1.0 / (a + b * r + c * r * r)
        ndl = np.sum(n * l, axis=1)
        refl = 2 * ndl[:, None] * n - l
        spec = np.where(ndl > 0, np.maximum(0, refl @ e) ** s, 0.0)
        col = np.asarray(light.get("colour", 1.0), float)
        out += (E * np.maximum(0, ndl))[:, None] * col * np.asarray(kd, float) \
            + (E * spec)[:, None] * col * np.asarray(ks, float)
    return np.clip(out, 0, 1)


def test_phong_vertices_follow_the_lecture_equation(sd):
    rng = np.random.default_rng(8)
    v = np.hstack([rng.normal(size=(300, 3)), rng.normal(size=(300, 3))])
    lights = [{"direction": [0.3, 0.5, 1.0], "colour": [1.0, 0.9, 0.8]},
              {"position": [2.0, -1.0, 3.0], "colour": 0.7, "attenuation": [1.0, 0.1, 0.05]}]
    args = dict(ka=[0.05, 0.05, 0.1], kd=[0.6, 0.3, 0.2], ks=[0.4, 0.4, 0.4], s=25.0)
    got = sd.phong_vertices(v, view=[0.0, 0.2, 1.0], lights=lights, ambient=args["ka"], diffuse=args["kd"],
                            specular=args["ks"], shininess=args["s"])
    assert got.shape == (300, 6)
    assert np.array_equal(got[:, :3], v[:, :3])
    assert got[:, 3:] == pytest.approx(phong_numpy(v, [0.0, 0.2, 1.0], lights, **args), abs=1e-12)
    with pytest.raises(ValueError, match="6 entries"):
        sd.phong_vertices(v[:, :5])
    with pytest.raises(ValueError, match="direction"):
        sd.phong_vertices(v, lights=[{"colour": 1.0}])


PLANE = {"camera": {"eye": [0, -3, 2], "look_at": [0, 0, 0], "width": 20, "height": 15},
         "materials": [{"name": "m", "type": "lambert", "albedo": 0.6}],
         "shapes": [{"type": "plane", "point": [0, 0, 0], "normal": [0, 0, 1], "material": "m"}],
         "lights": [{"type": "point", "position": [0, 0, 2], "intensity": {"constant": 0.01}}]}


def without_timing(report):
    return {k: v for k, v in report.items() if k not in ("timing_s", "scene")}


def test_render_is_the_render_job(sd, tmp_path):
    """spectrad.render goes through the library's render job (api/render_job.h): its report is the
    command line's, a dict scene is the same scene as its file, and the keywords the module took
    before the job's parameters (0, -1, '': the scene's default) still mean what they meant."""
    import json
    path = tmp_path / "plane.json"
    path.write_text(json.dumps(PLANE))
    a = sd.render(PLANE, spp=4, bounces=0, probe=[[10, 7]])
    b = sd.render(str(path), spp=4, bounces=0, probe=[(10, 7)])
    assert without_timing(a["report"]) == without_timing(b["report"])
    # the probe: L = rho/pi * I cos / r^2 at the point the camera looks at (r = 2 m, cos = 1)
    want = 0.6 / math.pi * 0.01 / 4
    assert a["report"]["probes"][0]["radiance"]["values"] == pytest.approx([want] * 95, rel=0.02)
    legacy = sd.render(PLANE, spp=4, bounces=0, seed=-1, wavelengths=0, size="", observer="")
    assert without_timing(legacy["report"]) == without_timing(sd.render(PLANE, spp=4, bounces=0)["report"])
    with pytest.raises(ValueError, match="field 'spp': 2.5 is not an integer"):
        sd.render(PLANE, spp=2.5)
    with pytest.raises(ValueError, match="field 'probe'"):
        sd.render(PLANE, spp=1, probe=[[99, 0]])
    with pytest.raises(ValueError, match="give either `spp` or `target_noise`"):
        sd.render(None, size="8x6", spp=2, target_noise=1.0)
    plan = sd.render(PLANE, plan=True)
    assert plan["shadow_rays"] is False and "plan" in plan


def test_render_writes_its_outputs_when_asked(sd, tmp_path):
    out = tmp_path / "p.exr"
    r = sd.render(PLANE, spp=2, mode="rgb", output=str(out))
    assert r["report"]["outputs"] == [str(out), str(tmp_path / "p.png"), str(tmp_path / "p-summary.json")]
    import json
    summary = json.loads((tmp_path / "p-summary.json").read_text())
    assert summary == r["report"]
    with pytest.raises(ValueError, match="exists"):
        sd.render(PLANE, spp=2, mode="rgb", output=str(out))
    sd.render(PLANE, spp=2, mode="rgb", output=str(out), force=True)
    # without output nothing is written
    before = sorted(tmp_path.iterdir())
    sd.render(PLANE, spp=2, mode="rgb")
    assert sorted(tmp_path.iterdir()) == before


def test_phong_vertices_takes_the_highlight_names_of_shade(sd):
    """highlight='plastic' and 'metal' (shade's spellings) are 'light' and 'surface'; the rest is refused
    with every choice named (issue 27: Python had refused them)."""
    v = np.array([[0, 0, 0, 0, 0, 1.0]])
    lights = [{"direction": [0, 0, 1], "colour": 1.0}]
    kw = dict(view=[0, 0, 1], lights=lights, diffuse=[0.8, 0.4, 0.2], specular=0.5, shininess=5, clamp=False)
    assert (sd.phong_vertices(v, highlight="plastic", **kw) == sd.phong_vertices(v, highlight="light", **kw)).all()
    metal = sd.phong_vertices(v, highlight="metal", **kw)
    assert (metal == sd.phong_vertices(v, highlight="surface", **kw)).all()
    # metal: k_s times the surface colour (the diffuse colour scaled to a largest channel of 1)
    assert metal[0, 3:] == pytest.approx([0.8 + 0.5 * 1.0, 0.4 + 0.5 * 0.5, 0.2 + 0.5 * 0.25], rel=1e-12)
    with pytest.raises(ValueError, match="choose one of"):
        sd.phong_vertices(v, highlight="chrome", **kw)


def textured_quad(albedo):
    """A quad seen from above under a directional light, its albedo a texture form (docs/textures.md)."""
    return {"camera": {"eye": [0, 0, 4], "look_at": [0, 0, 0], "up": [0, 1, 0], "fov_deg": 20,
                       "width": 16, "height": 16},
            "materials": [{"name": "m", "type": "lambert", "albedo": albedo}],
            "shapes": [{"type": "quad", "corner": [-1, -1, 0], "edge_u": [2, 0, 0], "edge_v": [0, 2, 0],
                        "material": "m"}],
            "lights": [{"type": "directional", "direction": [0, 0, -1], "irradiance": 1}]}


def test_textured_scene_dicts_render_and_bad_textures_are_value_errors(sd, tmp_path):
    # The UV grid (cells of 8 x 8 over the quad, no file): the RGB model's pixels are the
    # cells' linear colours times the light: the red channel grows along +x, green along +y.
    r = sd.render(textured_quad({"uv_grid": 2, "filter": "nearest"}), spp=1, mode="rgb")
    rgb = np.asarray(r["rgb"])
    assert rgb.shape[:2] == (16, 16)
    # Image rows run down (+y is up on this quad): the bottom-left pixel is cell (0, 0), the
    # top-right one cell (1, 1): red (i + 1/2) / 2, green (j + 1/2) / 2 in proportion.
    bl, tr = rgb[12, 3], rgb[3, 12]
    assert tr[0] / bl[0] == pytest.approx(3.0, rel=1e-6)
    assert tr[1] / bl[1] == pytest.approx(3.0, rel=1e-6)
    # A missing image: ValueError naming the field and the file, as the command line's exit 2.
    with pytest.raises(ValueError, match=r"albedo\.texture.*missing\.png.*no such file"):
        sd.render(textured_quad({"texture": str(tmp_path / "missing.png")}), spp=1)
    with pytest.raises(ValueError, match="wrap"):
        sd.render(textured_quad({"uv_grid": 2, "wrap": "tile"}), spp=1)
    # The ColorChecker chart through the same job as the command line's diverge --chart.
    d = sd.diverge(illuminant=["A"], chart="colorchecker", double=True)
    assert len(d["rows"]) == 24 and d["rows"][6]["sample"] == "orange"


def test_numpy_arrays_are_textures_in_scene_dicts(sd):
    # A 2 x 2 linear float array, row 0 at the top: the quad's top-left quarter shows texel [0, 0].
    tex = np.array([[[0.8, 0.2, 0.1], [0.1, 0.6, 0.2]],
                    [[0.3, 0.3, 0.3], [0.05, 0.1, 0.7]]])
    r = sd.render(textured_quad({"texture": tex, "filter": "nearest"}), spp=1, mode="rgb")
    rgb = np.asarray(r["rgb"])
    # Every pixel is texel x (the light's RGB) / pi: the ratio of two pixels is that of their texels.
    np.testing.assert_allclose(rgb[3, 3] / rgb[12, 12], tex[0, 0] / tex[1, 1], rtol=1e-6)
    np.testing.assert_allclose(rgb[3, 12] / rgb[12, 3], tex[0, 1] / tex[1, 0], rtol=1e-6)
    # 8-bit arrays are sRGB-encoded like an 8-bit file: 255 is 1, 128 is the sRGB decode of 128 / 255.
    u8 = np.array([[255, 128]], dtype=np.uint8)
    r = sd.render(textured_quad({"texture": u8, "filter": "nearest"}), spp=1, mode="rgb")
    rgb = np.asarray(r["rgb"])
    c = 128 / 255
    want = ((c + 0.055) / 1.055) ** 2.4  # IEC 61966-2-1
    assert rgb[8, 12][1] / rgb[8, 3][1] == pytest.approx(want, rel=1e-5)
    # A spectral array: wavelengths_nm names its last axis; flat 0.5 beside flat 0.25 reflects
    # twice the light in both colour models (bands: the same wavelengths in every pixel).
    nm = [400.0, 500.0, 600.0, 700.0]
    cube = np.stack([np.full((1, 4), 0.5), np.full((1, 4), 0.25)], axis=1)  # (1, 2, 4)
    r = sd.render(textured_quad({"texture": cube, "wavelengths_nm": nm, "filter": "nearest"}), spp=1, wavelengths=8,
                  model="bands")
    for key in ("spectral_xyz", "rgb_xyz"):
        img = np.asarray(r[key])
        assert img[8, 3, 1] / img[8, 12, 1] == pytest.approx(2.0, rel=1e-6), key
    # An emitting quad with an array: the RGB model shows the texels (linear, above 1 allowed).
    glow = np.array([[[2.0, 0.5, 0.1], [0.2, 0.3, 1.5]]], dtype=np.float32)
    scene = textured_quad(0.5)
    scene["shapes"][0] = {"type": "quad", "corner": [-1, -1, 0], "edge_u": [2, 0, 0], "edge_v": [0, 2, 0],
                          "emission": {"texture": glow, "filter": "nearest"}}
    del scene["lights"]
    r = sd.render(scene, spp=1, mode="rgb")
    rgb = np.asarray(r["rgb"])
    np.testing.assert_allclose(rgb[8, 3], glow[0, 0], rtol=1e-5)
    np.testing.assert_allclose(rgb[8, 12], glow[0, 1], rtol=1e-5)
    # Bad arrays are ValueErrors naming the field.
    bad = tex.copy()
    bad[1, 0, 2] = np.nan
    with pytest.raises(ValueError, match=r"albedo\.texture.*texel \(0, 1\) is not finite"):
        sd.render(textured_quad({"texture": bad}), spp=1)
    with pytest.raises(ValueError, match=r"albedo\.texture.*\(H, W\) or \(H, W, C\)"):
        sd.render(textured_quad({"texture": np.zeros((2, 2, 3, 1))}), spp=1)
    with pytest.raises(ValueError, match=r"albedo\.texture.*wavelengths_nm gives 2"):
        sd.render(textured_quad({"texture": cube, "wavelengths_nm": [400, 700]}), spp=1)


def test_diverge_image_of_an_array_matches_the_samples_table(sd):
    # A 2 x 3 spectral image of flat and coloured reflectances: each pixel's Delta E is what the
    # diverge job's table gives the same spectrum given as a sample file (one path for all pixels,
    # another one spectrum at a time); a flat reflectance does not diverge.
    nm = np.arange(380.0, 781.0, 10.0)
    ramp = (nm - 380.0) / 400.0
    spectra = [np.full_like(nm, 0.5), 0.1 + 0.8 * ramp, 0.9 - 0.8 * ramp,
               0.2 + 0.6 * np.exp(-((nm - 550) / 30) ** 2), np.full_like(nm, 0.05), 0.5 + 0.4 * np.sin(nm / 40.0)]
    cube = np.array(spectra).reshape(2, 3, len(nm))
    r = sd.diverge_image(cube, wavelengths_nm=list(nm), illuminant=["A", "F11"])
    assert r["illuminants"] == ["A", "F11"]
    assert r["delta_e2000"].shape == (2, 2, 3)
    assert r["spectral_xyz"].shape == (2, 2, 3, 3)
    assert r["delta_e2000"][:, 0, 0].max() < 1e-9 and r["delta_e2000"][:, 1, 1].max() < 1e-9
    assert r["delta_e2000"][0].max() > 0.5
    # The same spectra as samples through the diverge table (a CSV of them, held beyond its ends).
    import tempfile, os
    with tempfile.TemporaryDirectory() as d:
        path = os.path.join(d, "px.csv")
        with open(path, "w") as f:
            f.write("# quantity: reflectance\n# unit: 1\n# source: test\nwavelength_nm," +
                    ",".join(f"p{i}" for i in range(6)) + "\n")
            for k, l in enumerate(nm):
                f.write(f"{l:g}," + ",".join(f"{float(np.float32(s[k])):.9g}" for s in spectra) + "\n")
        t = sd.diverge(illuminant=["A", "F11"], samples=[path], extrapolate="nearest", double=True)
    rows = t["rows"]
    for k in range(2):
        for i in range(6):
            assert r["delta_e2000"][k].ravel()[i] == pytest.approx(rows[k * 6 + i]["delta_e2000"], rel=1e-6, abs=1e-9)
    # RGB images are the XYZ images' linear working-space RGB.
    assert np.isfinite(r["spectral_rgb"]).all() and np.isfinite(r["rgb_rgb"]).all()
    assert r["report"]["by_illuminant"]["A"]["max"] == pytest.approx(r["delta_e2000"][0].max())
    # Bad input: ValueErrors naming the field.
    with pytest.raises(ValueError, match="wavelengths_nm"):
        sd.diverge_image(cube)
    with pytest.raises(ValueError, match=r"image.*not finite"):
        bad = cube.copy()
        bad[0, 1, 3] = np.inf
        sd.diverge_image(bad, wavelengths_nm=list(nm))


def test_render_shards_write_parts_that_merge(sd, tmp_path):
    """spectrad.render with `shard` writes the part and returns its report; spectrad.merge of the
    parts is the one-process render (docs/distributed.md)."""
    parts = []
    for k in range(2):
        r = sd.render(None, size="8x6", spp=16, shard=f"{k}/2", output=str(tmp_path / f"p{k}.exr"))
        assert r["part"] == str(tmp_path / f"p{k}.exr") and r["shard"] == f"{k}/2"
        parts.append(r["part"])
    merged = sd.merge(parts=parts, output=str(tmp_path / "m.exr"), no_png=True)
    one = sd.render(None, size="8x6", spp=16)["report"]
    assert merged["samples"] == one["samples"]
    assert merged["delta_e2000"]["mean"] == pytest.approx(one["delta_e2000"]["mean"], rel=1e-9)
    with pytest.raises(ValueError, match="shard"):
        sd.render(None, size="8x6", spp=16, shard="2/2", output=str(tmp_path / "bad.exr"))
    with pytest.raises(ValueError, match="missing"):
        sd.merge(parts=parts[:1], output=str(tmp_path / "m1.exr"))
    # a texture in memory cannot travel with a part
    scene = {"camera": {"eye": [0, -3, 1], "look_at": [0, 0, 0], "width": 8, "height": 6},
             "materials": [{"name": "t", "type": "lambert",
                            "albedo": {"texture": np.full((4, 4, 3), 0.5), "color_space": "lin_rec709"}}],
             "shapes": [{"type": "plane", "point": [0, 0, 0], "normal": [0, 0, 1], "material": "t"}],
             "lights": [{"type": "point", "position": [0, 0, 2], "intensity": {"spectrum": "D65", "intensity_cd": 5}}]}
    with pytest.raises(ValueError, match="textures as files"):
        sd.render(scene, spp=16, shard="0/2", output=str(tmp_path / "tex.exr"))
