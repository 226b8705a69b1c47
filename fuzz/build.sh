#!/usr/bin/env bash
# Builds clipkit's libFuzzer harnesses the OSS-Fuzz way, without CMake:
#   $CXX, $CXXFLAGS      compiler and flags for every translation unit
#   $LIB_FUZZING_ENGINE  link flags of the fuzzing engine
#   $OUT                 where the harnesses, seed corpora and dictionaries go
# Defaults (for a local build): clang++-14, ASan + UBSan + libFuzzer, build/fuzz-out.
# Run from the repository root: bash fuzz/build.sh
set -euo pipefail

cd "$(dirname "${BASH_SOURCE[0]}")/.."
SRC=$PWD
: "${CXX:=clang++-14}"
: "${CXXFLAGS:=-O1 -g -fsanitize=address,undefined -fsanitize=fuzzer-no-link}"
: "${LIB_FUZZING_ENGINE:=-fsanitize=fuzzer}"
: "${OUT:=build/fuzz-out}"
mkdir -p "$OUT"
OUT=$(cd "$OUT" && pwd)
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT

read -r -a cxxflags <<<"$CXXFLAGS"
read -r -a engine <<<"$LIB_FUZZING_ENGINE"
read -r -a gmp_flags <<<"$(pkg-config --cflags gmpxx gmp)"
read -r -a gmp_libs <<<"$(pkg-config --libs gmpxx gmp)"
common=(-std=c++20 "${cxxflags[@]}" "${gmp_flags[@]}" -I"$SRC/include" -I"$SRC/oracle/include")

compile() {  # compile <source> <object>
  echo "build.sh: $CXX ${1#"$SRC"/}"
  "$CXX" "${common[@]}" -c "$1" -o "$2"
}

# The library and the oracle. Of the io module only the WKT reader is needed
# (fuzz_wkt, fuzz_batch); image.cpp would need libpng.
objects=()
for src in src/core/*.cpp src/clip/*.cpp src/tess/*.cpp src/raster/*.cpp src/io/wkt.cpp \
  oracle/src/*.cpp; do
  obj="$WORK/$(echo "$src" | tr '/' '_').o"
  compile "$SRC/$src" "$obj"
  objects+=("$obj")
done

# One binary per harness, with its seed corpus and dictionary.
for harness in fuzz/*.cpp; do
  name=$(basename "$harness" .cpp)
  compile "$SRC/$harness" "$WORK/$name.o"
  "$CXX" "${cxxflags[@]}" "$WORK/$name.o" "${objects[@]}" "${engine[@]}" "${gmp_libs[@]}" \
    -o "$OUT/$name"
  echo "build.sh: built $OUT/$name"
  if [ -d "fuzz/corpus/$name" ]; then
    if command -v zip >/dev/null 2>&1; then
      rm -f "$OUT/${name}_seed_corpus.zip"
      (cd "fuzz/corpus/$name" && zip -q -j "$OUT/${name}_seed_corpus.zip" ./*)
    else
      rm -rf "$OUT/${name}_seed_corpus"
      cp -r "fuzz/corpus/$name" "$OUT/${name}_seed_corpus"
    fi
  fi
  if [ -f "fuzz/$name.dict" ]; then cp "fuzz/$name.dict" "$OUT/$name.dict"; fi
done
echo "build.sh: done; harnesses in $OUT"
