#!/usr/bin/env bash
# clipkit tessellate: triangles and convex pieces, fill rules, kernels, the
# indices format, --delaunay, --stats, errors.
source "$(dirname "$0")/common.sh"

# The number of members of the MULTIPOLYGON on each output line.
members() {
  while IFS= read -r line; do
    if [[ $line == "MULTIPOLYGON EMPTY" ]]; then
      echo 0
    else
      grep -o '((' <<<"$line" | wc -l
    fi
  done <"$WORK/out"
}

# expect_members NAME INPUT "N1 N2 ..." ARGS...: exit 0, one output line per
# input geometry, with N1, N2, ... triangles (or pieces).
expect_members() {
  local name=$1 input=$2 expected=$3
  shift 3
  checks=$((checks + 1))
  run "$input" tessellate "$@"
  if [[ $rc -ne 0 ]]; then
    fail "$name: exit status $rc; stderr: $(cat "$WORK/err")"
    return
  fi
  local got
  got=$(members | tr '\n' ' ' | sed 's/ $//')
  [[ $got == "$expected" ]] || fail "$name: $got members, expected $expected: $(cat "$WORK/out")"
}

# Validates `--format indices` output in $WORK/out against the documented
# grammar (docs/CLI.md): per geometry 'vertices N', N lines of two numbers,
# then 'triangles T' and T lines of 3 indices < N, or 'pieces P' and P lines
# 'k i0 .. i(k-1)' with k >= 3 indices < N. Prints the number of blocks.
check_indices() {
  awk '
    function bad(m) { print "line " NR ": " m; err = 1; exit 1 }
    BEGIN { state = "start" }
    state == "start" {
      if ($1 != "vertices" || NF != 2 || $2 !~ /^[0-9]+$/) bad("expected vertices N")
      n = $2 + 0; left = n; state = n > 0 ? "v" : "head"; next
    }
    state == "v" {
      if (NF != 2 || $1 !~ /^-?[0-9][0-9.\/e+-]*$/ || $2 !~ /^-?[0-9][0-9.\/e+-]*$/) bad("expected x y")
      if (--left == 0) state = "head"; next
    }
    state == "head" {
      if (NF != 2 || $2 !~ /^[0-9]+$/ || ($1 != "triangles" && $1 != "pieces"))
        bad("expected triangles T or pieces P")
      kind = $1; left = $2 + 0; blocks++; state = left > 0 ? "i" : "start"; next
    }
    state == "i" {
      first = 1
      if (kind == "triangles" && NF != 3) bad("expected i j k")
      if (kind == "pieces") {
        if ($1 !~ /^[0-9]+$/ || $1 + 0 < 3 || NF != $1 + 1) bad("expected k i0 .. i(k-1)")
        first = 2
      }
      for (f = first; f <= NF; f++) if ($f !~ /^[0-9]+$/ || $f + 0 >= n) bad("bad index " $f)
      if (--left == 0) state = "start"; next
    }
    END { if (!err && state != "start") bad("truncated block"); if (!err) print blocks + 0 }
  ' "$WORK/out"
}

expect_indices() {
  local name=$1 input=$2 blocks=$3
  shift 3
  checks=$((checks + 1))
  run "$input" tessellate --format indices "$@"
  if [[ $rc -ne 0 ]]; then
    fail "$name: exit status $rc; stderr: $(cat "$WORK/err")"
    return
  fi
  local got
  got=$(check_indices) || {
    fail "$name: not the indices grammar: $got"
    return
  }
  [[ $got == "$blocks" ]] || fail "$name: $got blocks, expected $blocks"
}

square='POLYGON((0 0, 2 0, 2 2, 0 2, 0 0))'
holed='POLYGON((0 0, 6 0, 6 6, 0 6, 0 0), (2 2, 2 4, 4 4, 4 2, 2 2))'
bowtie='POLYGON((0 0, 2 2, 2 0, 0 2, 0 0))' # left lobe counter-clockwise (+1), right lobe -1
comb='POLYGON((11 14, 0 14, 0 12, 1 12, 1 5, 2 5, 2 12, 4 12, 4 5, 5 5, 5 12, 7 12, 7 5, 8 5, 8 12, 11 12, 11 14))'
star='POLYGON((10 19, 16 1, 1 12, 19 12, 4 1, 10 19))'
cross='POLYGON((0 0, 1 0, 0 1, 3 2, 0 0))' # edges (1 0)-(0 1) and (3 2)-(0 0) cross at (3/5 2/5)

