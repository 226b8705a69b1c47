#!/usr/bin/env bash
# A convex polygon window (Cyrus-Beck), in either orientation.
source "$(dirname "$0")/common.sh"

tri_ccw='POLYGON((0 0, 4 0, 2 3, 0 0))'
tri_cw='POLYGON((0 0, 2 3, 4 0, 0 0))'
input='LINESTRING(-1 1, 5 1)
LINESTRING(-1 1/3, 5 1/3)
LINESTRING(1 1, 2 1)
LINESTRING(5 5, 6 6)
LINESTRING(2 3, 2 5)
LINESTRING(-2 0, 6 0)'
exact='LINESTRING(2/3 1, 10/3 1)
LINESTRING(2/9 1/3, 34/9 1/3)
LINESTRING(1 1, 2 1)
LINESTRING EMPTY
LINESTRING(2 3, 2 3)
LINESTRING(0 0, 4 0)'
fixed='LINESTRING(171/256 1, 853/256 1)
LINESTRING(57/256 85/256, 967/256 85/256)
LINESTRING(1 1, 2 1)
LINESTRING EMPTY
LINESTRING(2 3, 2 3)
LINESTRING(0 0, 4 0)'
expect_ok "triangle exact" "$input" "$exact" clip --window "$tri_ccw" --kernel exact
expect_ok "triangle exact clockwise" "$input" "$exact" clip --window "$tri_cw" --kernel exact
expect_ok "triangle explicit cyrus-beck" "$input" "$exact" clip --window "$tri_ccw" --kernel exact \
  --algorithm cyrus-beck
expect_ok "triangle fixed" "$input" "$fixed" clip --window "$tri_ccw" --kernel fixed
expect_ok "triangle fixed decimal" 'LINESTRING(-1 1, 5 1)' 'LINESTRING(0.66796875 1, 3.33203125 1)' \
  clip --window "$tri_ccw" --kernel fixed --decimal

# The report's pentagon: a slanted-edge exit, a vertex touch, an edge overlap.
penta='POLYGON((1 0, 5 0, 7 3, 4 6, 0 4, 1 0))'
expect_ok "pentagon exact" 'LINESTRING(3 3, 1 8)
LINESTRING(6 5, 8 1)
LINESTRING(3 -3, 9 6)
LINESTRING(-1 1, 8 5)' 'LINESTRING(3 3, 13/6 61/12)
LINESTRING(7 3, 7 3)
LINESTRING(5 0, 7 3)
LINESTRING(23/40 17/10, 77/13 53/13)' clip --window "$penta" --kernel exact
expect_ok "pentagon float" 'LINESTRING(6 5, 8 1)
LINESTRING(3 -3, 9 6)' 'LINESTRING(7 3, 7 3)
LINESTRING(5 0, 7 3)' clip --window "$penta" --kernel float
finish
