#!/usr/bin/env bash
# The error contract: "clipkit: error: <where>: <what>" on stderr, exit
# status 2, and nothing on stdout, even when earlier lines were fine.
source "$(dirname "$0")/common.sh"

three='LINESTRING(-1 0.5, 2 0.5)
LINESTRING(0 0, 1 x)
LINESTRING(2 2, 3 3)'
for k in float fixed exact; do
  expect_error "bad line 2 of 3 ($k)" "$three" 'clipkit: error: line 2: column 19: invalid number' \
    clip --window 0,0,1,1 --kernel $k
done
expect_error "bad line 7" "$(printf 'LINESTRING(0 0, 1 1)\n%.0s' 1 2 3 4 5 6)
LINESTRING(0 0)" 'clipkit: error: line 7: column 11: a LINESTRING needs at least 2 points' \
  clip --window 0,0,1,1
expect_error "three points" 'LINESTRING(0 0, 1 1, 2 2)' \
  'clipkit: error: line 1: expected a LINESTRING with exactly 2 points' clip --window 0,0,1,1
expect_error "not a linestring" 'POINT(0 0)' \
  'clipkit: error: line 1: expected a LINESTRING with exactly 2 points, a POLYGON or a MULTIPOLYGON, got a POINT' clip --window 0,0,1,1
expect_error "empty linestring" 'LINESTRING EMPTY' \
  'clipkit: error: line 1: expected a LINESTRING with exactly 2 points, a POLYGON or a MULTIPOLYGON, got LINESTRING EMPTY' \
  clip --window 0,0,1,1
expect_error "3D coordinate" 'LINESTRING(0 0 1, 1 1 1)' 'clipkit: error: line 1: column 16: expected' \
  clip --window 0,0,1,1
expect_error "unterminated" 'LINESTRING(0 0, 1 1' \
  "clipkit: error: line 1: column 20: expected ',' or ')' but the text ended" clip --window 0,0,1,1
expect_error "trailing text" 'LINESTRING(0 0, 1 1) x' \
  'clipkit: error: line 1: column 22: unexpected text after the geometry' clip --window 0,0,1,1
expect_error "unknown type" 'LINE(0 0, 1 1)' "clipkit: error: line 1: column 1: unknown geometry type 'LINE'" \
  clip --window 0,0,1,1
expect_error "zero denominator" 'LINESTRING(0 1/0, 1 1)' 'clipkit: error: line 1: column 14: invalid number' \
  clip --window 0,0,1,1 --kernel exact
expect_error "float domain" 'LINESTRING(0 0, 1e300 1)' \
  'clipkit: error: line 1: point 2: coordinate 1e+300 exceeds the float kernel limit 2^200' \
  clip --window 0,0,1,1
expect_error "fixed range" 'LINESTRING(0 0, 1e7 1)' 'clipkit: error: line 1: point 2: coordinate 10000000 exceeds' \
  clip --window 0,0,1,1 --kernel fixed

# Window and option errors.
expect_error "missing window" '' 'clipkit: error: clip: --window is required' clip
expect_error "inverted window" '' 'clipkit: error: --window: window must have xmin < xmax' clip --window 1,0,0,1
expect_error "three numbers" '' 'clipkit: error: --window: expected xmin,ymin,xmax,ymax' clip --window 0,0,1
expect_error "bad window number" '' "clipkit: error: --window: ymax: invalid number 'y'" clip --window 0,0,1,y
expect_error "window collapses on the grid" '' 'clipkit: error: --window: the window collapses on the fixed grid' \
  clip --window 0,0,0.001,1 --kernel fixed
expect_error "non-convex window" '' 'clipkit: error: --window: window is not convex' \
  clip --window 'POLYGON((0 0, 4 0, 4 4, 3 1, 0 0))'
expect_error "open ring" '' 'clipkit: error: --window: column 9: polygon ring is not closed' \
  clip --window 'POLYGON((0 0, 4 0, 2 3, 1 1))'
expect_error "polygon with hole" '' 'clipkit: error: --window: a window polygon must not have holes' \
  clip --window 'POLYGON((0 0, 4 0, 0 4, 0 0), (1 1, 2 1, 1 2, 1 1))'
expect_error "polygon and liang-barsky" '' 'clipkit: error: --algorithm: a POLYGON window is clipped by cyrus-beck only' \
  clip --window 'POLYGON((0 0, 4 0, 2 3, 0 0))' --algorithm liang-barsky
expect_error "unknown algorithm" '' "clipkit: error: --algorithm: unknown algorithm 'foo'" \
  clip --window 0,0,1,1 --algorithm foo
expect_error "unknown kernel" '' "clipkit: error: --kernel: unknown kernel 'double'" \
  clip --window 0,0,1,1 --kernel double
expect_error "frac-bits range" '' "clipkit: error: --frac-bits: expected an integer in [0, 24], got '25'" \
  clip --window 0,0,1,1 --kernel fixed --frac-bits 25
expect_error "unknown option" '' "clipkit: error: clip: unknown option '--bogus'" clip --window 0,0,1,1 --bogus
expect_error "missing value" '' 'clipkit: error: clip: option --kernel needs a value' clip --window 0,0,1,1 --kernel
expect_error "repeated option" '' 'clipkit: error: clip: option --kernel given more than once' \
  clip --window 0,0,1,1 --kernel exact --kernel float
expect_error "two files" '' 'clipkit: error: clip: expected at most one input file' clip --window 0,0,1,1 a b
expect_error "missing file" '' "clipkit: error: $WORK/nope.wkt: cannot open" clip --window 0,0,1,1 "$WORK/nope.wkt"
expect_error "unknown verb" '' "clipkit: error: usage: unknown verb 'frobnicate'" frobnicate
expect_error "no verb" '' 'clipkit: error: usage: missing verb'

# clip-homogeneous.
expect_error "homogeneous count" '0 0 0 1 1 1 1' 'clipkit: error: line 1: expected 8 numbers' clip-homogeneous
expect_error "homogeneous bad line 2 of 3" '0 0 0 1 1 1 1 1
0 0 0 1 1 1 x 1
0 0 0 1 1 1 1 1' "clipkit: error: line 2: column 13: invalid number 'x'" clip-homogeneous --kernel exact
expect_error "homogeneous zero point" '0 0 0 0 1 1 1 1' \
  'clipkit: error: line 1: segment start: (0, 0, 0, 0) is not a homogeneous point' clip-homogeneous

# demo usage errors.
expect_error "demo without --out" '' 'clipkit: error: demo: --out DIR is required' demo
expect_error "demo bad cases" '' "clipkit: error: --cases: expected an integer in [1, 10000000], got 'many'" \
  demo --out "$WORK/d" --cases many
expect_error "demo bad seed" '' "clipkit: error: --seed: expected an unsigned 64-bit integer, got '-1'" \
  demo --out "$WORK/d" --seed -1
finish
