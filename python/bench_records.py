#!/usr/bin/python3
"""Reading every record of a Morrowind-sized plugin: lxengine against plain Python.

    PYTHONPATH=build/release/python /usr/bin/python3 python/bench_records.py [--scale 1.0] [--file X.esm]

Writes the synthetic plugin with `lx esm generate` (deterministic; --scale 1.0 is about
Morrowind.esm's size) unless --file names one, then times, each best of --repeat runs:

  python   struct.unpack_from of every 16-byte record header on the mapped file, skipping
           the data
  open     lxengine: Plugin.open alone (map, check every subrecord header, index the IDs)
  records  lxengine: open, then visit every Record's type, ID, size and flags
  arrays   lxengine: open, then Plugin.headers(ids=True): the same columns as NumPy arrays
  decoded  lxengine: open and every record's decoded fields (or raw subrecords) as Python values

and prints the times and the ratios. Not run by the tests.
"""

import argparse
import mmap
import os
import pathlib
import struct
import subprocess
import sys
import tempfile
import time

HERE = pathlib.Path(__file__).resolve().parent
CHECKOUT = HERE.parent
# python/lxengine is the package's source half, without the extension: keep it from
# shadowing the built package, which comes from PYTHONPATH or else the release build.
sys.path = [p for p in sys.path if pathlib.Path(p or ".").resolve() != HERE]
sys.path.append(str(CHECKOUT / "build" / "release" / "python"))

import lxengine  # noqa: E402


def python_headers(path):
    # Mapped, as lxengine maps it: reading 80 MiB into a bytes object first would
    # cost the plain reader more than its loop does.
    with open(path, "rb") as f, mmap.mmap(f.fileno(), 0, access=mmap.ACCESS_READ) as data:
        unpack = struct.Struct("<4sIII").unpack_from
        pos, n, end = 0, 0, len(data)
        while pos < end:
            _type, size, _unused, _flags = unpack(data, pos)
            pos += 16 + size
            n += 1
    return n - 1  # the TES3 header is not a record of the plugin's own


def lxengine_open(path):
    return len(lxengine.Plugin.open(path))


def lxengine_headers(path):
    n = 0
    for r in lxengine.Plugin.open(path):
        r.type, r.id, r.size, r.flags
        n += 1
    return n


def lxengine_arrays(path):
    h = lxengine.Plugin.open(path).headers(ids=True)
    return len(h["offset"])


def lxengine_decoded(path):
    n = 0
    for r in lxengine.Plugin.open(path):
        if r.fields is None:
            r.subrecords
        n += 1
    return n


def best(fn, path, repeat):
    times, count = [], None
    for _ in range(repeat):
        t = time.perf_counter()
        count = fn(path)
        times.append(time.perf_counter() - t)
    return min(times), count


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--scale", type=float, default=1.0, help="lx esm generate --scale (1.0: Morrowind-sized)")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--file", help="time this plugin instead of generating one")
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--lx", default=os.environ.get("LX_BINARY", str(CHECKOUT / "build/release/apps/lx/lx")))
    a = ap.parse_args()

    with tempfile.TemporaryDirectory() as tmp:
        path = a.file
        if not path:
            path = os.path.join(tmp, "synthetic.esm")
            subprocess.run([a.lx, "-q", "esm", "generate", path, "--scale", str(a.scale), "--seed", str(a.seed)],
                           check=True, stdout=subprocess.DEVNULL)
        size = os.path.getsize(path)
        py_t, py_n = best(python_headers, path, a.repeat)
        op_t, op_n = best(lxengine_open, path, a.repeat)
        hd_t, hd_n = best(lxengine_headers, path, a.repeat)
        ar_t, ar_n = best(lxengine_arrays, path, a.repeat)
        de_t, de_n = best(lxengine_decoded, path, a.repeat)
        if not py_n == op_n == hd_n == ar_n == de_n:
            sys.exit(f"record counts differ: python {py_n}, lxengine {hd_n} / {ar_n} / {de_n}")
        what = a.file or f"synthetic plugin, scale {a.scale}, seed {a.seed}"
        print(f"{what}: {size / 2**20:.1f} MiB, {py_n} records, best of {a.repeat}")
        print(f"  python struct headers:        {py_t * 1000:9.1f} ms")
        for label, t in (("lxengine open (index) only:", op_t), ("lxengine Record objects:", hd_t),
                         ("lxengine headers() arrays:", ar_t), ("lxengine decoded fields:", de_t)):
            print(f"  {label:<29} {t * 1000:9.1f} ms   ({t / py_t:.2f}x the plain-Python time)")


if __name__ == "__main__":
    main()
