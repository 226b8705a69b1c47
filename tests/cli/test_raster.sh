#!/usr/bin/env bash
# clipkit raster: fills, tie rules, kernels, lines, logic ops, formats, errors.
source "$(dirname "$0")/common.sh"

# expect_image NAME INPUT EXPECTED_HEX ARGS...: runs `clipkit raster ARGS -o
# $WORK/img.pbm` and compares the PBM bytes after the header (rows top first,
# 1 = drawn: black on the default white background) with EXPECTED_HEX.
expect_image() {
  local name=$1 input=$2 expected=$3
  shift 3
  checks=$((checks + 1))
  rm -f "$WORK/img.pbm"
  run "$input" raster "$@" -o "$WORK/img.pbm"
  if [[ $rc -ne 0 ]]; then
    fail "$name: exit status $rc; stderr: $(cat "$WORK/err")"
    return
  fi
  local got
  got=$(tail -c +$(($(head -2 "$WORK/img.pbm" | wc -c) + 1)) "$WORK/img.pbm" | od -An -tx1 | tr -d ' \n')
  [[ $got == "$expected" ]] || fail "$name: pixels $got, expected $expected"
}

square='POLYGON((1.5 1.5, 5.5 1.5, 5.5 5.5, 1.5 5.5, 1.5 1.5))'
for k in float fixed exact; do
  # llvmpipe's rule: left and bottom edges through centres inside, right and top outside.
  expect_image "square bottom-left ($k)" "$square" 0000007878787800 --size 8x8 --kernel $k
  expect_image "square top-left ($k)" "$square" 0000787878780000 --size 8x8 --kernel $k --tie top-left
done
expect_image "lower-right triangle keeps the diagonal" 'POLYGON((1.5 1.5, 5.5 1.5, 5.5 5.5, 1.5 1.5))' \
  0000000818387800 --size 8x8
expect_image "fixed kernel snaps to the grid (2 bits: 1.6 -> 1.5)" \
  'POLYGON((1.6 1.6, 5.5 1.6, 5.5 5.5, 1.6 5.5, 1.6 1.6))' 0000007878787800 --size 8x8 \
  --kernel fixed --subpixel-bits 2
expect_image "float kernel does not (1.6: column 1 and row 1 not covered)" \
  'POLYGON((1.6 1.6, 5.5 1.6, 5.5 5.5, 1.6 5.5, 1.6 1.6))' 0000003838380000 --size 8x8

# Fill rules: a square with a same-direction inner square (winding 2 inside).
nested='POLYGON((0 0, 8 0, 8 8, 0 8, 0 0), (2 2, 6 2, 6 6, 2 6, 2 2))'
expect_image "nonzero fills winding 2" "$nested" ffffffffffffffff --size 8x8
expect_image "even-odd leaves it empty" "$nested" ffffc3c3c3c3ffff --size 8x8 --fill even-odd
expect_image "positive" "$nested" ffffffffffffffff --size 8x8 --fill positive
expect_image "negative: nothing (counter-clockwise)" "$nested" 0000000000000000 --size 8x8 \
  --fill negative

# Lines: Bresenham between the pixels containing the vertices; polylines draw
# shared vertices once (XOR shows it).
expect_image "bresenham (0,0)-(7,3)" 'LINESTRING(0 0, 7 3)' 030c30c0 --size 8x4
expect_image "dda equals bresenham" 'LINESTRING(0.5 0.5, 7.9 3.2)' 030c30c0 --size 8x4 --line dda
expect_image "polyline vertex once under XOR" 'LINESTRING(0 0, 3 0, 3 3)' 00101010f0 --size 8x5 \
  --logic-op XOR --color 1,1,1,0
expect_image "diamond exit: last pixel not drawn" 'LINESTRING(0.5 0.5, 7.5 0.5)' fe --size 8x1 \
  --line diamond
expect_image "point" 'POINT(6.99 0)' 02 --size 8x1

# Stipple (glLineStipple): the pattern runs on across a polyline's vertices.
expect_image "stipple 0x00FF: dashes of 8" 'LINESTRING(0 0, 15 0)' ff00 --size 16x1 --stipple 0x00FF
expect_image "stipple across a vertex" 'LINESTRING(0 0, 5 0, 15 0)' ff00 --size 16x1 --stipple 255
expect_image "stipple factor 2" 'LINESTRING(0 0, 15 0)' ff00 --size 16x1 --stipple 0x000F \
  --stipple-factor 2
expect_error "bad stipple" 'LINESTRING(0 0, 15 0)' "clipkit: error: --stipple" raster --size 16x1 \
  --stipple 0x10000 -o "$WORK/x.pbm"
