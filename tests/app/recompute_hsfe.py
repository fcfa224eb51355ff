#!/usr/bin/python3
"""Recomputes the HSFE of a session from its `starbench export --samples` CSV alone.

Independent of StarBench's code: method section 2 as docs/METHOD-NOTES.md states it.
Each step's reference is the table's recorded position: the plan's (expected) pixel moved
by the mean readback of its usable captures minus the commanded angles, through the
nominal pinhole camera (focal length (W / 2) / tan(FOV / 2), FOV = IFOV * W) and the
method's table (x = f tan(rotation), y = f tan(tilt) / cos(rotation) about the centre).
Each route's step residual is the mean usable centroid along the route's axis minus that
reference; a linear trend in the reference position is removed; the route RMS is
sqrt(sum r^2 / (n - 2)); sigma per axis is the mean of its routes' RMS and
HSFE = IFOV * 3 sigma. The drift reference visits are not points of a route. With
--remove-drift (the analysis's drift.remove_hsfe=true) the drift is taken out first: the
visits' mean centroids less their table shift (as for a step), minus the first visit's,
interpolated linearly in the step's finishing time and held beyond the first and last
visit, less their mean over the points.

Usage: recompute_hsfe.py SAMPLES.csv IFOV_ARCSEC [WIDTH_PX] [--remove-drift]
       ->  prints {"hsfe.x": ..., "hsfe.y": ...}
"""
import csv
import json
import math
import sys

import numpy as np

LOST = 1  # CaptureFlag kCaptureLost


def pixel(focal_px, rotation_deg, tilt_deg):
    a, b = math.radians(rotation_deg), math.radians(tilt_deg)
    return np.array([focal_px * math.tan(a), focal_px * math.tan(b) / math.cos(a)])


def main():
    remove_drift = "--remove-drift" in sys.argv[3:]
    positional = [a for a in sys.argv[1:] if a != "--remove-drift"]
    path, ifov_arcsec = positional[0], float(positional[1])
    width_px = int(positional[2]) if len(positional) > 2 else 2048
    fov_rad = math.radians(ifov_arcsec * width_px / 3600.0)
    focal_px = (width_px / 2.0) / math.tan(fov_rad / 2.0)
    with open(path, newline="") as f:
        rows = [r for r in csv.DictReader(line for line in f if not line.startswith("#"))]
    steps = {}  # (route, route_step) -> commanded px, time and the usable centroids
    visits = {}  # step index of a drift reference visit -> the same
    for r in rows:
        if r["part"] != "hsfe" or r["step_status"] != "done":
            continue
        x, y = float(r["x_px"]), float(r["y_px"])
        fields = {"expected": (float(r["expected_x_px"]), float(r["expected_y_px"])),
                  "target": (float(r["commanded_rotation_deg"]), float(r["commanded_tilt_deg"])),
                  "time": float(r["step_finished_s"]), "xy": [], "readback": []}
        if r["drift_reference"] == "1":
            step = visits.setdefault(int(r["step"]), fields)
        else:
            step = steps.setdefault((int(r["route"]), int(r["route_step"])), fields)
        if int(r["flags"]) & LOST or not (math.isfinite(x) and math.isfinite(y)):
            continue
        step["xy"].append((x, y))
        step["readback"].append((float(r["capture_readback_rotation_deg"]), float(r["capture_readback_tilt_deg"])))
    for step in list(steps.values()) + list(visits.values()):
        shift = np.zeros(2)
        if step["readback"]:
            rotation, tilt = np.mean(np.array(step["readback"]), axis=0)
            shift = pixel(focal_px, rotation, tilt) - pixel(focal_px, *step["target"])
        step["commanded"] = tuple(np.array(step["expected"]) + shift)
        step["shift"] = shift
    visits = sorted((v["time"], np.mean(np.array(v["xy"]), axis=0) - v["shift"]) for v in visits.values() if v["xy"])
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
