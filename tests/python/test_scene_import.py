"""Scenes from pbrt-v4 and Mitsuba 3 (docs/scene-import.md) through the Python module: the same
import as the command line's (render and convert), refusals as ValueError naming file and line,
lenient renders listing what they skip."""
import os

import numpy as np
import pytest

import spectrad

DATA = os.path.join(os.path.dirname(__file__), "..", "scene", "data")

HEAD = (
    'LookAt 0 -4 1  0 0 0.5  0 0 1\nCamera "perspective" "float fov" [40]\n'
    'Film "rgb" "integer xresolution" [16] "integer yresolution" [12]\nWorldBegin\n'
    'LightSource "point" "point3 from" [1 -2 3] "float power" [800]\n'
)


def test_convert_returns_the_scene_render_reads(tmp_path):
    for path in (os.path.join(DATA, "pbrt", "materials.pbrt"), os.path.join(DATA, "mitsuba", "bsdfs.xml")):
        r = spectrad.convert(scene=path)
        assert r["import"]["format"] in ("pbrt-v4", "mitsuba3")
        assert r["import"]["skipped"] == []
        # The converted dict renders the imported file's image exactly (the same reader).
        a = spectrad.render(path, spp=2, seed=3, mode="spectral")
        cwd = os.getcwd()
        os.chdir(os.path.dirname(path))  # the dict's file names are relative to the working folder
        try:
            b = spectrad.render(spectrad.convert(scene=os.path.basename(path))["json"], spp=2, seed=3, mode="spectral")
        finally:
            os.chdir(cwd)
        assert np.array_equal(a["spectral_xyz"], b["spectral_xyz"])
        assert a["spectral_xyz"].sum() > 0


def test_refusals_are_value_errors_naming_file_and_line(tmp_path):
    p = tmp_path / "s.pbrt"
    p.write_text(HEAD + 'Shape "cylinder"\nShape "sphere"\n')
    with pytest.raises(ValueError, match=r"s\.pbrt:6: field 'Shape \"cylinder\"'"):
        spectrad.render(str(p), spp=1)
    with pytest.raises(ValueError, match=r"s\.pbrt:6"):
        spectrad.convert(scene=str(p))
    m = tmp_path / "s.xml"
    m.write_text('<scene version="3.0.0">\n<sensor type="perspective"><float name="fov" value="40"/></sensor>\n'
                 '<shape type="sphere"><bsdf type="plastic"/></shape>\n</scene>\n')
    with pytest.raises(ValueError, match=r"s\.xml:3: field 'bsdf \"plastic\"'"):
        spectrad.render(str(m), spp=1)


def test_lenient_renders_and_lists_what_it_skipped(tmp_path):
    p = tmp_path / "s.pbrt"
    p.write_text(HEAD + 'Shape "cylinder"\nShape "sphere"\n')
    r = spectrad.render(str(p), spp=1, lenient=True)
    skipped = r["report"]["import"]["skipped"]
    assert [(s["line"], s["item"]) for s in skipped] == [(6, 'Shape "cylinder"')]
    c = spectrad.convert(scene=str(p), lenient=True, output=str(tmp_path / "s.json"))
    assert c["output"].endswith("s.json") and os.path.exists(tmp_path / "s.json")
