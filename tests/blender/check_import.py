# Blender as a real glTF client: imports the .glb that `lx export` wrote and
# checks it against the file itself (its JSON chunk, read here with the
# standard library only) and against `lx export --json` / `lx cells --json`.
#
#   blender -b --factory-startup --python-exit-code 1 \
#       --python tests/blender/check_import.py -- HALL.glb EXPORT.json [CELLS.json]
#
# Environment: LX_BLENDER_T0 (the shell's start time, date +%s.%N: prints
# how long Blender took to start), LX_BLENDER_THREADS (Cycles threads, default 2),
# LX_BLENDER_SAMPLES (default 16), LX_BLENDER_RENDER (output PNG; default
# render.png beside the .glb).
#
# What Blender 3.4's importer (io_scene_gltf2 3.4.50, under
# /usr/share/blender/scripts/addons/io_scene_gltf2 on Debian) does with what
# this checks:
# - KHR_lights_punctual point light: blender/imp/gltf2_blender_light.py,
#   _calc_energy_pointlike() (line 64, the default 'SPEC' lighting mode):
#       energy [W] = intensity [cd] / PBR_WATTS_TO_LUMENS * 4 * pi
#   with PBR_WATTS_TO_LUMENS = 683 (blender/com/gltf2_blender_conversion.py,
#   line 8). The colour is copied as is (line 32). `range` is not imported
#   at all (line 34: "# TODO range"): the light keeps Blender's defaults
#   (use_custom_distance off, shadow_soft_size 0.25 m). The light's extras
#   become custom properties of the light data (line 36), the node's extras
#   custom properties of the object (gltf2_blender_node.py, line 87); a
#   JSON true becomes the integer 1.
# - Camera (gltf2_blender_camera.py): angle_y = yfov, sensor_fit VERTICAL;
#   aspectRatio is ignored ("# TODO: fov/aspect ratio") and the scene camera
#   and the render resolution are left alone, so this script sets them.
# - Axes: Blender (x, y, z) = glTF (x, -z, y) (gltf2_blender_gltf.py).
# - Embedded images are packed; names are the glTF image names.

import json
import math
import os
import re
import struct
import sys
import time
import warnings
from collections import Counter

# Blender 3.4's glTF importer uses numpy.bool (gltf2_blender_mesh.py), which
# numpy 1.24 (Debian 12) removed; it is numpy.bool_ under the old name.
import numpy
with warnings.catch_warnings():
    warnings.simplefilter("ignore")
    if not hasattr(numpy, "bool"):
        numpy.bool = numpy.bool_

import bpy
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from lx_blender import black_world, clear_scene  # noqa: E402

if os.environ.get("LX_BLENDER_T0"):
    print(f"check_import: Blender started in {time.time() - float(os.environ['LX_BLENDER_T0']):.2f} s", flush=True)

PBR_WATTS_TO_LUMENS = 683.0  # as in io_scene_gltf2 3.4
COLOUR_TOL = 1e-3

failures = []


def check(cond, msg):
    if not cond:
        failures.append(msg)
        print("check_import: FAIL: " + msg, flush=True)
    return cond


def die(msg):
    print("check_import: FAIL: " + msg, flush=True)
    sys.exit(1)


# ---------------------------------------------------------------- arguments
argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
if len(argv) < 2:
    die("usage: blender -b --python check_import.py -- FILE.glb EXPORT.json [CELLS.json]")
glb_path, export_json_path = argv[0], argv[1]
cells_json_path = argv[2] if len(argv) > 2 else None
out_dir = os.path.dirname(os.path.abspath(glb_path))
render_path = os.environ.get("LX_BLENDER_RENDER") or os.path.join(out_dir, "render.png")
threads = int(os.environ.get("LX_BLENDER_THREADS") or 2)
samples = int(os.environ.get("LX_BLENDER_SAMPLES") or 16)

with open(export_json_path) as f:
    export = json.load(f)


