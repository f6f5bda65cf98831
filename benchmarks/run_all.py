"""Run every benchmark script in this folder, one after the other (`make bench`).

Each script prints its own table (medians of several warm runs, with the machine);
see docs/accuracy-speed.md and docs/accuracy-dynamics.md for what they measure.
"""
from __future__ import annotations

import subprocess
import sys
from pathlib import Path

SCRIPTS = ("bench_kernels.py", "bench_integrator.py", "bench_dynamics.py", "bench_statics.py",
           "bench_alternatives.py", "bench_scenes.py", "bench_accuracy.py",
           "bench_accuracy_dynamics.py")


def main():
    here = Path(__file__).resolve().parent
    failed = []
    for name in SCRIPTS:
        print(f"\n===== {name} =====", flush=True)
        r = subprocess.run([sys.executable, str(here / name)])
        if r.returncode:
            failed.append(name)
    if failed:
        print(f"\nfailed: {', '.join(failed)}")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
