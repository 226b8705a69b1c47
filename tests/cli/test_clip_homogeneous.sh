#!/usr/bin/env bash
# clip-homogeneous: 8 numbers in; "x0 y0 z0 w0 x1 y1 z1 w1 t0 t1" or EMPTY out.
# Polygons: "POLYGON x y z w a1..aN, ..." in (N = --attributes); the same or EMPTY out.
source "$(dirname "$0")/common.sh"

input='-2 0 0 1 2 0 0 1
2 0 0 1 3 0 0 1
0 0 0 1 0.5 0 0 1
0 0 0 1 3 0 0 1
1 1 1 1 -1 -1 -1 -1
# comment
0.5 0.25 0 1 4 0.25 -3 2'
exact='-1 0 0 1 1 0 0 1 1/4 3/4
EMPTY
0 0 0 1 1/2 0 0 1 0 1
0 0 0 1 1 0 0 1 0 1/3
1 1 1 1 1 1 1 1 0 0
1/2 1/4 0 1 6/5 1/4 -3/5 6/5 0 1/5'
expect_ok "homogeneous exact" "$input" "$exact" clip-homogeneous --kernel exact
expect_ok "homogeneous exact decimal" '0.5 0.25 0 1 4 0.25 -3 2' '0.5 0.25 0 1 1.2 0.25 -0.6 1.2 0 0.2' \
  clip-homogeneous --kernel exact --decimal
expect_ok "homogeneous float" '-2 0 0 1 2 0 0 1
2 0 0 1 3 0 0 1
0 0 0 1 0.5 0 0 1' '-1 0 0 1 1 0 0 1 0.25 0.75
EMPTY
0 0 0 1 0.5 0 0 1 0 1' clip-homogeneous
expect_ok "homogeneous fixed" '0.5 0.25 0 1 4 0.25 -3 2' '1/2 1/4 0 1 307/256 1/4 -77/128 307/256 0 0.2' \
  clip-homogeneous --kernel fixed
expect_ok "homogeneous fixed decimal" '0.5 0.25 0 1 4 0.25 -3 2' \
  '0.5 0.25 0 1 1.19921875 0.25 -0.6015625 1.19921875 0 0.2' clip-homogeneous --kernel fixed --decimal
expect_ok "homogeneous p/q input" '-2 0 0 1 2 0 0 1/1' '-1 0 0 1 1 0 0 1 1/4 3/4' \
  clip-homogeneous --kernel exact
# ---- polygons with attributes ----
expect_ok "polygon exact, one plane" 'POLYGON 0 0 0 1 0, 2 0 0 1 10, 0 1 0 1 20' \
  'POLYGON 0 0 0 1 0, 1 0 0 1 5, 1 1/2 0 1 15, 0 1 0 1 20' clip-homogeneous --kernel exact --attributes 1
expect_ok "polygon exact decimal" 'POLYGON 0 0 0 1 0, 2 0 0 1 10, 0 1 0 1 20' \
  'POLYGON 0 0 0 1 0, 1 0 0 1 5, 1 0.5 0 1 15, 0 1 0 1 20' clip-homogeneous --kernel exact --decimal --attributes=1
# Vertex 2 is behind the eye (w < 0); the result is cut by z <= w.
expect_ok "polygon float, crossing w = 0" 'POLYGON 0 0 0 6 0, 0 0 6 -6 3, 0 6 0 6 6' \
  'POLYGON 0 0 0 6 0, 0 0 2 2 1, 0 2 2 2 3, 0 6 0 6 6' clip-homogeneous --attributes 1
# Two attributes, two planes; fixed coordinates round to 1/256, attributes
# are interpolated at the exact crossing.
poly2='POLYGON -5 1 0 3 0.1 5, 7 2 1 3 0.7 -3, 0 -2 0 3 9 9'
expect_ok "polygon exact, two attributes" "$poly2" \
  'POLYGON -3 7/6 1/6 3 0.2 3.6666666666666665, 3 5/3 2/3 3 0.5 -0.3333333333333333, 3 -2/7 3/7 3 5.442857142857143 3.857142857142857, 0 -2 0 3 9 9, -3 -1/5 0 3 3.66 6.6' \
  clip-homogeneous --kernel exact --attributes 2