# ------------------------------------------- the file, read independently
def read_glb(path):
    with open(path, "rb") as f:
        data = f.read()
    if len(data) < 20:
        die(f"{path}: {len(data)} bytes, too short for a GLB")
    magic, version, length = struct.unpack_from("<4sII", data, 0)
    if magic != b"glTF" or version != 2:
        die(f"{path}: not a glTF 2.0 binary (magic {magic!r}, version {version})")
    if length != len(data):
        die(f"{path}: header length {length} != file size {len(data)}")
    chunks = []
    off = 12
    while off + 8 <= length:
        clen, ctype = struct.unpack_from("<II", data, off)
        chunks.append((ctype, data[off + 8:off + 8 + clen]))
        off += 8 + clen
    if not chunks or chunks[0][0] != 0x4E4F534A:  # 'JSON'
        die(f"{path}: first chunk is not JSON")
    doc = json.loads(chunks[0][1].decode("utf-8"))
    binary = next((c for t, c in chunks[1:] if t == 0x004E4942), b"")  # 'BIN\0'
    return doc, binary


gltf, gltf_bin = read_glb(glb_path)
nodes = gltf.get("nodes", [])
file_lights = gltf.get("extensions", {}).get("KHR_lights_punctual", {}).get("lights", [])


def mat_mul(a, b):  # 4x4, row-major lists
    return [[sum(a[i][k] * b[k][j] for k in range(4)) for j in range(4)] for i in range(4)]


