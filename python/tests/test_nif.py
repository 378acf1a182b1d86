"""Nif against `lx nif dump/tree --json` and nif/EXPECTED_blocks.json."""

import json

import numpy as np
import pytest

import lxengine


@pytest.fixture(scope="session")
def sample_nifs(sample):
    nifs = sorted((sample / "loose" / "meshes").rglob("*.nif"))
    assert nifs
    return nifs


def test_blocks_match_lx_dump(sample_nifs, lx):
    for path in sample_nifs:
        want = lx("nif", "dump", path, "--json")
        n = lxengine.Nif.open(path)
        assert n.version == want["version"]
        assert n.roots == want["roots"]
        assert n.blocks == want["blocks"], path.name


def f32(v):
    return np.asarray(v, dtype=np.float32)


def same_tree(got, want):
    """A node of Nif.tree() against the same node of `lx nif tree --json`."""
    assert (got["index"], got["type"], got["name"]) == (want["index"], want["type"], want["name"])
    if "flags" in want:
        assert got["flags"] == want["flags"]
        assert np.array_equal(got["translation"], f32(want["translation"]))
        assert np.array_equal(got["rotation"], f32(want["rotation"]))
        assert np.float32(got["scale"]) == np.float32(want["scale"])
        assert [list(p) for p in got["properties"]] == [[p["index"], p["type"]] for p in want["properties"]]
    if "shape" in want:
        assert (got["vertices"], got["triangles"]) == (want["shape"]["vertices"], want["shape"]["triangles"])
    assert len(got.get("children", [])) == len(want.get("children", []))
    for g, w in zip(got.get("children", []), want.get("children", [])):
        same_tree(g, w)


def test_tree_matches_lx_tree(sample_nifs, lx):
    for path in sample_nifs:
        want = lx("nif", "tree", path, "--json")
        got = lxengine.Nif.open(path).tree()
        assert len(got) == len(want["roots"])
        for g, w in zip(got, want["roots"]):
            same_tree(g, w)


def walk(node):
    yield node
    for c in node.get("children", []):
        yield from walk(c)


def test_shapes_arrays(sample_nifs):
    for path in sample_nifs:
        n = lxengine.Nif.open(path)
        nodes = {x["index"]: x for root in n.tree() for x in walk(root)}
        for s in n.shapes():
            node = nodes[s["block"]]
            # Every vertex of the shape's data, and every triangle (none dropped).
            assert s["positions"].shape == (node["vertices"], 3) and s["positions"].dtype == np.float32
            assert s["triangles"].shape == (node["triangles"], 3) and s["triangles"].dtype == np.uint32
            assert s["triangles"].max() < len(s["positions"])
            assert s["normals"].shape in ((0, 3), s["positions"].shape)
            for uv in s["uvs"]:
                assert uv.shape == (len(s["positions"]), 2)
            # The shape's transform takes it to model space; model_space=True bakes it in.
            baked = n.shapes(model_space=True)[[x["block"] for x in n.shapes()].index(s["block"])]
            homo = np.c_[s["positions"], np.ones(len(s["positions"]), np.float32)]
            assert np.allclose((homo @ s["transform"].T)[:, :3], baked["positions"], atol=1e-3)


def test_shape_textures_match_lx_tree(sample, lx):
    path = sample / "loose" / "meshes" / "lx" / "candle.nif"
    want = {x["index"]: x for root in lx("nif", "tree", path, "--json")["roots"] for x in walk(root)}
    for s in lxengine.Nif.open(path).shapes():
        assert list(s["textures"].values()) == want[s["block"]]["shape"]["textures"]


def test_open_from_bytes(sample_nifs):
    path = sample_nifs[0]
    a = lxengine.Nif.open(path)
    b = lxengine.Nif.open(path.read_bytes())
    c = lxengine.Nif.open(memoryview(bytearray(path.read_bytes())))
    assert a.blocks == b.blocks == c.blocks
    assert b.name == "<bytes>"


def test_truncated_nif_raises_format_error_with_offset(sample_nifs, tmp_path, lx):
    path = max(sample_nifs, key=lambda p: p.stat().st_size)
    data = path.read_bytes()
    bad = tmp_path / "cut.nif"
    bad.write_bytes(data[:len(data) // 2])
    with pytest.raises(lxengine.FormatError) as e:
        lxengine.Nif.open(bad)
    assert e.value.path == str(bad)
    assert e.value.offset is not None and 0 < e.value.offset <= len(data) // 2
    r = lx("nif", "dump", bad, check=False)
    assert r.returncode != 0
    assert f"0x{e.value.offset:X}".lower() in r.stderr.lower()
    # From bytes, the error names what the caller called it.
    with pytest.raises(lxengine.FormatError) as e2:
        lxengine.Nif.open(data[:len(data) // 2], name="half.nif")
    assert e2.value.path == "half.nif" and e2.value.offset == e.value.offset


# --- real models -------------------------------------------------------------------


@pytest.fixture(scope="session")
def expected_blocks(realdata):
    return json.loads((realdata / "nif" / "EXPECTED_blocks.json").read_text())


def test_real_nifs_match_expected(realdata, expected_blocks):
    checked = 0
    for rel, want in expected_blocks.items():
        path = realdata / "nif" / rel
        if not path.exists() or "not_4.0.0.2" in rel:
            continue
        n = lxengine.Nif.open(path)
        assert len(n) == want["num_blocks"], rel
        assert n.roots == want["roots"], rel
        got = n.blocks
        for b in want["blocks"]:
            g = got[b["i"]]
            assert (g["type"], g["offset"], g["end"]) == (b["type"], b["offset"], b["end"]), (rel, b)
            if "name" in b:
                assert g["name"] == b["name"], (rel, b)
        checked += 1
    assert checked >= 10


def test_real_shape_vertex_counts(realdata, expected_blocks):
    rel = "greatness7_tes3/random_objects.nif"
    want = {b["i"]: b for b in expected_blocks[rel]["blocks"] if "num_vertices" in b}
    shapes = lxengine.Nif.open(realdata / "nif" / rel).shapes()
    assert shapes
    for s in shapes:
        w = want[s["data_block"]]
        assert len(s["positions"]) == w["num_vertices"]
        if w["type"] == "NiTriShapeData":
            assert len(s["triangles"]) == w["num_triangles"]


def test_other_nif_versions_are_refused(realdata):
    for path in sorted((realdata / "nif" / "not_4.0.0.2").glob("*.nif")):
        with pytest.raises(lxengine.FormatError) as e:
            lxengine.Nif.open(path)
        assert e.value.path == str(path)
