# Blender side of bench/cycles (make bench-cycles) and of the agreement stage
# of make test-blender: imports a .glb that `lx export` wrote and renders it
# with Cycles set up to compute what lxengine's ray tracer computes with
#   --attenuation inverse-square --no-clamp --no-ambient --no-fog
#   --shadows soft --area-mode soft-shadow --light-mode all --bounces 0
# then writes each render as a linear float EXR.
#
#   blender -b --factory-startup --debug-cycles --python-exit-code 1 \
#       --python bench/cycles/cycles_render.py -- \
#       --glb HALL.glb --out DIR --width 160 --height 90 --threads 2 \
#       --render refA:4096:1001 --render s16:16:1 ...
#
# Each --render is NAME:SAMPLES:SEED and writes DIR/cycles_NAME.exr. What is
# timed and printed (one JSON line per event, prefixed 'cycles_render: ', on
# stderr): Blender's start-up (from LX_T0, the shell's `date +%s.%N` before
# it started blender, to this script's first line), the glTF import, the
# scene set-up below, and for each render the wall time of
# bpy.ops.render.render (which includes Cycles' scene sync: BVH build, image
# upload, kernel load, and the EXR write). Cycles' own split, its "Render
# time (without synchronization)", is in Cycles' log (--debug-cycles, also
# stderr); analyse.py reads it between the 'render-begin' and 'render-end'
# lines this script prints.
#
# What Cycles is made to do, and why (README.md beside this file has the
# measurements behind each):
# - Direct light only: max_bounces 0 (and every per-type bounce 0); 8
#   transparent bounces so that alpha works.
# - Every Principled BSDF becomes a Lambert surface: a Diffuse BSDF with
#   roughness 0 fed by the importer's own base colour (texture x factor x
#   COLOR_0), plus an Emission shader with the importer's emissive colour
#   at strength / (683 pi), the scale of the lights (below), seen by camera
#   rays only and not sampled as a light: lxengine's glow is seen, it lights
#   nothing. Mixed with a Transparent BSDF by the alpha: OPAQUE 1; MASK
#   (alpha >= cutoff) for every ray (Cycles ignores blend_method CLIP,
#   lxengine's alpha test is binary); BLEND alpha for camera rays and
#   (alpha >= 0.5) for shadow rays, as lxengine's shadow filter does.
# - Double-sided materials: lxengine (like Morrowind) lights both sides with
#   the mesh's normals, so a back face takes the light on the far side: a
#   Translucent BSDF on Cycles' back faces; and faces wound against their
#   vertex normals are turned round (keeping the normals), which Cycles needs
#   to class light directions as lxengine does.
# - Geometry inside a light's emitter sphere does not stop shadow rays (per
#   object material copies that know the spheres): lxengine's shadow rays end
#   at the sphere, so a lamp's own flame never shadows its light.
# - Back faces of single-sided materials are not culled unless
#   --cull-back-faces (lxengine culls them for camera rays; on the scenes
#   measured it changed nothing and would make every such material a
#   transparent one for Cycles' shadow rays).
# - Images are read as 'Non-Color' with alpha 'CHANNEL_PACKED': lxengine
#   uses texel values as they are, with no sRGB decoding and no
#   premultiplication, so the comparison is in that space.
# - Point lights: the importer's watts (cd * 4 pi / 683), shadow_soft_size =
#   the light's `emitter_radius` extra (metres), invisible to camera rays.
#   A Cycles point light of P watts has the intensity P / (4 pi) W/sr; a
#   Lambert surface of albedo a at distance d, angle theta, returns
#   a P cos(theta) / (4 pi^2 d^2) = a cd cos(theta) / (683 pi d^2), and
#   lxengine's inverse-square term is a cd cos(theta) / d^2 (d in metres, cd
#   the exported intensity): Cycles' pixel x 683 pi is lxengine's pixel.
#   The EXRs are written as Cycles renders them; analyse.py multiplies by
#   683 pi. (Cycles 3.4 samples a point light with a radius as a disk
#   through its centre facing the shading point, not as a sphere.)
# - A black world, no fog, denoising off (Debian's Blender has no
#   OpenImageDenoise), adaptive sampling off, light_sampling_threshold 0 (the
#   default 0.01 drops most shadow rays at these small wattages), a one-pixel
#   box pixel filter (lxengine averages its samples over the pixel with equal
#   weights; Cycles' default is a 1.5-pixel Blackman-Harris), CPU, a fixed
#   thread count and seed.