# A square: two counter-clockwise triangles, the same in every kernel.
for k in float fixed exact; do
  expect_ok "square ($k)" "$square" 'MULTIPOLYGON(((2 0, 0 2, 0 0, 2 0)), ((2 2, 0 2, 2 0, 2 2)))' \
    tessellate --kernel $k
done
expect_ok "square, indices" "$square" 'vertices 4
0 0
2 0
2 2
0 2
triangles 2
1 3 0
2 3 1' tessellate --format indices
expect_ok "square, one convex piece" "$square" 'MULTIPOLYGON(((0 2, 0 0, 2 0, 2 2, 0 2)))' \
  tessellate --convex
expect_ok "square, convex indices" "$square" 'vertices 4
0 0
2 0
2 2
0 2
pieces 1
4 3 0 1 2' tessellate --convex --format indices

# A square with a square hole: n + 2h - 2 = 8 + 2 - 2 = 8 triangles, under every
# rule that makes the hole a hole (it runs clockwise).
for f in evenodd even-odd nonzero positive; do
  expect_members "square with hole ($f)" "$holed" 8 --fill $f
done
expect_members "square with hole (negative: empty)" "$holed" 0 --fill negative
expect_members "square with hole (abs-geq-two: empty)" "$holed" 0 --fill abs-geq-two
# Two overlapping squares under |w| >= 2: only the overlap, two triangles.
expect_members "overlap (abs-geq-two)" 'MULTIPOLYGON(((0 0, 4 0, 4 4, 0 4, 0 0)), ((2 2, 6 2, 6 6, 2 6, 2 2)))' 2 --fill abs-geq-two
expect_members "square with hole (exact)" "$holed" 8 --kernel exact
expect_members "square with hole (fixed)" "$holed" 8 --kernel fixed --frac-bits 0

# The bow-tie under each fill rule (general path: the crossing (1, 1) is a
# Steiner point, on every kernel's grid).
for k in float fixed exact; do
  expect_ok "bow-tie even-odd ($k)" "$bowtie" \
    'MULTIPOLYGON(((1 1, 0 2, 0 0, 1 1)), ((2 2, 1 1, 2 0, 2 2)))' tessellate --kernel $k
  expect_ok "bow-tie nonzero ($k)" "$bowtie" \
    'MULTIPOLYGON(((1 1, 0 2, 0 0, 1 1)), ((2 2, 1 1, 2 0, 2 2)))' tessellate --kernel $k \
    --fill nonzero
  expect_ok "bow-tie positive ($k)" "$bowtie" 'MULTIPOLYGON(((1 1, 0 2, 0 0, 1 1)))' \
    tessellate --kernel $k --fill positive
  expect_ok "bow-tie negative ($k)" "$bowtie" 'MULTIPOLYGON(((2 2, 1 1, 2 0, 2 2)))' \
    tessellate --kernel $k --fill negative
done
expect_ok "bow-tie indices: the Steiner point follows the input vertices" "$bowtie" 'vertices 5
0 0
2 2
2 0
0 2
1 1
triangles 2
4 3 0
1 4 2' tessellate --kernel exact --format indices

# Nested rings: winding 2 inside under nonzero.
nested='POLYGON((0 0, 8 0, 8 8, 0 8, 0 0), (2 2, 6 2, 6 6, 2 6, 2 2))'
expect_members "nested, even-odd: a frame" "$nested" 8
checks=$((checks + 1))
run "$nested" tessellate --fill nonzero --stats
# Every input edge is a triangle edge, also between winding 1 and 2: 8 + 2 = 10.
[[ $(members) == 10 ]] || fail "nested, nonzero: $(members) triangles, expected 10"
grep -q '^tessellate: line 1: path=simple vertices=8 steiner=0 triangles=10 peak_rss_kib=[1-9][0-9]*$' "$WORK/err" ||
  fail "nested, nonzero stats: $(cat "$WORK/err")"

# The seed's concave comb: 16 vertices, 14 triangles, 4 convex pieces (the
# back and three teeth).
expect_members "comb triangles" "$comb" 14
expect_ok "comb convex pieces" "$comb" 'MULTIPOLYGON(((0 14, 0 12, 1 12, 2 12, 4 12, 5 12, 7 12, 8 12, 11 12, 11 14, 0 14)), ((2 5, 2 12, 1 12, 1 5, 2 5)), ((5 5, 5 12, 4 12, 4 5, 5 5)), ((8 5, 8 12, 7 12, 7 5, 8 5)))' \
  tessellate --convex
for k in float fixed exact; do
  expect_members "comb convex ($k)" "$comb" 4 --convex --kernel $k
