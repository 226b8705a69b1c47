#!/usr/bin/env bash
# Polygon and multipolygon clipping: split (default) and --raw, each kernel.
source "$(dirname "$0")/common.sh"

comb='POLYGON((11 14, 0 14, 0 12, 1 12, 1 5, 2 5, 2 12, 4 12, 4 5, 5 5, 5 12, 7 12, 7 5, 8 5, 8 12, 11 12, 11 14))'
pieces='MULTIPOLYGON(((1 5, 2 5, 2 10, 1 10, 1 5)), ((4 5, 5 5, 5 10, 4 10, 4 5)), ((7 5, 8 5, 8 10, 7 10, 7 5)))'
for k in float fixed exact; do
  expect_ok "seed comb splits into three ($k)" "$comb" "$pieces" clip --window 0,0,10,10 --kernel $k
done
expect_ok "seed comb raw: one polygon with bridges" "$comb" \
  'MULTIPOLYGON(((1 10, 1 5, 2 5, 2 10, 4 10, 4 5, 5 5, 5 10, 7 10, 7 5, 8 5, 8 10, 1 10)))' \
  clip --window 0,0,10,10 --raw

tri='POLYGON((-1 -1, 3 -1, 1 3, -1 -1))'
expect_ok "triangle exact" "$tri" 'MULTIPOLYGON(((0 0, 2 0, 2 1, 3/2 2, 1/2 2, 0 1, 0 0)))' \
  clip --window 0,0,2,2 --kernel exact
expect_ok "triangle fixed, rounded to 2^-2" 'POLYGON((0 0, 3 1, 0 2, 0 0))' \
  'MULTIPOLYGON(((0 0, 1 1/4, 1 7/4, 0 2, 0 0)))' clip --window 0,0,1,2 --kernel fixed --frac-bits 2
expect_ok "triangle exact thirds" 'POLYGON((0 0, 3 1, 0 2, 0 0))' \
  'MULTIPOLYGON(((0 0, 1 1/3, 1 5/3, 0 2, 0 0)))' clip --window 0,0,1,2 --kernel exact
expect_ok "outside, inside, enclosing" 'POLYGON((20 20, 30 20, 30 30, 20 20))
POLYGON((1 1, 1 2, 2 1, 1 1))
POLYGON((-5 -5, 15 -5, 15 15, -5 15, -5 -5))' 'MULTIPOLYGON EMPTY
MULTIPOLYGON(((1 1, 2 1, 1 2, 1 1)))
MULTIPOLYGON(((0 0, 10 0, 10 10, 0 10, 0 0)))' clip --window 0,0,10,10 --kernel exact

# A hole kept, a hole opened by the window edge; multipolygon members.
holed='POLYGON((0 0, 10 0, 10 10, 0 10, 0 0), (3 3, 3 7, 7 7, 7 3, 3 3))'
expect_ok "hole kept" "$holed" \
  'MULTIPOLYGON(((1 1, 9 1, 9 9, 1 9, 1 1), (3 3, 3 7, 7 7, 7 3, 3 3)))' \
  clip --window 1,1,9,9 --kernel exact
expect_ok "hole opened" "$holed" \
  'MULTIPOLYGON(((0 0, 5 0, 5 3, 3 3, 3 7, 5 7, 5 10, 0 10, 0 0)))' \
  clip --window -1,-1,5,11 --kernel exact
expect_ok "multipolygon members" \
  'MULTIPOLYGON(((8 8, 12 8, 12 12, 8 12, 8 8)), ((-2 -2, 2 -2, 2 2, -2 2, -2 -2)))' \
  'MULTIPOLYGON(((0 0, 2 0, 2 2, 0 2, 0 0)), ((8 8, 10 8, 10 10, 8 10, 8 8)))' \
  clip --window 0,0,10,10 --kernel exact
