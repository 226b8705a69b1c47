#!/usr/bin/env bash
# Hardening for embedding (issue 17): inputs that must give an error or a
# result, never a crash, a hang or a flood of output; and the small defects a
# new user meets. Each check names its issue item.
source "$(dirname "$0")/common.sh"

# expect_quick NAME SECONDS CMD...: CMD finishes within SECONDS (a generous
# bound for a linear run; the quadratic or unbounded behaviour it replaces
# takes far longer) with exit status 0 or 2.
expect_quick() {
  local name=$1 seconds=$2
  shift 2
  checks=$((checks + 1))
  local rc=0
  timeout "$seconds" "$@" >"$WORK/out" 2>"$WORK/err" || rc=$?
  if [[ $rc -ne 0 && $rc -ne 2 ]]; then
    fail "$name: exit status $rc (124: timed out after ${seconds}s); stderr: $(head -c 300 "$WORK/err")"
  fi
}
# expect_stderr_contains NAME TEXT: the last run's stderr contains TEXT.
expect_stderr_contains() {
  checks=$((checks + 1))
  grep -qF -- "$2" "$WORK/err" || fail "$1: stderr lacks '$2': $(head -c 300 "$WORK/err")"
}
nested() {  # nested DEPTH INNER: INNER inside DEPTH GEOMETRYCOLLECTIONs
  python3 -c "import sys; d=int(sys.argv[1]); print('GEOMETRYCOLLECTION(' * d + sys.argv[2] + ')' * d)" "$1" "$2"
}
sq='POLYGON((0 0, 2 0, 2 2, 0 2, 0 0))'

# ---- 1. deep nesting: a clear error naming the limit, never a stack overflow ----
nested 20000 'POLYGON EMPTY' >"$WORK/gc.wkt"
expect_error "1: nesting 20000 (operand file)" '' \
  "clipkit: error: $WORK/gc.wkt: line 1: member 1: member 1: member 1: [994 more levels]: member 1: member 1: member 1: column 19001: GEOMETRYCOLLECTION nested deeper than the nesting depth limit of 1000 levels" \
  boolean --op union "$WORK/gc.wkt" 'POLYGON EMPTY'
printf '%s\t%s\n' "$(nested 20000 'POLYGON EMPTY')" "$sq" >"$WORK/batch.txt"
expect_error "1: nesting 20000 (--batch)" '' 'clipkit: error: line 1: A: member 1: ' \
  boolean --op union --batch "$WORK/batch.txt"
expect_stderr_contains "1: nesting 20000 (--batch)" 'nesting depth limit of 1000'
printf '%s\t%s\n' "$sq" "$(nested 20000 'POLYGON EMPTY')" >"$WORK/batch.txt"
expect_error "1: nesting 20000 (--batch, B)" '' 'clipkit: error: line 1: B: member 1: ' \
  boolean --op union --batch "$WORK/batch.txt"
nested 20000 'LINESTRING(0 0, 1 1)' >"$WORK/gcl.wkt"
expect_error "1: nesting 20000 (--lines)" '' "clipkit: error: $WORK/gcl.wkt: line 1: member 1: " \
  boolean --lines "$WORK/gcl.wkt" "$sq"
expect_stderr_contains "1: nesting 20000 (--lines)" 'nesting depth limit of 1000'
nested 1000 "$sq" >"$WORK/gc1000.wkt"
expect_ok "1: nesting 1000 is read" '' 'MULTIPOLYGON(((0 0, 2 0, 2 2, 0 2, 0 0)))' \
  boolean --op union "$WORK/gc1000.wkt" 'POLYGON EMPTY'
checks=$((checks + 1))
[[ $(wc -c <"$WORK/err") -lt 400 ]] || fail "1: message length $(wc -c <"$WORK/err")"

