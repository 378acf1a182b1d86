"""lxengine: Morrowind (TES3) data from Python.

    import lxengine
    p = lxengine.Plugin.open("Morrowind.esm")      # records, decoded fields
    a = lxengine.Archive.open("Morrowind.bsa")     # entries, read(name) -> bytes
    n = lxengine.Nif.open(a.read("meshes\\x.nif"))  # blocks, tree(), shapes() with NumPy arrays
    img = lxengine.decode_image(a.read("textures\\x.dds"))  # HxWx4 uint8
    w = lxengine.World(openmw_cfg="openmw.cfg")    # merged load order; w.cells(), w.scene(cell)
    rgba = lxengine.render(w.scene("Balmora"), width=640, height=360)

Errors are lxengine.FormatError (a ValueError) for bad bytes and lxengine.IoError
(an OSError) for unreadable files, both with `path` and `offset` attributes.
"""

from ._lxengine import (  # noqa: F401  (the package's public names)
    Archive,
    Error,
    FormatError,
    IoError,
    Nif,
    Plugin,
    Record,
    RefusedError,
    Scene,
    Vfs,
    World,
    __version__,
    decode_image,
    frame_camera,
    image_info,
    render,
)

__all__ = [
    "Archive", "Error", "FormatError", "IoError", "Nif", "Plugin", "Record", "RefusedError", "Scene", "Vfs",
    "World", "decode_image", "frame_camera", "image_info", "render",
]
