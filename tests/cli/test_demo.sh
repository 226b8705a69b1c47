#!/usr/bin/env bash
# clipkit demo writes a self-contained report and agrees with the oracle.
source "$(dirname "$0")/common.sh"

out="$WORK/x/nested"
checks=$((checks + 1))
rc=0
"$CLIPKIT" demo --out "$out" --cases 300 >"$WORK/out" 2>"$WORK/err" || rc=$?
if [[ $rc -ne 0 ]]; then
  fail "demo exit status $rc: $(cat "$WORK/err")"
elif [[ ! -s "$out/index.html" ]]; then
  fail "demo did not write $out/index.html"
else
  grep -q '<svg' "$out/index.html" || fail "index.html has no <svg"
  grep -q 'Line clipping' "$out/index.html" || fail "index.html has no 'Line clipping' chapter"
  grep -q 'agreement' "$out/index.html" || fail "index.html has no agreement table"
  if grep -Eq '<(link|script|img)[ >]|(src|href)="(https?:)?//' "$out/index.html"; then
    fail "index.html references external resources"
  fi
  [[ $(wc -l <"$WORK/out") -eq 1 ]] || fail "demo summary is not one line: $(cat "$WORK/out")"
  grep -q "^wrote $out/index.html: .* 300 cases .* 0 mismatches$" "$WORK/out" ||
    fail "unexpected summary: $(cat "$WORK/out")"
  [[ ! -e "$out/index.html.tmp" ]] || fail "temporary file left behind"
  for i in 0 1 2; do
    [[ -s "$out/bitmap-$i.png" ]] || fail "demo did not write $out/bitmap-$i.png"
  done
  grep -q 'Polygon clipping' "$out/index.html" || fail "index.html has no 'Polygon clipping' chapter"
  grep -q 'Tessellation' "$out/index.html" || fail "index.html has no 'Tessellation' chapter"
  grep -q 'Boolean operations' "$out/index.html" || fail "index.html has no 'Boolean operations' chapter"
  grep -q 'id="bool-shadow"' "$out/index.html" || fail "index.html has no shadow example"
  grep -q '^wrote .*: 7 chapters, ' "$WORK/out" || fail "expected 7 chapters: $(cat "$WORK/out")"
  grep -q "hidden-surface removal" "$out/index.html" || fail "index.html has no pipeline chapter"
  for f in pipeline-cube pipeline-zbuffer pipeline-painter pipeline-cyclic-painter; do
    [[ -s "$out/$f.png" ]] || fail "demo did not write $out/$f.png"
  done
fi

# Deterministic: the same seed writes the same page.
checks=$((checks + 1))
"$CLIPKIT" demo --out "$WORK/y" --cases 300 >/dev/null 2>&1 || true
cmp -s "$out/index.html" "$WORK/y/index.html" || fail "two runs with the same seed differ"

# --frac-bits picks the fixed kernel's grid; out of range is a usage error.
checks=$((checks + 1))
rc=0
"$CLIPKIT" demo --out "$WORK/z" --cases 200 --frac-bits 0 >"$WORK/out" 2>"$WORK/err" || rc=$?
[[ $rc -eq 0 ]] || fail "demo --frac-bits 0 exit status $rc: $(cat "$WORK/err")"
grep -q 'F = 0' "$WORK/z/index.html" || fail "index.html does not mention the fixed grid F = 0"
checks=$((checks + 1))
rc=0
"$CLIPKIT" demo --out "$WORK/w" --frac-bits 25 >"$WORK/out" 2>"$WORK/err" || rc=$?
[[ $rc -eq 2 ]] || fail "demo --frac-bits 25: exit status $rc, expected 2"
grep -q '^clipkit: error: --frac-bits:' "$WORK/err" || fail "unexpected stderr: $(cat "$WORK/err")"
[[ ! -s "$WORK/out" ]] || fail "stdout not empty on error"
finish
