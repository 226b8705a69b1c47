#!/usr/bin/env bash
# clipkit boolean: each operation, each fill rule, orientation as written,
# operands as WKT text, files and stdin, GEOMETRYCOLLECTION, --batch, --lines,
# kernels, --stats, errors.
source "$(dirname "$0")/common.sh"

A='POLYGON((0 0, 2 0, 2 2, 0 2, 0 0))'
B='POLYGON((1 1, 3 1, 3 3, 1 3, 1 1))'
inter='MULTIPOLYGON(((1 1, 2 1, 2 2, 1 2, 1 1)))'
union='MULTIPOLYGON(((0 0, 2 0, 2 1, 3 1, 3 3, 1 3, 1 2, 0 2, 0 0)))'
diff='MULTIPOLYGON(((0 0, 2 0, 2 1, 1 1, 1 2, 0 2, 0 0)))'
xor='MULTIPOLYGON(((0 0, 2 0, 2 1, 1 1, 1 2, 0 2, 0 0)), ((1 2, 2 2, 2 1, 3 1, 3 3, 1 3, 1 2)))'

# Two overlapping squares: every operation, exact expected WKT, every kernel
# (integer input: the kernels agree vertex for vertex).
for k in float fixed exact; do
  expect_ok "squares intersection $k" '' "$inter" boolean --op intersection --kernel $k "$A" "$B"
  expect_ok "squares union $k" '' "$union" boolean --op union --kernel $k "$A" "$B"
  expect_ok "squares difference $k" '' "$diff" boolean --op difference --kernel $k "$A" "$B"
  expect_ok "squares xor $k" '' "$xor" boolean --op xor --kernel $k "$A" "$B"
done
expect_ok "difference is A minus B" '' \
  'MULTIPOLYGON(((1 2, 2 2, 2 1, 3 1, 3 3, 1 3, 1 2)))' boolean --op difference "$B" "$A"
expect_ok "--op=VALUE form" '' "$inter" boolean --op=intersection "$A" "$B"
expect_ok "empty result" '' 'MULTIPOLYGON EMPTY' boolean --op intersection "$A" \
  'POLYGON((5 5, 6 5, 6 6, 5 6, 5 5))'
expect_ok "empty operands" '' 'MULTIPOLYGON EMPTY' boolean --op union 'POLYGON EMPTY' \
  'MULTIPOLYGON EMPTY'
expect_ok "keywords in any case" '' "$inter" boolean --op intersection \
  'polygon ( (0 0,2 0,2 2,0 2,0 0) )' "$B"

# A bow-tie (counter-clockwise left lobe: winding +1; clockwise right lobe:
# winding -1) under each fill rule; B empty.
bow='POLYGON((0 0, 2 2, 2 0, 0 2, 0 0))'
left='((0 0, 1 1, 0 2, 0 0))'
right='((1 1, 2 0, 2 2, 1 1))'
expect_ok "bow-tie evenodd" '' "MULTIPOLYGON($left, $right)" boolean --op union "$bow" \
  'POLYGON EMPTY'
expect_ok "bow-tie even-odd spelling" '' "MULTIPOLYGON($left, $right)" boolean --op union \
  --fill even-odd "$bow" 'POLYGON EMPTY'
expect_ok "bow-tie nonzero" '' "MULTIPOLYGON($left, $right)" boolean --op union --fill nonzero \
  "$bow" 'POLYGON EMPTY'
expect_ok "bow-tie positive" '' "MULTIPOLYGON($left)" boolean --op union --fill positive "$bow" \
  'POLYGON EMPTY'
expect_ok "bow-tie negative" '' "MULTIPOLYGON($right)" boolean --op union --fill negative "$bow" \
  'POLYGON EMPTY'
expect_ok "bow-tie abs-geq-two" '' 'MULTIPOLYGON EMPTY' boolean --op union --fill abs-geq-two \
  "$bow" 'POLYGON EMPTY'
