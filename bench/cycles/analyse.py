#!/usr/bin/env python3
"""bench/cycles analysis (make bench-cycles; README.md beside this file).

  analyse.py camera FILE.glb                 lx render's --camera, --look-at and --fov for the file's camera
  analyse.py grey-tga FILE.tga               a 16x16 50% grey TGA (the stand-in texture, before lx image convert)
  analyse.py standins CHECK.json CELL DIR TEMPLATE.dds
                                             copies TEMPLATE to DIR/<path> for each texture of CELL that
                                             `lx check --json` found missing; prints the count
  analyse.py scene DIR [options]             reads one scene's renders, writes DIR/result.json
  analyse.py report OUT [options]            the table (Markdown, printed and written), the plot (PNG)
  analyse.py agree LX.exr CYCLES.exr [options]
                                             make test-blender's check: the two images agree

Only numpy (and matplotlib for the plot) besides the standard library; the
OpenEXR reader below reads what lxengine's --exr and Blender's OPEN_EXR
output write.

Conventions (README.md says why):
- Cycles' pixels are multiplied by 683 pi (SCALE) to be in lxengine's units.
- 'Lit' pixels: those where either reference is above 0 in some channel
  (the world is black; a pixel no light reaches is 0 in both).
- The mean lit value m: the mean over lit pixels and channels of the two
  references' average. Errors are given relative to m.
- A render's RMSE is against its own renderer's reference R = (A + B) / 2,
  two independent halves, less the reference's own noise:
  RMSE^2 = mean((X - R)^2) - mean((A - B)^2) / 4, over lit pixels and
  channels (X, A and B independent and unbiased for the same image).
"""

import argparse
import json
import math
import os
import re
import shutil
import struct
import sys
import zlib

import numpy as np

SCALE = 683.0 * math.pi  # Cycles' pixel x SCALE = lxengine's pixel (cycles_render.py)

# ----------------------------------------------------------------------------- EXR

_PIXEL = {0: ("<u4", 4), 1: ("<f2", 2), 2: ("<f4", 4)}  # UINT, HALF, FLOAT


def _exr_attributes(data):
    off = 8
    attrs = {}
    while True:
        end = data.index(b"\0", off)
        name = data[off:end].decode()
        off = end + 1
        if not name:
            return attrs, off
        end = data.index(b"\0", off)
        typ = data[off:end].decode()
        off = end + 1
        (size,) = struct.unpack_from("<i", data, off)
        off += 4
        attrs[name] = (typ, data[off:off + size])
        off += size


def _exr_channels(raw):
    out = []
    off = 0
    while raw[off:off + 1] != b"\0":
        end = raw.index(b"\0", off)
        name = raw[off:end].decode()
        ptype, _lin, _r, xs, ys = struct.unpack_from("<iB3sii", raw, end + 1)
        if xs != 1 or ys != 1:
            raise ValueError(f"channel {name}: subsampled channels are not supported")
        out.append((name, ptype))
        off = end + 1 + 16
    return out  # sorted by name in the file, as EXR keeps them


def _exr_unzip(block, expected):
    raw = np.frombuffer(zlib.decompress(block), dtype=np.uint8)
    if raw.size != expected:
        raise ValueError(f"ZIP block holds {raw.size} bytes, expected {expected}")
    # Undo the predictor (t[i] = t[i-1] + d[i] - 128), then the interleaving.
    d = raw.astype(np.int64)
    d[1:] -= 128
    t = (np.cumsum(d) & 0xFF).astype(np.uint8)
    half = (t.size + 1) // 2
    out = np.empty(t.size, dtype=np.uint8)
    out[0::2] = t[:half]
    out[1::2] = t[half:]
    return out.tobytes()