done
checks=$((checks + 1))
run "$comb" tessellate --convex --stats
grep -q '^tessellate: line 1: path=simple vertices=16 steiner=0 triangles=14 pieces=4 peak_rss_kib=[1-9][0-9]*$' "$WORK/err" ||
  fail "comb convex stats: $(cat "$WORK/err")"

# The star: general path, five Steiner points; 5 tips (even-odd) or 8
# triangles (nonzero).
for k in float fixed exact; do
  checks=$((checks + 1))
  run "$star" tessellate --kernel $k --stats
  [[ $(members) == 5 ]] || fail "star even-odd ($k): $(members) triangles"
  grep -q '^tessellate: line 1: path=general vertices=10 steiner=5 triangles=5 peak_rss_kib=[1-9][0-9]*$' "$WORK/err" ||
    fail "star even-odd stats ($k): $(cat "$WORK/err")"
  expect_members "star nonzero ($k)" "$star" 8 --kernel $k --fill nonzero
done

# Kernels and number formats: the crossing (3/5, 2/5).
expect_ok "exact: p/q tokens" "$cross" \
  'MULTIPOLYGON(((1 0, 3/5 2/5, 0 0, 1 0)), ((3 2, 0 1, 3/5 2/5, 3 2)))' tessellate --kernel exact
expect_ok "exact --decimal" "$cross" \
  'MULTIPOLYGON(((1 0, 0.6 0.4, 0 0, 1 0)), ((3 2, 0 1, 0.6 0.4, 3 2)))' tessellate --kernel exact \
  --decimal
expect_ok "fixed: snapped to 1/256" "$cross" \
  'MULTIPOLYGON(((1 0, 77/128 51/128, 0 0, 1 0)), ((3 2, 0 1, 77/128 51/128, 3 2)))' \
  tessellate --kernel fixed
expect_ok "fixed --decimal" "$cross" \
  'MULTIPOLYGON(((1 0, 0.6015625 0.3984375, 0 0, 1 0)), ((3 2, 0 1, 0.6015625 0.3984375, 3 2)))' \
  tessellate --kernel fixed --decimal
expect_ok "float: snapped to 2^-50" "$cross" \
  'MULTIPOLYGON(((1 0, 0.5999999999999996 0.40000000000000036, 0 0, 1 0)), ((3 2, 0 1, 0.5999999999999996 0.40000000000000036, 3 2)))' \
  tessellate
expect_ok "fixed input rounded to the grid (--frac-bits 2: 0.3 -> 1/4)" \
  'POLYGON((0.3 0, 2 0, 0.3 2, 0.3 0))' 'MULTIPOLYGON(((2 0, 1/4 2, 1/4 0, 2 0)))' tessellate \
  --kernel fixed --frac-bits 2

# --delaunay: a thin kite swept along x gets the long diagonal; Delaunay flips
# it to the short one (same vertices, same count).
kite='POLYGON((0 -10, 1 0, 0 10, -1 0, 0 -10))'
expect_ok "kite, sweep" "$kite" 'MULTIPOLYGON(((0 10, -1 0, 0 -10, 0 10)), ((1 0, 0 10, 0 -10, 1 0)))' \
  tessellate
for k in float fixed exact; do
  expect_ok "kite, --delaunay ($k)" "$kite" \
    'MULTIPOLYGON(((0 -10, 1 0, -1 0, 0 -10)), ((1 0, 0 10, -1 0, 1 0)))' tessellate --delaunay \
    --kernel $k
done
expect_members "comb --delaunay: 14 triangles" "$comb" 14 --delaunay

# The indices grammar, on several shapes, with and without --convex.
all="$square
$holed
# a comment

$comb
$star
$bowtie
POLYGON EMPTY"
for k in float fixed exact; do
  expect_indices "indices grammar ($k)" "$all" 6 --kernel $k
  expect_indices "indices grammar, convex ($k)" "$all" 6 --kernel $k --convex
  expect_indices "indices grammar, nonzero, delaunay ($k)" "$all" 6 --kernel $k --fill nonzero \
    --delaunay
done
expect_ok "empty polygon, indices" 'POLYGON EMPTY' 'vertices 0
triangles 0' tessellate --format indices
expect_ok "empty polygon, convex indices" 'MULTIPOLYGON EMPTY' 'vertices 0
pieces 0' tessellate --format indices --convex

# One output line per geometry; comments and blank lines skipped; a
# MULTIPOLYGON is one polygon set.
expect_members "lines" "# squares
$square