expect_ok "polygons and segments mixed, convex window" 'POLYGON((0 0, 4 0, 4 4, 0 4, 0 0))
LINESTRING(-1 1, 5 1)' 'MULTIPOLYGON(((0 0, 4 0, 2 3, 0 0)))
LINESTRING(2/3 1, 10/3 1)' clip --window 'POLYGON((0 0, 4 0, 2 3, 0 0))' --kernel exact
expect_ok "empty polygon" 'POLYGON EMPTY' 'MULTIPOLYGON EMPTY' clip --window 0,0,1,1
# Members that overlap, share an edge or touch inside the window: their union
# (never overlapping pieces); members apart stay apart. Every kernel.
for k in exact fixed float; do
  expect_ok "overlapping members merged ($k)" \
    'MULTIPOLYGON(((0 0, 2 0, 2 2, 0 2, 0 0)), ((1 1, 3 1, 3 3, 1 3, 1 1)))' \
    'MULTIPOLYGON(((0 0, 2 0, 2 1, 3 1, 3 3, 1 3, 1 2, 0 2, 0 0)))' clip --window 0,0,4,4 --kernel "$k"
  expect_ok "members sharing an edge merged ($k)" \
    'MULTIPOLYGON(((0 0, 2 0, 2 2, 0 2, 0 0)), ((2 0, 4 0, 4 2, 2 2, 2 0)))' \
    'MULTIPOLYGON(((1 0, 4 0, 4 1, 1 1, 1 0)))' clip --window 1,-1,5,1 --kernel "$k"
  expect_ok "members apart kept apart ($k)" \
    'MULTIPOLYGON(((0 0, 1 0, 1 1, 0 1, 0 0)), ((2 0, 3 0, 3 1, 2 1, 2 0)))' \
    'MULTIPOLYGON(((0 0, 1 0, 1 1, 0 1, 0 0)), ((2 0, 3 0, 3 1, 2 1, 2 0)))' clip --window -1,-1,4,4 --kernel "$k"
done

expect_error "bad polygon coordinate names the ring and point" 'POLYGON((0 0, 1 0, 1e400 1, 0 0))' \
  "clipkit: error: line 1: ring 1 point 3: coordinate" clip --window 0,0,1,1 --kernel float
expect_error "fixed range" 'POLYGON((0 0, 1 0, 99999999999 1, 0 0))' \
  "clipkit: error: line 1: ring 1 point 3: coordinate" clip --window 0,0,1,1 --kernel fixed
expect_error "nothing half-written" 'POLYGON((0 0, 1 0, 1 1, 0 0))
POLYGON((0 0, 1 0, 1 1))' "clipkit: error: line 2:" clip --window 0,0,1,1
# --jobs: the same output and the same (first) error for any number of threads.
lines=""
for k in $(seq 1 60); do
  lines+="POLYGON((-1 -1, $k -1, $((k % 9)) 7, -1 $((k % 4 + 1)), -1 -1))"$'\n'
  lines+="LINESTRING(-3 $((k % 5)), 9 $((k % 3)))"$'\n'
done
run "$lines" clip --window 0,0,5,5 --jobs 1
cp "$WORK/out" "$WORK/jobs1"
[[ $(wc -l <"$WORK/jobs1") -eq 120 ]] || fail "clip --jobs 1: expected 120 lines"
for j in 2 0; do
  checks=$((checks + 1))
  run "$lines" clip --window 0,0,5,5 --jobs "$j"
  [[ $rc -eq 0 ]] && cmp -s "$WORK/out" "$WORK/jobs1" || fail "clip --jobs $j differs from --jobs 1"
done
bad=$(printf '%sLINESTRING(0 0)\n%sPOLYGON((0 0, nan 1, 1 0, 0 0))\n' "$lines" "$lines")
for j in 1 3; do
  expect_error "clip --jobs $j: the first bad line" "$bad" "clipkit: error: line 121: column 11: a LINESTRING needs at least 2 points" \
    clip --window 0,0,5,5 --jobs "$j"
done

finish
