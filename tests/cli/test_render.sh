#!/usr/bin/env bash
# clipkit render: the built-in scene, OBJ files, culling, hidden surfaces,
# depth formats, determinism, errors.
source "$(dirname "$0")/common.sh"

# The pixels of a binary PPM (rows top first) as one hex string, 6 digits a pixel.
ppm_pixels() {
  tail -c +$(($(head -3 "$1" | wc -c) + 1)) "$1" | od -An -v -tx1 | tr -d ' \n'
}
# The colour of pixel (x, y) of a W-wide PPM, y counted from the top row.
ppm_pixel() {
  local file=$1 w=$2 x=$3 y=$4
  ppm_pixels "$file" | cut -c $((6 * (y * w + x) + 1))-$((6 * (y * w + x) + 6))
}
distinct_colours() {
  ppm_pixels "$1" | fold -w 6 | sort -u | wc -l
}
# Runs `clipkit render ARGS`, expecting exit status 0 and empty stdout.
expect_render() {
  local name=$1
  shift
  checks=$((checks + 1))
  run '' render "$@"
  if [[ $rc -ne 0 ]]; then
    fail "$name: exit status $rc; stderr: $(cat "$WORK/err")"
    return 1
  fi
  [[ ! -s "$WORK/out" ]] || fail "$name: stdout not empty: $(head -c 200 "$WORK/out")"
}
# expect_error, then: no image was written.
expect_render_error() {
  local name=$1 prefix=$2
  shift 2
  rm -f "$WORK/err.png" "$WORK/err.ppm"
  expect_error "$name" '' "$prefix" render "$@"
  checks=$((checks + 1))
  [[ ! -e "$WORK/err.png" && ! -e "$WORK/err.ppm" ]] || fail "$name: an image was written"
}

# The built-in scene: a PNG of the requested size.
expect_render "built-in scene, PNG" --size 64x48 -o "$WORK/scene.png"
checks=$((checks + 1))
[[ $(head -c 8 "$WORK/scene.png" | od -An -tx1 | tr -d ' \n') == 89504e470d0a1a0a ]] ||
  fail "PNG signature"
checks=$((checks + 1))
# IHDR: width and height as big-endian 32-bit integers at bytes 16..23.
[[ $(od -An -tx1 -j16 -N8 "$WORK/scene.png" | tr -d ' \n') == 0000004000000030 ]] ||
  fail "PNG size: $(od -An -tx1 -j16 -N8 "$WORK/scene.png")"

# As a PPM: the top-left corner is sky (the white background), the bottom
# centre is the ground, and the shading gives many colours.
expect_render "built-in scene, PPM" --size 80x60 -o "$WORK/scene.ppm"
checks=$((checks + 1))
[[ $(head -2 "$WORK/scene.ppm" | tr '\n' ' ') == "P6 80 60 " ]] || fail "PPM header"
checks=$((checks + 1))
[[ $(ppm_pixel "$WORK/scene.ppm" 80 0 0) == ffffff ]] ||
  fail "top-left is not the background: $(ppm_pixel "$WORK/scene.ppm" 80 0 0)"
checks=$((checks + 1))
[[ $(ppm_pixel "$WORK/scene.ppm" 80 40 58) != ffffff ]] || fail "bottom centre is background"
checks=$((checks + 1))
n=$(distinct_colours "$WORK/scene.ppm")
[[ $n -gt 50 ]] || fail "built-in scene has only $n colours"
expect_render "background option" --size 80x60 --background 0,0,0 -o "$WORK/black.ppm"
checks=$((checks + 1))
[[ $(ppm_pixel "$WORK/black.ppm" 80 0 0) == 000000 ]] || fail "--background 0,0,0"

# Determinism: the same command twice writes the same bytes.
expect_render "again" --size 80x60 -o "$WORK/scene2.ppm"
checks=$((checks + 1))
cmp -s "$WORK/scene.ppm" "$WORK/scene2.ppm" || fail "two runs differ"

# --stats: one line of counts; all 2374 faces of the built-in scene go in.
checks=$((checks + 1))
run '' render --size 80x60 --stats -o "$WORK/s.png"
[[ $rc -eq 0 && $(wc -l <"$WORK/out") -eq 1 &&
  $(cat "$WORK/out") =~ ^polygons=2374\ clipped_away=[0-9]+\ culled=[1-9][0-9]*\ degenerate=[0-9]+\ triangles=[1-9][0-9]*$ ]] ||
  fail "--stats: rc $rc, stdout '$(cat "$WORK/out")'"

# Flat and Gouraud shading differ; so do other lights.
expect_render "flat" --size 80x60 --shading flat -o "$WORK/flat.ppm"
checks=$((checks + 1))
! cmp -s "$WORK/scene.ppm" "$WORK/flat.ppm" || fail "flat == gouraud"
expect_render "light" --size 80x60 --light 0,1,0 --ambient 0.1 --diffuse 0.5 -o "$WORK/light.ppm"
checks=$((checks + 1))
! cmp -s "$WORK/scene.ppm" "$WORK/light.ppm" || fail "--light changes nothing"

