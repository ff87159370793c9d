#!/usr/bin/env python3
"""Writes meso's bundled samples (made here, CC0): a UV sphere OBJ and a brick height map.

  sample/sphere.obj        UV sphere, radius 1, 32 x 16 segments, normals and UVs, one seam
  sample/bricks_height.pgm 256 x 256 16-bit height map of tileable bricks with bevelled mortar
The PGM is turned into sample/bricks_height.png by `oiiotool` (see setup in the README).
"""
import math, os

here = os.path.dirname(os.path.abspath(__file__))

def sphere(path, seg=32, rings=16):
    lines = ["# meso sample: UV sphere, radius 1"]
    for r in range(rings + 1):
        theta = math.pi * r / rings
        for s in range(seg + 1):
            phi = 2 * math.pi * s / seg
            x, y, z = math.sin(theta) * math.cos(phi), math.cos(theta), -math.sin(theta) * math.sin(phi)
            lines.append(f"v {x:.6f} {y:.6f} {z:.6f}")
            lines.append(f"vn {x:.6f} {y:.6f} {z:.6f}")
            lines.append(f"vt {s / seg:.6f} {1 - r / rings:.6f}")
    for r in range(rings):
        for s in range(seg):
            a = r * (seg + 1) + s + 1
            b, c, d = a + seg + 1, a + seg + 2, a + 1
            if r != 0:
                lines.append(f"f {a}/{a}/{a} {b}/{b}/{b} {d}/{d}/{d}")
            if r != rings - 1:
                lines.append(f"f {d}/{d}/{d} {b}/{b}/{b} {c}/{c}/{c}")
    open(path, "w").write("\n".join(lines) + "\n")

def bricks(path, size=256):
    rows, cols, mortar = 8, 4, 0.06
    out = bytearray()
    for y in range(size):
        for x in range(size):
            v = (y + 0.5) / size * rows
            row = int(v)
            u = (x + 0.5) / size * cols + (0.5 if row % 2 else 0.0)
            fu, fv = u - math.floor(u), v - row
            d = min(fu, 1 - fu, (fv) * cols / rows * 2, (1 - fv) * cols / rows * 2)
            h = min(1.0, max(0.0, (d - mortar * 0.5) / mortar)) if d < mortar * 1.5 else 1.0
            h = 0.15 + 0.85 * (h * h * (3 - 2 * h))
            # gentle surface noise, deterministic
            h -= 0.04 * (math.sin(x * 0.9 + y * 0.37) * math.sin(y * 0.73 - x * 0.21)) ** 2
            code = int(round(max(0.0, min(1.0, h)) * 65535))
            out += bytes([code >> 8, code & 255])
    open(path, "wb").write(f"P5\n{size} {size}\n65535\n".encode() + out)

sphere(os.path.join(here, "sample", "sphere.obj"))
bricks(os.path.join(here, "sample", "bricks_height.pgm"))
