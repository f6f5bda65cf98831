"""``python -m derive``: derive every scene and print it into ``generated/``.

Usage::

    python -m derive --out generated          # (re)write the committed modules
    python -m derive --check generated        # regenerate into a temp dir and diff
    python -m derive --out DIR --only static_n1_nobg,locked_n1_nobg

Output is deterministic: the same derive sources, scene list and SymPy version give
byte-identical files. SymPy's internal ordering can depend on Python's string hashing,
so this entry point re-executes itself with PYTHONHASHSEED=0 when another seed is set.
"""
from __future__ import annotations

import argparse
import difflib
import hashlib
import os
import sys
import tempfile
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

GENERATOR_CMD = "python -m derive --out generated"
REQUIRED_SYMPY = "1.14.0"


def source_hash(scene_repr: str) -> str:
    """sha256 of the derive/ sources and the scene (same recipe as rotpend.staleness)."""
    here = Path(__file__).resolve().parent
    h = hashlib.sha256()
    for p in sorted(here.glob("*.py")):
        h.update(p.name.encode())
        h.update(b"\0")
        h.update(p.read_bytes().replace(b"\r\n", b"\n"))
        h.update(b"\0")
    h.update(scene_repr.encode())
    return h.hexdigest()


def scene_repr(scene) -> str:
    return f"Scene(modes={scene.modes}, hub={scene.hub!r}, beam_gravity={scene.beam_gravity})"


def render(scene) -> tuple[str, str, float]:
    """(module file name, source text, seconds) for one scene."""
    import sympy

    from .codegen import NumbaGenerator
    from .equations import derive

    t0 = time.perf_counter()
    derived = derive(scene)
    header = "\n".join([
        "# GENERATED FILE -- DO NOT EDIT. Regenerate with `make regenerate`.",
        f"# Made by: {GENERATOR_CMD}",
        f"# From: derive/ (energies.py, equations.py, codegen.py, scenes.py) for {scene_repr(scene)}",
        f"# SymPy {sympy.__version__}",
        f"# SOURCE_HASH {source_hash(scene_repr(scene))}",
    ])
    src = NumbaGenerator(scene, derived).module_source(header)
    src = src.replace("SCENE = {", f"SOURCE_HASH = {source_hash(scene_repr(scene))!r}\nSCENE = {{", 1)
    return f"{scene.name}.py", src, time.perf_counter() - t0


def package_init(scenes) -> str:
    lines = [
        "# GENERATED FILE -- DO NOT EDIT. Regenerate with `make regenerate`.",
        f"# Made by: {GENERATOR_CMD}",
        '"""Generated Numba kernels, one module per scene (see derive/scenes.py)."""',
        "",
        "SCENES = {",
    ]
    for sc in scenes:
        lines.append(f"    {sc.name!r}: {{'modes': {sc.modes}, 'hub': {sc.hub!r}, "
                     f"'beam_gravity': {sc.beam_gravity!r}}},")
    lines.append("}")
    return "\n".join(lines) + "\n"


def generate(out: Path, only=None, jobs=None, verbose=True) -> float:
    from .scenes import SCENES

    scenes = [s for s in SCENES if not only or s.name in only]
    if only and len(scenes) != len(only):
        known = ", ".join(s.name for s in SCENES)
        raise SystemExit(f"--only: unknown scene(s) {sorted(set(only) - {s.name for s in scenes})}; known: {known}")
    out.mkdir(parents=True, exist_ok=True)
    t0 = time.perf_counter()
    with ProcessPoolExecutor(max_workers=jobs or os.cpu_count()) as ex:
        results = list(ex.map(render, scenes))
    for fname, src, secs in results:
        (out / fname).write_text(src)
        if verbose:
            print(f"  {fname:28s} {len(src):8d} bytes  {secs:6.2f} s")
    if not only:
        (out / "__init__.py").write_text(package_init(SCENES))
    total = time.perf_counter() - t0
    if verbose:
        print(f"generated {len(results)} modules into {out} in {total:.1f} s")
    return total


def check(committed: Path) -> int:
    with tempfile.TemporaryDirectory() as tmp:
        generate(Path(tmp), verbose=False)
        new = {p.name: p.read_text() for p in Path(tmp).glob("*.py")}
    old = {p.name: p.read_text() for p in committed.glob("*.py")}
    bad = 0
    for name in sorted(set(new) | set(old)):
        if new.get(name) != old.get(name):
            bad += 1
            diff = difflib.unified_diff(
                old.get(name, "").splitlines(), new.get(name, "").splitlines(),
                f"{committed}/{name} (committed)", f"{name} (regenerated)", lineterm="", n=1)
            print("\n".join(list(diff)[:40]))
    if bad:
        print(f"check-generated: {bad} file(s) differ from a fresh regeneration; run `make regenerate` and commit")
        return 1
    print(f"check-generated: {len(new)} generated files match the derive sources")
    return 0


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python -m derive", description=__doc__.split("\n")[0])
    g = ap.add_mutually_exclusive_group(required=True)
    g.add_argument("--out", type=Path, help="write the generated modules into this folder")
    g.add_argument("--check", type=Path, help="regenerate into a temp folder and diff against this one")
    ap.add_argument("--only", help="comma-separated scene names (with --out)")
    ap.add_argument("--jobs", type=int, default=None, help="parallel workers (default: all cores)")
    args = ap.parse_args(argv)
    if os.environ.get("PYTHONHASHSEED") != "0":
        env = dict(os.environ, PYTHONHASHSEED="0")
        os.execve(sys.executable, [sys.executable, "-m", "derive", *sys.argv[1:]], env)
    import sympy

    if sympy.__version__ != REQUIRED_SYMPY:
        raise SystemExit(f"derive needs SymPy {REQUIRED_SYMPY} exactly (cse output changes between "
                         f"releases); found {sympy.__version__}. pip install sympy=={REQUIRED_SYMPY}")
    if args.check:
        return check(args.check)
    only = set(args.only.split(",")) if args.only else None
    generate(args.out, only=only, jobs=args.jobs)
    return 0


if __name__ == "__main__":
    sys.exit(main())