# The bow-tie cut by a strip; --clip-fill keeps the strip (counter-clockwise)
# under even-odd while the bow-tie is under negative.
strip='POLYGON((0 0, 2 0, 2 1, 0 1, 0 0))'
for k in float fixed exact; do
  expect_ok "bow-tie positive ∩ strip $k" '' 'MULTIPOLYGON(((0 0, 1 1, 0 1, 0 0)))' boolean \
    --op intersection --fill positive --kernel $k "$bow" "$strip"
  expect_ok "bow-tie negative ∩ strip, --clip-fill $k" '' \
    'MULTIPOLYGON(((1 1, 2 0, 2 1, 1 1)))' boolean --op intersection --fill negative \
    --clip-fill evenodd --kernel $k "$bow" "$strip"
done
expect_ok "--fill negative applies to B too" '' 'MULTIPOLYGON EMPTY' boolean --op intersection \
  --fill negative "$bow" "$strip"
expect_ok "bow-tie nonzero xor strip" '' \
  'MULTIPOLYGON(((0 0, 2 0, 1 1, 0 0)), ((0 1, 1 1, 0 2, 0 1)), ((1 1, 2 1, 2 2, 1 1)))' \
  boolean --op xor --fill nonzero --kernel exact "$bow" "$strip"

# Orientation as written: two nested squares, the inner one counter-clockwise
# (winding 2 inside it) or clockwise (winding 0), as two one-ring polygons or
# as a polygon with a hole written counter-clockwise.
outer='((0 0, 4 0, 4 4, 0 4, 0 0))'
ccw='MULTIPOLYGON(((0 0, 4 0, 4 4, 0 4, 0 0)), ((1 1, 3 1, 3 3, 1 3, 1 1)))'
cw='MULTIPOLYGON(((0 0, 4 0, 4 4, 0 4, 0 0)), ((1 1, 1 3, 3 3, 3 1, 1 1)))'
hole_ccw='POLYGON((0 0, 4 0, 4 4, 0 4, 0 0), (1 1, 3 1, 3 3, 1 3, 1 1))'
framed='MULTIPOLYGON(((0 0, 4 0, 4 4, 0 4, 0 0), (1 1, 1 3, 3 3, 3 1, 1 1)))'
inner='MULTIPOLYGON(((1 1, 3 1, 3 3, 1 3, 1 1)))'
expect_ok "evenodd ignores orientation (ccw)" '' "$framed" boolean --op union "$ccw" 'POLYGON EMPTY'
expect_ok "evenodd ignores orientation (cw)" '' "$framed" boolean --op union "$cw" 'POLYGON EMPTY'
expect_ok "nonzero: ccw inner ring adds" '' "MULTIPOLYGON($outer)" boolean --op union \
  --fill nonzero "$ccw" 'POLYGON EMPTY'
expect_ok "nonzero: cw inner ring cancels" '' "$framed" boolean --op union --fill nonzero "$cw" \
  'POLYGON EMPTY'
expect_ok "nonzero: a hole written ccw is not a hole" '' "MULTIPOLYGON($outer)" boolean --op union \
  --fill nonzero "$hole_ccw" 'POLYGON EMPTY'
expect_ok "positive: cw inner ring cancels" '' "$framed" boolean --op union --fill positive "$cw" \
  'POLYGON EMPTY'
expect_ok "negative: a ccw square is empty" '' 'MULTIPOLYGON EMPTY' boolean --op union \
  --fill negative 'POLYGON((0 0, 4 0, 4 4, 0 4, 0 0))' 'POLYGON EMPTY'
expect_ok "negative: a cw square is filled" '' "MULTIPOLYGON($outer)" boolean --op union \
  --fill negative 'POLYGON((0 0, 0 4, 4 4, 4 0, 0 0))' 'POLYGON EMPTY'
expect_ok "abs-geq-two: where the ccw rings overlap" '' "$inner" boolean --op union \
  --fill abs-geq-two "$ccw" 'POLYGON EMPTY'
