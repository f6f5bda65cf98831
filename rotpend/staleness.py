"""Is a generated module older than the derive/ sources it came from?

Each generated module records ``SOURCE_HASH``: the sha256 of the derive/*.py sources
and its scene (recipe in ``derive/__main__.py:source_hash``, repeated here with hashlib
only, so the runtime never imports SymPy or derive). When the derive/ folder is present
(a source checkout) and the hashes differ, the runtime warns that ``make regenerate``
is due. In an installed copy without derive/ nothing is checked.
"""
from __future__ import annotations

import functools
import hashlib
import warnings
from pathlib import Path

__all__ = ["StaleGeneratedCodeWarning", "derive_dir", "expected_hash", "check_module"]


class StaleGeneratedCodeWarning(UserWarning):
    """The generated kernels do not match the derive/ sources: run `make regenerate`."""


def derive_dir() -> Path | None:
    """The derive/ folder of a source checkout, or None when not present."""
    d = Path(__file__).resolve().parent.parent / "derive"
    return d if (d / "energies.py").is_file() else None


def expected_hash(scene: dict, ddir: Path) -> str:
    """sha256 of the derive sources and the scene, as the generator computes it."""
    return _expected_hash(scene["modes"], scene["hub"], bool(scene["beam_gravity"]), ddir,
                          _sources_stamp(ddir))


def _sources_stamp(ddir: Path):
    return tuple((p.name, p.stat().st_mtime_ns, p.stat().st_size) for p in sorted(ddir.glob("*.py")))


@functools.lru_cache(maxsize=256)
def _expected_hash(modes, hub, beam_gravity, ddir, stamp):
    scene = {"modes": modes, "hub": hub, "beam_gravity": beam_gravity}
    h = hashlib.sha256()
    for p in sorted(ddir.glob("*.py")):
        h.update(p.name.encode())
        h.update(b"\0")
        h.update(p.read_bytes().replace(b"\r\n", b"\n"))
        h.update(b"\0")
    rep = (f"Scene(modes={scene['modes']}, hub={scene['hub']!r}, "
           f"beam_gravity={scene['beam_gravity']})")
    h.update(rep.encode())
    return h.hexdigest()


def check_module(module) -> bool:
    """Warn (and return False) when ``module`` is stale with respect to derive/."""
    ddir = derive_dir()
    if ddir is None:
        return True
    if expected_hash(module.SCENE, ddir) != module.SOURCE_HASH:
        warnings.warn(
            f"generated module {module.__name__} is stale: derive/ changed since it was "
            "generated; run `make regenerate` (and commit generated/)",
            StaleGeneratedCodeWarning, stacklevel=3)
        return False
    return True