def read_exr(path):
    """Single-part scanline OpenEXR, HALF/FLOAT channels, NONE/ZIPS/ZIP:
    rows top to bottom, channels R, G, B, as float64 (h, w, 3)."""
    with open(path, "rb") as f:
        data = f.read()
    magic, version = struct.unpack_from("<iI", data, 0)
    if magic != 20000630:
        raise ValueError(f"{path}: not an OpenEXR file")
    if version & 0x1A00:
        raise ValueError(f"{path}: tiled, multi-part or deep files are not supported")
    attrs, off = _exr_attributes(data)
    chans = _exr_channels(attrs["channels"][1])
    (comp,) = struct.unpack("<B", attrs["compression"][1])
    xmin, ymin, xmax, ymax = struct.unpack("<iiii", attrs["dataWindow"][1])
    w, h = xmax - xmin + 1, ymax - ymin + 1
    lines = {0: 1, 2: 1, 3: 16}.get(comp)
    if lines is None:
        raise ValueError(f"{path}: compression {comp} is not supported (only NONE, ZIPS, ZIP)")
    nblocks = (h + lines - 1) // lines
    offsets = struct.unpack_from(f"<{nblocks}Q", data, off)
    planes = {name: np.empty((h, w), dtype=np.float64) for name, _ in chans}
    bytes_per_row = sum(_PIXEL[t][1] for _, t in chans) * w
    for boff in offsets:
        y, size = struct.unpack_from("<ii", data, boff)
        block = data[boff + 8:boff + 8 + size]
        row0 = y - ymin
        nrows = min(lines, h - row0)
        expected = bytes_per_row * nrows
        raw = block if (comp == 0 or size == expected) else _exr_unzip(block, expected)
        pos = 0
        for r in range(nrows):
            for name, t in chans:
                dt, sz = _PIXEL[t]
                planes[name][row0 + r] = np.frombuffer(raw, dtype=dt, count=w, offset=pos)
                pos += sz * w
    missing = [c for c in "RGB" if c not in planes]
    if missing:
        raise ValueError(f"{path}: channels {[c for c, _ in chans]}, no {missing}")
    return np.stack([planes["R"], planes["G"], planes["B"]], axis=-1)


# ----------------------------------------------------------------------------- glTF


def read_glb_json(path):
    with open(path, "rb") as f:
        data = f.read()
    magic, version, _length = struct.unpack_from("<4sII", data, 0)
    if magic != b"glTF" or version != 2:
        raise ValueError(f"{path}: not a glTF 2.0 binary")
    clen, ctype = struct.unpack_from("<II", data, 12)
    if ctype != 0x4E4F534A:
        raise ValueError(f"{path}: first chunk is not JSON")
    return json.loads(data[20:20 + clen].decode("utf-8"))


def _quat_rotate(q, v):
    x, y, z, w = q
    vx, vy, vz = v
    # t = 2 q.xyz x v; v' = v + w t + q.xyz x t
    tx, ty, tz = 2 * (y * vz - z * vy), 2 * (z * vx - x * vz), 2 * (x * vy - y * vx)
    return (vx + w * tx + (y * tz - z * ty), vy + w * ty + (z * tx - x * tz), vz + w * tz + (x * ty - y * tx))


def camera_args(glb):
    """--camera, --look-at (game units) and --fov (degrees) for the file's
    camera node 'view': glTF (x, y, z) metres = game (x, z, -y) / units_per_metre."""
    g = read_glb_json(glb)
    upm = g["asset"]["extras"]["units_per_metre"]
    node = next(n for n in g["nodes"] if n.get("name") == "view" and "camera" in n)
    cam = g["cameras"][node["camera"]]
    if "matrix" in node:
        raise ValueError("camera node with a matrix: not handled")
    q = node.get("rotation", [0, 0, 0, 1])
    t = node.get("translation", [0, 0, 0])
    fwd = _quat_rotate(q, (0.0, 0.0, -1.0))

    def game(p):
        return (p[0] * upm, -p[2] * upm, p[1] * upm)

    pos = game(t)
    f = game(fwd)
    n = math.sqrt(sum(c * c for c in f))
    target = tuple(pos[i] + 1000.0 * f[i] / n for i in range(3))
    fov = math.degrees(cam["perspective"]["yfov"])
    return ",".join(f"{v:.5f}" for v in pos), ",".join(f"{v:.5f}" for v in target), f"{fov:.6f}"


# ----------------------------------------------------------------------------- stand-in textures


def grey_tga(path, size=16, value=128):
    header = struct.pack("<BBBHHBHHHHBB", 0, 0, 2, 0, 0, 0, 0, 0, size, size, 32, 8)
    with open(path, "wb") as f:
        f.write(header + bytes([value, value, value, 255]) * (size * size))


