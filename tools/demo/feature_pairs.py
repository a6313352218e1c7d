#!/usr/bin/env python3
"""The demo's aerial-perspective pairs, marked as a user would mark them, from the virtual
rig's own layout: each column of the near feature board is paired with the same column of
the far one. Projects each column's face (manifest.json: at_range.targets) through the
at-range camera of the bundle (at-range-camera.json, pointing as the scene gives it) and keeps
the inner half of it, so no pixel straddles an edge.

Usage: feature_pairs.py MANIFEST CAMERA AZIMUTH_DEG DEPRESSION_DEG
Prints the [[composite.atmosphere.pairs]] tables (TOML) on stdout."""
import json
import math
import sys


def main():
    manifest, camera_file, azimuth, depression = sys.argv[1], sys.argv[2], float(sys.argv[3]), float(sys.argv[4])
    targets = json.load(open(manifest))["at_range"]["targets"]
    cam = json.load(open(camera_file))
    # at-range.exr has one pixel per 2 x 2 photosite block (docs/formats/bundle.md).
    s = 0.5
    fx, fy = cam["fx_px"] * s, cam["fy_px"] * s
    cx, cy = (cam["cx_px"] + 0.5) * s, (cam["cy_px"] + 0.5) * s
    a, d = math.radians(azimuth), math.radians(depression)
    fwd = (math.sin(a) * math.cos(d), math.cos(a) * math.cos(d), -math.sin(d))
    right = (math.cos(a), -math.sin(a), 0.0)
    down = (fwd[1] * right[2] - fwd[2] * right[1], fwd[2] * right[0] - fwd[0] * right[2],
            fwd[0] * right[1] - fwd[1] * right[0])

    def project(p):
        z = sum(p[i] * fwd[i] for i in range(3))
        return (cx + fx * sum(p[i] * right[i] for i in range(3)) / z, cy + fy * sum(p[i] * down[i] for i in range(3)) / z)

    boards = {t["name"]: t for t in targets}
    near, far = boards["feature-board-near"], boards["feature-board-far"]

    def column_rect(t, k):
        e, n, z = t["bottom_centre_enu_m"]
        # The face is perpendicular to the line of sight; its columns run to the rig's right.
        r = math.hypot(e, n)
        tx, ty = n / r, -e / r
        w = t["width_m"] / t["columns"]
        left = -0.5 * t["width_m"] + k * w
        pts = [(e + tx * (left + u * w), n + ty * (left + u * w), z + v * t["height_m"]) for u in (0.25, 0.75)
               for v in (0.25, 0.75)]
        xy = [project(p) for p in pts]
        xs, ys = [p[0] for p in xy], [p[1] for p in xy]
        return [math.floor(min(xs)), math.floor(min(ys)), math.ceil(max(xs)), math.ceil(max(ys))], t["slant_range_m"]

    names = ["grass", "dry soil", "gravel"]
    for k in range(near["columns"]):
        (nr, ns), (fr, fs) = column_rect(near, k), column_rect(far, k)
        print("[[composite.atmosphere.pairs]]")
        print(f'name = "{names[k] if k < len(names) else "column " + str(k + 1)}"')
        print(f"near = {nr}\nnear_range_m = {ns:.2f}\nfar = {fr}\nfar_range_m = {fs:.2f}")


if __name__ == "__main__":
    main()
