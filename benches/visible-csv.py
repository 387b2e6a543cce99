#!/usr/bin/env python3
"""Writes benches/visible-polygons.csv (algorithm, polygons, milliseconds: criterion's median)
from the results of `cargo bench -p grafika --bench visible -- visible/polygons`, which the
showcase plate `visible-time` plots. Run from the repository root after the benchmark."""
import json
import pathlib
import sys

root = pathlib.Path(__file__).resolve().parent.parent
group = root / "target" / "criterion" / "visible_polygons"
order = ["z-buffer", "depth-sort", "bsp", "warnock", "scanline", "ray-cast"]
rows = []
for algorithm in order:
    for run in sorted((group / algorithm).glob("*/new/estimates.json"), key=lambda p: int(p.parent.parent.name)):
        n = int(run.parent.parent.name)
        ms = json.loads(run.read_text())["median"]["point_estimate"] / 1e6
        rows.append((algorithm, n, ms))
if not rows:
    sys.exit(f"no results under {group}: run the benchmark first")
out = root / "benches" / "visible-polygons.csv"
with open(out, "w") as f:
    f.write("algorithm,polygons,milliseconds\n")
    for a, n, ms in rows:
        f.write(f"{a},{n},{ms:.4f}\n")
print(f"wrote {out} ({len(rows)} rows)")