# An OBJ cube (quads, no normals). The default camera looks at it along
# (3, 2, 4): back-face culling removes exactly the three faces turned away.
cat >"$WORK/cube.obj" <<'EOF'
# a unit cube, faces counter-clockwise from outside
o cube
v 0 0 0
v 1 0 0
v 1 1 0
v 0 1 0
v 0 0 1
v 1 0 1
v 1 1 1
v 0 1 1
f 1 4 3 2
f 5 6 7 8
f 1 2 6 5
f 4 8 7 3
f 1 5 8 4
f 2 3 7 6
EOF
expect_ok "cube: stats" '' "polygons=6 clipped_away=0 culled=3 degenerate=0 triangles=6" \
  render "$WORK/cube.obj" --size 64x64 --shading flat --stats -o "$WORK/cube.ppm"
checks=$((checks + 1))
n=$(distinct_colours "$WORK/cube.ppm")
[[ $n -eq 4 ]] || fail "flat cube: $n colours, expected 3 faces and the background"
checks=$((checks + 1))
[[ $(ppm_pixel "$WORK/cube.ppm" 64 32 32) != ffffff ]] || fail "the cube is not in the centre"
expect_ok "cube, no culling" '' "polygons=6 clipped_away=0 culled=0 degenerate=0 triangles=12" \
  render "$WORK/cube.obj" --size 64x64 --shading flat --cull none --stats -o "$WORK/none.ppm"
checks=$((checks + 1))
cmp -s "$WORK/cube.ppm" "$WORK/none.ppm" || fail "the z-buffer does not hide the back faces"
expect_render "cube, front culling" "$WORK/cube.obj" --size 64x64 --shading flat --cull front \
  -o "$WORK/front.ppm"
checks=$((checks + 1))
! cmp -s "$WORK/cube.ppm" "$WORK/front.ppm" || fail "--cull front == --cull back"
checks=$((checks + 1))
n=$(distinct_colours "$WORK/front.ppm")
[[ $n -eq 2 ]] || fail "inside of the cube: $n colours, expected 2 (ambient only, background)"

# The painter's algorithm paints the same picture of a convex object. (The
# two triangles of a snapped quad are not exactly coplanar, so the sort may
# split a few.)
checks=$((checks + 1))
run '' render "$WORK/cube.obj" --size 64x64 --shading flat --cull none --hsr painter --stats \
  -o "$WORK/painter.ppm"
[[ $rc -eq 0 && $(cat "$WORK/out") =~ ^polygons=6\ clipped_away=0\ culled=0\ degenerate=0\ triangles=12\ pieces=1[2-9]\ swaps=[0-9]+\ splits=[0-9]+\ cycles=[0-9]+\ comparisons=[0-9]+$ ]] ||
  fail "painter --stats: rc $rc, stdout '$(cat "$WORK/out")', stderr '$(cat "$WORK/err")'"
checks=$((checks + 1))
cmp -s "$WORK/cube.ppm" "$WORK/painter.ppm" || fail "painter differs from the z-buffer on a cube"
expect_render "built-in scene, painter" --size 80x60 --hsr painter -o "$WORK/painter_scene.ppm"

# Fixed-point depth buffers.
for d in fixed24 fixed32 float; do
  expect_render "cube, --depth $d" "$WORK/cube.obj" --size 64x64 --shading flat --cull none \
    --depth $d -o "$WORK/depth_$d.ppm"
  checks=$((checks + 1))
  cmp -s "$WORK/cube.ppm" "$WORK/depth_$d.ppm" || fail "--depth $d differs on a cube"
done
expect_render "built-in scene, fixed24" --size 80x60 --depth fixed24 -o "$WORK/fixed24.png"

# Every OBJ form, from stdin, with a camera, fov and clip planes of its own.
checks=$((checks + 1))
rc=0
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1 1\nvt 0 0\nvn 0 0 1\nvn 1 1 1\nf 1/1/1 2/1/1 3/1/1\nf -4//-1 -1//-1 -3//-1\nf 1/1 3/1 4/1\nf 2 4 3\n' |
  "$CLIPKIT" render - --size 32x32 --camera 2,2,2,0,0,0,0,1,0 --fov 60 --near 1 --far 10 \
    --stats -o "$WORK/tet.ppm" >"$WORK/out" 2>"$WORK/err" || rc=$?
[[ $rc -eq 0 && $(cat "$WORK/out") == polygons=4\ * ]] ||
  fail "OBJ from stdin: rc $rc, stdout '$(cat "$WORK/out")', stderr '$(cat "$WORK/err")'"
checks=$((checks + 1))
[[ $(distinct_colours "$WORK/tet.ppm") -ge 3 ]] || fail "the tetrahedron is not drawn"

