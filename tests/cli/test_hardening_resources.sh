#!/usr/bin/env bash
# Hardening for embedding (issue 17), the resource items: GMP running out of
# memory is the documented error, never an abort (item 2); raster lines cost
# their visible pixels, not their length (item 5).
source "$(dirname "$0")/common.sh"

# ---- 2. GMP out of memory: `memory: out of memory`, exit 2, never SIGABRT ----
# One POLYGON of a million points 1e1000 (each coordinate a 416-byte GMP
# integer) in the exact kernel, under address-space limits at which GMP's
# allocation is the one that fails (GMP's default functions abort there:
# exit 134). Skipped when the binary cannot run under `ulimit -v` at all
# (sanitizer builds reserve terabytes of shadow memory).
if (ulimit -v 300000 && "$CLIPKIT" --version) >/dev/null 2>&1; then
  python3 -c "print('POLYGON((' + ', '.join(['1e1000 1e1000'] * 1000000) + '))')" >"$WORK/big.wkt"
  for limit in 300000 400000 500000; do
    checks=$((checks + 1))
    rc=0
    (ulimit -v "$limit" && exec "$CLIPKIT" clip --kernel exact --window 0,0,1,1 "$WORK/big.wkt") \
      >"$WORK/out" 2>"$WORK/err" || rc=$?
    if [[ $rc -ne 2 ]]; then
      fail "2: GMP out of memory under ulimit -v $limit: exit status $rc (expected 2); stderr: $(head -c 300 "$WORK/err")"
    elif [[ -s "$WORK/out" ]]; then
      fail "2: GMP out of memory under ulimit -v $limit: stdout not empty"
    elif [[ $(cat "$WORK/err") != 'clipkit: error: memory: out of memory' ]]; then
      fail "2: GMP out of memory under ulimit -v $limit: stderr: $(head -c 300 "$WORK/err")"
    fi
  done
else
  echo "skipped item 2 (the binary does not run under ulimit -v)"
fi

