#!/usr/bin/env python3
"""A cluttered room as one OBJ mesh, and its scene (issue 36):

    bench/scale/room.py 200000 DIR   # writes DIR/room.obj and DIR/room.yaml
    mocapnav run DIR/room.yaml -o out --no-render --figures none
"""
import math, random, sys
random.seed(3)
import os
target = int(sys.argv[1]); folder = sys.argv[2]; out = os.path.join(folder, "room.obj")
os.makedirs(folder, exist_ok=True)
V = []; F = []
def quad_grid(o, u, w, n):
    base = len(V)
    for i in range(n + 1):
        for j in range(n + 1):
            V.append(tuple(o[k] + u[k] * i / n + w[k] * j / n for k in range(3)))
    for i in range(n):
        for j in range(n):
            a = base + i * (n + 1) + j; b = a + 1; c = a + n + 1; d = c + 1
            F.append((a, c, b)); F.append((b, c, d))
def crate(x, y, sx, sy, sz, n):
    x0, y0 = x - sx / 2, y - sy / 2
    quad_grid((x0, y0, 0), (sx, 0, 0), (0, sy, 0), n)
    quad_grid((x0, y0, sz), (sx, 0, 0), (0, sy, 0), n)
    quad_grid((x0, y0, 0), (sx, 0, 0), (0, 0, sz), n)
    quad_grid((x0, y0 + sy, 0), (sx, 0, 0), (0, 0, sz), n)
    quad_grid((x0, y0, 0), (0, sy, 0), (0, 0, sz), n)
    quad_grid((x0 + sx, y0, 0), (0, sy, 0), (0, 0, sz), n)
def stool(x, y, r, h, seg):
    base = len(V)
    for k in range(seg):
        a = 2 * math.pi * k / seg
        V.append((x + r * math.cos(a), y + r * math.sin(a), 0)); V.append((x + r * math.cos(a), y + r * math.sin(a), h))
    top = len(V); V.append((x, y, h))
    for k in range(seg):
        a0, a1 = base + 2 * k, base + 2 * ((k + 1) % seg)
        F.append((a0, a1, a0 + 1)); F.append((a1, a1 + 1, a0 + 1)); F.append((a0 + 1, a1 + 1, top))
placed = []
while len(F) < target:
    x, y = random.uniform(-14, 14), random.uniform(-14, 14)
    if math.hypot(x + 13, y + 13) < 3 or math.hypot(x - 13, y - 13) < 3: continue
    if any(math.hypot(x - px, y - py) < pr + 1.4 for px, py, pr in placed): continue
    if random.random() < 0.5:
        s = random.uniform(0.4, 0.9); crate(x, y, s, s, random.uniform(0.5, 1.6), 16); placed.append((x, y, 0.7 * s))
    else:
        r = random.uniform(0.15, 0.3); stool(x, y, r, random.uniform(0.45, 0.8), 192); placed.append((x, y, r))
with open(out, 'w') as f:
    for v in V: f.write('v %.4f %.4f %.4f\n' % v)
    for t in F: f.write('f %d %d %d\n' % (t[0] + 1, t[1] + 1, t[2] + 1))
print(len(V), 'vertices', len(F), 'triangles', len(placed), 'objects')
with open(os.path.join(folder, 'room.yaml'), 'w') as f:
    f.write('name: cluttered-room\n'
            'description: "A 30 x 30 m room of crates and stools, one OBJ mesh of %d triangles"\n'
            'floor: {min: [-15, -15], max: [15, 15]}\n'
            'start: {x: -13, y: -13, heading_deg: 45}\n'
            'goal: {x: 13, y: 13, heading_deg: 45}\n'
            'obstacles:\n  - mesh: {file: room.obj}\nseed: 1\n' % len(F))
