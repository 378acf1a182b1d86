"""Plugin and Record against `lx esm stats/dump --json` and esm/EXPECTED_records.json."""

import json

import numpy as np
import pytest

import lxengine

# Fields that `lx esm dump --json` prints as hex text where lxengine gives ints.
HEX_FLAGS = {"CELL", "LAND", "LIGH"}


def jsonish(v):
    if isinstance(v, dict):
        return {k: jsonish(x) for k, x in v.items()}
    if isinstance(v, (list, tuple)):
        return [jsonish(x) for x in v]
    return v


def shortest(x):
    """A float32 as the shortest decimal that reads back as it, as lx prints floats."""
    return float(repr(np.float32(x)))


def as_dump(rec):
    """Record.to_dict() reshaped to what `lx esm dump --json` prints for the same record."""
    d = rec.to_dict()
    out = {k: jsonish(v) for k, v in d.items() if k not in ("fields", "subrecords")}
    out["flags"] = f"0x{d['flags']:X}"
    if d["type"] in ("SKIL", "MGEF"):
        out["index"] = rec.index
    if "subrecords" in d:
        out["subrecords"] = [{"tag": s["tag"], "size": len(s["data"])} for s in d["subrecords"]]
        return out
    f = dict(d["fields"])
    if d["type"] in HEX_FLAGS:
        f["flags"] = f"0x{f['flags']:X}"
    if "other" in f:
        f["other"] = [{"tag": t, "size": len(b)} for t, b in f["other"]]
    if d["type"] == "LAND":
        heights, offset = f.pop("heights", None), f.pop("height_offset", None)
        if heights is not None:
            f["heights"] = {"offset": offset, "min": shortest(heights.min()), "max": shortest(heights.max())}
        for key in ("normals", "colors", "world_map"):
            f["has_" + key] = f.pop(key, None) is not None
        if "textures" in f:
            f["textures"] = f["textures"].tolist()
    out["fields"] = jsonish(f)
    return out


@pytest.fixture(scope="session")
def sample_esm(sample):
    return sample / "lxsample.esm"


def test_header_matches_lx_stats(sample_esm, lx):
    want = lx("esm", "stats", sample_esm, "--json")
    p = lxengine.Plugin.open(sample_esm)
    assert p.author == want["author"]
    assert p.description == want["description"]
    assert p.version == want["version"]
    assert p.file_type == want["file_type"] and p.type == want["type"]
    assert p.record_count == want["hedr_record_count"]
    assert p.masters == want["masters"]
    assert len(p) == want["records"]
    assert p.types == want["types"]


@pytest.mark.parametrize("name", ["lxsample.esm", "lxsample_patch.esp"])
def test_every_record_matches_lx_dump(sample, lx, name):
    want = lx("esm", "dump", sample / name, "--json")
    p = lxengine.Plugin.open(sample / name)
    got = [as_dump(p.header_record)] + [as_dump(r) for r in p]
    assert len(got) == len(want)
    for g, w in zip(got, want):
        assert g == w, f"{w['type']} {w['id']} at {w['offset']}"


def test_lookup_by_type_and_id(sample_esm, lx):
    p = lxengine.Plugin.open(sample_esm)
    lights = p.records("LIGH")
    assert len(lights) == lx("esm", "stats", sample_esm, "--json")["types"]["LIGH"]
    first = lights[0]
    want = lx("esm", "dump", sample_esm, "--type", "LIGH", "--id", first.id, "--json")
    assert len(want) == 1
    # IDs are case-insensitive, as in the game.
    found = p.record("LIGH", first.id.upper())
    assert found is not None and found.offset == want[0]["offset"]
    assert found.fields["radius"] == want[0]["fields"]["radius"]
    assert found.fields["color"] == tuple(want[0]["fields"]["color"])
    assert p.record("LIGH", "no such light") is None
    assert p.record("STAT", first.id) is None  # right ID, other type
    with pytest.raises(ValueError):
        p.records("LIGHT")


def test_iteration_indexing_and_raw_bytes(sample_esm):
    data = sample_esm.read_bytes()
    p = lxengine.Plugin.open(sample_esm)
    records = list(p)
    assert len(records) == len(p)
    assert records[-1].offset == p[-1].offset
    for r in records:
        raw = r.raw
        assert raw == data[r.offset:r.offset + 16 + r.size]
        assert raw[:4] == r.type.encode()
        # Subrecords: 8-byte headers and their data, tiling the record exactly.
        assert sum(8 + len(b) for _, b in r.subrecords) == r.size
        assert len(r.subrecords) == r.subrecord_count
    with pytest.raises(IndexError):
        p[len(p)]


def test_header_arrays_match_lx_dump(sample_esm, lx):
    want = lx("esm", "dump", sample_esm, "--json")[1:]  # without TES3
    h = lxengine.Plugin.open(sample_esm).headers(ids=True)
    assert h["offset"].dtype == np.uint64 and h["type"].dtype == np.dtype("S4")
    assert [t.decode() for t in h["type"]] == [w["type"] for w in want]
    assert h["offset"].tolist() == [w["offset"] for w in want]
    assert h["size"].tolist() == [w["size"] for w in want]
    assert [f"0x{f:X}" for f in h["flags"]] == [w["flags"] for w in want]
    assert h["subrecord_count"].tolist() == [w["subrecord_count"] for w in want]
    assert h["id"] == [w["id"] for w in want]


