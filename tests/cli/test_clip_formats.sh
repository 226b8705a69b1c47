#!/usr/bin/env bash
# Number formats: p/q tokens in and out, --decimal, fixed-point rounding,
# float shortest round trip, comments and blank lines, input from a file.
source "$(dirname "$0")/common.sh"

expect_ok "brief example" 'LINESTRING(-1 0.5, 2 0.5)' 'LINESTRING(0 1/2, 1 1/2)' \
  clip --window 0,0,1,1 --kernel exact
expect_ok "p/q in and out" 'LINESTRING(-1 1/3, 2 1/3)' 'LINESTRING(0 1/3, 1 1/3)' \
  clip --window 0,0,1,1 --kernel exact
expect_ok "exact cut at a p/q point" 'LINESTRING(0 0, 3 1)' 'LINESTRING(0 0, 1 1/3)' \
  clip --window 0,0,1,1 --kernel exact
expect_ok "exponents and signs" 'LINESTRING(-1e1 +2.5E-1, 1e+1 25e-2)' 'LINESTRING(0 1/4, 1 1/4)' \
  clip --window 0,0,1,1 --kernel exact
expect_ok "exact --decimal" 'LINESTRING(-1 0.5, 2 0.5)
LINESTRING(0 0, 3 1)' 'LINESTRING(0 0.5, 1 0.5)
LINESTRING(0 0, 1 0.3333333333333333)' clip --window 0,0,1,1 --kernel exact --decimal
expect_ok "float shortest round trip" 'LINESTRING(-1 1/3, 2 1/3)
LINESTRING(-1 0.1, 2 0.1)' 'LINESTRING(0 0.3333333333333333, 1 0.3333333333333333)
LINESTRING(0 0.1, 1 0.1)' clip --window 0,0,1,1 --kernel float
expect_ok "float --decimal changes nothing" 'LINESTRING(-1 0.5, 2 0.5)' 'LINESTRING(0 0.5, 1 0.5)' \
  clip --window 0,0,1,1 --kernel float --decimal

# Fixed: inputs and constructions go to the nearest grid point, ties to even.
expect_ok "fixed input rounding F=0" 'LINESTRING(0.5 1.5, 2.5 -1.5)' 'LINESTRING(0 2, 2 -2)' \
  clip --window -10,-10,10,10 --kernel fixed --frac-bits 0
expect_ok "fixed construction rounding F=0" 'LINESTRING(0 0, 3 1)
LINESTRING(0 0, 4 1)
LINESTRING(0 1, 4 2)' 'LINESTRING(0 0, 2 1)
LINESTRING(0 0, 2 0)
LINESTRING(0 1, 2 2)' clip --window 0,0,2,2 --kernel fixed --frac-bits 0
expect_ok "fixed default F=8" 'LINESTRING(-1 1/3, 2 1/3)' 'LINESTRING(0 85/256, 1 85/256)' \
  clip --window 0,0,1,1 --kernel fixed
expect_ok "fixed --decimal is exact" 'LINESTRING(-1 1/3, 2 1/3)' 'LINESTRING(0 0.33203125, 1 0.33203125)' \
  clip --window 0,0,1,1 --kernel fixed --decimal
expect_ok "fixed F=24" 'LINESTRING(-1 1/3, 2 1/3)' 'LINESTRING(0 5592405/16777216, 1 5592405/16777216)' \
  clip --window 0,0,1,1 --kernel fixed --frac-bits 24
expect_ok "--opt=value form" 'LINESTRING(-1 1/3, 2 1/3)' 'LINESTRING(0 85/256, 1 85/256)' \
  clip --window=0,0,1,1 --kernel=fixed --frac-bits=8

# Comments and blank lines produce no output; CRLF line ends are accepted.
expect_ok "comments and blanks" '# a comment

   # indented comment
LINESTRING(-1 0.5, 2 0.5)
	
LINESTRING(2 2, 3 3)' 'LINESTRING(0 1/2, 1 1/2)
LINESTRING EMPTY' clip --window 0,0,1,1 --kernel exact
expect_ok "CRLF" $'LINESTRING(-1 0.5, 2 0.5)\r\nLINESTRING(2 2, 3 3)\r\n' 'LINESTRING(0 1/2, 1 1/2)
LINESTRING EMPTY' clip --window 0,0,1,1 --kernel exact
expect_ok "keywords are case-insensitive" 'linestring ( -1 0.5 , 2 0.5 )' 'LINESTRING(0 1/2, 1 1/2)' \
  clip --window 0,0,1,1 --kernel exact
expect_ok "empty input" '' '' clip --window 0,0,1,1

# A file argument, and '-' for stdin.
printf 'LINESTRING(-1 0.5, 2 0.5)\n' >"$WORK/in.wkt"
expect_ok "file argument" '' 'LINESTRING(0 1/2, 1 1/2)' clip --window 0,0,1,1 --kernel exact "$WORK/in.wkt"
expect_ok "dash is stdin" 'LINESTRING(-1 0.5, 2 0.5)' 'LINESTRING(0 1/2, 1 1/2)' \
  clip --window 0,0,1,1 --kernel exact -
finish