import argparse
import json
import math
import os
import sys
import time
import warnings

T_SCRIPT = time.time()

import numpy  # noqa: E402  (Blender 3.4's importer needs numpy.bool, gone in numpy 1.24)
with warnings.catch_warnings():
    warnings.simplefilter("ignore")
    if not hasattr(numpy, "bool"):
        numpy.bool = numpy.bool_

import bpy  # noqa: E402
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tests", "blender"))
from lx_blender import black_world, clear_scene  # noqa: E402
import bmesh  # noqa: E402
import mathutils  # noqa: E402

PBR_WATTS_TO_LUMENS = 683.0  # io_scene_gltf2 3.4, blender/com/gltf2_blender_conversion.py
SCALE = PBR_WATTS_TO_LUMENS * math.pi  # Cycles' pixel x SCALE = lxengine's pixel


def emit(event, **kw):
    kw["event"] = event
    print("cycles_render: " + json.dumps(kw, sort_keys=True), file=sys.stderr, flush=True)


def die(msg):
    emit("error", message=msg)
    sys.exit(1)


argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
ap = argparse.ArgumentParser(prog="cycles_render.py")
ap.add_argument("--glb", required=True)
ap.add_argument("--out", required=True)
ap.add_argument("--width", type=int, default=320)
ap.add_argument("--height", type=int, default=180)
ap.add_argument("--threads", type=int, default=2)
ap.add_argument("--transparent-bounces", type=int, default=8)
ap.add_argument("--render", action="append", default=[], help="NAME:SAMPLES:SEED (repeatable)")
ap.add_argument("--blend", help="also save the set-up scene as this .blend (for looking at it)")
# Diagnostics (not used by the benchmark): point lights of radius 0 and/or no
# shadows, to compare with lx render --light-size 0 / --shadows none, which
# isolates the materials and the intensity conversion from light sampling.
ap.add_argument("--cull-back-faces", action="store_true",
                help="back faces of single-sided materials transparent to camera rays, as lxengine culls them "
                     "(makes every such material a transparent one for Cycles' shadow rays, which slows it)")
ap.add_argument("--point-lights", action="store_true", help="radius 0 lights (diagnostic)")
ap.add_argument("--no-shadows", action="store_true", help="lights cast no shadows (diagnostic)")
args = ap.parse_args(argv)

t0 = os.environ.get("LX_T0")
emit("started", startup_s=(T_SCRIPT - float(t0)) if t0 else None, blender=bpy.app.version_string)
os.makedirs(args.out, exist_ok=True)

# ------------------------------------------------------------------ import
clear_scene(bpy)  # --factory-startup's cube, light, camera

t = time.monotonic()
try:
    result = bpy.ops.import_scene.gltf(filepath=os.path.abspath(args.glb))
except Exception as e:
    die(f"Blender's glTF importer failed: {type(e).__name__}: {e}")
if result != {"FINISHED"}:
    die(f"Blender's glTF importer returned {result}")
import_s = time.monotonic() - t
t_setup = time.monotonic()

scene = bpy.context.scene
view = bpy.data.objects.get("view")
if view is None or view.type != "CAMERA":
    die("no camera object named 'view' in the file")
scene.camera = view

# ------------------------------------------------------------------ render settings
scene.render.engine = "CYCLES"
cy = scene.cycles
cy.device = "CPU"
cy.use_denoising = False
cy.use_adaptive_sampling = False
cy.light_sampling_threshold = 0.0
cy.max_bounces = 0
cy.diffuse_bounces = 0
cy.glossy_bounces = 0
cy.transmission_bounces = 0
cy.volume_bounces = 0
cy.transparent_max_bounces = args.transparent_bounces
cy.caustics_reflective = False
cy.caustics_refractive = False
cy.sample_clamp_direct = 0.0
cy.sample_clamp_indirect = 0.0
cy.use_animated_seed = False
cy.pixel_filter_type = "BOX"
cy.filter_width = 1.0
scene.render.threads_mode = "FIXED"
scene.render.threads = args.threads
scene.render.resolution_x = args.width
scene.render.resolution_y = args.height
scene.render.resolution_percentage = 100
scene.render.film_transparent = False
scene.render.use_persistent_data = False  # every render syncs the scene anew: what the split measures
scene.render.image_settings.file_format = "OPEN_EXR"
scene.render.image_settings.color_mode = "RGB"
scene.render.image_settings.color_depth = "32"
scene.render.image_settings.exr_codec = "ZIP"
scene.view_settings.view_transform = "Standard"
scene.view_settings.look = "None"
scene.view_settings.exposure = 0.0
scene.view_settings.gamma = 1.0

