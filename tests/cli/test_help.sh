#!/usr/bin/env bash
# --help on the tool and on every verb: usage text on stdout, exit status 0.
source "$(dirname "$0")/common.sh"

check_help() {
  local name=$1
  shift
  checks=$((checks + 1))
  run '' "$@"
  if [[ $rc -ne 0 ]]; then
    fail "$name: exit status $rc"
  elif ! head -n 1 "$WORK/out" | grep -q '^usage: clipkit'; then
    fail "$name: stdout does not start with 'usage: clipkit': $(head -n 1 "$WORK/out")"
  elif [[ -s "$WORK/err" ]]; then
    fail "$name: stderr not empty"
  fi
}
check_help "clipkit --help" --help
check_help "clipkit -h" -h
check_help "clip --help" clip --help
check_help "clip -h with other options" clip --window 0,0,1,1 -h
check_help "clip-homogeneous --help" clip-homogeneous --help
check_help "raster --help" raster --help
check_help "raster -h with other options" raster --size 8x8 -h
check_help "render --help" render --help
check_help "render -h with other options" render --size 8x8 -h
check_help "demo --help" demo --help
expect_ok "--version" '' "clipkit $("$CLIPKIT" --version | cut -d' ' -f2)" --version
finish