expect_ok "nonzero difference with a hole as written" '' "$framed" boolean --op difference \
  --fill nonzero 'POLYGON((0 0, 4 0, 4 4, 0 4, 0 0))' 'POLYGON((1 1, 3 1, 3 3, 1 3, 1 1))'

# Canonical output: a hole, an island in it, overlapping input rings merged.
expect_ok "hole covered: xor gives an island" '' \
  'MULTIPOLYGON(((0 0, 10 0, 10 10, 0 10, 0 0), (2 2, 2 8, 8 8, 8 2, 2 2)), ((3 3, 7 3, 7 7, 3 7, 3 3)))' \
  boolean --op xor 'POLYGON((0 0, 10 0, 10 10, 0 10, 0 0), (3 3, 7 3, 7 7, 3 7, 3 3))' \
  'POLYGON((2 2, 8 2, 8 8, 2 8, 2 2))'
expect_ok "shared edge: union merges" '' 'MULTIPOLYGON(((0 0, 2 0, 2 1, 0 1, 0 0)))' boolean \
  --op union 'POLYGON((0 0, 1 0, 1 1, 0 1, 0 0))' 'POLYGON((1 0, 2 0, 2 1, 1 1, 1 0))'
expect_ok "touching at a vertex: two polygons" '' \
  'MULTIPOLYGON(((0 0, 1 0, 1 1, 0 1, 0 0)), ((1 1, 2 1, 2 2, 1 2, 1 1)))' boolean --op union \
  'POLYGON((0 0, 1 0, 1 1, 0 1, 0 0))' 'POLYGON((1 1, 2 1, 2 2, 1 2, 1 1))'

# Kernels on a non-integer crossing: exact p/q, fixed on its grid, decimals.
cross='POLYGON((0 0, 1 0, 0 1, 3 2, 0 0))'
expect_ok "exact crossing" '' \
  'MULTIPOLYGON(((0 0, 1 0, 3/5 2/5, 0 0)), ((0 1, 3/5 2/5, 3 2, 0 1)))' boolean --op union \
  --kernel exact "$cross" 'POLYGON EMPTY'
expect_ok "exact crossing --decimal" '' \
  'MULTIPOLYGON(((0 0, 1 0, 0.6 0.4, 0 0)), ((0 1, 0.6 0.4, 3 2, 0 1)))' boolean --op union \
  --kernel exact --decimal "$cross" 'POLYGON EMPTY'
expect_ok "fixed crossing snapped" '' \
  'MULTIPOLYGON(((0 0, 1 0, 77/128 51/128, 0 0)), ((0 1, 77/128 51/128, 3 2, 0 1)))' boolean \
  --op union --kernel fixed "$cross" 'POLYGON EMPTY'
expect_ok "fixed --frac-bits 0" '' 'MULTIPOLYGON(((0 0, 1 0, 1 1, 0 1, 0 0)))' boolean \
  --op intersection --kernel fixed --frac-bits 0 'POLYGON((0 0, 3/2 0, 3/2 3/2, 0 3/2, 0 0))' \
  'POLYGON((0 0, 1 0, 1 1, 0 1, 0 0))'
expect_ok "exact rationals in and out" '' 'MULTIPOLYGON(((1/3 1/3, 1 1/3, 1 1, 1/3 1, 1/3 1/3)))' \
  boolean --op intersection --kernel exact "$A" 'POLYGON((1/3 1/3, 1 1/3, 1 1, 1/3 1, 1/3 1/3))'

# --stats: one line on stderr per case, nothing else changes.
checks=$((checks + 1))
run '' boolean --op xor --stats "$A" "$B"
# (the last field, peak_rss_kib=K, is the process's peak resident set: a
# positive number that varies from run to run)
nopeak() { sed -E 's/ peak_rss_kib=[1-9][0-9]*$//' "$WORK/err"; }
[[ $rc -eq 0 && $(cat "$WORK/out") == "$xor" &&
  $(nopeak) == 'boolean: path=general polygons=2 holes=0 vertices=12 area=6' ]] ||
  fail "--stats: rc $rc, out $(cat "$WORK/out"), err $(cat "$WORK/err")"