# Colour interpolation: black to white over 16 fragments is 17 k at fragment k.
checks=$((checks + 1))
run 'LINESTRING(0 0, 15 0)' raster --size 16x1 --color 0,0,0 --color-end 1,1,1 -o "$WORK/g.ppm"
want=$(for k in $(seq 0 15); do printf '%02x%02x%02x' $((17 * k)) $((17 * k)) $((17 * k)); done)
got=$(tail -c 48 "$WORK/g.ppm" | od -An -tx1 | tr -d ' \n')
[[ $rc -eq 0 && $got == "$want" ]] || fail "gradient: $got, expected $want"

# Logic op: XOR twice restores the background.
expect_image "XOR overlap" 'POLYGON((0 0, 6 0, 6 1, 0 1, 0 0))
POLYGON((2 0, 8 0, 8 1, 2 1, 2 0))' c3 --size 8x1 --logic-op xor --color 1,1,1,0

expect_ok "summary line" "$square" "raster: 8x8, 1 geometry, 16 fragments, wrote $WORK/s.png" \
  raster --size 8x8 -o "$WORK/s.png"
[[ $(head -c 4 "$WORK/s.png" | od -An -c | tr -d ' ') == '211PNG' ]] || fail "PNG signature"
checks=$((checks + 1))

expect_error "size required" "$square" "clipkit: error: raster: --size" raster -o "$WORK/x.pbm"
expect_error "output required" "$square" "clipkit: error: raster: -o" raster --size 8x8
expect_error "bad size" "$square" "clipkit: error: --size" raster --size 0x8 -o "$WORK/x.pbm"
expect_error "bad format" "$square" "clipkit: error: -o" raster --size 8x8 -o "$WORK/x.jpg"
expect_error "bad fill" "$square" "clipkit: error: --fill: unknown fill rule 'odd'" \
  raster --size 8x8 --fill odd -o "$WORK/x.pbm"
expect_error "bad tie" "$square" "clipkit: error: --tie" raster --size 8x8 --tie left \
  -o "$WORK/x.pbm"
expect_error "bad line" "$square" "clipkit: error: --line" raster --size 8x8 --line wu \
  -o "$WORK/x.pbm"
expect_error "bad colour" "$square" "clipkit: error: --color" raster --size 8x8 --color 2,0,0 \
  -o "$WORK/x.pbm"
expect_error "conflicting bits" "$square" "clipkit: error: --frac-bits" raster --size 8x8 \
  --subpixel-bits 4 --frac-bits 5 -o "$WORK/x.pbm"
expect_error "bad WKT names the line" "$square
POLYGON((0 0, 1 0))" "clipkit: error: line 2:" raster --size 8x8 -o "$WORK/x.pbm"
# Lines are clipped before they are stepped: any length is drawn (there used
# to be a 2^24-pixel limit); the DDA keeps its exact range |v| < 2^25.
expect_ok "a line of 10^8 pixels" 'LINESTRING(0 0, 100000000 0)' \
  "raster: 8x8, 1 geometry, 8 fragments, wrote $WORK/long.pbm" raster --size 8x8 -o "$WORK/long.pbm"
expect_error "DDA outside its range" 'LINESTRING(0 0, 100000000 0)' \
  "clipkit: error: line 1: dda_line: endpoint coordinate x1 = 1e+08 is not an integer pixel position with |v| < 2^25" \
  raster --size 8x8 --line dda -o "$WORK/x.pbm"
checks=$((checks + 1))
[[ ! -e "$WORK/x.pbm" ]] || fail "an image was written despite an error"

# --jobs: a 600-point self-intersecting star (enough edges and rows for bands
# of rows) fills the same image on 1, 2, 3 and every thread, in every kernel.
star=$(awk 'BEGIN { printf "POLYGON(("; for (k = 0; k <= 600; ++k) { a = (k % 600) * 2 * 3.14159265358979 * 37 / 600; r = (k % 2) ? 70 : 35; printf "%s%.3f %.3f", (k ? ", " : ""), 100 + r * cos(a), 75 + r * sin(a) } print "))" }')
for k in float fixed exact; do
  for j in 1 2 3 0; do
    checks=$((checks + 1))
    run "$star" raster --size 200x150 --kernel $k --fill even-odd --jobs $j -o "$WORK/star$j.ppm"
    [[ $rc -eq 0 ]] || fail "--jobs $j ($k): exit status $rc; stderr: $(cat "$WORK/err")"
  done
  for j in 2 3 0; do
    checks=$((checks + 1))
    cmp -s "$WORK/star1.ppm" "$WORK/star$j.ppm" || fail "--jobs $j ($k) differs from --jobs 1"
  done
done
checks=$((checks + 1))
grep -q 'fragments' "$WORK/out" && ! grep -q ' 0 fragments' "$WORK/out" || fail "the star covers nothing"
expect_error "--jobs out of range" "$square" "clipkit: error: --jobs" raster --size 8x8 --jobs 999 \
  -o "$WORK/x.pbm"

finish
