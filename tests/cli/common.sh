# Helpers for the clipkit command-line contract tests. Each test script is run
# by ctest as `bash test_X.sh path/to/clipkit` and sources this file.
#
#   expect_ok NAME INPUT EXPECTED ARGS...   stdin INPUT; exit 0; stdout == EXPECTED
#   expect_error NAME INPUT PREFIX ARGS...  stdin INPUT; exit 2; stdout empty;
#                                           stderr is one line starting with PREFIX
#   finish                                  exit 1 if any check failed
set -euo pipefail

CLIPKIT=${1:?usage: $0 path/to/clipkit}
[[ -x "$CLIPKIT" ]] || { echo "not executable: $CLIPKIT" >&2; exit 1; }
WORK=$(mktemp -d "${TMPDIR:-/tmp}/clipkit-cli.XXXXXX")
trap 'rm -rf "$WORK"' EXIT
failures=0
checks=0

fail() {
  echo "FAIL: $1" >&2
  failures=$((failures + 1))
}

# Runs "$CLIPKIT" "$@" with stdin from $1; sets rc, leaves $WORK/out, $WORK/err.
run() {
  local input=$1
  shift
  rc=0
  printf '%s' "$input" | "$CLIPKIT" "$@" >"$WORK/out" 2>"$WORK/err" || rc=$?
}

expect_ok() {
  local name=$1 input=$2 expected=$3
  shift 3
  checks=$((checks + 1))
  run "$input" "$@"
  if [[ -z $expected ]]; then
    : >"$WORK/expected"
  else
    printf '%s\n' "$expected" >"$WORK/expected"
  fi
  if [[ $rc -ne 0 ]]; then
    fail "$name: exit status $rc (expected 0); stderr: $(cat "$WORK/err")"
  elif ! diff -u "$WORK/expected" "$WORK/out" >"$WORK/diff"; then
    fail "$name: unexpected stdout"
    sed 's/^/    /' "$WORK/diff" >&2
  fi
}

expect_error() {
  local name=$1 input=$2 prefix=$3
  shift 3
  checks=$((checks + 1))
  run "$input" "$@"
  if [[ $rc -ne 2 ]]; then
    fail "$name: exit status $rc (expected 2); stderr: $(cat "$WORK/err")"
  elif [[ -s "$WORK/out" ]]; then
    fail "$name: stdout not empty: $(head -c 200 "$WORK/out")"
  elif [[ $(wc -l <"$WORK/err") -ne 1 ]]; then
    fail "$name: expected one line on stderr, got: $(cat "$WORK/err")"
  elif [[ $(cat "$WORK/err") != "$prefix"* ]]; then
    fail "$name: stderr does not start with '$prefix': $(cat "$WORK/err")"
  fi
}

finish() {
  if [[ $failures -ne 0 ]]; then
    echo "$failures of $checks checks failed" >&2
    exit 1
  fi
  echo "all $checks checks passed"
}