checks=$((checks + 1))
run '' boolean --op union --kernel exact --stats "$cross" 'POLYGON EMPTY'
[[ $(nopeak) == 'boolean: path=general polygons=2 holes=0 vertices=6 area=7/5' ]] ||
  fail "--stats exact area: $(cat "$WORK/err")"

# Operands from files, stdin and GEOMETRYCOLLECTION.
printf '%s\n# a comment\n\nMULTIPOLYGON(((5 5, 6 5, 6 6, 5 6, 5 5)))\n' "$A" >"$WORK/a.wkt"
with_far='MULTIPOLYGON(((0 0, 2 0, 2 1, 3 1, 3 3, 1 3, 1 2, 0 2, 0 0)), ((5 5, 6 5, 6 6, 5 6, 5 5)))'
expect_ok "A from a file (all lines)" '' "$with_far" boolean --op union "$WORK/a.wkt" "$B"
expect_ok "B from stdin" "$B" "$with_far" boolean --op union "$WORK/a.wkt" -
expect_ok "A from stdin" "$A" "$inter" boolean --op intersection - "$B"
expect_ok "GEOMETRYCOLLECTION" '' "$with_far" boolean --op union \
  "GEOMETRYCOLLECTION($A, MULTIPOLYGON(((5 5, 6 5, 6 6, 5 6, 5 5))), GEOMETRYCOLLECTION EMPTY)" \
  "$B"
expect_ok "GEOMETRYCOLLECTION EMPTY" '' "MULTIPOLYGON(((0 0, 2 0, 2 2, 0 2, 0 0)))" boolean \
  --op union "$A" 'GEOMETRYCOLLECTION EMPTY'

# --batch: one output line per case, comments and blank lines skipped.
batch=$(printf '%s\t%s\n# comment\n\n%s\t%s\n%s\tPOLYGON EMPTY\n%s\t%s\n' "$A" "$B" "$B" "$A" \
  "$A" "$bow" "$strip")
expect_ok "batch" "$batch" "$xor
$xor
MULTIPOLYGON(((0 0, 2 0, 2 2, 0 2, 0 0)))
MULTIPOLYGON(((0 0, 2 0, 1 1, 0 0)), ((0 1, 1 1, 0 2, 0 1)), ((1 1, 2 1, 2 2, 1 1)))" \
  boolean --op xor --batch -
printf '%s\n' "$batch" >"$WORK/batch.txt"
expect_ok "batch from a file, intersection" '' "$inter
$inter
MULTIPOLYGON EMPTY
MULTIPOLYGON(((0 0, 1 1, 0 1, 0 0)), ((1 1, 2 0, 2 1, 1 1)))" boolean --op intersection \
  --batch "$WORK/batch.txt"
checks=$((checks + 1))
run "$batch" boolean --op xor --batch - --stats
[[ $rc -eq 0 && $(nopeak | sed -n '1p;4p' | tr '\n' '|') == \
  'boolean: line 1: path=general polygons=2 holes=0 vertices=12 area=6|boolean: line 6: path=general polygons=3 holes=0 vertices=9 area=2|' ]] ||
  fail "batch --stats: $(cat "$WORK/err")"
expect_ok "batch: only comments" $'# nothing\n\n' '' boolean --op union --batch -
expect_error "batch: bad line names it, nothing printed" \
  "$(printf '%s\t%s\n%s\t%s\n%s\tPOLYGON((0 0, 1 0, 1 1, 0 0, x))\n' "$A" "$B" "$A" "$B" "$A")" \
  "clipkit: error: line 3: B: column 65: invalid number 'x'" boolean --op xor --batch -
expect_error "batch: a line without a tab" "$(printf '%s\t%s\n\n%s %s\n' "$A" "$B" "$A" "$B")" \
  'clipkit: error: line 3: expected two WKT geometries separated by a tab' boolean --op xor \
  --batch -
