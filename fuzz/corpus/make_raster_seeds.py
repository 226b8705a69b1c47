#!/usr/bin/env python3
"""Seed corpus of fuzz_raster: the harness decodes any bytes (first byte %
3: 0 grid rings, 1 off-grid rings, 2 a mesh), so the seeds are deterministic
pseudo-random byte strings of 40..160 bytes, five per kind, long enough for
three rings of nine vertices or a 4x4 quad grid. Run from this directory."""
import random

rng = random.Random(20261216)
names = {0: "grid_rings", 1: "off_grid_rings", 2: "mesh"}
for kind, name in names.items():
    for i in range(5):
        body = bytes(rng.randrange(256) for _ in range(rng.randrange(40, 161)))
        with open(f"fuzz_raster/{name}_{i}", "wb") as f:
            f.write(bytes([kind]) + body)
