"""Imports Debian's gmsh module after the HexBlocks loader (so that Plugin(HexBlocks) loads)."""
import ctypes
import os

ctypes.CDLL(os.environ["HB_GMSH_LOADER"], ctypes.RTLD_GLOBAL)  # before `import gmsh`
import gmsh  # noqa: E402


def snapshot():
    """Entities, element counts per type and view tags: what a failed run must not change."""
    ents = sorted(gmsh.model.getEntities())
    types, tags, _ = gmsh.model.mesh.getElements()
    counts = {int(t): len(e) for t, e in zip(types, tags)}
    nodes = len(gmsh.model.mesh.getNodes()[0])
    return {"entities": ents, "elements": counts, "nodes": nodes, "views": list(gmsh.view.getTags())}


def box(h=0.3):
    gmsh.model.add("box")
    gmsh.model.occ.addBox(0, 0, 0, 1, 1, 1)
    gmsh.model.occ.synchronize()
    gmsh.option.setNumber("Mesh.CharacteristicLengthMax", h)
    gmsh.model.mesh.generate(3)


def run_plugin(**options):
    """Sets the options, runs the plugin; returns (ok, messages of this run)."""
    gmsh.logger.start()
    for k, v in options.items():
        if isinstance(v, str):
            gmsh.plugin.setString("HexBlocks", k, v)
        else:
            gmsh.plugin.setNumber("HexBlocks", k, v)
    ok = True
    try:
        gmsh.plugin.run("HexBlocks")
    except Exception as e:  # Msg::Error throws in API mode
        print("info: plugin run raised:", e)
        ok = False
    log = "\n".join(gmsh.logger.get())
    gmsh.logger.stop()
    return ok, log


def view_name(tag):
    return gmsh.option.getString("View[%d].Name" % gmsh.view.getIndex(tag))