expect_error "batch: bad A" "$(printf 'POLYGON((0 0, 1 0, 0 1))\t%s\n' "$B")" \
  'clipkit: error: line 1: A: column 9: polygon ring is not closed' boolean --op xor \
  --batch -
expect_error "batch: a LINESTRING" "$(printf '%s\tLINESTRING(0 0, 1 1)\n' "$A")" \
  'clipkit: error: line 1: B: expected a POLYGON or a MULTIPOLYGON, got a LINESTRING' boolean \
  --op xor --batch -
expect_error "batch: no operands with it" '' 'clipkit: error: boolean: --batch takes no operands' \
  boolean --op xor --batch - "$A"
expect_error "batch: missing file" '' "clipkit: error: $WORK/none.txt: cannot open" boolean \
  --op xor --batch "$WORK/none.txt"

# Kernels agree on integer input (random-ish shapes through every operation).
shapes=(
  'POLYGON((0 0, 6 0, 6 6, 0 6, 0 0), (2 2, 2 4, 4 4, 4 2, 2 2))'
  'POLYGON((3 -1, 7 3, 3 7, -1 3, 3 -1))'
  'MULTIPOLYGON(((0 0, 4 0, 4 4, 0 4, 0 0)), ((2 2, 6 2, 6 6, 2 6, 2 2)))'
  'POLYGON((0 0, 6 6, 6 0, 0 6, 0 0))'
)
for op in intersection union difference xor; do
  for f in evenodd nonzero; do
    for i in 0 1 2 3; do
      j=$(((i + 1) % 4))
      checks=$((checks + 1))
      want=$("$CLIPKIT" boolean --op $op --fill $f --kernel exact "${shapes[$i]}" "${shapes[$j]}")
      for k in float fixed; do
        got=$("$CLIPKIT" boolean --op $op --fill $f --kernel $k "${shapes[$i]}" "${shapes[$j]}")
        [[ $got == "$want" ]] ||
          fail "kernels disagree: $op $f shapes $i $j: exact $want, $k $got"
      done
    done
  done
done

# --lines: polylines clipped by a polygon set.
expect_ok "lines inside" '' 'MULTILINESTRING((0 1, 2 1))' boolean --lines \
  'LINESTRING(-1 1, 3 1, 3 5)' "$A"
expect_ok "lines outside" '' 'MULTILINESTRING((-1 1, 0 1), (2 1, 3 1, 3 5))' boolean --lines \
  --outside 'MULTILINESTRING((-1 1, 3 1, 3 5), EMPTY, (0 0, 2 2))' "$A"
expect_ok "lines: none inside" '' 'MULTILINESTRING EMPTY' boolean --lines \
  'LINESTRING(5 5, 6 6)' "$A"
expect_ok "lines exact cut" '' 'MULTILINESTRING((0 0, 2 2/3))' boolean --lines --kernel exact \
  'LINESTRING(0 0, 3 1)' "$A"
expect_ok "lines fixed cut" '' 'MULTILINESTRING((0 0, 2 171/256))' boolean --lines --kernel fixed \
  'LINESTRING(0 0, 3 1)' "$A"
expect_ok "lines under positive (bow-tie)" '' 'MULTILINESTRING((0 1/2, 1/2 1/2))' boolean --lines \
  --fill positive --kernel exact 'LINESTRING(0 1/2, 2 1/2)' "$bow"
expect_ok "lines in batch" "$(printf 'LINESTRING(-1 1, 3 1)\t%s\n' "$A")" \
  'MULTILINESTRING((0 1, 2 1))' boolean --lines --batch -
expect_error "lines: A must be lines" '' \
  'clipkit: error: A: expected a LINESTRING or a MULTILINESTRING, got a POLYGON' boolean --lines \
  "$A" "$B"
