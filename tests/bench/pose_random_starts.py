#!/usr/bin/env python3
"""Paper §3's positioning from seeded random starts: how many converge, how many images they take.

usage: pose_random_starts.py BIN_DIR SCENARIO OUT_DIR [--seed S] [--starts N] [--object box|nonconvex|box_cylinder]

Each start is a camera looking at the object (at a point within 2 cm of its origin) from a distance
drawn in [0.40, 0.52] m, an azimuth in [0, 360°), an elevation in [35°, 75°] above the object's
top face and a roll in [−20°, 20°]; a draw is kept when the camera's displacement from the
scenario's desired pose is 15–22 cm and 40–55° (the paper's "large displacement" and more). The
scenario's initial pose (and model object) is replaced, the rest kept; vs-sim runs it. Prints one
JSON line per start and a summary line: converged (within 1 mm at the end, never lost), and the
images until the camera stays within 2 mm and 0.5° of the desired pose.
"""
import argparse
import csv
import json
import math
import os
import random
import re
import subprocess


def mul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def mv(a, v):
    return [sum(a[i][k] * v[k] for k in range(3)) for i in range(3)]


def transpose(a):
    return [[a[j][i] for j in range(3)] for i in range(3)]


def norm(v):
    return math.sqrt(sum(x * x for x in v))


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def rotation_exp(w):
    """Rodrigues: the rotation of θu = w."""
    th = norm(w)
    if th < 1e-12:
        return [[1.0, 0, 0], [0, 1.0, 0], [0, 0, 1.0]]
    k = [x / th for x in w]
    kx = [[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]]
    k2 = mul(kx, kx)
    return [[(1 if i == j else 0) + math.sin(th) * kx[i][j] + (1 - math.cos(th)) * k2[i][j] for j in range(3)]
            for i in range(3)]


def theta_u(r):
    """θu of a rotation, robust near π (the axis from the largest diagonal of (R + I)/2)."""
    c = max(-1.0, min(1.0, (r[0][0] + r[1][1] + r[2][2] - 1) / 2))
    th = math.acos(c)
    if th < 1e-9:
        return [0.0, 0.0, 0.0]
    skew = [r[2][1] - r[1][2], r[0][2] - r[2][0], r[1][0] - r[0][1]]
    if th < 3.0:
        return [th * x / (2 * math.sin(th)) for x in skew]
    b = [[(r[i][j] + (1 if i == j else 0)) / 2 for j in range(3)] for i in range(3)]
    k = max(range(3), key=lambda i: b[i][i])
    u = [b[k][j] / math.sqrt(b[k][k]) for j in range(3)]
    if sum(x * y for x, y in zip(u, skew)) < 0:
        u = [-x for x in u]
    return [th * x for x in u]


def look_at(eye, target, roll_deg):
    """cMo of a camera at `eye` (object frame) whose optical axis goes through `target`, rolled."""
    z = [t - e for t, e in zip(target, eye)]
    z = [x / norm(z) for x in z]
    x = cross(z, [0.0, 0.0, -1.0])
    x = [a / norm(x) for a in x]
    y = cross(z, x)
    o_r_c = mul([[x[i], y[i], z[i]] for i in range(3)], rotation_exp([0.0, 0.0, math.radians(roll_deg)]))
    c_r_o = transpose(o_r_c)
    return c_r_o, [-a for a in mv(c_r_o, eye)]


def pose_of(v):
    return rotation_exp([math.radians(x) for x in v[3:]]), v[:3]


def displacement(desired, initial):
    """‖t‖ (m) and angle (°) of c*Mc."""
    r = mul(desired[0], transpose(initial[0]))
    t = [a - b for a, b in zip(desired[1], mv(r, initial[1]))]
    return norm(t), math.degrees(norm(theta_u(r)))


def draw_start(rng, desired):
    while True:
        r, az, el = rng.uniform(0.40, 0.52), rng.uniform(0, 2 * math.pi), math.radians(rng.uniform(35, 75))
        eye = [r * math.cos(el) * math.cos(az), r * math.cos(el) * math.sin(az), r * math.sin(el)]
        start = look_at(eye, [rng.uniform(-0.02, 0.02), rng.uniform(-0.02, 0.02), 0.0], rng.uniform(-20, 20))
        d, a = displacement(desired, start)
        tu = theta_u(start[0])
        if 0.15 <= d <= 0.22 and 40 <= a <= 55 and norm(tu) < 0.999 * math.pi:
            return start[1] + [math.degrees(x) for x in tu], d, a


def positioned_after(rows):
    first = None
    for row in rows:
        inside = float(row["translation_error_mm"]) <= 2.0 and float(row["rotation_error_deg"]) <= 0.5
        first = None if not inside else (int(row["iteration"]) if first is None else first)
    return None if first is None else first + 1


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("bin_dir")
    p.add_argument("scenario")
    p.add_argument("out_dir")
    p.add_argument("--seed", type=int, default=7)
    p.add_argument("--starts", type=int, default=12)
    p.add_argument("--object", default=None)
    a = p.parse_args()
    text = open(a.scenario).read()
    desired = pose_of([float(x) for x in re.search(r"^desired_pose: \[(.*)\]", text, re.M).group(1).split(",")])
    rng = random.Random(a.seed)
    os.makedirs(a.out_dir, exist_ok=True)
    images, converged = [], 0
    for k in range(a.starts):
        start, d, angle = draw_start(rng, desired)
        run_text = re.sub(r"^initial_pose: .*$", "initial_pose: [" + ", ".join(f"{x:.6f}" for x in start) + "]", text,
                          flags=re.M)
        if a.object:
            run_text = re.sub(r"^  object: .*$", f"  object: {a.object}", run_text, flags=re.M)
        path, out = os.path.join(a.out_dir, f"start_{k}.yaml"), os.path.join(a.out_dir, f"start_{k}")
        open(path, "w").write(run_text)
        subprocess.run([os.path.join(a.bin_dir, "vs-sim"), path, "--out", out, "--quiet", "--no-plots"])
        summary = json.load(open(os.path.join(out, "summary.json")))
        rows = list(csv.DictReader(open(os.path.join(out, "log.csv"))))
        never_lost = all(row["measured"] == "1" for row in rows)
        ok = summary["converged"] and never_lost and summary["final_translation_error_mm"] <= 1.0
        n = positioned_after(rows)
        converged += ok
        if ok and n is not None:
            images.append(n)
        print(json.dumps({"start": k, "displacement_cm": round(100 * d, 1), "angle_deg": round(angle, 1),
                          "converged": ok, "images_to_2mm_0.5deg": n, "never_lost": never_lost,
                          "final_mm": round(summary["final_translation_error_mm"], 3),
                          "peak_m_s": round(summary["peak_translation_speed_m_s"], 3),
                          "peak_deg_s": round(summary["peak_rotation_speed_deg_s"], 1)}))
    images.sort()
    print(json.dumps({"converged": converged, "starts": a.starts, "images": images,
                      "median_images": images[len(images) // 2] if images else None,
                      "within_35": sum(1 for n in images if n <= 35)}))


if __name__ == "__main__":
    main()