black_world(bpy, scene)

# ------------------------------------------------------------------ images
for im in bpy.data.images:
    if im.type == "IMAGE":
        im.colorspace_settings.name = "Non-Color"
        im.alpha_mode = "CHANNEL_PACKED"

# ------------------------------------------------------------------ lights
lights = []
for ob in bpy.data.objects:
    if ob.type != "LIGHT":
        continue
    ld = ob.data
    if ld.type != "POINT":
        die(f"light {ob.name!r} is a {ld.type} light; only point lights are handled")
    if "emitter_radius" not in ld.keys():
        die(f"light {ob.name!r} has no 'emitter_radius' custom property (the export's light extras)")
    ld.shadow_soft_size = 0.0 if args.point_lights else float(ld["emitter_radius"])
    ld.use_shadow = not args.no_shadows
    ld.cycles.cast_shadow = not args.no_shadows
    ob.visible_camera = False  # lxengine's camera rays do not see the light spheres
    lights.append({"name": ob.name, "watts": ld.energy, "radius_m": ld.shadow_soft_size})


# ------------------------------------------------------------------ materials
def source(sock):
    """(socket feeding `sock`, or None; its default value)."""
    if sock.links:
        return sock.links[0].from_socket, None
    v = sock.default_value
    return None, (tuple(v) if hasattr(v, "__len__") else v)


def feed(nt, dst, src):
    sock, value = src
    if sock is not None:
        nt.links.new(dst, sock)
    else:
        dst.default_value = value


def put(nt, dst, v):
    """Connects v to the input dst: a (socket, value) pair, a socket or a number."""
    if isinstance(v, tuple):
        feed(nt, dst, v)
    elif hasattr(v, "node"):
        nt.links.new(dst, v)
    else:
        dst.default_value = float(v)


def math_node(nt, op, a, b, x):
    n = nt.nodes.new("ShaderNodeMath")
    n.operation = op
    n.location = (x, -400)
    put(nt, n.inputs[0], a)
    put(nt, n.inputs[1], b)
    return n.outputs[0]


def shader_inputs(mat):
    """What the importer built: base colour, alpha, emission colour and strength
    (each a (socket, value) pair), and whether the material is unlit."""
    nt = mat.node_tree
    out = next((n for n in nt.nodes if n.type == "OUTPUT_MATERIAL" and n.is_active_output), None) or next(
        (n for n in nt.nodes if n.type == "OUTPUT_MATERIAL"), None)
    if out is None or not out.inputs["Surface"].links:
        return None
    top = out.inputs["Surface"].links[0].from_node
    if top.type == "BSDF_PRINCIPLED":
        p = top
        return {"base": source(p.inputs["Base Color"]), "alpha": source(p.inputs["Alpha"]),
                "emission": source(p.inputs["Emission"]),
                "strength": p.inputs["Emission Strength"].default_value, "unlit": False}
    # KHR_materials_unlit (gltf2_blender_KHR_materials_unlit.py): an Emission
    # seen by camera rays only, then maybe mixed with a Transparent BSDF by
    # the alpha.
    alpha = (None, 1.0)
    node = top
    if node.type == "MIX_SHADER" and any(l.from_node.type == "BSDF_TRANSPARENT" for l in node.inputs[1].links) \
            and node.inputs[2].links and node.inputs[2].links[0].from_node.type == "MIX_SHADER":
        alpha = source(node.inputs["Fac"])
        node = node.inputs[2].links[0].from_node
    if node.type == "MIX_SHADER" and node.inputs[2].links and node.inputs[2].links[0].from_node.type == "EMISSION":
        em = node.inputs[2].links[0].from_node
        return {"base": source(em.inputs["Color"]), "alpha": alpha, "emission": (None, (0, 0, 0, 1)),
                "strength": 0.0, "unlit": True}
    return None


def is_black(src):
    sock, value = src
    return sock is None and all(abs(c) < 1e-9 for c in value[:3])


mat_summary = {"lambert": 0, "unlit": 0, "emissive": 0, "mask": 0, "blend": 0, "culled": 0, "two_sided": 0,
               "near_light_copies": 0, "skipped": []}