# ---- 3. linear parsing of collection members ----
python3 -c "print('GEOMETRYCOLLECTION(' + ', '.join(['POLYGON EMPTY'] * 100000) + ')')" >"$WORK/many.wkt"
expect_quick "3: 100000 GEOMETRYCOLLECTION members" 30 "$CLIPKIT" boolean --op union "$WORK/many.wkt" 'POLYGON EMPTY'
[[ $(cat "$WORK/out") == 'MULTIPOLYGON EMPTY' ]] || fail "3: collection members: $(head -c 200 "$WORK/out")"
python3 -c "print('MULTILINESTRING(' + ', '.join(['(0 0, 1 1)'] * 100000) + ')')" >"$WORK/lines.wkt"
expect_quick "3: 100000 MULTILINESTRING members" 30 "$CLIPKIT" boolean --lines "$WORK/lines.wkt" 'POLYGON EMPTY'
[[ $(cat "$WORK/out") == 'MULTILINESTRING EMPTY' ]] || fail "3: multilinestring members: $(head -c 200 "$WORK/out")"

# ---- 4. huge exponents: rejected at once, naming the value and the limit ----
python3 -c "print('POLYGON((' + ', '.join(['1e999999 1e999999'] * 6001) + '))')" >"$WORK/exp.wkt"
expect_quick "4: 6001 x 1e999999" 10 "$CLIPKIT" clip --window 0,0,1,1 "$WORK/exp.wkt"
expect_stderr_contains "4: 6001 x 1e999999" \
  "clipkit: error: line 1: column 10: invalid number '1e999999': exponent 999999 is outside the limit [-1000, 1000]"
for k in float fixed exact; do
  expect_error "4: 1e999999 ($k)" 'LINESTRING(0 0, 1e999999 1)' \
    "clipkit: error: line 1: column 17: invalid number '1e999999': exponent 999999 is outside the limit [-1000, 1000]" \
    clip --window 0,0,1,1 --kernel $k
done
expect_ok "4: 1e1000 is read (exact)" 'LINESTRING(0 0, 1e1000 0)' 'LINESTRING(0 0, 1 0)' \
  clip --window 0,0,1,1 --kernel exact
expect_error "4: 1e+1001" 'LINESTRING(0 0, 1e+1001 0)' \
  "clipkit: error: line 1: column 17: invalid number '1e+1001': exponent 1001 is outside the limit" \
  clip --window 0,0,1,1 --kernel exact
expect_error "4: 10001 digits" "LINESTRING(0 0, $(printf '1%.0s' $(seq 10001)) 0)" \
  "clipkit: error: line 1: column 17: invalid number '1111111111111111111111111111111111111111...': the decimal has 10001 digits, above the limit 10000" \
  clip --window 0,0,1,1 --kernel exact

# ---- 7. values beyond the double range are out of range, not 0 or inf ----
expect_error "7: 1e-330" 'LINESTRING(0 0, 1e-330 1)' \
  'clipkit: error: line 1: point 2: coordinate ~1e-330 is nonzero but below the float kernel limit 2^-200' \
  clip --window 0,0,1,1
expect_error "7: 1e-400" 'LINESTRING(0 0, 1e-400 1)' \
  'clipkit: error: line 1: point 2: coordinate ~1e-400 is nonzero but below the float kernel limit 2^-200' \
  clip --window 0,0,1,1
expect_error "7: 1e-310" 'LINESTRING(0 0, 1e-310 1)' \
  'clipkit: error: line 1: point 2: coordinate 1e-310 is nonzero but below the float kernel limit 2^-200' \
  clip --window 0,0,1,1
expect_error "7: 1e400" 'LINESTRING(0 0, 1e400 1)' \
  'clipkit: error: line 1: point 2: coordinate ~1e+400 exceeds the float kernel limit 2^200 (it is out of the double range)' \
  clip --window 0,0,1,1

# ---- 8. short, printable messages that say what was expected ----
python3 -c "print('LINESTRING(0 0, 1 ' + 'x' * 10000000 + ')')" >"$WORK/bigtoken.wkt"
expect_error "8: 10 MB bad token" '' \
  "clipkit: error: line 1: column 19: invalid number 'xxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx...': expected a decimal number" \
  clip --window 0,0,1,1 "$WORK/bigtoken.wkt"
checks=$((checks + 1))
[[ $(wc -c <"$WORK/err") -lt 300 ]] || fail "8: 10 MB token: $(wc -c <"$WORK/err") bytes of message"
python3 -c "print('1 0 0 1 ' + '(' * 100000)" >"$WORK/parens.txt"
expect_error "8: 100k '('" '' "clipkit: error: line 1: column 9: invalid number '((((((((((((((((((((((((((((((((((((((((...'" \
  clip-homogeneous "$WORK/parens.txt"
