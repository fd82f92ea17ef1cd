#!/usr/bin/env bash
# The main job: set up a fresh Debian 12 machine, build, and run vs-moments on the sample scene
# (the complex planar object of paper §2.2.1). Run as root (or it asks sudo for the setup).
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh
./scripts/build.sh release
mkdir -p build/sample
./build/bin/vs-make-sample build/sample
echo "== vs-moments build/sample/object.png --camera build/sample/camera.yaml --overlay build/sample/object_overlay.png"
./build/bin/vs-moments build/sample/object.png --camera build/sample/camera.yaml \
  --overlay build/sample/object_overlay.png | tee build/sample/object.json
echo "== features and interaction matrix: build/sample/object.json"
echo "== picture (centre, equivalent ellipse, oriented axis alpha): build/sample/object_overlay.png"