def test_from_bytes_reads_the_same(sample_esm):
    a = lxengine.Plugin.open(sample_esm)
    b = lxengine.Plugin.from_bytes(sample_esm.read_bytes(), name="copy.esm")
    assert b.name == "copy.esm"
    assert [r.to_dict()["offset"] for r in a] == [r.to_dict()["offset"] for r in b]
    assert a.types == b.types


def test_land_arrays(sample_esm, lx):
    p = lxengine.Plugin.open(sample_esm)
    want = {tuple(j["fields"]["grid"]): j["fields"] for j in lx("esm", "dump", sample_esm, "--type", "LAND", "--json")}
    lands = p.records("LAND")
    assert len(lands) == len(want) > 0
    for r in lands:
        f = r.fields
        w = want[f["grid"]]
        assert f["heights"].shape == (65, 65) and f["heights"].dtype == np.float32
        assert shortest(f["heights"].max()) == w["heights"]["max"]
        assert shortest(f["heights"].min()) == w["heights"]["min"]
        if "textures" in w:
            assert f["textures"].tolist() == w["textures"]


def test_truncated_plugin_raises_format_error_with_offset(sample_esm, tmp_path, lx):
    data = sample_esm.read_bytes()
    p = lxengine.Plugin.open(sample_esm)
    cell = p.records("CELL")[1]
    # Cut in the middle of a record: its header promises bytes that are not there.
    bad = tmp_path / "cut.esm"
    bad.write_bytes(data[:cell.offset + 16 + cell.size // 2])
    with pytest.raises(lxengine.FormatError) as e:
        lxengine.Plugin.open(bad)
    assert isinstance(e.value, ValueError)
    assert e.value.path == str(bad)
    assert e.value.offset is not None
    # The CLI reports the same failure, at the same place.
    r = lx("esm", "stats", bad, check=False)
    assert r.returncode != 0
    assert f"0x{e.value.offset:X}" in r.stderr
    assert e.value.message in r.stderr


def test_missing_file_is_an_os_error(tmp_path):
    with pytest.raises(OSError) as e:
        lxengine.Plugin.open(tmp_path / "absent.esm")
    assert isinstance(e.value, lxengine.IoError)
    assert e.value.path == str(tmp_path / "absent.esm")


def test_unknown_encoding_is_refused(sample_esm):
    with pytest.raises(ValueError):
        lxengine.Plugin.open(sample_esm, encoding="utf-16")


# --- real plugins ----------------------------------------------------------------


@pytest.fixture(scope="session")
def expected_records(realdata):
    return json.loads((realdata / "esm" / "EXPECTED_records.json").read_text())


def test_real_plugins_match_expected(realdata, expected_records):
    for rel, want in expected_records.items():
        p = lxengine.Plugin.open(realdata / "esm" / rel)
        assert p.version == pytest.approx(want["header"]["version"], rel=1e-6), rel
        assert p.file_type == want["header"]["file_type"], rel
        assert p.record_count == want["header"]["num_records_field"], rel
        assert p.masters == want["masters"], rel
        assert len(p) == want["num_records_actual"], rel
        assert p.types == want["record_types"], rel
        for r, w in zip(p, want.get("records", [])):  # every record listed for small files only
            assert (r.type, r.offset, r.size, r.flags) == (w["type"], w["offset"], w["size"], w["flags"]), rel
            # The corpus's reader keys INFO by its NAME (the response text); lxengine by INAM, as OpenMW
            # does. SKIL and MGEF have no NAME (lxengine gives their INDX as `index`).
            if w.get("id") is not None and r.type not in ("SKIL", "MGEF", "INFO"):
                assert r.id == w["id"], (rel, w)
            tags = [t for t, _ in r.subrecords]
            if w["subs"].endswith(" subrecords"):  # long tag lists are given as a count
                assert len(tags) == int(w["subs"].split()[0]), (rel, w)
            else:
                assert "".join(tags) == w["subs"], (rel, w)


def test_all_types_plugin_matches_lx_dump(realdata, lx):
    path = realdata / "esm" / "greatness7_tes3" / "all_types.esp"
    want = lx("esm", "dump", path, "--json")
    p = lxengine.Plugin.open(path)
    got = [as_dump(p.header_record)] + [as_dump(r) for r in p]
    assert got == want


def test_hedr_count_is_not_trusted(realdata):
    # README: OpenMW-CS wrote 1852 records and a HEDR count of 1824.
    p = lxengine.Plugin.open(realdata / "esm" / "openmw_example_suite" / "template.omwgame")
    assert len(p) == 1852
    assert p.record_count == 1824


def test_oblivion_plugin_is_refused(realdata):
    path = realdata / "esm" / "not_tes3" / "pyffi_tes4_oblivion.esp"
    with pytest.raises(lxengine.FormatError) as e:
        lxengine.Plugin.open(path)
    assert e.value.path == str(path)
    assert "TES4" in str(e.value)


@pytest.mark.parametrize("encoding", ["win1252", "win1251"])
def test_code_page_text_matches_lx(realdata, lx, encoding):
    # Blank.esp's description is cp1252 text ("€ƒŠ" in cp1252); read as cp1251 it is other letters.
    path = realdata / "esm" / "ortham_testing_plugins" / "Blank.esp"
    want = lx("esm", "stats", path, "--encoding", encoding, "--json")
    p = lxengine.Plugin.open(path, encoding=encoding)
    assert p.description == want["description"] and p.encoding == encoding
    assert any(ord(c) > 127 for c in p.description)