def camera_only(nt, strength_input, value):
    """Emission seen by camera rays only: lxengine's glow is what the eye
    sees, it lights nothing. (sample_as_light off keeps Cycles from sampling
    the surface as a light; this keeps the ray Cycles still traces at
    max_bounces 0, to pick up emission at the next surface, from finding it.)"""
    lp = nt.nodes.new("ShaderNodeLightPath")
    lp.location = (200, 0)
    put(nt, strength_input, math_node(nt, "MULTIPLY", lp.outputs["Is Camera Ray"], value, 300))


def convert(mat, spheres=()):
    """Rebuilds the importer's material in place (see the top of this file).
    spheres: (centre, radius) of the lights whose emitter sphere the object
    using this copy reaches; what lies inside one is transparent to shadow
    rays, as in lxengine, whose shadow rays end at the sphere's surface (so a
    lamp's own flame or wick never shadows its light)."""
    si = shader_inputs(mat)
    if si is None:
        mat_summary["skipped"].append(mat.name)
        return
    nt = mat.node_tree
    out = next(n for n in nt.nodes if n.type == "OUTPUT_MATERIAL")
    for link in list(out.inputs["Surface"].links):
        nt.links.remove(link)
    if si["unlit"]:
        # lxengine: lighting off, the colour is the texture x emissive as it is.
        surf = nt.nodes.new("ShaderNodeEmission")
        feed(nt, surf.inputs["Color"], si["base"])
        camera_only(nt, surf.inputs["Strength"], 1.0 / SCALE)
        surface = surf.outputs[0]
        mat_summary["unlit"] += 1
    else:
        diff = nt.nodes.new("ShaderNodeBsdfDiffuse")
        diff.location = (400, 300)
        feed(nt, diff.inputs["Color"], si["base"])
        diff.inputs["Roughness"].default_value = 0.0
        surface = diff.outputs[0]
        if not mat.use_backface_culling:
            # Double-sided: lxengine lights the back of the surface with the
            # mesh's normals as they are (Morrowind's fixed-function lighting
            # does so): seen from behind, the surface takes the light that
            # falls on its other side, with the cosine to the mesh's normal.
            # For Cycles, whose normal faces the viewer on a back face, that
            # is a Translucent BSDF: mix(Diffuse, Translucent, Backfacing).
            geo = nt.nodes.new("ShaderNodeNewGeometry")
            geo.location = (0, 600)
            tl = nt.nodes.new("ShaderNodeBsdfTranslucent")
            tl.location = (400, 500)
            feed(nt, tl.inputs["Color"], si["base"])
            sides = nt.nodes.new("ShaderNodeMixShader")
            sides.location = (600, 400)
            nt.links.new(sides.inputs["Fac"], geo.outputs["Backfacing"])
            nt.links.new(sides.inputs[1], diff.outputs[0])
            nt.links.new(sides.inputs[2], tl.outputs[0])
            surface = sides.outputs[0]
            mat_summary["two_sided"] += 1
        mat_summary["lambert"] += 1
        if not is_black(si["emission"]) and si["strength"] > 0.0:
            em = nt.nodes.new("ShaderNodeEmission")
            em.location = (400, 100)
            feed(nt, em.inputs["Color"], si["emission"])
            camera_only(nt, em.inputs["Strength"], si["strength"] / SCALE)
            add = nt.nodes.new("ShaderNodeAddShader")
            add.location = (600, 200)
            nt.links.new(add.inputs[0], surface)
            nt.links.new(add.inputs[1], em.outputs[0])
            surface = add.outputs[0]
            mat_summary["emissive"] += 1
    # The glow of an emissive surface is seen, it lights nothing (as in lxengine).
    mat.cycles.sample_as_light = False
    mat.cycles.use_transparent_shadow = True

    mode = mat.blend_method  # the importer: OPAQUE, CLIP (MASK, with alpha_threshold), BLEND
    cull = bool(mat.use_backface_culling) and args.cull_back_faces
    if mode == "OPAQUE" and not cull and not spheres:
        # No Transparent BSDF: Cycles then knows the surface stops shadow
        # rays without running its shader.
        nt.links.new(out.inputs["Surface"], surface)
        return
    x = 200
    if mode == "CLIP":
        # Binary for every ray; >= the cutoff (GREATER_THAN against a hair below it).
        a_cam = math_node(nt, "GREATER_THAN", si["alpha"], mat.alpha_threshold - 1e-6, x)
        a_shadow = a_cam
        mat_summary["mask"] += 1
    elif mode == "BLEND":
        a_cam = si["alpha"]
        a_shadow = math_node(nt, "GREATER_THAN", si["alpha"], 0.5 - 1e-6, x)
        mat_summary["blend"] += 1
    else:
        a_cam = (None, 1.0)
        a_shadow = (None, 1.0)
    lp = nt.nodes.new("ShaderNodeLightPath")
    lp.location = (0, -600)
    geo = nt.nodes.new("ShaderNodeNewGeometry")
    geo.location = (0, -800)
    if cull:
        front = math_node(nt, "SUBTRACT", 1.0, geo.outputs["Backfacing"], x)
        a_cam = math_node(nt, "MULTIPLY", a_cam, front, x + 150)
        mat_summary["culled"] += 1
    for centre, radius in spheres:
        # a_shadow *= (|P - centre| >= radius)
        d = nt.nodes.new("ShaderNodeVectorMath")
        d.operation = "DISTANCE"
        d.location = (x, -1000)
        nt.links.new(d.inputs[0], geo.outputs["Position"])
        d.inputs[1].default_value = tuple(centre)
        outside = math_node(nt, "GREATER_THAN", d.outputs["Value"], radius, x + 150)
        a_shadow = math_node(nt, "MULTIPLY", a_shadow, outside, x + 300)
    # alpha = a_cam + IsShadowRay (a_shadow - a_cam)
    diffa = math_node(nt, "SUBTRACT", a_shadow, a_cam, x + 300)
    sel = math_node(nt, "MULTIPLY", lp.outputs["Is Shadow Ray"], diffa, x + 450)
    alpha = math_node(nt, "ADD", a_cam, sel, x + 600)
    tr = nt.nodes.new("ShaderNodeBsdfTransparent")
    tr.location = (600, 400)
    mix = nt.nodes.new("ShaderNodeMixShader")
    mix.location = (800, 300)
    nt.links.new(mix.inputs["Fac"], alpha)
    nt.links.new(mix.inputs[1], tr.outputs[0])
    nt.links.new(mix.inputs[2], surface)
    nt.links.new(out.inputs["Surface"], mix.outputs[0])


