# What both Blender-side scripts need (tests/blender/check_import.py and
# bench/cycles/cycles_render.py): an empty scene to import into, and a black
# world, so that only the imported lights light the scene.


def black_world(bpy, scene):
    if scene.world is None:
        scene.world = bpy.data.worlds.new("World")
    scene.world.color = (0.0, 0.0, 0.0)
    if scene.world.use_nodes:
        for nd in scene.world.node_tree.nodes:
            if nd.type == "BACKGROUND":
                nd.inputs["Color"].default_value = (0.0, 0.0, 0.0, 1.0)
                nd.inputs["Strength"].default_value = 0.0


def clear_scene(bpy):
    """--factory-startup's cube, light and camera, and their data, removed:
    everything left comes from the file imported next."""
    for obj in list(bpy.data.objects):
        bpy.data.objects.remove(obj, do_unlink=True)
    for coll in (bpy.data.meshes, bpy.data.lights, bpy.data.cameras, bpy.data.materials, bpy.data.images):
        for block in list(coll):
            coll.remove(block)