# Output formats by extension.
for ext in pgm pbm; do
  expect_render "format $ext" "$WORK/cube.obj" --size 16x16 -o "$WORK/cube.$ext"
  checks=$((checks + 1))
  [[ $(head -c 2 "$WORK/cube.$ext") == P$([[ $ext == pgm ]] && echo 5 || echo 4) ]] ||
    fail "$ext magic"
done

# Errors: exit status 2, one line on stderr, nothing written.
printf 'v 0 0 0\nv 1 0 0\nf 1 2 9\n' >"$WORK/bad.obj"
printf 'v 0 0 0\n' >"$WORK/empty.obj"
expect_render_error "missing -o" "clipkit: error: render: -o OUT" --size 8x8
expect_render_error "bad format" "clipkit: error: -o" -o "$WORK/err.jpg"
expect_render_error "bad size" "clipkit: error: --size" --size 0x8 -o "$WORK/err.png"
expect_render_error "size without x" "clipkit: error: --size: expected WxH" --size 64 \
  -o "$WORK/err.png"
expect_render_error "camera count" \
  "clipkit: error: --camera: expected 9 comma-separated numbers (eye x,y,z, target x,y,z, up x,y,z), got 6" \
  --camera 1,2,3,0,0,0 -o "$WORK/err.png"
expect_render_error "camera number" "clipkit: error: --camera: number 2" --camera 1,x,3,0,0,0,0,1,0 \
  -o "$WORK/err.png"
expect_render_error "camera eye == target" "clipkit: error: --camera: look_at" \
  --camera 1,1,1,1,1,1,0,1,0 -o "$WORK/err.png"
expect_render_error "unknown cull" "clipkit: error: --cull: unknown value 'sides' (back, front, none)" \
  --cull sides -o "$WORK/err.png"
expect_render_error "unknown hsr" "clipkit: error: --hsr: unknown value 'abuffer'" --hsr abuffer \
  -o "$WORK/err.png"
expect_render_error "unknown depth" "clipkit: error: --depth: unknown value 'fixed16'" \
  --depth fixed16 -o "$WORK/err.png"
expect_render_error "unknown shading" "clipkit: error: --shading" --shading phong -o "$WORK/err.png"
expect_render_error "fov" "clipkit: error: --fov" --fov 180 -o "$WORK/err.png"
expect_render_error "near >= far" "clipkit: error: --far: must be greater than --near" --near 2 \
  --far 1 -o "$WORK/err.png"
expect_render_error "zero light" "clipkit: error: --light" --light 0,0,0 -o "$WORK/err.png"
expect_render_error "colour range" "clipkit: error: --color" --color 1,2,0 -o "$WORK/err.png"
expect_render_error "unknown option" "clipkit: error: render: unknown option '--zbuffer'" \
  --zbuffer -o "$WORK/err.png"
expect_render_error "missing file" "clipkit: error: $WORK/missing.obj: cannot open" \
  "$WORK/missing.obj" -o "$WORK/err.png"
expect_render_error "malformed OBJ names the line" \
  "clipkit: error: $WORK/bad.obj:3: column 7: vertex index 9 is out of range (2 vertices)" \
  "$WORK/bad.obj" -o "$WORK/err.ppm"
expect_render_error "no faces" "clipkit: error: $WORK/empty.obj: no faces to render" \
  "$WORK/empty.obj" -o "$WORK/err.png"
expect_render_error "two scenes" "clipkit: error: render: expected at most one scene file" \
  "$WORK/cube.obj" "$WORK/cube.obj" -o "$WORK/err.png"
expect_render_error "unwritable output" "clipkit: error: $WORK/no/such/dir/x.png" \
  -o "$WORK/no/such/dir/x.png"

# --help, and the verb in the tool's help.
checks=$((checks + 1))
run '' render --help
[[ $rc -eq 0 && $(head -1 "$WORK/out") == "usage: clipkit render"* ]] || fail "render --help"
for opt in --size --camera --fov --cull --hsr --depth --shading --light --stats; do
  checks=$((checks + 1))
  grep -q -- "$opt" "$WORK/out" || fail "render --help does not mention $opt"
done
checks=$((checks + 1))
run '' --help
grep -q '^  render ' "$WORK/out" || fail "clipkit --help does not list render"

# --jobs: the z-buffer image on 1, 2, 3 and every thread is the same image
# (bands of rows; the built-in scene has about 2,000 triangles).
for j in 1 2 3 0; do
  expect_render "--jobs $j" --size 200x150 --jobs $j -o "$WORK/jobs$j.ppm"
done
for j in 2 3 0; do
  checks=$((checks + 1))
  cmp -s "$WORK/jobs1.ppm" "$WORK/jobs$j.ppm" || fail "--jobs $j differs from --jobs 1"
done
expect_render_error "--jobs out of range" "clipkit: error: --jobs" --jobs 999 -o "$WORK/err.ppm"

finish