expect_error "lines: no --op" '' 'clipkit: error: boolean: --op is not used with --lines' boolean \
  --lines --op union 'LINESTRING(0 0, 1 1)' "$A"
expect_error "--outside needs --lines" '' 'clipkit: error: boolean: --outside needs --lines' \
  boolean --op union --outside "$A" "$B"
expect_error "lines: bad member" '' 'clipkit: error: A: column 43: invalid number' boolean --lines \
  'MULTILINESTRING((-1 1, 3 1), (0 0, 2 2, 1 x))' "$A"

# Errors: what, where, why; exit status 2; nothing on stdout.
expect_error "unknown op" '' "clipkit: error: --op: unknown operation 'inter' (expected intersection, union, difference or xor)" \
  boolean --op inter "$A" "$B"
expect_error "missing --op" '' 'clipkit: error: boolean: missing --op' boolean "$A" "$B"
expect_error "missing operand" '' 'clipkit: error: boolean: expected two operands A and B, got 1' \
  boolean --op union "$A"
expect_error "three operands" '' 'clipkit: error: boolean: expected two operands A and B, got 3' \
  boolean --op union "$A" "$B" "$B"
expect_error "bad WKT with position" '' \
  "clipkit: error: A: column 22: invalid number 'x'" boolean --op union \
  'POLYGON((0 0, 1 0, 1 x, 0 0))' "$B"
expect_error "bad WKT in B" '' "clipkit: error: B: column 29: expected ',' or ')'" boolean \
  --op union "$A" 'POLYGON((0 0, 1 0, 1 1, 0 0)'
expect_error "unclosed ring" '' 'clipkit: error: B: column 9: polygon ring is not closed' boolean \
  --op union "$A" 'POLYGON((0 0, 1 0, 1 1, 0 1))'
expect_error "bad fill rule" '' "clipkit: error: --fill: unknown fill rule 'odd'" boolean \
  --op union --fill odd "$A" "$B"
expect_error "bad clip fill rule" '' "clipkit: error: --clip-fill: unknown fill rule 'x'" boolean \
  --op union --clip-fill x "$A" "$B"
expect_error "bad kernel" '' 'clipkit: error: --kernel: unknown kernel' boolean --op union \
  --kernel big "$A" "$B"
expect_error "bad frac-bits" '' 'clipkit: error: --frac-bits:' boolean --op union --kernel fixed \
  --frac-bits 30 "$A" "$B"
expect_error "unknown option" '' "clipkit: error: boolean: unknown option '--bogus'" boolean \
  --op union --bogus "$A" "$B"
expect_error "not a polygon" '' \
  'clipkit: error: A: expected a POLYGON or a MULTIPOLYGON, got a LINESTRING' boolean --op union \
  'LINESTRING(0 0, 1 1)' "$B"
expect_error "collection member" '' \
  'clipkit: error: A: member 2: expected a POLYGON or a MULTIPOLYGON, got a POINT' boolean \
  --op union "GEOMETRYCOLLECTION($A, POINT(1 2))" "$B"
expect_error "unbalanced collection" '' "clipkit: error: A: column 54: expected ',' or ')' but the text ended" boolean \
  --op union "GEOMETRYCOLLECTION($A" "$B"
expect_error "float range" '' \
  'clipkit: error: A: ring 1 point 2: coordinate 1e+300 exceeds the float kernel limit' boolean \
  --op union 'POLYGON((0 0, 1e300 0, 1 1, 0 0))' "$B"
expect_error "fixed range names the polygon" '' \
  'clipkit: error: B: polygon 2 ring 1 point 2: coordinate 10000000000 exceeds the fixed kernel limit' \
  boolean --op union --kernel fixed "$A" \
  'MULTIPOLYGON(((0 0, 1 0, 1 1, 0 0)), ((0 0, 1e10 0, 1 1, 0 0)))'
printf '%s\nPOLYGON((1 x))\n' "$A" >"$WORK/bad.wkt"
expect_error "bad line in a file" '' "clipkit: error: $WORK/bad.wkt: line 2: column 12: invalid number" \
  boolean --op union "$WORK/bad.wkt" "$B"
