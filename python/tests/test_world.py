"""Vfs, World, Scene and render() against `lx vfs/cells/scene/render` and mods/ README figures."""

import pathlib
import threading

import numpy as np
import pytest

import lxengine

HALL = "Lx Sample Hall"


@pytest.fixture(scope="session")
def cfg(sample):
    return sample / "openmw.cfg"


@pytest.fixture(scope="session")
def world(cfg):
    return lxengine.World(openmw_cfg=cfg)


@pytest.fixture(scope="session")
def hall(world):
    return world.scene(HALL)


def test_vfs_list_matches_lx(cfg, lx):
    want = lx("vfs", "ls", "--openmw-cfg", cfg, "--json")
    v = lxengine.Vfs(openmw_cfg=cfg)
    assert v.list() == want
    assert len(v) == len(want)
    assert v.list("meshes\\*") == [w for w in want if w["path"].startswith("meshes\\")]


def test_vfs_read_and_precedence(sample, cfg):
    v = lxengine.Vfs(openmw_cfg=cfg)
    a = lxengine.Archive.open(sample / "lxsample.bsa")
    name = a.names()[0]
    assert v.read(name.upper().replace("\\", "/")) == a.read(name)
    assert v.lookup(name)["kind"] == "archive"
    assert v.lookup("meshes\\no\\such.nif") is None
    with pytest.raises(KeyError):
        v.read("meshes\\no\\such.nif")
    # A loose copy in a data folder wins over the archive.
    loose = lxengine.Vfs(data=[sample, sample / "loose"], archives=["lxsample.bsa"])
    assert loose.lookup(name)["kind"] == "folder"
    assert loose.read(name) == a.read(name)


def test_missing_plugin_warns_and_loads_the_rest(sample, lx):
    with pytest.warns(RuntimeWarning) as caught:
        w = lxengine.World(data=[sample], content=["lxsample.esm", "absent.esp"])
    assert w.errors and all("absent.esp" in e for e in w.errors)
    assert [str(c.message) for c in caught] == w.errors
    assert len(w.plugins) == 1
    # The CLI reports the same errors, and goes on too.
    r = lx("cells", "--data", sample, "--content", "lxsample.esm", "--content", "absent.esp", check=False)
    assert all(e in r.stderr for e in w.errors)
    assert len(w.cells()) == len(lx("cells", "--data", sample, "--content", "lxsample.esm", "--json"))


def test_cells_match_lx_cells(world, cfg, lx):
    want = lx("cells", "--openmw-cfg", cfg, "--json")
    got = [{k: c[k] for k in ("name", "grid", "interior", "references", "lights")} for c in world.cells()]
    for c in got:
        c["grid"] = list(c["grid"]) if c["grid"] is not None else None
    assert got == want


def test_world_record_lookup(world, sample, lx):
    patch = sample / "lxsample_patch.esp"
    # A record the patch overrides: the merged world shows the patch's version.
    overridden = [r for r in lxengine.Plugin.open(patch) if r.type not in ("TES3", "CELL") and r.id]
    assert overridden
    r = overridden[0]
    got = world.record(r.type, r.id)
    assert got["plugin"].lower().endswith("lxsample_patch.esp")
    assert got["offset"] == r.offset
    assert world.record("STAT", "no such thing") is None


def test_scene_matches_lx_scene(hall, cfg, lx):
    want = lx("scene", "--openmw-cfg", cfg, "--cell", HALL, "--json")
    assert len(hall.meshes) == want["meshes"]
    assert len(hall.materials) == want["materials"]
    assert len(hall.textures) == want["textures"]
    assert len(hall.instances["mesh"]) == want["instances"]
    assert len(hall.lights["position"]) == want["lights"]
    assert hall.triangle_count == want["triangles"]
    assert hall.report["references"] == want["references"]
    assert hall.particle_systems == want["particle_systems"]
    assert np.allclose(hall.bounds, [want["bounds"]["min"], want["bounds"]["max"]])


def test_scene_arrays(hall):
    inst = hall.instances
    n = len(inst["mesh"])
    assert inst["transform"].shape == (n, 4, 4) and inst["transform"].dtype == np.float32
    assert np.allclose(inst["transform"][:, 3], [0, 0, 0, 1])  # row-major affine
    assert inst["mesh"].min() >= 0 and inst["mesh"].max() < len(hall.meshes)
    # The world bounds are the instances' mesh corners moved by their transforms.
    lo, hi = np.full(3, np.inf), np.full(3, -np.inf)
    for m, xf in zip(inst["mesh"], inst["transform"]):
        p = hall.meshes[m]["positions"]
        w = p @ xf[:3, :3].T + xf[:3, 3]
        lo, hi = np.minimum(lo, w.min(0)), np.maximum(hi, w.max(0))
    assert np.allclose(lo, hall.bounds[0], atol=0.5) and np.allclose(hi, hall.bounds[1], atol=0.5)
    tris = sum(len(hall.meshes[m]["indices"]) for m in inst["mesh"])
    assert tris == hall.triangle_count
    lights = hall.lights
    assert lights["position"].shape == (len(lights["name"]), 3)
    assert (lights["radius"] > 0).all() and ((lights["color"] >= 0) & (lights["color"] <= 1)).all()


def test_scene_by_grid(world, cfg, lx):
    want = lx("scene", "--openmw-cfg", cfg, "--cell", "0,0", "--json")
    for cell in ((0, 0), "0,0"):
        s = world.scene(cell)
        assert len(s.instances["mesh"]) == want["instances"]
        assert s.triangle_count == want["triangles"]


