#!/usr/bin/env bash
# The seed chapter's Cohen-Sutherland segments (Angel, fig. 7.7) under every
# algorithm and kernel: AB inside (accepted), CD one endpoint outside
# (shortened), EF both above (rejected), GH left and above crossing the
# window (clipped), IJ left and above missing it (rejected).
source "$(dirname "$0")/common.sh"

# Coordinates chosen so that every clipped endpoint is a small dyadic number:
# all three kernels must print exactly the same thing.
input='LINESTRING(1 1, 5 6)
LINESTRING(4 2, 12 6)
LINESTRING(1 9, 6 12)
LINESTRING(-4 2, 4 10)
LINESTRING(-4 6, 1 12)'
expected='LINESTRING(1 1, 5 6)
LINESTRING(4 2, 8 4)
LINESTRING EMPTY
LINESTRING(0 6, 2 8)
LINESTRING EMPTY'
for k in float fixed exact; do
  for a in cohen-sutherland liang-barsky cyrus-beck; do
    expect_ok "textbook dyadic $k $a" "$input" "$expected" clip --window 0,0,8,8 --kernel $k --algorithm $a
  done
done
# The default algorithm (liang-barsky) and kernel (float).
expect_ok "textbook defaults" "$input" "$expected" clip --window 0,0,8,8

# The report's figure (window 0,0,6,4): non-dyadic cut points, written as
# p/q by the exact kernel and as the nearest 2^-8 grid point by the fixed one.
input='LINESTRING(1 1, 4 3)
LINESTRING(4 1, 7 3)
LINESTRING(1 5, 5 6.5)
LINESTRING(-2 1, 4 6)
LINESTRING(-2 3, 2 6)'
exact='LINESTRING(1 1, 4 3)
LINESTRING(4 1, 6 7/3)
LINESTRING EMPTY
LINESTRING(0 8/3, 8/5 4)
LINESTRING EMPTY'
fixed='LINESTRING(1 1, 4 3)
LINESTRING(4 1, 6 597/256)
LINESTRING EMPTY
LINESTRING(0 683/256, 205/128 4)
LINESTRING EMPTY'
for a in cohen-sutherland liang-barsky cyrus-beck; do
  expect_ok "textbook exact $a" "$input" "$exact" clip --window 0,0,6,4 --kernel exact --algorithm $a
  expect_ok "textbook fixed $a" "$input" "$fixed" clip --window 0,0,6,4 --kernel fixed --algorithm $a
done

# Liang-Barsky orderings (Angel, fig. 7.8): 1 > a4 > a3 > a2 > a1 > 0 keeps
# [a2, a3]; 1 > a4 > a2 > a3 > a1 > 0 is rejected.
expect_ok "liang-barsky ordering a" 'LINESTRING(-3 -2, 9 5)' 'LINESTRING(3/7 0, 39/7 3)' \
  clip --window 0,0,6,3 --kernel exact
expect_ok "liang-barsky ordering b" 'LINESTRING(-5 -1, 7 11)' 'LINESTRING EMPTY' \
  clip --window 0,0,6,3 --kernel exact

# Degenerate but valid: a point, a segment along an edge, a corner touch.
input='LINESTRING(1 1, 1 1)
LINESTRING(9 9, 9 9)
LINESTRING(0 -1, 0 5)
LINESTRING(-1 3, 1 5)
LINESTRING(0 4, 6 4)'
expected='LINESTRING(1 1, 1 1)
LINESTRING EMPTY
LINESTRING(0 0, 0 4)
LINESTRING(0 4, 0 4)
LINESTRING(0 4, 6 4)'
for k in float fixed exact; do
  for a in cohen-sutherland liang-barsky cyrus-beck; do
    expect_ok "degenerate $k $a" "$input" "$expected" clip --window 0,0,6,4 --kernel $k --algorithm $a
  done
done
finish
