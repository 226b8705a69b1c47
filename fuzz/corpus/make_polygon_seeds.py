#!/usr/bin/env python3
"""Writes the seed corpus of fuzz_polygon_clip (fuzz/corpus/fuzz_polygon_clip/).

Each seed is encoded the way include/clipkit/testing/polygon_fuzz_decoder.hpp
(and the window decoders of fuzz_decoder.hpp) decode it, using only small grid
values (-6..6), which every kernel decodes alike.
Run from the repository root: python3 fuzz/corpus/make_polygon_seeds.py
"""
import os

OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "fuzz_polygon_clip")
BOX, CONVEX = 0, 1
STAR, ASIS, SWAP = 0, 3, 5  # shape selectors (weights 3, 2, 1)


def small(v):  # decode_value: selector 0 (small grid), then -6 + byte % 13
    assert -6 <= v <= 6
    return [0, v + 6]


def box(xmin, xmax, ymin, ymax):
    return [BOX] + small(xmin) + small(xmax) + small(ymin) + small(ymax)


def convex(points, reverse=False):
    out = [CONVEX, len(points) - 3]
    for x, y in points:
        out += small(x) + small(y)
    return out + [0, 0, 1 if reverse else 0]  # start index, no extra vertex, orientation


# Vertices (selector byte of weights {3, 2, 1, 4, 1, 1}, sum 12).
def free(x, y):
    return [6] + small(x) + small(y)


def wv(i):  # window vertex i (counter-clockwise from the lowest-leftmost)
    return [0, i]


def edge_mid(i):  # midpoint of window edge i
    return [3, i]


def repeat():  # the previous vertex again
    return [5]


def cross(i, j):  # x of window vertex i, y of window vertex j
    return [10, i, j]


def mid_prev():  # midpoint of the previous two vertices
    return [11]


def member(vertices, shape=ASIS, holes=(), clockwise=False, swap_at=None):
    out = [shape, len(vertices) - 3]
    for v in vertices:
        out += v
    if shape == SWAP:
        out += [swap_at or 0]
    out += [len(holes)]
    for h in holes:
        out += h
    return out + [1 if clockwise else 0]


def shrunk(t):  # hole: the star outer ring shrunk by 1/2, 1/3, 2/3 (t = 0, 1, 2)
    return [0, t]


def free_hole(vertices):
    out = [2, len(vertices) - 3]
    for v in vertices:
        out += v
    return out


def polygons(*members):
    return [len(members) - 1] + [b for m in members for b in m]


W = box(-3, 3, -2, 2)
SEEDS = {
    "box_square_inside": W + polygons(member([free(-1, -1), free(1, -1), free(1, 1), free(-1, 1)])),
    "box_square_covering": W
    + polygons(member([free(-5, -5), free(5, -5), free(5, 5), free(-5, 5)])),
    "box_square_outside": W + polygons(member([free(4, 3), free(6, 3), free(6, 5), free(4, 5)])),
    # The seed chapter's concave polygon that clips into three pieces.
    "box_concave_three_pieces": W
    + polygons(
        member(
            [free(-5, -1), free(5, -1), free(5, 4), free(3, 4), free(3, 0), free(1, 0),
             free(1, 4), free(-1, 4), free(-1, 0), free(-4, 0), free(-4, 4), free(-5, 4)]
        )
    ),
    "box_star_with_hole": W
    + polygons(member([free(-5, 0), free(0, -4), free(4, 0), free(0, 4), free(2, 2)], STAR,
                      [shrunk(0)])),
    "box_bowtie": W + polygons(member([free(-4, -3), free(4, 3), free(4, -3), free(-4, 3)])),
    "box_corners_and_edges": W
    + polygons(member([wv(0), edge_mid(0), wv(1), free(5, 0), wv(2), wv(3)])),
    "box_along_window_edge": W + polygons(member([wv(0), wv(1), free(3, -5), free(-3, -5)])),
    "box_repeated_collinear": W
    + polygons(member([free(-4, -4), repeat(), free(4, -4), mid_prev(), free(0, 4), repeat()])),
    "box_two_members": W
    + polygons(
        member([free(-5, -1), free(0, -1), free(0, 1), free(-5, 1)]),
        member([free(0, -1), free(5, -3), free(5, 3)], clockwise=True),
    ),
    "box_zero_area": W + polygons(member([free(-5, -5), free(5, 5), mid_prev()])),
    "box_clockwise_free_hole": W
    + polygons(
        member([free(-5, -3), free(5, -3), free(5, 3), free(-5, 3)], ASIS,
               [free_hole([free(-1, -1), free(1, -1), free(0, 5)])], clockwise=True)
    ),
    "box_swapped_star": W
    + polygons(member([free(-4, -4), free(4, -4), free(5, 2), free(0, 5), free(-5, 2)], SWAP,
                      swap_at=2)),
    "box_cross_coordinates": W
    + polygons(member([cross(0, 2), cross(1, 3), free(5, -5), cross(2, 0), free(-6, 6)], STAR)),
    "convex_triangle_square": convex([(-4, -3), (4, -3), (0, 4)])
    + polygons(member([free(-3, -3), free(3, -3), free(3, 3), free(-3, 3)])),
    "convex_hexagon_star_hole": convex([(-3, 0), (-1, -3), (2, -3), (4, 0), (2, 3), (-1, 3)],
                                       reverse=True)
    + polygons(member([free(-5, 0), wv(1), free(5, -1), edge_mid(3), free(0, 5)], STAR,
                      [shrunk(1)])),
    "convex_bowtie_through_vertices": convex([(-3, -3), (3, -3), (3, 3), (-3, 3), (0, 5)])
    + polygons(member([wv(0), wv(2), wv(1), wv(3)])),
    "convex_window_itself": convex([(-2, -2), (3, -1), (1, 4)]) + polygons(member([wv(0), wv(1), wv(2)])),
}


def main():
    os.makedirs(OUT, exist_ok=True)
    for name, data in SEEDS.items():
        assert all(0 <= b < 256 for b in data), name
        with open(os.path.join(OUT, name), "wb") as f:
            f.write(bytes(data))
    print(f"wrote {len(SEEDS)} seeds to {OUT}")


if __name__ == "__main__":
    main()