def node_matrix(n):
    if "matrix" in n:  # glTF stores it column-major
        m = n["matrix"]
        return [[m[c * 4 + r] for c in range(4)] for r in range(4)]
    tx, ty, tz = n.get("translation", [0, 0, 0])
    x, y, z, w = n.get("rotation", [0, 0, 0, 1])
    sx, sy, sz = n.get("scale", [1, 1, 1])
    r = [[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
         [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
         [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]]
    s = (sx, sy, sz)
    return [[r[i][0] * s[0], r[i][1] * s[1], r[i][2] * s[2], (tx, ty, tz)[i]] for i in range(3)] + [[0, 0, 0, 1]]


parent = {}
for i, n in enumerate(nodes):
    for c in n.get("children", []):
        parent[c] = i


def world_matrix(i):
    m = node_matrix(nodes[i])
    while i in parent:
        i = parent[i]
        m = mat_mul(node_matrix(nodes[i]), m)
    return m


def blender_location(i):
    """The node's world position in Blender's axes (z up)."""
    m = world_matrix(i)
    x, y, z = m[0][3], m[1][3], m[2][3]
    return (x, -z, y)


mesh_nodes = [i for i, n in enumerate(nodes) if "mesh" in n]
light_nodes = [i for i, n in enumerate(nodes)
               if "KHR_lights_punctual" in n.get("extensions", {})]
camera_nodes = [i for i, n in enumerate(nodes) if "camera" in n]

# The lights the file should hold: the cell's lights (lx cells) less the
# negative ones the exporter reported dropping.
dropped = 0
for w in export.get("warnings", []):
    m = re.search(r"(\d+) negative lights? dropped", w)
    if m:
        dropped += int(m.group(1))
cell_lights = None
if cells_json_path:
    with open(cells_json_path) as f:
        cells = json.load(f)
    match = [c for c in cells if c.get("name", "").lower() == str(export.get("cell", "")).lower()]
    if check(len(match) == 1, f"cell {export.get('cell')!r} appears {len(match)} times in {cells_json_path}"):
        cell_lights = match[0]["lights"]
expected_lights = (cell_lights - dropped) if cell_lights is not None else export.get("lights")

print(f"check_import: file: {len(nodes)} nodes ({len(mesh_nodes)} mesh, {len(light_nodes)} light, "
      f"{len(camera_nodes)} camera), {len(file_lights)} lights, {len(gltf.get('images', []))} images; "
      f"cell lights {cell_lights}, dropped {dropped}, expected lights {expected_lights}", flush=True)

# The file against lx export's own summary.
check(export.get("nodes") == len(nodes),
      f"export JSON nodes {export.get('nodes')} != glTF nodes {len(nodes)}")
check(len(mesh_nodes) == export.get("nodes", 0) - len(light_nodes) - len(camera_nodes),
      f"glTF mesh nodes {len(mesh_nodes)} != export JSON nodes {export.get('nodes')} - "
      f"{len(light_nodes)} light nodes - {len(camera_nodes)} camera nodes")
check(len(file_lights) == expected_lights,
      f"glTF KHR_lights_punctual lights {len(file_lights)} != expected {expected_lights} "
      f"(cell lights {cell_lights} - {dropped} dropped)")
check(len(light_nodes) == expected_lights,
      f"glTF nodes with a light {len(light_nodes)} != expected {expected_lights}")
check(export.get("lights") == expected_lights,
      f"export JSON lights {export.get('lights')} != expected {expected_lights}")
check(len(gltf.get("images", [])) == export.get("textures"),
      f"glTF images {len(gltf.get('images', []))} != export JSON textures {export.get('textures')}")
check(len(camera_nodes) == 1, f"{len(camera_nodes)} camera nodes in the file, expected 1")

# ------------------------------------------------------------------ import
# Everything counted below comes from the file.
clear_scene(bpy)

t0 = time.monotonic()
try:
    result = bpy.ops.import_scene.gltf(filepath=os.path.abspath(glb_path))
except Exception as e:  # the importer raises on what it rejects
    die(f"Blender's glTF importer failed: {type(e).__name__}: {e}")
import_s = time.monotonic() - t0
if result != {"FINISHED"}:
    die(f"Blender's glTF importer returned {result}")
print(f"check_import: imported in {import_s:.2f} s", flush=True)

bpy.context.view_layer.update()  # matrix_world of everything imported
objects = list(bpy.data.objects)
by_type = Counter(o.type for o in objects)
mesh_objs = [o for o in objects if o.type == "MESH"]
light_objs = [o for o in objects if o.type == "LIGHT"]
camera_objs = [o for o in objects if o.type == "CAMERA"]


def plain(v):
    """A custom property's value as plain Python (JSON-like)."""
    if hasattr(v, "to_dict"):
        v = v.to_dict()
    elif hasattr(v, "to_list"):
        v = v.to_list()
    if isinstance(v, dict):
        return {k: plain(x) for k, x in v.items()}
    if isinstance(v, (list, tuple)):
        return [plain(x) for x in v]
    return v


def json_as_blender(v):
    """What a JSON value becomes as a Blender custom property (true -> 1)."""
    if isinstance(v, bool):
        return int(v)
    if isinstance(v, dict):
        return {k: json_as_blender(x) for k, x in v.items()}
    if isinstance(v, list):
        return [json_as_blender(x) for x in v]
    return v


def custom_props(idblock):
    return {k: plain(idblock[k]) for k in idblock.keys()
            if k not in ("cycles", "cycles_visibility", "cycles_curves")}


def key_of(d):
    return json.dumps(d, sort_keys=True)


def dist(a, b):
    return math.sqrt(sum((x - y) ** 2 for x, y in zip(a, b)))


def base_name(blender_name, names):
    """Blender appends .001, .002 ... to duplicate names."""
    if blender_name in names:
        return blender_name
    m = re.match(r"^(.*)\.\d{3,}$", blender_name)
    return m.group(1) if m and m.group(1) in names else blender_name


# ------------------------------------------------------------ mesh objects
check(len(mesh_objs) == len(mesh_nodes),
      f"Blender imported {len(mesh_objs)} mesh objects, the file has {len(mesh_nodes)} nodes with a mesh")
check(len(mesh_objs) == export.get("nodes", 0) - len(light_nodes) - len(camera_nodes),
      f"Blender imported {len(mesh_objs)} mesh objects != export JSON nodes {export.get('nodes')} - "
      f"{len(light_nodes)} lights - {len(camera_nodes)} cameras")
names = {nodes[i].get("name", "") for i in mesh_nodes}
want = Counter((nodes[i].get("name", ""), key_of(json_as_blender(nodes[i].get("extras", {}))))
               for i in mesh_nodes)
got = Counter((base_name(o.name, names), key_of(custom_props(o))) for o in mesh_objs)
if not check(want == got, "mesh objects' names and custom properties differ from the file's node names and extras"):
    for k in list((want - got).keys())[:5]:
        print(f"check_import:   in the file, not in Blender: {k}")
    for k in list((got - want).keys())[:5]:
        print(f"check_import:   in Blender, not in the file: {k}")
# Each mesh object where its node is (matched by name and extras, which
# hold the reference's refnum).
by_key = {}
for i in mesh_nodes:
    by_key.setdefault((nodes[i].get("name", ""), key_of(json_as_blender(nodes[i].get("extras", {})))), []).append(i)
misplaced = []
for o in mesh_objs:
    cands = by_key.get((base_name(o.name, names), key_of(custom_props(o))), [])
    if cands and min(dist(o.matrix_world.translation, blender_location(i)) for i in cands) > 1e-3:
        misplaced.append(o.name)
check(not misplaced, f"{len(misplaced)} mesh objects are not where their glTF node is, e.g. {misplaced[:5]}")
empty = [o.name for o in mesh_objs if len(o.data.polygons) == 0]
check(not empty, f"{len(empty)} mesh objects without faces, e.g. {empty[:5]}")
tris = sum(len(p.vertices) - 2 for o in mesh_objs for p in o.data.polygons)
print(f"check_import: {len(mesh_objs)} mesh objects, {tris} triangles "
      f"(export JSON: {export.get('triangles')} triangles over {export.get('instances')} instances)")

# ------------------------------------------------------------------ lights
check(len(light_objs) == expected_lights,
      f"Blender imported {len(light_objs)} lights, expected {expected_lights} "
      f"(cell lights {cell_lights} - {dropped} dropped)")

# The exporter states its range conversion in the asset's extras; Blender
# does not import range (see the top), so what is checked is that the value
# it is derived from (the game radius, in the light's extras) reaches
# Blender and gives the file's range back.
asset_note = gltf.get("asset", {}).get("extras", {}).get("light_intensity", "")
upm = gltf.get("asset", {}).get("extras", {}).get("units_per_metre")
m = re.search(r"range = ([0-9.]+) max\(radius, ([0-9.]+)\) / units_per_metre", asset_note)
check(m is not None and upm,
      "asset.extras no longer states 'range = K max(radius, R0) / units_per_metre' and units_per_metre; "
      f"update this check (light_intensity: {asset_note!r}, units_per_metre: {upm!r})")
range_k, range_r0 = (float(m.group(1)), float(m.group(2))) if m else (None, None)


unmatched = list(light_objs)
for i in light_nodes:
    n = nodes[i]
    li = n["extensions"]["KHR_lights_punctual"]["light"]
    fl = file_lights[li]
    where = blender_location(i)
    label = f"light node {i} {n.get('name')!r} (light {li})"
    if not unmatched:
        check(False, f"{label}: no Blender light left to match")
        continue
    ob = min(unmatched, key=lambda o: dist(o.matrix_world.translation, where))
    d = dist(ob.matrix_world.translation, where)
    if not check(d < 1e-3, f"{label}: no Blender light at {tuple(round(x, 4) for x in where)} "
                           f"(nearest {ob.name!r}, {d:.4f} m away)"):
        continue
    unmatched.remove(ob)
    bl = ob.data
    check(base_name(ob.name, {n.get("name", "")}) == n.get("name", ""),
          f"{label}: Blender object is named {ob.name!r}")
    check(bl.type == {"point": "POINT", "spot": "SPOT", "directional": "SUN"}.get(fl.get("type")),
          f"{label}: type {fl.get('type')!r} imported as {bl.type}")
    colour = fl.get("color", [1.0, 1.0, 1.0])
    check(all(abs(a - b) <= COLOUR_TOL for a, b in zip(bl.color, colour)),
          f"{label}: colour {tuple(round(c, 4) for c in bl.color)} != file {tuple(round(c, 4) for c in colour)}")
    if fl.get("type") in ("point", "spot"):
        watts = fl.get("intensity", 1.0) / PBR_WATTS_TO_LUMENS * 4 * math.pi
        check(abs(bl.energy - watts) <= 1e-5 * watts,
              f"{label}: energy {bl.energy:.6g} W != {fl.get('intensity', 1.0):.6g} cd * 4 pi / 683 = {watts:.6g} W")
    check(custom_props(ob) == json_as_blender(n.get("extras", {})),
          f"{label}: object custom properties {custom_props(ob)} != node extras {n.get('extras')}")
    check(custom_props(bl) == json_as_blender(fl.get("extras", {})),
          f"{label}: light custom properties {custom_props(bl)} != light extras {fl.get('extras')}")
    if "range" in fl:
        if bl.use_custom_distance:  # a Blender that imports range (3.4 does not)
            check(abs(bl.cutoff_distance - fl["range"]) <= 1e-3,
                  f"{label}: cutoff_distance {bl.cutoff_distance} != range {fl['range']}")
        if range_k is not None and "radius" in bl.keys():
            r = float(bl["radius"])
            derived = range_k * max(r, range_r0) / upm
            check(abs(derived - fl["range"]) <= 1e-3 * max(1.0, fl["range"]),
                  f"{label}: range {fl['range']:.5g} m != {range_k} max(radius {r}, {range_r0}) / {upm:.5g} = {derived:.5g} m")
        else:
            check(False, f"{label}: has a range but no 'radius' custom property reached Blender")
        check(fl["range"] > 0, f"{label}: range {fl['range']} is not positive")

# ------------------------------------------------------------------ camera
view = bpy.data.objects.get("view")
check(len(camera_objs) == len(camera_nodes), f"Blender imported {len(camera_objs)} cameras, the file has {len(camera_nodes)}")
if check(view is not None and view.type == "CAMERA", "no camera object named 'view'"):
    cn = next(i for i in camera_nodes if nodes[i].get("name") == "view") if any(
        nodes[i].get("name") == "view" for i in camera_nodes) else None
    if check(cn is not None, "no camera node named 'view' in the file"):
        cam = gltf["cameras"][nodes[cn]["camera"]]
        d = dist(view.matrix_world.translation, blender_location(cn))
        check(d < 1e-3, f"camera 'view' is {d:.4f} m from the file's position")
        if cam.get("type") == "perspective":
            check(abs(view.data.angle_y - cam["perspective"]["yfov"]) < 1e-4,
                  f"camera angle_y {view.data.angle_y} != yfov {cam['perspective']['yfov']}")

# ------------------------------------------------------------------ images
images = [im for im in bpy.data.images if im.type == "IMAGE"]
file_images = gltf.get("images", [])
check(len(images) == export.get("textures"),
      f"Blender has {len(images)} images, export JSON textures {export.get('textures')}")
check(len(images) == len(file_images), f"Blender has {len(images)} images, the file {len(file_images)}")


def png_size(img):
    """Width and height from the embedded PNG's IHDR (None if not a PNG in a bufferView)."""
    if "bufferView" not in img:
        return None
    bv = gltf["bufferViews"][img["bufferView"]]
    start = bv.get("byteOffset", 0)
    head = gltf_bin[start:start + 24]
    if head[:8] != b"\x89PNG\r\n\x1a\n" or head[12:16] != b"IHDR":
        return None
    return struct.unpack(">II", head[16:24])


by_name = {im.name: im for im in images}
for idx, fi in enumerate(file_images):
    name = fi.get("name") or f"Image_{idx}"
    im = by_name.get(name)
    if not check(im is not None, f"image {idx} {name!r}: not in Blender (images: {sorted(by_name)[:12]})"):
        continue
    w, h = im.size
    size = png_size(fi)
    check(size is not None, f"image {idx} {name!r}: bufferView does not hold a PNG")
    check(w > 0 and h > 0 and im.has_data, f"image {idx} {name!r}: Blender size {w}x{h}, has_data {im.has_data}")
    if size is not None:
        check((w, h) == size, f"image {idx} {name!r}: Blender size {w}x{h} != PNG {size[0]}x{size[1]}")
    px = numpy.empty(w * h * im.channels, dtype=numpy.float32)
    if w > 0 and h > 0:
        im.pixels.foreach_get(px)
    check(px.size > 0 and float(px.max()) > 0.0, f"image {idx} {name!r}: pixels all zero or none ({px.size} values)")

used = set()
for mat in bpy.data.materials:
    if not mat.use_nodes:
        continue
    for nd in mat.node_tree.nodes:
        if nd.type == "TEX_IMAGE":
            if check(nd.image is not None, f"material {mat.name!r}: image texture node {nd.name!r} has no image"):
                used.add(nd.image.name)
check(used == set(by_name), f"images used by materials {sorted(used)} != images imported {sorted(by_name)}")
file_textured = sum(1 for mt in gltf.get("materials", [])
                    if "baseColorTexture" in mt.get("pbrMetallicRoughness", {}))
bl_textured = sum(1 for mat in bpy.data.materials if mat.use_nodes and any(
    nd.type == "TEX_IMAGE" for nd in mat.node_tree.nodes))
check(bl_textured >= file_textured,
      f"{bl_textured} Blender materials with an image texture, the file has {file_textured} with a baseColorTexture")

# ------------------------------------------------------------------ render
scene = bpy.context.scene
if view is not None and view.type == "CAMERA":
    scene.camera = view
scene.render.engine = "CYCLES"
scene.cycles.device = "CPU"
scene.cycles.samples = samples
scene.cycles.use_denoising = False  # Debian's Blender has no OpenImageDenoise
scene.cycles.use_adaptive_sampling = False
scene.cycles.seed = 0
scene.render.threads_mode = "FIXED"
scene.render.threads = threads
scene.render.resolution_x = 160
scene.render.resolution_y = 90
scene.render.resolution_percentage = 100
scene.render.film_transparent = False
scene.render.image_settings.file_format = "PNG"
scene.render.image_settings.color_mode = "RGB"
# Only the imported lights light the room: a black world.
black_world(bpy, scene)
# The importer turns candela into physical watts (1 W = 683 lm) and a
# diffuse surface returns E / pi: the exposure 683 pi (11.07 stops) makes a
# white surface lit with 1 lux read 1.0, the scale of the exporter's
# intensity (asset.extras.light_intensity). Standard view: no Filmic curve.
exposure_k = PBR_WATTS_TO_LUMENS * math.pi
scene.view_settings.view_transform = "Standard"
scene.view_settings.look = "None"
scene.view_settings.exposure = math.log2(exposure_k)
scene.view_settings.gamma = 1.0
# Cycles drops, at random, shadow rays whose light would add less than this
# (default 0.01); the physical watts are far below it, and with it the room
# renders as sparse fireflies (mean ~0.05, 9% of pixels above 0.02, against
# ~0.16 and 96% without it).
scene.cycles.light_sampling_threshold = 0.0
# The importer leaves emission in Blender's units (emissiveFactor 1 ->
# Emission Strength 1; its lighting-mode conversion does not cover
# materials, io_scene_gltf2/__init__.py: "Applies to lights# TODO: and
# emissive materials"): bring it to the lights' scale so that the
# exposure above does not turn the flames into lamps 2145 times too strong.
for mat in bpy.data.materials:
    if mat.use_nodes:
        for nd in mat.node_tree.nodes:
            if nd.type == "BSDF_PRINCIPLED":
                nd.inputs["Emission Strength"].default_value /= exposure_k
            elif nd.type == "EMISSION":
                nd.inputs["Strength"].default_value /= exposure_k


def render(path):
    """Renders to path; returns (seconds, RGB pixels as an N x 3 array) or None."""
    if os.path.exists(path):
        os.remove(path)
    scene.render.filepath = path
    t = time.monotonic()
    bpy.ops.render.render(write_still=True)
    seconds = time.monotonic() - t
    if not check(os.path.isfile(path), f"Cycles wrote no {path}"):
        return seconds, None
    shot = bpy.data.images.load(path)
    rw, rh = shot.size
    check((rw, rh) == (160, 90), f"{path} is {rw}x{rh}, expected 160x90")
    px = numpy.empty(rw * rh * shot.channels, dtype=numpy.float32)
    shot.pixels.foreach_get(px)
    return seconds, px.reshape(-1, shot.channels)[:, :3]


render_s, rgb = render(render_path)
mean = float("nan")
if rgb is not None:
    mean = float(rgb.mean())
    lit = float((rgb.max(axis=1) > 0.02).mean())
    print(f"check_import: render {render_path}: 160x90, {samples} samples, {threads} threads, "
          f"{render_s:.2f} s, mean {mean:.4f}, min {float(rgb.min()):.4f}, max {float(rgb.max()):.4f}, "
          f"{lit * 100:.1f}% of pixels above 0.02", flush=True)
    check(mean > 0.02, f"render mean {mean:.5f} <= 0.02: the render is (nearly) black")
    check(float(rgb.max()) > float(rgb.min()), "render: every pixel has the same value")
    check(lit > 0.25, f"render: only {lit * 100:.1f}% of pixels above 0.02 (expected most of the room lit)")

# The same view with the imported lights hidden: what lights the room must
# be those lights (the world is black; the flames alone give ~0.002).
for o in light_objs:
    o.hide_render = True
dark_path = os.path.splitext(render_path)[0] + "-nolights.png"
dark_s, dark = render(dark_path)
for o in light_objs:
    o.hide_render = False
dark_mean = float("nan")
if dark is not None and rgb is not None:
    dark_mean = float(dark.mean())
    print(f"check_import: render without the lights: {dark_s:.2f} s, mean {dark_mean:.4f}", flush=True)
    check(dark_mean < 0.25 * mean,
          f"render without the lights has mean {dark_mean:.4f}, not well below {mean:.4f} with them: "
          "the imported lights do not light the room")

print(f"check_import: {'FAILED' if failures else 'ok'}: {len(mesh_objs)} mesh objects "
      f"({dict(by_type)}), {len(light_objs)} lights, {len(images)} images, "
      f"render mean {mean:.4f} (without the lights {dark_mean:.4f}), "
      f"import {import_s:.2f} s, renders {render_s:.2f} + {dark_s:.2f} s"
      + (f", {len(failures)} failures" if failures else ""), flush=True)
sys.exit(1 if failures else 0)