# ---- 5. long raster lines are clipped before they are stepped ----
# expect_raster NAME SECONDS EXPECTED_STDOUT ARGS...: stdin from $WORK/in,
# finishes within SECONDS with exit 0 and EXPECTED_STDOUT.
expect_raster() {
  local name=$1 seconds=$2 expected=$3
  shift 3
  checks=$((checks + 1))
  local rc=0
  timeout "$seconds" "$CLIPKIT" raster "$@" <"$WORK/in" >"$WORK/out" 2>"$WORK/err" || rc=$?
  if [[ $rc -ne 0 ]]; then
    fail "$name: exit status $rc (124: timed out after ${seconds}s); stderr: $(head -c 300 "$WORK/err")"
  elif [[ $(cat "$WORK/out") != "$expected" ]]; then
    fail "$name: stdout: $(head -c 300 "$WORK/out") (expected: $expected)"
  fi
}
# expect_image NAME PBM: the image equals the reference of the lines in
# $WORK/in (Bresenham's definition, docs/ALGORITHMS.md §11, evaluated at
# each visible column; shared vertices once), with the stipple PATTERN
# (third argument, default solid) counted over every fragment of the strip.
expect_image() {
  checks=$((checks + 1))
  python3 - "$WORK/in" "$2" "${3:-65535}" <<'EOF' || fail "$1: image differs from the reference"
import sys
lines, pbm, pattern = sys.argv[1], sys.argv[2], int(sys.argv[3])
data = open(pbm, 'rb').read()
magic, w, h, rest = data.split(maxsplit=3)
w, h = int(w), int(h)
row = (w + 7) // 8
got = {(x, h - 1 - r) for r in range(h) for x in range(w) if rest[r * row + x // 8] >> (7 - x % 8) & 1}
want = set()
for text in open(lines):
    pts = [tuple(int(v) for v in p.split()) for p in text.strip()[len('LINESTRING('):-1].split(',')]
    index = 0  # fragment number in the strip
    for i, ((x0, y0), (x1, y1)) in enumerate(zip(pts, pts[1:])):
        dx, dy = x1 - x0, y1 - y0
        assert abs(dx) >= abs(dy)  # the test lines are x-major
        n = abs(dx)
        sx = 1 if dx >= 0 else -1
        for x in range(w):
            k = (x - x0) * sx
            if k < 0 or k > n or (i > 0 and k == 0):
                continue
            y = (2 * (y0 * n + k * dy) + n) // (2 * n) if n else y0  # nearest, ties up
            c = index + k - (1 if i > 0 else 0)
            if 0 <= y < h and pattern >> (c % 16) & 1:
                want.add((x, y))
        index += n + (1 if i == 0 else 0)
if got != want:
    print('got', sorted(got), 'want', sorted(want), file=sys.stderr)
    sys.exit(1)
EOF
}

# A 64-point LINESTRING of 2^24-pixel segments across an 8x8 image (it used
# to run out of memory after 15-21 s), and the same with 2^31-pixel ones
# (beyond the old 2^24 limit), in every line algorithm.
python3 -c "
pts = [(-8388600 if i % 2 == 0 else 8388616, 3 + (i % 3)) for i in range(64)]
print('LINESTRING(' + ', '.join('%d %d' % p for p in pts) + ')')" >"$WORK/in"
for alg in bresenham dda; do
  expect_raster "5: 64 x 2^24 pixels ($alg)" 10 "raster: 8x8, 1 geometry, 504 fragments, wrote $WORK/zig.pbm" \
    --size 8x8 --line $alg -o "$WORK/zig.pbm"
  expect_image "5: 64 x 2^24 pixels ($alg)" "$WORK/zig.pbm"
done
expect_raster "5: 64 x 2^24 pixels (stipple)" 10 "raster: 8x8, 1 geometry, 283 fragments, wrote $WORK/zig.pbm" \
  --size 8x8 --stipple 0x0F3C -o "$WORK/zig.pbm"
expect_image "5: 64 x 2^24 pixels (stipple)" "$WORK/zig.pbm" $((0x0F3C))
expect_raster "5: 64 x 2^24 pixels (diamond)" 10 "raster: 8x8, 1 geometry, 504 fragments, wrote $WORK/zig.pbm" \
  --size 8x8 --line diamond --subpixel-bits 0 -o "$WORK/zig.pbm"

python3 -c "
pts = [(-2147483647 if i % 2 == 0 else 2147483647, 2 + (i % 5)) for i in range(64)]
print('LINESTRING(' + ', '.join('%d %d' % p for p in pts) + ')')" >"$WORK/in"
expect_raster "5: 64 x 2^32 pixels" 10 "raster: 8x8, 1 geometry, 504 fragments, wrote $WORK/wide.pbm" \
  --size 8x8 -o "$WORK/wide.pbm"
expect_image "5: 64 x 2^32 pixels" "$WORK/wide.pbm"

# 200 separate long lines (they used to time out).
python3 -c "
for i in range(200):
    print('LINESTRING(%d %d, %d %d)' % (-1000000000 - i, i % 8, 1000000000 + 7 * i, (i * 3) % 8))" >"$WORK/in"
expect_raster "5: 200 lines of 2^31 pixels" 10 "raster: 8x8, 200 geometries, 1600 fragments, wrote $WORK/many.pbm" \
  --size 8x8 -o "$WORK/many.pbm"
expect_image "5: 200 lines of 2^31 pixels" "$WORK/many.pbm"

# ---- 6. the painter's algorithm on a soup: bounded, an error past its limits ----
# soup N SCALE: N triangles with centres uniform in [-1, 1]^3 and corners up to
# SCALE away (SCALE 1: corners anywhere, the issue's random soup; large
# triangles that interpenetrate need about N^2 pieces).
soup() {
  python3 - "$1" "$2" <<'EOF'
import random, sys
n, s = int(sys.argv[1]), float(sys.argv[2])
rng = random.Random(17)
for t in range(n):
    c = [rng.uniform(-1, 1) for _ in range(3)]
    for k in range(3):
        print("v %.6f %.6f %.6f" % tuple(c[i] + rng.uniform(-s, s) for i in range(3)))
for t in range(n):
    print("f %d %d %d" % (3 * t + 1, 3 * t + 2, 3 * t + 3))
EOF
}
# expect_render_in NAME SECONDS RC STDERR_PATTERN ARGS...
expect_render_in() {
  local name=$1 seconds=$2 want=$3 pattern=$4
  shift 4
  checks=$((checks + 1))
  local rc=0
  timeout "$seconds" "$CLIPKIT" render "$@" >"$WORK/out" 2>"$WORK/err" || rc=$?
  if [[ $rc -ne $want ]]; then
    fail "$name: exit status $rc, expected $want (124: timed out after ${seconds}s); stderr: $(head -c 300 "$WORK/err")"
  elif [[ -n $pattern ]] && ! grep -Eq -- "$pattern" "$WORK/err"; then
    fail "$name: stderr does not match '$pattern': $(head -c 300 "$WORK/err")"
  elif [[ -z $pattern && -s "$WORK/err" ]]; then
    fail "$name: stderr not empty: $(head -c 300 "$WORK/err")"
  fi
}
soup 3000 1 >"$WORK/soup.obj"
rm -f "$WORK/soup.png"
expect_render_in "6: 3,000-triangle random soup, painter" 60 2 \
  '^clipkit: error: .*soup.obj: draw_painter: the depth order needs more than [0-9]+ (pieces|comparisons) \(DepthSortOptions::max_(pieces|comparisons)' \
  "$WORK/soup.obj" --hsr painter --cull none -o "$WORK/soup.png"
checks=$((checks + 1))
[[ ! -e "$WORK/soup.png" && ! -s "$WORK/out" ]] || fail "6: soup: an image or stdout was written"
expect_render_in "6: the same soup, --max-pieces 5000" 60 2 \
  'needs more than 5000 pieces \(DepthSortOptions::max_pieces' \
  "$WORK/soup.obj" --hsr painter --cull none --max-pieces 5000 -o "$WORK/soup.png"
expect_render_in "6: the same soup, z-buffer" 60 0 '' "$WORK/soup.obj" --cull none -o "$WORK/soup.png"
# 3,000 small triangles (corners within 0.1) sort well within the limits.
soup 3000 0.1 >"$WORK/small.obj"
expect_render_in "6: 3,000 small random triangles, painter" 60 0 '' \
  "$WORK/small.obj" --hsr painter --cull none --stats -o "$WORK/small.png"
checks=$((checks + 1))
[[ $(cat "$WORK/out") =~ ^polygons=3000\ .*\ pieces=[0-9]+\ swaps=[0-9]+\ splits=[1-9][0-9]*\ cycles=[0-9]+\ comparisons=[0-9]+$ ]] ||
  fail "6: small soup --stats: $(cat "$WORK/out")"
expect_render_in "6: --max-comparisons 0 is rejected" 10 2 '--max-comparisons' \
  "$WORK/small.obj" --hsr painter --max-comparisons 0 -o "$WORK/small.png"

finish