def standins(check_json, cell, out_dir, template):
    """The textures `lx check --json` lists as unresolved for `cell`, as
    copies of template under out_dir, where lx's VFS looks first
    (vfs/resources.cpp: textures\\ or bookart\\, .dds first)."""
    with open(check_json) as f:
        check = json.load(f)
    cells = [c for c in check["cells"] if c.get("name", "").lower() == cell.lower()]
    if not cells:
        raise SystemExit(f"standins: cell {cell!r} not in {check_json}")
    n = 0
    for t in cells[0].get("textures", []):
        if t.get("resolved") is not None:
            continue
        p = t["name"].lower().replace("\\", "/")
        if not (p.startswith("textures/") or p.startswith("bookart/")):
            p = "textures/" + p.split("/textures/")[-1]
        p = os.path.splitext(p)[0] + ".dds"
        dst = os.path.join(out_dir, p)
        os.makedirs(os.path.dirname(dst), exist_ok=True)
        shutil.copyfile(template, dst)
        n += 1
    return n


# ----------------------------------------------------------------------------- metrics


def blocks(im, k=4):
    h, w = im.shape[:2]
    return im[:h // k * k, :w // k * k].reshape(h // k, k, w // k, k, -1).mean(axis=(1, 3))


def agreement(lx, cy, lx_noise_mse=0.0, cy_noise_mse=0.0):
    """lx and cy in the same units. Returns the figures the tolerance is on."""
    lit = (lx.max(axis=2) > 0) | (cy.max(axis=2) > 0)
    if not lit.any():
        raise ValueError("no lit pixel in either image")
    m = 0.5 * (lx[lit].mean() + cy[lit].mean())
    bl, bc = blocks(lx), blocks(cy)
    blit = blocks(lit[..., None].astype(float))[..., 0] > 0
    return {
        "lit_fraction": float(lit.mean()),
        "mean_lit_lx": float(lx[lit].mean()),
        "mean_lit_cycles": float(cy[lit].mean()),
        "mean_lit": float(m),
        "mean_ratio": float(lx[lit].mean() / cy[lit].mean()),
        "mad_rel": float(np.abs(lx - cy)[lit].mean() / m),
        "mad4_rel": float(np.abs(bl - bc)[blit].mean() / m),
        # What the two references' own noise alone would give (independent
        # Gaussian noise: E|x| = sqrt(2/pi) sigma), for reading mad_rel.
        "mad_noise_rel": float(math.sqrt(2 / math.pi) * math.sqrt(lx_noise_mse + cy_noise_mse) / m),
    }, lit, m


def rmse_rel(x, ref, ref_noise_mse, lit, m):
    raw = float(((x - ref)[lit] ** 2).mean())
    return math.sqrt(max(raw - ref_noise_mse, 0.0)) / m, math.sqrt(raw) / m


def time_to(points, target):
    """points: (seconds, rmse) in render order (more samples later). The time
    at which the log-log line through the measured points reaches target:
    interpolated between the two ladder points around the first crossing;
    else extrapolated along the least-squares log-log slope of the last
    three points (the first three, backwards, when even the first point is
    below the target). Returns (seconds, how) with how 'interpolated',
    'extrapolated' or 'extrapolated-back', or (None, why)."""
    pts = [(t, e) for t, e in points if t > 0 and e > 0]
    if len(pts) < 2:
        return None, "fewer than two ladder points"
    lt = [math.log(t) for t, _ in pts]
    le = [math.log(e) for _, e in pts]
    lg = math.log(target)
    for i in range(1, len(pts)):
        if le[i] <= lg < le[i - 1]:
            f = (lg - le[i - 1]) / (le[i] - le[i - 1])
            return math.exp(lt[i - 1] + f * (lt[i] - lt[i - 1])), "interpolated"
    if le[0] <= lg:
        idx, how = list(range(min(3, len(pts)))), "extrapolated-back"
    else:
        idx, how = list(range(max(0, len(pts) - 3), len(pts))), "extrapolated"
    xs = [lt[i] for i in idx]
    ys = [le[i] for i in idx]
    mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
    sxx = sum((x - mx) ** 2 for x in xs)
    slope = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sxx if sxx > 0 else 0.0
    if not slope < -0.05:
        slope = -0.5  # Monte Carlo's 1/sqrt(N) when the points say nothing usable
        how += " (slope -1/2)"
    j = idx[-1] if how.startswith("extrapolated") and not how.startswith("extrapolated-back") else idx[0]
    return math.exp(lt[j] + (lg - le[j]) / slope), f"{how}, slope {slope:.2f}"


# ----------------------------------------------------------------------------- blender log


def read_blender_log(path):
    """The events cycles_render.py printed, with Cycles' own 'Render time
    (without synchronization)' attached to each render."""
    events = []
    current = None
    with open(path, errors="replace") as f:
        for line in f:
            if line.startswith("cycles_render: "):
                ev = json.loads(line[len("cycles_render: "):])
                events.append(ev)
                if ev["event"] == "render-begin":
                    current = ev
                elif ev["event"] == "render-end":
                    ev["render_s"] = current.get("render_s") if current else None
                    current = None
                continue
            m = re.search(r"Render time \(without synchronization\): ([0-9.eE+-]+)", line)
            if m and current is not None:
                current["render_s"] = float(m.group(1))
    return events


# ----------------------------------------------------------------------------- scene


def scene(args):
    d = args.dir
    target = args.target
    cy_events = read_blender_log(os.path.join(d, "blender.log"))
    by = {e["event"]: e for e in cy_events if e["event"] in ("started", "setup", "done")}
    renders = {e["name"]: e for e in cy_events if e["event"] == "render-end"}
    for e in renders.values():
        if e.get("render_s") is None:
            raise SystemExit(f"{d}/blender.log: no 'Render time (without synchronization)' for {e['name']} "
                             "(was blender run with --debug-cycles?)")

    cA = read_exr(os.path.join(d, "cycles_refA.exr")) * SCALE
    cB = read_exr(os.path.join(d, "cycles_refB.exr")) * SCALE
    lA = read_exr(os.path.join(d, "lx_refA.exr"))
    lB = read_exr(os.path.join(d, "lx_refB.exr"))
    cR, lR = 0.5 * (cA + cB), 0.5 * (lA + lB)
    # Noise of the references (means of two halves): mean((A - B)^2) / 4, per pixel and channel.
    agree, lit, m = agreement(lR, cR)
    c_noise = float(((cA - cB)[lit] ** 2).mean()) / 4
    l_noise = float(((lA - lB)[lit] ** 2).mean()) / 4
    agree["mad_noise_rel"] = float(math.sqrt(2 / math.pi) * math.sqrt(c_noise + l_noise) / m)
    agree["ref_rmse_rel"] = {"lx": math.sqrt(l_noise) / m, "cycles": math.sqrt(c_noise) / m}
    agree["tolerance"] = {"mad4_rel": args.tol_mad4}
    agree["pass"] = bool(agree["mad4_rel"] <= args.tol_mad4)

    # lxengine's ladders: lx_l<LS>_s<SPP>.json/.exr (+ .wall: the process's wall seconds).
    ladders = {}
    for name in sorted(os.listdir(d)):
        mt = re.fullmatch(r"lx_l(\d+)(one)?_s(\d+)\.json", name)
        if not mt:
            continue
        ls, spp = int(mt.group(1)), int(mt.group(3))
        key = f"{ls} one" if mt.group(2) else str(ls)
        with open(os.path.join(d, name)) as f:
            js = json.load(f)
        wall = None
        wp = os.path.join(d, name[:-5] + ".wall")
        if os.path.exists(wp):
            with open(wp) as f:
                wall = float(f.read().strip())
        x = read_exr(os.path.join(d, name[:-5] + ".exr"))
        e, raw = rmse_rel(x, lR, l_noise, lit, m)
        ladders.setdefault(key, []).append({"spp": spp, "light_samples": ls, "light_pick": "one" if mt.group(2) else "every", "seconds": js["trace"]["seconds"],
                                           "wall_s": wall, "rmse_rel": e, "rmse_raw_rel": raw,
                                           "shadow_rays": js["trace"].get("shadow_rays"),
                                           "rays_per_second": js["trace"].get("rays_per_second")})
    lx = {"ladders": {}, "best": None}
    for ls, pts in sorted(ladders.items(), key=lambda kv: ladder_order(kv[0])):
        pts.sort(key=lambda p: p["spp"])
        t, how = time_to([(p["seconds"], p["rmse_rel"]) for p in pts], target)
        also = {f"{x:g}": time_to([(p["seconds"], p["rmse_rel"]) for p in pts], x) for x in args.also}
        lx["ladders"][ls] = {"points": pts, "time_to_target": t, "how": how, "also": also}
        if t is not None and (lx["best"] is None or t < lx["ladders"][lx["best"]]["time_to_target"]):
            lx["best"] = ls
    cyl = []
    for name, e in renders.items():
        if not name.startswith("s"):
            continue
        x = read_exr(os.path.join(d, f"cycles_{name}.exr")) * SCALE
        err, raw = rmse_rel(x, cR, c_noise, lit, m)
        cyl.append({"samples": e["samples"], "seconds": e["render_s"], "wall_s": e["wall_s"],
                    "sync_s": e["wall_s"] - e["render_s"], "rmse_rel": err, "rmse_raw_rel": raw})
    cyl.sort(key=lambda p: p["samples"])
    ct, chow = time_to([(p["seconds"], p["rmse_rel"]) for p in cyl], target)
    calso = {f"{x:g}": time_to([(p["seconds"], p["rmse_rel"]) for p in cyl], x) for x in args.also}
    best = lx["ladders"].get(lx["best"]) if lx["best"] else None
    meta = {}
    mp = os.path.join(d, "meta.json")
    if os.path.exists(mp):
        with open(mp) as f:
            meta = json.load(f)
    result = {
        "scene": args.name, "dir": d, "target_rmse_rel": target, **meta,
        "agreement": agree,
        "lx": lx,
        "cycles": {"ladder": cyl, "time_to_target": ct, "how": chow, "also": calso,
                   "startup_s": by.get("started", {}).get("startup_s"),
                   "import_s": by.get("setup", {}).get("import_s"),
                   "setup_s": by.get("setup", {}).get("setup_s"),
                   "materials": by.get("setup", {}).get("materials"),
                   "turned_faces": by.get("setup", {}).get("turned_faces"),
                   "single_sided_faces_against_normals": by.get("setup", {}).get("single_sided_faces_against_normals"),
                   "refs": {k: {"samples": renders[k]["samples"], "seconds": renders[k]["render_s"],
                                "wall_s": renders[k]["wall_s"]} for k in ("refA", "refB") if k in renders},
                   "blender": by.get("started", {}).get("blender")},
        "ratio": (best["time_to_target"] / ct) if best and ct else None,
        "also": {k: {"lx": best["also"][k] if best else None, "cycles": calso[k],
                     "ratio": (best["also"][k][0] / calso[k][0]) if best and best["also"][k][0] and calso[k][0] else None}
                 for k in calso},
    }
    with open(os.path.join(d, "result.json"), "w") as f:
        json.dump(result, f, indent=1, sort_keys=True)
    np.save(os.path.join(d, "refs.npy"), np.stack([lR, cR]).astype(np.float32))
    s = agree
    print(f"{args.name}: lit {s['lit_fraction'] * 100:.1f}%, mean lx/cycles {s['mean_ratio']:.4f}, "
          f"MAD {s['mad_rel'] * 100:.2f}% (4x4 blocks {s['mad4_rel'] * 100:.2f}%; the references' own RMSE: "
          f"lx {s['ref_rmse_rel']['lx'] * 100:.2f}%, Cycles {s['ref_rmse_rel']['cycles'] * 100:.2f}%): "
          f"{'agree' if s['pass'] else 'DISAGREE'} (tolerance: 4x4 MAD <= {args.tol_mad4 * 100:.0f}% of the mean lit value)")
    for ls, lad in lx["ladders"].items():
        print(f"  lx {ladder_label(ls)}: " + ", ".join(
            f"{p['spp']} spp {p['seconds']:.3f} s {p['rmse_rel'] * 100:.2f}%" for p in lad["points"])
            + f" -> {target * 100:g}% at {fmt_s(lad['time_to_target'])} ({lad['how']})")
    print("  cycles: " + ", ".join(f"{p['samples']} spp {p['seconds']:.3f} s {p['rmse_rel'] * 100:.2f}%" for p in cyl)
          + f" -> {target * 100:g}% at {fmt_s(ct)} ({chow})")
    if not agree["pass"]:
        print("  the references disagree: the times above are not a comparison of the same picture")
    elif result["ratio"]:
        print(f"  lx / cycles time to {target * 100:g}%: {result['ratio']:.3f}")
    for k, v in result["also"].items():
        if v["ratio"] and agree["pass"]:
            print(f"  to {float(k) * 100:g}%: lx {fmt_s(v['lx'][0])} ({v['lx'][1]}), cycles {fmt_s(v['cycles'][0])} "
                  f"({v['cycles'][1]}): {v['ratio']:.3f}")
    return 0


def ladder_order(key):
    """Ladder keys: "<light samples>" (--light-pick every) or "<light samples> one"."""
    parts = key.split()
    return ("one" in parts, int(parts[0]))


def ladder_label(key):
    if not key:
        return "n/a"
    ls = key.split()[0]
    text = f"{ls} light sample{'s' if ls != '1' else ''}"
    return text + (" to one drawn light" if key.endswith("one") else " per light")


def fmt_s(t):
    if t is None:
        return "n/a"
    return f"{t:.3g} s" if t < 100 else f"{t:.0f} s"


# ----------------------------------------------------------------------------- report


def report(args):
    results = []
    for d in args.scenes:
        with open(os.path.join(d, "result.json")) as f:
            results.append(json.load(f))
    target = results[0]["target_rmse_rel"]
    also = sorted(results[0].get("also", {}), key=float, reverse=True)
    lines = []
    lines.append(f"Target: RMSE {target * 100:g}% of the mean lit value, each renderer against its own reference "
                 "(the reference's own noise taken out); times are the render alone (lxengine's trace seconds, "
                 "Cycles' 'render time without synchronization').")
    lines.append("")
    head = ("| scene | size | threads | lit px | mean lx/Cycles | MAD, full (4x4 blocks) | agree | "
            f"lxengine best | lxengine to {target * 100:g}% | Cycles to {target * 100:g}% | lx / Cycles |")
    rule = "|---|---|---|---|---|---|---|---|---|---|---|"
    for k in also:
        head += f" lx to {float(k) * 100:g}% | Cycles to {float(k) * 100:g}% | lx / Cycles |"
        rule += "---|---|---|"
    lines += [head, rule]

    def star(how):
        if not how or "extra" not in how:
            return ""
        m = re.search(r"slope (-?[0-9.]+)", how)
        return f" * ({m.group(1)})" if m else " *"
    for r in results:
        a = r["agreement"]
        best = r["lx"]["best"]
        lb = r["lx"]["ladders"].get(best, {}) if best else {}
        if not a["pass"]:
            # No speed figure on two different pictures.
            lines.append(f"| {r['scene']} | {r.get('width')}x{r.get('height')} | {r.get('threads')} | "
                         f"{a['lit_fraction'] * 100:.0f}% | {a['mean_ratio']:.3f} | {a['mad_rel'] * 100:.1f}% "
                         f"({a['mad4_rel'] * 100:.1f}%) | **no** | the references disagree: no time is given |"
                         + " |" * (3 + 3 * len(also)))
            continue
        row = (f"| {r['scene']} | {r.get('width')}x{r.get('height')} | {r.get('threads')} | "
               f"{a['lit_fraction'] * 100:.0f}% | {a['mean_ratio']:.3f} | {a['mad_rel'] * 100:.1f}% "
               f"({a['mad4_rel'] * 100:.1f}%) | {'yes' if a['pass'] else '**no**'} | "
               f"{ladder_label(best)} | "
               f"{fmt_s(lb.get('time_to_target'))}{star(lb.get('how'))} | "
               f"{fmt_s(r['cycles']['time_to_target'])}{star(r['cycles']['how'])} | "
               + (f"{r['ratio']:.2f} |" if r["ratio"] else "n/a |"))
        for k in also:
            v = r["also"][k]
            row += (f" {fmt_s(v['lx'][0] if v['lx'] else None)}{star(v['lx'][1] if v['lx'] else None)} | "
                    f"{fmt_s(v['cycles'][0])}{star(v['cycles'][1])} | "
                    + (f"{v['ratio']:.2f} |" if v["ratio"] else "n/a |"))
        lines.append(row)
    lines.append("")
    lines.append("\\* extrapolated along the least-squares log-log slope (in brackets) of the last three ladder "
                 "points: the ladder does not reach that RMSE.")
    lines.append("")
    lines.append("| scene | Blender start-up | glTF import | scene set-up (script) | Cycles sync per render "
                 "(median) | lx process less tracing, per render (median) | Cycles references | "
                 "lxengine references | lxengine ladders |")
    lines.append("|---|---|---|---|---|---|---|---|---|")
    for r in results:
        c = r["cycles"]
        syncs = sorted(p["sync_s"] for p in c["ladder"])
        sync = syncs[len(syncs) // 2] if syncs else None
        refs = c.get("refs", {})
        over = sorted(p["wall_s"] - p["seconds"] for lad in r["lx"]["ladders"].values() for p in lad["points"]
                      if p.get("wall_s") is not None)
        lxo = over[len(over) // 2] if over else None
        lines.append(
            f"| {r['scene']} | {fmt_s(c['startup_s'])} | {fmt_s(c['import_s'])} | {fmt_s(c['setup_s'])} | "
            f"{fmt_s(sync)} | {fmt_s(lxo)} | " + " + ".join(f"{v['samples']} spp {fmt_s(v['seconds'])}" for v in refs.values())
            + f" | {r.get('lx_ref', '')} | " + "; ".join(
                f"ls {ls}: spp " + ",".join(str(p["spp"]) for p in lad["points"])
                for ls, lad in sorted(r["lx"]["ladders"].items(), key=lambda kv: ladder_order(kv[0]))) + " |")
    text = "\n".join(lines) + "\n"
    print(text)
    if args.md:
        with open(args.md, "w") as f:
            f.write(text)
    if args.png:
        plot(results, args.png)
    return 0 if all(r["agreement"]["pass"] for r in results) else 3


def plot(results, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    n = len(results)
    fig = plt.figure(figsize=(4.8 * n, 5.6), dpi=80)
    gs = fig.add_gridspec(2, 3 * n, height_ratios=[2.7, 0.9])
    for i, r in enumerate(results):
        ax = fig.add_subplot(gs[0, 3 * i:3 * i + 3])
        target = r["target_rmse_rel"]
        for ls, lad in sorted(r["lx"]["ladders"].items(), key=lambda kv: ladder_order(kv[0])):
            pts = lad["points"]
            best = ls == r["lx"]["best"]
            ax.loglog([p["seconds"] for p in pts], [p["rmse_rel"] * 100 for p in pts], "o-" if "one" in ls else "o--",
                      color="tab:blue", alpha=1.0 if best else 0.35, lw=2 if best else 1, ms=3,
                      label=f"lxengine, {ladder_label(ls)}" + (" (best)" if best else ""))
        cy = r["cycles"]["ladder"]
        ax.loglog([p["seconds"] for p in cy], [p["rmse_rel"] * 100 for p in cy], "s-", color="tab:orange", lw=2, ms=3,
                  label="Cycles (Blender " + str(r["cycles"].get("blender")) + ")")
        ax.axhline(target * 100, color="grey", ls="--", lw=1)
        for t, col in ((r["lx"]["ladders"].get(r["lx"]["best"], {}).get("time_to_target"), "tab:blue"),
                       (r["cycles"]["time_to_target"], "tab:orange")):
            if t:
                ax.axvline(t, color=col, ls=":", lw=1)
        ax.set_xlabel("render seconds (tracing alone)")
        ax.set_ylabel("RMSE, % of the mean lit value")
        title = f"{r['scene']} {r.get('width')}x{r.get('height')}, {r.get('threads')} threads"
        if r["ratio"]:
            title += f"\nlx / Cycles time to {target * 100:g}%: {r['ratio']:.2f}"
        ax.set_title(title, fontsize=9)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=7)
        refs = np.load(os.path.join(r["dir"], "refs.npy"))
        lR, cR = refs[0], refs[1]
        m = r["agreement"]["mean_lit"]
        k = 0.18 / max(m, 1e-9)

        def tm(x):
            return np.clip((x * k) ** (1 / 2.2), 0, 1)
        for j, (img, label) in enumerate(((tm(lR), "lxengine reference"), (tm(cR), "Cycles reference x 683 pi"),
                                          (None, "(lx - Cycles) / mean lit"))):
            a = fig.add_subplot(gs[1, 3 * i + j])
            if img is None:
                diff = (lR - cR).mean(axis=2) / m
                im = a.imshow(diff, cmap="coolwarm", vmin=-1, vmax=1, interpolation="nearest")
                fig.colorbar(im, ax=a, fraction=0.03, pad=0.02)
            else:
                a.imshow(img.astype(np.float32), interpolation="nearest")
            a.set_title(label, fontsize=7)
            a.set_xticks([])
            a.set_yticks([])
    fig.tight_layout()
    fig.savefig(path, dpi=80)
    if os.path.getsize(path) > 95_000:  # docs/cycles_rmse.png stays under 100 KB
        fig.savefig(path, dpi=68)
    print(f"wrote {path} ({os.path.getsize(path)} bytes)")


# ----------------------------------------------------------------------------- agree


def agree_cmd(args):
    lx = read_exr(args.lx)
    cy = read_exr(args.cycles) * SCALE
    if lx.shape != cy.shape:
        print(f"agree: lx {lx.shape[1]}x{lx.shape[0]} vs Cycles {cy.shape[1]}x{cy.shape[0]}")
        return 1
    a, _, _ = agreement(lx, cy)
    ok = a["mad4_rel"] <= args.tol_mad4
    print(f"agree: lit {a['lit_fraction'] * 100:.1f}%, mean lit lx {a['mean_lit_lx']:.5f} Cycles "
          f"{a['mean_lit_cycles']:.5f} (ratio {a['mean_ratio']:.4f}), MAD {a['mad_rel'] * 100:.2f}%, "
          f"4x4 blocks {a['mad4_rel'] * 100:.2f}% (tolerance: 4x4 MAD <= {args.tol_mad4 * 100:g}% of the mean lit "
          f"value): {'ok' if ok else 'FAILED'}")
    return 0 if ok else 1


# ----------------------------------------------------------------------------- main

# The agreement tolerance: the mean absolute difference of the two references,
# over 4x4-pixel blocks (which keeps the references' own noise and the two
# renderers' different texture filtering out of it), at most this fraction of
# the mean lit value. It also bounds the difference of the means. README.md
# says where the differences that remain come from.
TOL_MAD4 = 0.10


def main():
    ap = argparse.ArgumentParser(prog="analyse.py")
    sub = ap.add_subparsers(dest="cmd", required=True)
    p = sub.add_parser("camera")
    p.add_argument("glb")
    p = sub.add_parser("grey-tga")
    p.add_argument("path")
    p = sub.add_parser("standins")
    p.add_argument("check_json")
    p.add_argument("cell")
    p.add_argument("out_dir")
    p.add_argument("template")
    p = sub.add_parser("scene")
    p.add_argument("dir")
    p.add_argument("--name", required=True)
    p.add_argument("--target", type=float, default=0.10)
    p.add_argument("--also", type=float, nargs="*", default=[0.02],
                   help="further targets, reported too (extrapolated when the ladders do not reach them)")
    p.add_argument("--tol-mad4", type=float, default=TOL_MAD4)
    p = sub.add_parser("report")
    p.add_argument("scenes", nargs="+")
    p.add_argument("--md")
    p.add_argument("--png")
    p = sub.add_parser("agree")
    p.add_argument("lx")
    p.add_argument("cycles")
    p.add_argument("--tol-mad4", type=float, default=TOL_MAD4)
    args = ap.parse_args()
    if args.cmd == "camera":
        print(*camera_args(args.glb))
        return 0
    if args.cmd == "grey-tga":
        grey_tga(args.path)
        return 0
    if args.cmd == "standins":
        print(standins(args.check_json, args.cell, args.out_dir, args.template))
        return 0
    if args.cmd == "scene":
        return scene(args)
    if args.cmd == "report":
        return report(args)
    if args.cmd == "agree":
        return agree_cmd(args)
    return 2


if __name__ == "__main__":
    sys.exit(main())