def fix_windings():
    """Faces of double-sided materials whose winding disagrees with their
    vertex normals (the sample hall's banner cloth is wound facing the wall,
    its normals face the room) are turned round, keeping the normals: for
    lxengine the winding of a double-sided surface only says which side is
    the 'back', and it lights both sides with the vertex normals; Cycles
    classes light directions as reflected or transmitted against the
    geometric normal, and would leave such a face black. Returns the number
    of faces turned, and of single-sided ones that disagree (left alone:
    lxengine culls by the winding)."""
    turned = disagree_single = 0
    seen = set()
    for ob in bpy.data.objects:
        if ob.type != "MESH" or ob.data.name in seen:
            continue
        me = ob.data
        seen.add(me.name)
        two_sided = [slot.material is not None and not slot.material.use_backface_culling
                     for slot in ob.material_slots] or [False]
        me.calc_normals_split()
        nl, npoly = len(me.loops), len(me.polygons)
        if npoly == 0:
            continue
        ln = numpy.empty(nl * 3, dtype=numpy.float32)
        me.loops.foreach_get("normal", ln)
        ln = ln.reshape(-1, 3)
        pn = numpy.empty(npoly * 3, dtype=numpy.float32)
        me.polygons.foreach_get("normal", pn)
        pn = pn.reshape(-1, 3)
        start = numpy.empty(npoly, dtype=numpy.int64)
        me.polygons.foreach_get("loop_start", start)
        mi = numpy.empty(npoly, dtype=numpy.int64)
        me.polygons.foreach_get("material_index", mi)
        order = numpy.argsort(start)  # reduceat wants increasing starts
        summed = numpy.empty_like(pn)
        summed[order] = numpy.add.reduceat(ln, start[order], axis=0)
        against = (summed * pn).sum(axis=1) < 0.0
        ts = numpy.array(two_sided, dtype=bool)[numpy.minimum(mi, len(two_sided) - 1)]
        disagree_single += int((against & ~ts).sum())
        flip = numpy.nonzero(against & ts)[0].tolist()
        normals = [tuple(v) for v in ln.tolist()] if flip else None
        if not flip:
            continue
        by_corner = {}  # (polygon, vertex) -> normal
        for p in me.polygons:
            for li in p.loop_indices:
                by_corner[(p.index, me.loops[li].vertex_index)] = normals[li]
        bm = bmesh.new()
        bm.from_mesh(me)
        bm.faces.ensure_lookup_table()
        bmesh.ops.reverse_faces(bm, faces=[bm.faces[i] for i in flip])
        bm.to_mesh(me)
        bm.free()
        me.use_auto_smooth = True
        me.normals_split_custom_set([by_corner[(p.index, me.loops[li].vertex_index)]
                                     for p in me.polygons for li in p.loop_indices])
        turned += len(flip)
    return turned, disagree_single


