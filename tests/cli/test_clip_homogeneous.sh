#!/usr/bin/env bash
# clip-homogeneous: 8 numbers in; "x0 y0 z0 w0 x1 y1 z1 w1 t0 t1" or EMPTY out.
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
1 1 1 1 0 0 0 0 0 1/2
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
finish