def test_scene_radius(world, cfg, lx):
    want = lx("scene", "--openmw-cfg", cfg, "--cell", "0,0", "--radius", 1, "--json")
    s = world.scene((0, 0), radius=1)
    assert (len(s.instances["mesh"]), s.triangle_count) == (want["instances"], want["triangles"])
    assert s.triangle_count > world.scene((0, 0)).triangle_count
    with pytest.raises(ValueError):
        world.scene((0, 0), radius=-1)


def test_no_data_means_the_sample_set(world, tmp_path, monkeypatch):
    monkeypatch.setenv("LX_SAMPLE_DIR", str(tmp_path / "sample"))
    w = lxengine.World()
    assert w.sample and not world.sample
    assert (tmp_path / "sample" / "openmw.cfg").exists()
    assert w.cells() == world.cells()
    assert w.scene().name == HALL  # no cell: the sample hall


def test_unknown_cell_raises(world):
    with pytest.raises(lxengine.Error):
        world.scene("No Such Cell Anywhere")


def test_frame_camera_matches_lx_render(hall, cfg, lx, tmp_path):
    want = lx("render", "--openmw-cfg", cfg, "--cell", HALL, "--width", 64, "--height", 48,
              "--out", tmp_path / "x.png", "--json")["camera"]
    got = lxengine.frame_camera(hall, width=64, height=48)
    assert np.allclose(got["position"], want["position"], atol=1e-3)
    assert np.allclose(got["target"], want["target"], atol=1e-3)


def render_lx(lx, cfg, out, renderer, *extra):
    lx("render", "--openmw-cfg", cfg, "--cell", HALL, "--width", 64, "--height", 48, "--renderer", renderer,
       "--out", out, *extra)
    pil = pytest.importorskip("PIL.Image")
    with pil.open(out) as im:
        return np.asarray(im.convert("RGBA"))


def test_raster_render_matches_lx_render(hall, cfg, lx, tmp_path):
    try:
        got = lxengine.render(hall, width=64, height=48, renderer="raster")
    except lxengine.Error as e:  # no EGL / GL 3.3 on this machine
        pytest.skip(f"no headless OpenGL: {e}")
    assert got.shape == (48, 64, 4) and got.dtype == np.uint8
    want = render_lx(lx, cfg, tmp_path / "raster.png", "raster")
    assert np.array_equal(got, want)  # same driver, same options: the same pixels
    assert got[..., :3].std() > 1  # a picture, not a cleared frame


def test_raster_render_from_another_thread(hall):
    try:
        first = lxengine.render(hall, width=32, height=24)
    except lxengine.Error as e:
        pytest.skip(f"no headless OpenGL: {e}")
    out = {}
    t = threading.Thread(target=lambda: out.setdefault("img", lxengine.render(hall, width=32, height=24)))
    t.start()
    t.join()
    assert np.array_equal(out["img"], first)
    assert np.array_equal(lxengine.render(hall, width=32, height=24), first)


def test_trace_render_matches_lx_render(hall, cfg, lx, tmp_path):
    got = lxengine.render(hall, width=64, height=48, renderer="trace", spp=1)
    want = render_lx(lx, cfg, tmp_path / "trace.png", "trace", "--spp", 1)
    assert np.array_equal(got, want)


def test_render_rejects_bad_arguments(hall):
    with pytest.raises(ValueError):
        lxengine.render(hall, renderer="vulkan")
    with pytest.raises(ValueError):
        lxengine.render(hall, width=0)
    with pytest.raises(ValueError):
        lxengine.render(hall, camera={"position": (0, 0, 0)})


# --- real mod data -----------------------------------------------------------------


@pytest.fixture(scope="session")
def oaab_data(realdata):
    return realdata / "mods" / "oaab" / "Data Files"


@pytest.fixture(scope="session")
def oaab(oaab_data):
    return lxengine.World(data=[oaab_data], content=["OAAB_Data.esm", "OAAB_Cells.ESP"])


# README table (mods/): references per OAAB cell.
OAAB_REFS = {"OAAB_Oblivion": 221, "OAAB_Water": 61, "OAAB_Helper": 22, "OAAB_Dwemer": 706, "OAAB_CaveKwama": 151}


def test_oaab_cells_and_masters(oaab):
    cells = {c["name"]: c for c in oaab.cells()}
    for name, refs in OAAB_REFS.items():
        assert cells[name]["references"] == refs, name
        assert cells[name]["interior"]
    missing = {m.lower() for p, m in oaab.missing_masters if pathlib.Path(p).name.lower() == "oaab_cells.esp"}
    assert {"morrowind.esm", "tribunal.esm", "bloodmoon.esm"} <= missing


def test_oaab_scene_report(oaab, oaab_data, lx):
    # README: OAAB_Helper has 1 reference whose ID no loaded plugin defines, and 17 of its 18 models.
    s = oaab.scene("oaab_helper")
    assert sum(s.report["unresolved_ids"].values()) == 1
    assert len(s.report["missing_models"]) == 1
    want = lx("scene", "--data", oaab_data, "--content", "OAAB_Data.esm", "--content", "OAAB_Cells.ESP",
              "--cell", "OAAB_Helper", "--json")
    assert (s.report["references"], s.report["skipped"]) == (want["references"], want["skipped"])
    assert len(s.instances["mesh"]) == want["instances"] and s.triangle_count == want["triangles"]
