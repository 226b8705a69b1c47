#!/usr/bin/env python3
"""Writes the seed corpus of fuzz_line_clip (fuzz/corpus/fuzz_line_clip/).

Each seed is encoded the way include/clipkit/testing/fuzz_decoder.hpp decodes
it, using only small grid values (-6..6), which every kernel decodes alike.
Run from the repository root: python3 fuzz/corpus/make_seeds.py
"""
import os

OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "fuzz_line_clip")
RECT, CONVEX, HOMOG = 0, 1, 2


def small(v):  # decode_value: selector 0 (small grid), then -6 + byte % 13
    assert -6 <= v <= 6
    return [0, v + 6]


def free(v):  # decode_coordinate_near: selector 0 -> decode_value
    return [0] + small(v)


def bound(hi):  # decode_coordinate_near: selector 4 -> pick lo (0) or hi (1)
    return [4, 1 if hi else 0]


def coord(c):  # an int is a free value; ("lo"|"hi") a window bound
    return bound(c == "hi") if isinstance(c, str) else free(c)


def box(xmin, xmax, ymin, ymax):
    return small(xmin) + small(xmax) + small(ymin) + small(ymax)


# The seed chapter's window [1, 5] x [1, 4], shifted by (-4, -3) onto the small grid.
W = box(-3, 1, -2, 1)


def shifted(x, y):
    return coord(x - 4) + coord(y - 3)


def rect_segment(ax, ay, bx, by):  # kind byte 0: two points near the window
    return [RECT] + W + [0] + shifted(ax, ay) + shifted(bx, by)


def hpoint(x, y, z, w):
    out = [0, w + 2]  # w: selector 0, -2 + byte % 8

    def c(v):
        if v == w:
            return [3]
        if v == -w:
            return [5]
        return [0, v + 7]  # -7 + byte % 15

    return out + c(x) + c(y) + c(z) + [0]  # [0]: no fractional coordinate


SEEDS = {
    # Cohen-Sutherland figure: AB inside, CD one end out, EF both left,
    # GH crossing two sides, IJ on different sides but missing.
    "rect_AB": rect_segment(2, 2, 4, 3),
    "rect_CD": rect_segment(3, 2, 7, 4),
    "rect_EF": rect_segment(-2, 0, 0, 5),
    "rect_GH": rect_segment(0, 2, 3, 5),
    "rect_IJ": rect_segment(-1, 3, 2, 6),
    # Degenerate rectangle cases.
    "rect_point_on_corner": [RECT] + W + [5] + bound(False) + bound(True),
    "rect_vertical_on_edge": [RECT] + W + [6] + bound(False) + free(-6) + free(6),
    "rect_horizontal_touching_top": [RECT] + W + [7] + free(-6) + bound(True) + free(6),
    "rect_through_corner": [RECT] + W + [8] + free(-5) + free(-1) + [1, 1, 0],
    "rect_diagonal": [RECT] + W + [10, 0, 0, 1, 1],
    # Convex windows: n - 3, the points, extra vertex at i (0 none, 4 repeated,
    # 5 midpoint), reverse, then the segment (kind 0: two free ends).
    "convex_triangle_crossing": [CONVEX, 0] + small(0) + small(0) + small(4) + small(0)
    + small(0) + small(4) + [0, 0, 0] + [0] + [0] + small(-1) + small(1) + [0] + small(5)
    + small(1),
    "convex_hexagon_through_vertex": [CONVEX, 3] + small(2) + small(0) + small(4) + small(1)
    + small(4) + small(3) + small(2) + small(4) + small(0) + small(3) + small(0) + small(1)
    + [0, 0, 0] + [6] + [0] + small(-2) + small(-2) + [1, 0],
    "convex_square_diagonal": [CONVEX, 1] + small(0) + small(0) + small(3) + small(0)
    + small(3) + small(3) + small(0) + small(3) + [0, 0, 0] + [0] + [0] + small(-1) + small(-1)
    + [0] + small(4) + small(4),
    "convex_clockwise_repeated_along_edge": [CONVEX, 0] + small(-3) + small(-2) + small(3)
    + small(-1) + small(0) + small(4) + [1, 4, 1] + [8] + [0] + small(0) + small(0) + [1, 1, 1, 1],
    # Homogeneous: kind (0 two points, 5 zero length, 6 antipodal, 7 multiple).
    "homog_crossing_x": [HOMOG, 0] + hpoint(-2, 0, 0, 1) + hpoint(2, 0, 0, 1),
    "homog_point_inside": [HOMOG, 5] + hpoint(0, 0, 0, 1),
    "homog_antipodal": [HOMOG, 6] + hpoint(1, 1, 1, 1),
    "homog_on_two_planes": [HOMOG, 0] + hpoint(1, 1, 0, 1) + hpoint(-3, 1, 0, 1),
    "homog_negative_w": [HOMOG, 0] + hpoint(0, 0, 0, -1) + hpoint(0, 0, 0, 2),
    "homog_same_projection": [HOMOG, 7] + hpoint(1, 0, 0, 2) + [0],
}


def main():
    os.makedirs(OUT, exist_ok=True)
    for name, data in SEEDS.items():
        with open(os.path.join(OUT, name), "wb") as f:
            f.write(bytes(data))
    print(f"make_seeds: wrote {len(SEEDS)} seeds to {OUT}")


if __name__ == "__main__":
    main()