expect_error "missing file" '' "clipkit: error: $WORK/missing.wkt: cannot open" boolean --op union \
  "$WORK/missing.wkt" "$B"
expect_error "stdin twice" '' "clipkit: error: boolean: only one operand can be '-'" boolean \
  --op union - -
expect_error "--stats on error: only the error" '' 'clipkit: error: B:' boolean --op union --stats \
  "$A" 'POLYGON((0 0))'

# --help
checks=$((checks + 1))
run '' boolean --help
[[ $rc -eq 0 ]] && grep -q '^usage: clipkit boolean --op' "$WORK/out" || fail "boolean --help"
checks=$((checks + 1))
run '' --help
grep -q '^  boolean ' "$WORK/out" || fail "clipkit --help does not list boolean"
# --jobs: the same output and the same (first) error for any number of threads.
many=""
for k in $(seq 1 40); do
  many+=$(printf 'POLYGON((0 0, %d 0, %d %d, 0 %d, 0 0))\tPOLYGON((1 1, 3 %d, %d 5, 1 1))' \
    "$k" "$k" "$k" "$k" "$((k % 7))" "$((k % 5 + 2))")$'\n'
done
run "$many" boolean --op xor --batch - --jobs 1
cp "$WORK/out" "$WORK/jobs1"
for j in 2 3 0; do
  checks=$((checks + 1))
  run "$many" boolean --op xor --batch - --jobs "$j"
  [[ $rc -eq 0 ]] && cmp -s "$WORK/out" "$WORK/jobs1" || fail "boolean --batch --jobs $j differs from --jobs 1"
done
[[ $(wc -l <"$WORK/jobs1") -eq 40 ]] || fail "boolean --batch --jobs 1: expected 40 lines"
bad=$(printf '%s\n%s\tPOLYGON EMPTY\nPOLYGON((0 0, 1e999 0, 0 1, 0 0))\tPOLYGON EMPTY\n%s' "$many" "$A" "$many")
bad=$(printf '%s\nPOLYGON((0 0,\tPOLYGON EMPTY\n%s' "$bad" "$many")
for j in 1 2 4; do
  expect_error "batch --jobs $j: the first bad line" "$bad" \
    "clipkit: error: line 43: A: ring 1 point 2: coordinate ~1e+999 exceeds" boolean --op union --batch - --jobs "$j"
done
expect_error "--jobs not a number" "" "clipkit: error: --jobs:" boolean --op union --batch - --jobs x
expect_error "--jobs too many" "" "clipkit: error: --jobs:" boolean --op union --batch - --jobs 100000

# The float kernel reads doubles directly where that is exact
# (io::parse_wkt_float) and falls back to exact reading otherwise: a ring
# closed by another spelling of its first point, p/q numbers and decimals
# that round to the same double all give what exact reading gives.
expect_ok "float: ring closed by another spelling" '' "$inter" boolean --op intersection \
  'POLYGON((0 0, 2 0, 2 2, 0 2, 0.0 0e0))' "$B"
expect_ok "float: p/q coordinates" '' "$inter" boolean --op intersection \
  'POLYGON((0 0, 4/2 0, 2 2, 0 2, 0 0))' "$B"
expect_error "float: ends that round to one double are not closed" '' \
  'clipkit: error: A: column 9: polygon ring is not closed' boolean --op intersection \
  'POLYGON((0.1 0, 2 0, 2 2, 0.10000000000000000001 0))' "$B"
printf '%s\t%s\n' 'POLYGON((0 0, 2 0, 2 2, 0 2, 0.0 0))' "$B" > "$WORK/fast.tsv"
printf '%s\t%s\n' "$A" "$B" >> "$WORK/fast.tsv"
expect_ok "float batch: fast and exact lines" '' "$inter
$inter" boolean --op intersection --batch "$WORK/fast.tsv"

finish
