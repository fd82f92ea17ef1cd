#!/usr/bin/env bash
# The main job: set up a fresh Debian 12 machine, build, and run vs-moments on the sample scene
# (the complex planar object of paper §2.2.1). Run as root (or it asks sudo for the setup).
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh
./scripts/build.sh release
mkdir -p build/sample
./build/bin/vs-make-sample build/sample
./build/bin/vs-make-sample build/sample --pose 0,0,0.5,0,0,0 --name desired
echo "== vs-moments build/sample/object.png --desired build/sample/desired.png --camera build/sample/camera.yaml --overlay build/sample/object_overlay.png"
./build/bin/vs-moments build/sample/object.png --desired build/sample/desired.png --camera build/sample/camera.yaml \
  --overlay build/sample/object_overlay.png > build/sample/object.json
python3 - build/sample/object.json <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
row = lambda name: "  ".join(f"{k} {v:+.4f}" for k, v in d[name].items())
print("features s      ", row("features"))
print("desired s*      ", row("desired_features"))
print("error s - s*    ", row("error"))
print("interaction matrix L at s (cond %.2f):" % d["condition_number"])
for r in d["interaction_matrix"]:
    print("   " + " ".join(f"{v:+8.4f}" for v in r))
c = d["control"]
print(f"control step ({c['interaction_model']} L, lambda {c['gain']}): {c['status']}, cond {c['condition_number']:.2f}")
print("camera velocity ", "  ".join(f"{k} {v:+.4f}" for k, v in c["velocity"].items()), "(m/s, rad/s)")
PY
echo "== features, interaction matrix, error and one control step: build/sample/object.json"
echo "== picture (centre, equivalent ellipse, oriented axis alpha): build/sample/object_overlay.png"
