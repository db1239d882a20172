"""The URDF's visual meshes for rendering: resolved, converted once, cached.

MuJoCo reads STL and OBJ but not COLLADA (.dae, HyQ's and ANYmal's meshes), so a .dae is converted
once with trimesh and pycollada (``pip install legato[sim]``) into an STL under the user's cache
(``~/.cache/legato/meshes``, or $XDG_CACHE_HOME), keyed by the source file's SHA-1; STL and OBJ
are used as they are. Meshes are only ever drawn: the physics uses the collision primitives
(legato.sim.urdf_to_mjspec), and a model with meshes is built for rendering only.
"""
from __future__ import annotations

import hashlib
import os
import warnings
from pathlib import Path

__all__ = ["resolve_mesh", "mesh_file", "cache_dir"]

#: MuJoCo's STL reader takes at most this many triangles.
MAX_FACES = 200000


def cache_dir() -> Path:
    root = Path(os.environ.get("XDG_CACHE_HOME", Path.home() / ".cache"))
    return root / "legato" / "meshes"


def resolve_mesh(filename: str, urdf_path: Path) -> Path | None:
    """The file a URDF mesh reference names: package://PKG/REST looks for a directory named PKG
    above the URDF (and REST under it); a relative path is the URDF's directory's."""
    urdf_path = Path(urdf_path).resolve()
    if filename.startswith("package://"):
        pkg, _, rest = filename[len("package://"):].partition("/")
        for d in urdf_path.parents:
            if d.name == pkg and (d / rest).exists():
                return d / rest
            if (d / pkg / rest).exists():
                return d / pkg / rest
        return None
    if filename.startswith("file://"):
        filename = filename[len("file://"):]
    p = Path(filename)
    p = p if p.is_absolute() else urdf_path.parent / p
    return p if p.exists() else None


def mesh_file(path: Path) -> Path | None:
    """A file MuJoCo reads for the mesh at `path` (converted and cached if COLLADA), or None
    (with a warning) when it cannot be had: the robot is then drawn with its primitives."""
    suffix = path.suffix.lower()
    if suffix in (".stl", ".obj"):
        return path
    if not path.exists():
        return None
    if suffix != ".dae":
        warnings.warn(f"visual mesh {path.name}: format {suffix} is not supported (STL, OBJ, DAE)", stacklevel=2)
        return None
    digest = hashlib.sha1(path.read_bytes()).hexdigest()
    out = cache_dir() / f"{digest}.stl"
    if out.exists():
        return out
    try:
        import trimesh
    except ImportError:
        warnings.warn("visual meshes need trimesh and pycollada (pip install legato[sim]); drawing primitives",
                      stacklevel=2)
        return None
    try:
        mesh = trimesh.load(str(path), force="mesh")
        if mesh.is_empty:
            raise ValueError("no triangles")
        if len(mesh.faces) > MAX_FACES:
            raise ValueError(f"{len(mesh.faces)} triangles, MuJoCo reads at most {MAX_FACES}")
        out.parent.mkdir(parents=True, exist_ok=True)
        tmp = out.with_suffix(f".{os.getpid()}.tmp.stl")
        mesh.export(str(tmp))
        tmp.replace(out)  # atomic: parallel workers may convert the same file
    except Exception as exc:  # a broken file: draw the primitives
        warnings.warn(f"visual mesh {path}: cannot convert ({type(exc).__name__}: {exc})", stacklevel=2)
        return None
    return out