$holed
MULTIPOLYGON(((0 0, 1 0, 0 1, 0 0)), ((5 5, 6 5, 5 6, 5 5), (5.1 5.1, 5.2 5.1, 5.1 5.2, 5.1 5.1)))
POLYGON EMPTY" "2 8 7 0"
# Overlapping members of a MULTIPOLYGON: their rings count together.
overlap='MULTIPOLYGON(((0 0, 4 0, 4 4, 0 4, 0 0)), ((2 0, 6 0, 6 4, 2 4, 2 0)))'
checks=$((checks + 1))
run "$overlap" tessellate --kernel exact --format indices --stats
grep -q 'path=touching' "$WORK/err" || fail "overlapping members: $(cat "$WORK/err")"

# Input from a file, and '-' for stdin.
printf '%s\n%s\n' "$square" "$holed" >"$WORK/in.wkt"
expect_members "file argument" '' "2 8" "$WORK/in.wkt"
expect_members "stdin as -" "$square" "2" -

# --stats goes to stderr only, one line per geometry, after a successful run.
checks=$((checks + 1))
run "$square
$star" tessellate --stats
[[ $(wc -l <"$WORK/err") -eq 2 ]] || fail "--stats: expected 2 lines on stderr: $(cat "$WORK/err")"
grep -q '^tessellate: line 2: path=general vertices=10 steiner=5 triangles=5 peak_rss_kib=[1-9][0-9]*$' "$WORK/err" ||
  fail "--stats line 2: $(cat "$WORK/err")"
[[ $(wc -l <"$WORK/out") -eq 2 ]] || fail "--stats: stdout changed"

# Errors: exit 2, nothing on stdout, one line on stderr.
expect_error "bad fill rule" "$square" "clipkit: error: --fill: unknown fill rule 'odd'" \
  tessellate --fill odd
expect_error "bad format" "$square" "clipkit: error: --format: unknown format 'svg'" tessellate \
  --format svg
expect_error "bad kernel" "$square" "clipkit: error: --kernel: unknown kernel" tessellate --kernel big
expect_error "bad frac-bits" "$square" "clipkit: error: --frac-bits:" tessellate --kernel fixed \
  --frac-bits 25
expect_error "unknown option" "$square" "clipkit: error: tessellate: unknown option '--bogus'" \
  tessellate --bogus
expect_error "bad WKT names the line (nothing written for line 1)" "$square
POLYGON((0 0, 1 0, 0 x, 0 0))" "clipkit: error: line 2: column 22: invalid number 'x'" tessellate
expect_error "--stats on error: only the error" "$square
POLYGON((0 0, 1 0, 0 x, 0 0))" "clipkit: error: line 2:" tessellate --stats
expect_error "unclosed ring" 'POLYGON((0 0, 1 0, 0 1, 1 1))' "clipkit: error: line 1: column" tessellate
expect_error "not a polygon" 'LINESTRING(0 0, 1 1)' \
  "clipkit: error: line 1: expected a POLYGON or a MULTIPOLYGON, got a LINESTRING" tessellate
expect_error "float range" 'POLYGON((0 0, 1e300 0, 0 1, 0 0))' \
  "clipkit: error: line 1: ring 1 point 2: coordinate 1e+300 exceeds the float kernel limit" tessellate
expect_error "fixed range names the polygon" \
  'MULTIPOLYGON(((0 0, 1 0, 0 1, 0 0)), ((0 0, 1e10 0, 0 1, 0 0)))' \
  "clipkit: error: line 1: polygon 2 ring 1 point 2: coordinate 10000000000 exceeds the fixed kernel limit" \
  tessellate --kernel fixed
expect_error "missing file" '' "clipkit: error: $WORK/missing.wkt: cannot open" tessellate \
  "$WORK/missing.wkt"
expect_error "two files" '' "clipkit: error: tessellate: expected at most one input file" tessellate \
  a.wkt b.wkt

# --help.
checks=$((checks + 1))
run '' tessellate --help
if [[ $rc -ne 0 ]] || ! head -n 1 "$WORK/out" | grep -q '^usage: clipkit tessellate'; then
  fail "tessellate --help: exit $rc: $(head -n 1 "$WORK/out")"
fi
for opt in --fill --convex --delaunay --kernel --frac-bits --format --decimal --stats; do
  grep -q -- "$opt" "$WORK/out" || fail "tessellate --help does not mention $opt"
done
checks=$((checks + 1))
run '' tessellate --fill nonzero -h
[[ $rc -eq 0 && -s "$WORK/out" && ! -s "$WORK/err" ]] || fail "tessellate -h with other options"
checks=$((checks + 1))
run '' --help
grep -q '^  tessellate ' "$WORK/out" || fail "clipkit --help does not list tessellate"
finish
