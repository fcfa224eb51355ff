#!/usr/bin/python3
"""Recomputes the HSFE of a session from its `starbench export --samples` CSV alone.

Independent of StarBench's code: method section 2 as docs/METHOD-NOTES.md states it.
Each route's step residual is the mean usable centroid along the route's axis minus the
commanded (expected) pixel; a linear trend in the commanded position is removed; the
route RMS is sqrt(sum r^2 / (n - 2)); sigma per axis is the mean of its routes' RMS and
HSFE = IFOV * 3 sigma. The drift reference visits are not points of a route. With
--remove-drift (the analysis's drift.remove_hsfe=true) the drift is taken out first: the
visits' mean centroids (minus the first visit's), interpolated linearly in the step's
finishing time and held beyond the first and last visit, less their mean over the points.

Usage: recompute_hsfe.py SAMPLES.csv IFOV_ARCSEC [--remove-drift]
       ->  prints {"hsfe.x": ..., "hsfe.y": ...}
"""
import csv
import json
import math
import sys

import numpy as np

LOST = 1  # CaptureFlag kCaptureLost


def main():
    path, ifov_arcsec = sys.argv[1], float(sys.argv[2])
    remove_drift = sys.argv[3:] == ["--remove-drift"]
    with open(path, newline="") as f:
        rows = [r for r in csv.DictReader(line for line in f if not line.startswith("#"))]
    steps = {}  # (route, route_step) -> commanded px, time and the usable centroids
    visits = {}  # step index of a drift reference visit -> time and the usable centroids
    for r in rows:
        if r["part"] != "hsfe" or r["step_status"] != "done":
            continue
        x, y = float(r["x_px"]), float(r["y_px"])
        usable = not (int(r["flags"]) & LOST) and math.isfinite(x) and math.isfinite(y)
        time_s = float(r["step_finished_s"])
        if r["drift_reference"] == "1":
            visit = visits.setdefault(int(r["step"]), {"time": time_s, "xy": []})
            if usable:
                visit["xy"].append((x, y))
            continue
        key = (int(r["route"]), int(r["route_step"]))
        step = steps.setdefault(
            key, {"commanded": (float(r["expected_x_px"]), float(r["expected_y_px"])), "time": time_s, "xy": []})
        if usable:
            step["xy"].append((x, y))
    visits = sorted((v["time"], np.mean(np.array(v["xy"]), axis=0)) for v in visits.values() if v["xy"])
    if remove_drift and len(visits) >= 2:
        times = np.array([t for t, _ in visits])
        offsets = np.array([m - visits[0][1] for _, m in visits])
        points = [s for s in steps.values() if s["xy"]]
        point_times = np.array([s["time"] for s in points])
        drift = np.column_stack([np.interp(point_times, times, offsets[:, a]) for a in range(2)])
        drift -= drift.mean(axis=0)
        for s, d in zip(points, drift):
            s["xy"] = [(x - d[0], y - d[1]) for x, y in s["xy"]]
    routes = {}
    for (route, route_step), step in sorted(steps.items()):
        if step["xy"]:
            routes.setdefault(route, []).append(step)
    rms = {"x": [], "y": []}
    for route, route_steps in routes.items():
        commanded = np.array([s["commanded"] for s in route_steps])
        mean = np.array([np.mean(np.array(s["xy"]), axis=0) for s in route_steps])
        span = np.abs(commanded[-1] - commanded[0])
        axis = 0 if span[0] >= span[1] else 1
        position = commanded[:, axis]
        residual = mean[:, axis] - position
        mid, half = 0.5 * (position.min() + position.max()), 0.5 * (position.max() - position.min())
        s = (position - mid) / half
        design = np.column_stack([np.ones_like(s), s])
        coefficients, *_ = np.linalg.lstsq(design, residual, rcond=None)
        r = residual - design @ coefficients
        rms["xy"[axis]].append(math.sqrt(float(np.sum(r * r)) / (len(r) - 2)))
    out = {"hsfe." + a: ifov_arcsec * 3.0 * float(np.mean(v)) for a, v in rms.items() if v}
    print(json.dumps(out))


if __name__ == "__main__":
    main()
