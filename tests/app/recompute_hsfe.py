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
HSFE = IFOV * 3 sigma.

Usage: recompute_hsfe.py SAMPLES.csv IFOV_ARCSEC [WIDTH_PX]  ->  prints {"hsfe.x": ..., "hsfe.y": ...}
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
    path, ifov_arcsec = sys.argv[1], float(sys.argv[2])
    width_px = int(sys.argv[3]) if len(sys.argv) > 3 else 2048
    fov_rad = math.radians(ifov_arcsec * width_px / 3600.0)
    focal_px = (width_px / 2.0) / math.tan(fov_rad / 2.0)
    with open(path, newline="") as f:
        rows = [r for r in csv.DictReader(line for line in f if not line.startswith("#"))]
    steps = {}  # (route, route_step) -> commanded px and the usable centroids
    for r in rows:
        if r["part"] != "hsfe" or r["step_status"] != "done":
            continue
        x, y = float(r["x_px"]), float(r["y_px"])
        key = (int(r["route"]), int(r["route_step"]))
        step = steps.setdefault(key, {"expected": (float(r["expected_x_px"]), float(r["expected_y_px"])),
                                      "target": (float(r["commanded_rotation_deg"]), float(r["commanded_tilt_deg"])),
                                      "xy": [], "readback": []})
        if int(r["flags"]) & LOST or not (math.isfinite(x) and math.isfinite(y)):
            continue
        step["xy"].append((x, y))
        step["readback"].append((float(r["capture_readback_rotation_deg"]), float(r["capture_readback_tilt_deg"])))
    for step in steps.values():
        shift = np.zeros(2)
        if step["readback"]:
            rotation, tilt = np.mean(np.array(step["readback"]), axis=0)
            shift = pixel(focal_px, rotation, tilt) - pixel(focal_px, *step["target"])
        step["commanded"] = tuple(np.array(step["expected"]) + shift)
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
