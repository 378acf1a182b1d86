"""Fixtures for the lxengine Python tests.

The expected values come from the lx tool (its --json output) or from the real-data
corpus's EXPECTED_*.json files, never from lxengine's own Python side.

Environment (set by CTest, see python/CMakeLists.txt):
  PYTHONPATH   the build folder holding the lxengine package
  LX_BINARY    the lx tool (default: build/release/apps/lx/lx in the checkout)
  LX_REALDATA  the real third-party files (default: ../shared/realdata beside the checkout)
"""

import json
import os
import pathlib
import subprocess
import sys

import pytest

CHECKOUT = pathlib.Path(__file__).resolve().parents[2]

try:
    import lxengine  # noqa: F401
except ImportError:  # run by hand from the checkout: use the release build tree
    sys.path.insert(0, str(CHECKOUT / "build" / "release" / "python"))
    import lxengine  # noqa: F401


def _lx_path():
    return pathlib.Path(os.environ.get("LX_BINARY") or CHECKOUT / "build" / "release" / "apps" / "lx" / "lx")


@pytest.fixture(scope="session")
def lx():
    """Runs the lx tool: lx("esm", "stats", path, "--json") -> parsed JSON (or the text without --json)."""
    exe = _lx_path()
    if not exe.exists():
        pytest.skip(f"the lx tool is not built ({exe}); set LX_BINARY")

    def run(*args, check=True):
        r = subprocess.run([str(exe), "-q", *map(str, args)], capture_output=True, text=True)
        if check and r.returncode not in (0, 1):  # 1: finished with warnings
            raise AssertionError(f"lx {' '.join(map(str, args))} failed ({r.returncode}): {r.stderr}")
        if not check:
            return r
        return json.loads(r.stdout) if "--json" in args else r.stdout

    return run


@pytest.fixture(scope="session")
def sample(tmp_path_factory, lx):
    """`lx sample` written once per session, with the BSA's files also extracted under loose/."""
    d = tmp_path_factory.mktemp("sample")
    lx("sample", d)
    lx("bsa", "extract", d / "lxsample.bsa", d / "loose")
    return d


@pytest.fixture(scope="session")
def realdata():
    env = os.environ.get("LX_REALDATA")
    root = pathlib.Path(env) if env else CHECKOUT.parent / "shared" / "realdata"
    if not (root / "README.md").exists():
        pytest.skip(f"no real data at {root} (set LX_REALDATA)")
    return root