python3 -c "print('v 0 0 0\\nf 1 1 ' + '(' * 100000)" >"$WORK/parens.obj"
expect_error "8: 100k '(' (OBJ)" '' "clipkit: error: $WORK/parens.obj:2: column 7: invalid vertex index '((((((((" \
  render -o "$WORK/x.ppm" "$WORK/parens.obj"
checks=$((checks + 1))
[[ $(wc -c <"$WORK/err") -lt 300 ]] || fail "8: 100k '(' (OBJ): $(wc -c <"$WORK/err") bytes of message"
printf 'LINESTRING(0 0, 1 a\0b)\n' >"$WORK/nul.wkt"
expect_error "8: NUL byte" '' "clipkit: error: line 1: column 19: invalid number 'a\\x00b': expected a decimal number" \
  clip --window 0,0,1,1 "$WORK/nul.wkt"
expect_error "8: --window nan" '' \
  "clipkit: error: --window: xmin: invalid number 'nan': expected a decimal number" \
  clip --window nan,0,2,2
mkdir -p "$WORK/dir"
expect_error "8: directory input" '' "clipkit: error: $WORK/dir: cannot read: it is a directory" \
  clip --window 0,0,1,1 "$WORK/dir"
expect_error "8: image error names its path once" 'POINT(0 0)' \
  "clipkit: error: $WORK/nodir/x.ppm: cannot create a temporary file next to it: No such file or directory" \
  raster --size 2x2 -o "$WORK/nodir/x.ppm"
expect_error "8: unsupported image extension" 'POINT(0 0)' \
  "clipkit: error: -o: image '$WORK/x.gif': unsupported extension 'gif'" raster --size 2x2 -o "$WORK/x.gif"

# ---- 9. clip-homogeneous output is always valid input ----
expect_ok "9: clipped to the 4D origin" '1 0 0 1 -1 0 0 -1' '1 0 0 1 1 0 0 1 0 0' clip-homogeneous
expect_ok "9: its segment read back" '1 0 0 1 1 0 0 1' '1 0 0 1 1 0 0 1 0 1' clip-homogeneous
expect_ok "9: clipped to the 4D origin (start)" '-1 0 0 -1 1 0 0 1' '1 0 0 1 1 0 0 1 1 1' \
  clip-homogeneous --kernel exact
expect_ok "9: the origin alone is EMPTY" '1 0 0 0 -1 0 0 0' 'EMPTY' clip-homogeneous

# ---- 10. documentation against behaviour ----
run '' render --help
checks=$((checks + 1))
grep -q 'default 0.6,1,0.8' "$WORK/out" || fail "10: render --help --light default"
run '' raster --help
checks=$((checks + 1))
grep -q 'abs-geq-two' "$WORK/out" || fail "10: raster --help lacks abs-geq-two"
expect_error "10: raster --fill error" 'POINT(0 0)' \
  "clipkit: error: --fill: unknown fill rule 'bogus' (expected even-odd, nonzero, positive, negative or abs-geq-two)" \
  raster --size 2x2 -o "$WORK/x.ppm" --fill bogus
for k in float exact; do
  expect_ok "10: --frac-bits 99 ignored ($k)" 'LINESTRING(-1 0.5, 2 0.5)' 'LINESTRING(0 0.5, 1 0.5)' \
    clip --window 0,0,1,1 --kernel $k --frac-bits 99 --decimal
done
expect_error "10: --frac-bits 99 (fixed)" 'LINESTRING(0 0, 1 1)' \
  "clipkit: error: --frac-bits: expected an integer in [0, 24], got '99'" \
  clip --window 0,0,1,1 --kernel fixed --frac-bits 99
# -o keeps an existing file's mode and writes through a symbolic link.
printf 'old' >"$WORK/img.ppm"
chmod 600 "$WORK/img.ppm"
expect_ok "10: replace a 0600 image" 'POINT(0 0)' "raster: 2x2, 1 geometry, 1 fragment, wrote $WORK/img.ppm" \
  raster --size 2x2 -o "$WORK/img.ppm"
