#!/usr/bin/env python3
"""Checks that #include "..." between src/ modules points down the pipeline: a file may include
its own module's headers and those of modules listed before it in LAYERS, nothing else.

  tools/check_layers.py [SRC_DIR]     exit 1, naming each include that points up."""
import pathlib, re, sys

# Lowest first. A synthesis room is a module of its own (src/synthesis/<room>/).
LAYERS = ["core", "mocap", "anim", "body", "motiondb", "scene", "planner", "scenegen", "crowd", "segment",
          "synthesis/frames", "synthesis/locomotion", "synthesis/events", "synthesis/crawl",
          "synthesis/passes", "synthesis", "retarget", "render", "report", "compare",
          "scenario", "batch", "planbench", "app"]

def module_of(rel):
    parts = rel.split("/")
    two = "/".join(parts[:2])
    return two if two in LAYERS else parts[0]

src = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "src")
rank = {m: i for i, m in enumerate(LAYERS)}
bad = 0
for path in sorted(src.rglob("*")):
    if path.suffix not in (".h", ".cpp"):
        continue
    here = module_of(str(path.relative_to(src)))
    if here not in rank:
        print(f"{path}: module {here} is not in tools/check_layers.py's LAYERS")
        bad += 1
        continue
    for n, line in enumerate(path.read_text().splitlines(), 1):
        m = re.match(r'#include "([^"]+)"', line)
        if not m or not (src / m.group(1)).exists():
            continue
        there = module_of(m.group(1))
        if rank.get(there, -1) > rank[here]:
            print(f"{path}:{n}: {here} includes {m.group(1)} of {there}, which is above it")
            bad += 1
sys.exit(1 if bad else 0)
