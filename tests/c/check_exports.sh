#!/usr/bin/env bash
# libclipkit.so exports the C API and nothing else, under its SONAME.
set -euo pipefail
lib=$1
soname=$(readelf -d "$lib" | sed -n 's/.*Library soname: \[\(.*\)\]/\1/p')
[[ $soname == libclipkit.so.0 ]] || { echo "SONAME is '$soname', expected libclipkit.so.0"; exit 1; }
other=$(nm -D --defined-only "$lib" | awk '{print $3}' | grep -v -e '^ck_' -e '^CLIPKIT_C_0$' || true)
[[ -z $other ]] || { echo "exported beyond the C API:"; echo "$other" | head -20; exit 1; }
n=$(nm -D --defined-only "$lib" | awk '{print $3}' | grep -c '^ck_')
[[ $n -eq 9 ]] || { echo "$n ck_ functions exported, expected 9"; exit 1; }
echo "check_exports: $soname exports the 9 ck_ functions only"