checks=$((checks + 1))
[[ $(stat -c %a "$WORK/img.ppm") == 600 ]] || fail "10: mode after replacing: $(stat -c %a "$WORK/img.ppm")"
mkdir -p "$WORK/real"
printf 'old' >"$WORK/real/target.ppm"
ln -s real/target.ppm "$WORK/link.ppm"
expect_ok "10: replace through a symlink" 'POINT(0 0)' "raster: 2x2, 1 geometry, 1 fragment, wrote $WORK/link.ppm" \
  raster --size 2x2 -o "$WORK/link.ppm"
checks=$((checks + 1))
if [[ ! -L "$WORK/link.ppm" ]]; then
  fail "10: the symlink was replaced by a file"
elif [[ $(head -c 2 "$WORK/real/target.ppm") != P6 ]]; then
  fail "10: the symlink's target was not written"
fi
[[ -z $(ls "$WORK/real" | grep tmp) ]] || fail "10: temporary file left behind"
# OBJ materials: usemtl picks the Kd of mtllib's file next to the OBJ.
mkdir -p "$WORK/obj"
printf 'newmtl red\nKa 0 0 0\nKd 1 0 0\nnewmtl green\nKd 0 1 0\n' >"$WORK/obj/colours.mtl"
printf 'mtllib colours.mtl\nv -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nusemtl %s\nf 1 2 3 4\n' red >"$WORK/obj/red.obj"
printf 'mtllib colours.mtl\nv -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nusemtl %s\nf 1 2 3 4\n' unknown >"$WORK/obj/plain.obj"
for case in red:ff0000 plain:334455; do
  name=${case%%:*} want=${case#*:}
  run '' render --size 9x9 --cull none --ambient 1 --diffuse 0 --color 0.2,0.2666666666666667,0.3333333333333333 \
    -o "$WORK/$name.ppm" "$WORK/obj/$name.obj"
  checks=$((checks + 1))
  if [[ $rc -ne 0 ]]; then
    fail "10: OBJ material ($name): exit $rc: $(cat "$WORK/err")"
  else
    got=$(tail -c +$(($(head -3 "$WORK/$name.ppm" | wc -c) + 1)) "$WORK/$name.ppm" | od -An -v -tx1 | tr -d ' \n' |
      cut -c $((6 * 40 + 1))-$((6 * 40 + 6)))
    [[ $got == "$want" ]] || fail "10: OBJ material ($name): centre pixel $got, expected $want"
  fi
done
printf 'newmtl red\nKd 2 0 0\n' >"$WORK/obj/colours.mtl"
expect_error "10: a Kd outside [0, 1]" '' "clipkit: error: $WORK/obj/red.obj: colours.mtl:2: column 4: colour component 2 is not in [0, 1]" \
  render -o "$WORK/x.ppm" "$WORK/obj/red.obj"

# ---- 11. rings of 2 and 3 points are read and contribute nothing ----
degenerate='POLYGON((0 0, 2 0, 2 2, 0 2, 0 0), (1 1, 1 1), (0 0, 5 5, 0 0))'
expect_ok "11: boolean with degenerate rings" '' 'MULTIPOLYGON(((0 0, 2 0, 2 2, 0 2, 0 0)))' \
  boolean --op union "$degenerate" 'POLYGON EMPTY'
expect_ok "11: a polygon of a 2-point ring" '' 'MULTIPOLYGON EMPTY' \
  boolean --op union 'POLYGON((3 3, 3 3))' 'POLYGON EMPTY'
run "$degenerate" tessellate
checks=$((checks + 1))
[[ $rc -eq 0 && $(grep -o '((' "$WORK/out" | wc -l) -eq 2 ]] ||
  fail "11: tessellate with degenerate rings: rc $rc: $(cat "$WORK/out" "$WORK/err")"
expect_ok "11: clip with degenerate rings" "$degenerate" 'MULTIPOLYGON(((0 0, 1 0, 1 1, 0 1, 0 0)))' \
  clip --window 0,0,1,1
expect_error "11: a 1-point ring" 'POLYGON((0 0))' \
  'clipkit: error: line 1: column 9: a polygon ring needs at least 2 points' clip --window 0,0,1,1

finish
