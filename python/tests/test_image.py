"""decode_image and image_info against `lx info`/`lx image convert` and the corpus's reference
pictures (read with Pillow, an independent decoder)."""

import json

import numpy as np
import pytest

import lxengine


def pil_rgba(path):
    image = pytest.importorskip("PIL.Image")
    with image.open(path) as im:
        return np.asarray(im.convert("RGBA"))


def max_diff(a, b):
    assert a.shape == b.shape
    return int(np.abs(a.astype(np.int16) - b.astype(np.int16)).max())


@pytest.fixture(scope="session")
def sample_textures(sample):
    dds = sorted((sample / "loose" / "textures").rglob("*.dds"))
    assert dds
    return dds


def test_info_matches_lx_info(sample_textures, lx):
    for path in sample_textures:
        want = lx("info", path, "--json")
        got = lxengine.image_info(path)
        assert (got["format"], got["pixel_format"]) == (want["format"], want["pixel_format"])
        assert (got["width"], got["height"], got["mip_levels"]) == (want["width"], want["height"], want["mips"])


def test_decode_matches_lx_convert(sample_textures, lx, tmp_path):
    for path in sample_textures[:4]:
        png = tmp_path / (path.stem + ".png")
        lx("image", "convert", path, png)
        got = lxengine.decode_image(path.read_bytes())
        assert got.dtype == np.uint8 and got.ndim == 3 and got.shape[2] == 4
        assert max_diff(got, pil_rgba(png)) == 0, path.name


def test_mip_levels(sample_textures):
    path = sample_textures[0]
    info = lxengine.image_info(path)
    top = lxengine.decode_image(path)
    assert top.shape == (info["height"], info["width"], 4)
    last = lxengine.decode_image(path, mip=info["mip_levels"] - 1)
    assert last.shape[:2] == (max(1, info["height"] >> (info["mip_levels"] - 1)),
                              max(1, info["width"] >> (info["mip_levels"] - 1)))
    with pytest.raises(IndexError):
        lxengine.decode_image(path, mip=info["mip_levels"])


def test_truncated_dds_raises_format_error(sample_textures, tmp_path):
    data = sample_textures[0].read_bytes()
    with pytest.raises(lxengine.FormatError) as e:
        lxengine.decode_image(data[:200], name="cut.dds")
    assert e.value.path == "cut.dds"
    assert e.value.offset is not None and e.value.offset <= len(data)
    with pytest.raises(lxengine.FormatError):
        lxengine.decode_image(b"not an image at all")


# --- real textures -----------------------------------------------------------------


def test_real_dds_match_their_references(realdata):
    expected = json.loads((realdata / "dds" / "EXPECTED_dds.json").read_text())
    compared = 0
    for rel, e in expected.items():
        path = realdata / "dds" / rel
        h = e["header"]
        if h.get("fourcc") == "DX10":  # refused on purpose: Morrowind never uses DX10 headers
            with pytest.raises(lxengine.FormatError, match="DX10"):
                lxengine.decode_image(path)
            continue
        got = lxengine.decode_image(path)
        assert got.shape[:2] == (h["height"], h["width"]), rel
        ref = e.get("reference", {}).get("file", "")
        if not ref.endswith(".png"):
            continue
        # README: DXT decoders may round where Pillow truncates, by at most 1 per channel.
        tolerance = 1 if (h.get("fourcc") or "").startswith("DXT") else 0
        assert max_diff(got, pil_rgba(path.parent / ref)) <= tolerance, rel
        compared += 1
    assert compared >= 20


def test_real_tga_match_their_references(realdata):
    root = realdata / "tga" / "pillow_common"
    files = sorted(root.glob("*.tga"))
    assert len(files) >= 20
    for path in files:
        size, mode = path.stem.split("_")[:2]  # 200x32_rgba_bl_rle -> 200x32_rgba.png
        assert max_diff(lxengine.decode_image(path), pil_rgba(root / f"{size}_{mode}.png")) == 0, path.name


# bmpsuite's good files and the reference each shows; its 8- and 16-bit references were
# made with slightly other colour values (off by one), so those are held within 1.
GOOD_BMPS = [("pal1.bmp", "pal1.png", 0), ("pal1wb.bmp", "pal1.png", 0), ("pal4.bmp", "pal4.png", 0),
             ("pal4rle.bmp", "pal4.png", 0), ("pal8.bmp", "pal8.png", 1), ("pal8rle.bmp", "pal8.png", 1),
             ("rgb16.bmp", "rgb16.png", 1), ("rgb24.bmp", "rgb24.png", 0), ("rgb32.bmp", "rgb24.png", 0)]


@pytest.mark.parametrize("name,ref,tolerance", GOOD_BMPS)
def test_real_bmp_match_their_references(realdata, name, ref, tolerance):
    got = lxengine.decode_image(realdata / "bmp" / "bmpsuite_g" / name)
    assert max_diff(got, pil_rgba(realdata / "bmp" / "bmpsuite_ref" / ref)) <= tolerance


def test_bad_bmps_fail_cleanly(realdata):
    # baddens1/2 only carry absurd pixels-per-metre values, which no decoder reads.
    bad = [p for p in sorted((realdata / "bmp" / "bmpsuite_b").glob("*.bmp")) if "baddens" not in p.name]
    assert len(bad) >= 10
    for path in bad:
        with pytest.raises((lxengine.FormatError, lxengine.RefusedError)) as e:
            lxengine.decode_image(path)
        assert e.value.path == str(path)
