"""Archive against `lx bsa list/extract` and bsa/EXPECTED_bsa.json."""

import hashlib
import json

import pytest

import lxengine


def test_entries_match_lx_list(sample, lx):
    path = sample / "lxsample.bsa"
    want = lx("bsa", "list", path, "--json")
    a = lxengine.Archive.open(path)
    assert len(a) == len(want)
    got = [(e["name"], e["size"], e["offset"], e["hash"]) for e in a.entries]
    assert got == [(w["name"], w["size"], w["offset"], int(w["hash"], 16)) for w in want]


def test_read_matches_extracted_files(sample):
    a = lxengine.Archive.open(sample / "lxsample.bsa")
    data = (sample / "lxsample.bsa").read_bytes()
    for e in a.entries:
        loose = sample / "loose" / e["name"].replace("\\", "/")
        body = a.read(e["name"])
        assert body == loose.read_bytes(), e["name"]
        assert body == data[e["offset"]:e["offset"] + e["size"]]


def test_names_any_case_and_slash(sample):
    a = lxengine.Archive.open(sample / "lxsample.bsa")
    name = a.names()[0]
    other = name.upper().replace("\\", "/")
    assert other in a
    assert a.read(other) == a.read(name)
    assert a.entry(other)["name"] == name
    assert "meshes\\no\\such.nif" not in a
    with pytest.raises(KeyError):
        a.read("meshes\\no\\such.nif")


def test_truncated_archive_raises_format_error(sample, tmp_path, lx):
    data = (sample / "lxsample.bsa").read_bytes()
    bad = tmp_path / "cut.bsa"
    bad.write_bytes(data[:40])  # the header and part of the file table
    with pytest.raises(lxengine.FormatError) as e:
        lxengine.Archive.open(bad)
    assert e.value.path == str(bad)
    assert e.value.offset is not None
    r = lx("bsa", "list", bad, check=False)
    assert r.returncode != 0 and e.value.message in r.stderr


# --- real archives -----------------------------------------------------------------


@pytest.fixture(scope="session")
def expected_bsa(realdata):
    return json.loads((realdata / "bsa" / "EXPECTED_bsa.json").read_text())


def test_real_archives_match_expected(realdata, expected_bsa):
    for rel, want in expected_bsa["archives"].items():
        a = lxengine.Archive.open(realdata / "bsa" / rel)
        assert len(a) == want["num_files"], rel
        by_name = {e["name"]: e for e in a.entries}
        for f in want["files"]:
            e = by_name[f["name_cp1252"]]
            assert e["size"] == f["size"] and e["offset"] == f["abs_offset"], (rel, f["name_cp1252"])
            assert e["hash"] == (int(f["hash_lo"], 16) << 32) | int(f["hash_hi"], 16)
            assert hashlib.sha256(a.read(f["name_cp1252"])).hexdigest() == f["sha256"]


def test_loose_copies_are_byte_identical(realdata):
    root = realdata / "bsa" / "bsa_rs" / "tes3_read_test"
    a = lxengine.Archive.open(root / "test.bsa")
    assert a.read("share/License.txt") == (root / "share" / "License.txt").read_bytes()
    assert a.read("characters/character_0000.png") == (root / "characters" / "character_0000.png").read_bytes()


@pytest.mark.parametrize("rel", ["bsa_rs/tes3_invalid_test/invalid_magic.bsa",
                                 "bsa_rs/tes3_invalid_test/invalid_exhausted.bsa",
                                 "not_tes3/pyffi_oblivion_v103.bsa",
                                 "not_tes3/bsa_rs_fo4_guess.ba2"])
def test_invalid_archives_fail_cleanly(realdata, rel):
    path = realdata / "bsa" / rel
    with pytest.raises(lxengine.FormatError) as e:
        lxengine.Archive.open(path)
    assert e.value.path == str(path)
