#!/usr/bin/env python3
"""One frame of each teaching demo for scenes/demos/README.md.

Runs every scene of scenes/demos/ that has a lesson, with its frames, into a scratch folder, and copies the frame
at the fraction of the run given below (the moment the lesson is about) to docs/images/demos/<name>.png.

    python3 scenes/tools/demo_frames.py [--exe build/debrisbox] [--only NAME ...]

A demo that the watchdog stops (when_it_goes_wrong, exit 3) keeps the frames drawn up to the stop.
"""
import argparse
import glob
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
# The fraction of the frames at which each demo shows its idea (default: the last frame).
MOMENT = {
    "restitution_ladder": 0.47,   # the rebounds near their tops
    "slide_or_roll": 1.0,
    "angle_of_repose": 1.0,
    "column_collapse": 1.0,
    "hourglass": 0.5,
    "dry_or_wet": 0.6,
    "hitting_a_wall": 0.6,
    "when_it_goes_wrong": 1.0,
    "segregation": 0.3,   # the front close-up loses the layer once grains are thrown ahead of it
}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--exe", default=os.path.join(ROOT, "build", "debrisbox"))
    ap.add_argument("--only", nargs="*")
    args = ap.parse_args()
    out_images = os.path.join(ROOT, "docs", "images", "demos")
    os.makedirs(out_images, exist_ok=True)
    scratch = tempfile.mkdtemp(prefix="debrisbox-demo-frames-")
    for scene in sorted(glob.glob(os.path.join(ROOT, "scenes", "demos", "*.json"))):
        name = os.path.splitext(os.path.basename(scene))[0]
        if "lesson" not in json.load(open(scene)) or (args.only and name not in args.only):
            continue
        run = os.path.join(scratch, name)
        start = time.time()
        status = subprocess.call([args.exe, scene, "-q", "-o", run, "--cache", os.path.join(scratch, ".cache")])
        wall = time.time() - start
        frames = sorted(glob.glob(os.path.join(run, "frames", "*.png")))
        if not frames:
            sys.exit(f"{name}: no frames (exit {status})")
        pick = frames[min(len(frames) - 1, int(MOMENT.get(name, 1.0) * (len(frames) - 1)))]
        shutil.copyfile(pick, os.path.join(out_images, name + ".png"))
        print(f"{name}: exit {status} in {wall:.1f} s wall (frames on, prerequisites included), {os.path.basename(pick)} of {len(frames)} -> docs/images/demos/{name}.png")
    shutil.rmtree(scratch)


if __name__ == "__main__":
    main()