expect_ok "polygon fixed, two attributes" "$poly2" \
  'POLYGON -3 299/256 43/256 3 0.2 3.666666666666667, 3 427/256 171/256 3 0.5 -0.33333333333333304, 3 -73/256 55/128 3 5.442857142857143 3.8571428571428577, 0 -2 0 3 9 9, -3 -51/256 0 3 3.6600000000000006 6.6' \
  clip-homogeneous --kernel fixed --attributes 2
# The same edge in two polygons, in opposite directions: identical vertices.
expect_ok "polygon shared edge" 'POLYGON -5 1 0 3 0.1, 7 2 1 3 0.7, 0 -2 0 3 9
POLYGON 1 3 1 4 4, 7 2 1 3 0.7, -5 1 0 3 0.1' \
  'POLYGON -3 1.1666666666666667 0.16666666666666666 3 0.2, 3 1.6666666666666667 0.6666666666666666 3 0.5, 3 -0.2857142857142857 0.42857142857142855 3 5.442857142857143, 0 -2 0 3 9, -3 -0.2 0 3 3.6600000000000006
POLYGON 1 3 1 4 4, 3.5714285714285716 2.5714285714285716 1 3.5714285714285716 2.585714285714286, 3 1.6666666666666667 0.6666666666666666 3 0.5, -3 1.1666666666666667 0.16666666666666666 3 0.2, -3.2857142857142856 1.5714285714285714 0.2857142857142857 3.2857142857142856 1.2142857142857142' \
  clip-homogeneous --attributes 1
# Segments and polygons mix; keyword in any case; empty and outside polygons;
# an edge through the 4D origin loses that vertex (w > 0 guard).
expect_ok "polygon mixed stream" '-2 0 0 1 2 0 0 1
# comment
polygon 0 0 0 1, 4 0 0 1, 0 4 0 1
POLYGON
POLYGON 5 0 0 1, 6 1 0 1, 5 2 0 2
POLYGON 0 0 0 1, 0 0 0 -1, 1 0 0 1
  POLYGON 1 0 0 1, 2 1 0 1, 2 -1 0 1' '-1 0 0 1 1 0 0 1 1/4 3/4
POLYGON 0 0 0 1, 1 0 0 1, 1 1 0 1, 0 1 0 1
EMPTY
EMPTY
POLYGON 0 0 0 1, 1 0 0 1
POLYGON 1 0 0 1' clip-homogeneous --kernel exact
expect_ok "segments unchanged by --attributes" '0.5 0.25 0 1 4 0.25 -3 2' \
  '1/2 1/4 0 1 6/5 1/4 -3/5 6/5 0 1/5' clip-homogeneous --kernel exact --attributes 3

expect_error "polygon vertex count" 'POLYGON 0 0 0 1 0, 1 1 1 1' \
  'clipkit: error: line 1: vertex 2: expected 5 numbers (x y z w and 1 attribute), found 4' \
  clip-homogeneous --attributes 1
expect_error "polygon trailing comma" 'POLYGON 0 0 0 1, 1 0 0 1,' \
  'clipkit: error: line 1: vertex 3: expected 4 numbers (x y z w and 0 attributes), found 0' \
  clip-homogeneous
expect_error "polygon bad number after a good line" 'POLYGON 0 0 0 1
POLYGON 0 0 x 1' "clipkit: error: line 2: vertex 1: column 13: invalid number 'x'" clip-homogeneous
expect_error "polygon origin vertex" 'POLYGON 0 0 0 1, 0 0 0 0' \
  'clipkit: error: line 1: polygon vertex 2: (0, 0, 0, 0) is not a homogeneous point' \
  clip-homogeneous --kernel fixed
expect_error "polygon huge attribute" 'POLYGON 0 0 0 1 1e302' \
  'clipkit: error: line 1: polygon vertex 1: attribute 1 = 1e+302 exceeds the limit 2^1000' clip-homogeneous --attributes 1
expect_error "attributes option" 'POLYGON 0 0 0 1' \
  "clipkit: error: --attributes: expected an integer in [0, 1024], got 'x'" \
  clip-homogeneous --attributes x
finish