t_w = time.monotonic()
turned_faces, single_sided_disagree = fix_windings()
windings_s = time.monotonic() - t_w

# Objects that reach into a light's emitter sphere get their own copies of
# their materials, which know those spheres (per-object slot overrides, so
# that instanced meshes stay shared); every other object keeps the shared,
# plain material.
bpy.context.view_layer.update()
spheres_all = [(ob.matrix_world.translation.copy(), float(ob.data.shadow_soft_size))
               for ob in bpy.data.objects if ob.type == "LIGHT" and ob.data.shadow_soft_size > 0.0]
originals = [m for m in bpy.data.materials if m.use_nodes]
near = {}
for ob in bpy.data.objects:
    if ob.type != "MESH":
        continue
    corners = [ob.matrix_world @ mathutils.Vector(c) for c in ob.bound_box]
    lo = [min(c[i] for c in corners) for i in range(3)]
    hi = [max(c[i] for c in corners) for i in range(3)]
    hit = []
    for centre, radius in spheres_all:
        d2 = sum(max(lo[i] - centre[i], 0.0, centre[i] - hi[i]) ** 2 for i in range(3))
        if d2 < radius * radius:
            hit.append((tuple(centre), radius))
    if hit:
        near[ob.name] = hit
# Copies, before convert() changes them, of the materials the near objects use.
pristine = {}
for name in near:
    for slot in bpy.data.objects[name].material_slots:
        m = slot.material
        if m is not None and m.use_nodes and m.name not in pristine:
            pristine[m.name] = m.copy()
for m in originals:
    convert(m)
for name, hit in near.items():
    ob = bpy.data.objects[name]
    for slot in ob.material_slots:
        if slot.material is None or slot.material.name not in pristine:
            continue
        copy = pristine[slot.material.name].copy()
        copy.name = f"{slot.material.name}@{name}"
        convert(copy, hit)
        slot.link = "OBJECT"
        slot.material = copy
        mat_summary["near_light_copies"] += 1
for m in pristine.values():
    bpy.data.materials.remove(m)

setup_s = time.monotonic() - t_setup
emit("setup", import_s=import_s, setup_s=setup_s, lights=len(lights), materials=mat_summary,
     turned_faces=turned_faces, single_sided_faces_against_normals=single_sided_disagree, windings_s=windings_s,
     meshes=sum(1 for o in bpy.data.objects if o.type == "MESH"),
     images=sum(1 for im in bpy.data.images if im.type == "IMAGE"),
     width=args.width, height=args.height, threads=args.threads, scale=SCALE,
     sampling_pattern=getattr(cy, "sampling_pattern", None))
if mat_summary["skipped"]:
    die(f"materials whose node tree this script does not know: {mat_summary['skipped']}")
if args.blend:
    bpy.ops.wm.save_as_mainfile(filepath=os.path.abspath(args.blend), copy=True)

# ------------------------------------------------------------------ renders
for spec in args.render:
    try:
        name, samples, seed = spec.split(":")
        samples, seed = int(samples), int(seed)
    except ValueError:
        die(f"--render {spec!r}: expected NAME:SAMPLES:SEED")
    path = os.path.join(os.path.abspath(args.out), f"cycles_{name}.exr")
    if os.path.exists(path):
        os.remove(path)
    cy.samples = samples
    cy.seed = seed
    scene.render.filepath = path
    emit("render-begin", name=name, samples=samples, seed=seed)
    t = time.monotonic()
    bpy.ops.render.render(write_still=True)
    wall = time.monotonic() - t
    emit("render-end", name=name, samples=samples, seed=seed, wall_s=wall, path=path)
    if not os.path.isfile(path):
        die(f"Cycles wrote no {path}")

emit("done", total_s=time.time() - T_SCRIPT)
