#!/usr/bin/env bash
# Builds clipkit's libFuzzer harnesses the OSS-Fuzz way (the base-builder's
# conventions), without CMake:
#   $CC, $CXX            compilers (default clang-14, clang++-14)
#   $CFLAGS, $CXXFLAGS   flags for every C / C++ translation unit (default:
#                        -O1 -g, ASan + UBSan with UBSan fatal, fuzzer-no-link)
#   $LIB_FUZZING_ENGINE  link flags of the fuzzing engine (default -fsanitize=fuzzer)
#   $SANITIZER           what OSS-Fuzz builds for (address, undefined, memory);
#                        informational except for `memory`, see GMP below
#   $OUT                 where the harnesses, seed corpora and dictionaries go
#                        (default build/fuzz-out)
#   $WORK                scratch directory for objects (default: a temporary one)
#   $JOBS                parallel compilations (default: nproc)
#   $CLIPKIT_CCACHE      compile through ccache when it is installed (default
#                        1; 0 turns it off). Links are not cached.
# The harnesses are self-contained: GMP is linked statically, so they run on
# a machine without libgmp (OSS-Fuzz's base-runner).
#
# GMP. ASan and UBSan need no instrumented GMP: ASan intercepts malloc and
# checks clipkit's code and the oracle's, where every GMP value is created
# and used; UBSan checks only what it compiles. So by default Debian's static
# libgmp.a / libgmpxx.a (package libgmp-dev) are linked. MemorySanitizer does
# need an instrumented GMP (it reports every uninstrumented write as
# uninitialized): with SANITIZER=memory, or CLIPKIT_GMP_FROM_SOURCE=1, GMP is
# built from Debian's source package (`apt-get source gmp`, through a
# temporary deb-src list, into $WORK/gmp) with $CC/$CXX and the same flags,
# --disable-assembly (sanitizers cannot see into hand-written assembly; needs
# m4), and linked instead; CLIPKIT_GMP_SOURCE=DIR uses an unpacked GMP source tree.
# (MSan also needs an MSan-built C++ standard library, which OSS-Fuzz's
# base-builder has and Debian does not.)
#
# Run from anywhere: bash fuzz/build.sh
set -euo pipefail

cd "$(dirname "${BASH_SOURCE[0]}")/.."
SRC=$PWD
: "${CC:=clang-14}"
: "${CXX:=clang++-14}"
default_flags="-O1 -g -fno-omit-frame-pointer -fsanitize=address,undefined"
default_flags+=" -fno-sanitize-recover=undefined -fsanitize=fuzzer-no-link"
: "${CFLAGS:=$default_flags}"
: "${CXXFLAGS:=$default_flags}"
: "${LIB_FUZZING_ENGINE:=-fsanitize=fuzzer}"
: "${SANITIZER:=address}"
: "${OUT:=build/fuzz-out}"
: "${JOBS:=$(nproc)}"
mkdir -p "$OUT"
OUT=$(cd "$OUT" && pwd)
if [ -n "${WORK:-}" ]; then
  mkdir -p "$WORK"
  WORK=$(cd "$WORK" && pwd)
else
  WORK=$(mktemp -d)
  trap 'rm -rf "$WORK"' EXIT
fi

launcher=()
if [ "${CLIPKIT_CCACHE:-1}" = 1 ] && command -v ccache >/dev/null; then
  launcher=(ccache)
  # Paths below the source tree hash as relative ones, so another clone of
  # the repository (CI's clean clone) hits the same cache entries.
  : "${CCACHE_BASEDIR:=$SRC}"
  : "${CCACHE_NOHASHDIR:=1}"
  export CCACHE_BASEDIR CCACHE_NOHASHDIR
fi

read -r -a cflags <<<"$CFLAGS"
read -r -a cxxflags <<<"$CXXFLAGS"
read -r -a engine <<<"$LIB_FUZZING_ENGINE"

# ---- GMP ----
build_gmp() {  # build_gmp <source dir>: an instrumented static GMP in $WORK/gmp
  local src=$1 prefix=$WORK/gmp
  if [ -f "$prefix/lib/libgmp.a" ]; then return; fi
  if ! command -v m4 >/dev/null; then
    echo "build.sh: building GMP needs m4 (apt-get install m4)" >&2
    exit 1
  fi
  echo "build.sh: building GMP from $src with $CC"
  local build=$WORK/gmp-build
  rm -rf "$build"
  mkdir -p "$build"
  (cd "$build" && "$src/configure" --prefix="$prefix" --enable-cxx --disable-shared \
    --enable-static --disable-assembly CC="$CC" CXX="$CXX" CFLAGS="$CFLAGS" \
    CXXFLAGS="$CXXFLAGS" >configure.log 2>&1 && make -j"$JOBS" >make.log 2>&1 &&
    make install >install.log 2>&1) || {
    echo "build.sh: GMP build failed; logs in $build" >&2
    exit 1
  }
}
gmp_source() {  # Debian's GMP source package, unpacked in $WORK, printed
  local dir=$WORK/gmp-src
  if [ ! -d "$dir" ]; then
    local list=$WORK/deb-src.list
    local codename
    codename=$(. /etc/os-release && echo "$VERSION_CODENAME")
    echo "deb-src http://deb.debian.org/debian $codename main" >"$list"
    # Its own source list, package lists and cache: the system's apt state
    # is not touched.
    mkdir -p "$WORK/apt/lists/partial" "$WORK/apt/cache/archives/partial"
    local apt=(apt-get -q -o Dir::Etc::sourcelist="$list" -o Dir::Etc::sourceparts=-
      -o Dir::State::Lists="$WORK/apt/lists" -o Dir::Cache="$WORK/apt/cache")
    (cd "$WORK" && "${apt[@]}" update >/dev/null &&
      "${apt[@]}" source --download-only gmp >/dev/null 2>&1) || {
      echo "build.sh: apt-get source gmp failed (deb-src for $codename reachable?)" >&2
      exit 1
    }
    mkdir -p "$dir"
    tar -xf "$WORK"/gmp_*.orig.tar.* -C "$dir" --strip-components=1
    # Debian's +dfsg tarball drops the manual (doc/), which configure still
    # lists: an empty doc/Makefile.in stands in for it.
    if [ ! -f "$dir/doc/Makefile.in" ]; then
      mkdir -p "$dir/doc"
      printf 'all install install-data install-exec check clean distclean uninstall:\n\t@:\n' \
        >"$dir/doc/Makefile.in"
    fi
  fi
  echo "$dir"
}
if [ -n "${CLIPKIT_GMP_SOURCE:-}" ]; then
  build_gmp "$(cd "$CLIPKIT_GMP_SOURCE" && pwd)"
elif [ "$SANITIZER" = memory ] || [ "${CLIPKIT_GMP_FROM_SOURCE:-0}" = 1 ]; then
  build_gmp "$(gmp_source)"
fi
if [ -f "$WORK/gmp/lib/libgmp.a" ]; then
  gmp_cflags=(-isystem "$WORK/gmp/include")
  gmp_libs=("$WORK/gmp/lib/libgmpxx.a" "$WORK/gmp/lib/libgmp.a")
else
  read -r -a gmp_cflags <<<"$(pkg-config --cflags gmpxx gmp)"
  libdir=$(pkg-config --variable=libdir gmp)
  if [ -f "$libdir/libgmp.a" ] && [ -f "$libdir/libgmpxx.a" ]; then
    gmp_libs=("$libdir/libgmpxx.a" "$libdir/libgmp.a")
  else
    echo "build.sh: no static GMP in $libdir; linking the shared one" >&2
    read -r -a gmp_libs <<<"$(pkg-config --libs gmpxx gmp)"
  fi
fi
# MPFR (CGAL's interval conversion of mpq_class, in the oracle), static when
# Debian's libmpfr.a is there; it calls GMP, so it comes first.
mpfr_a=$(pkg-config --variable=libdir gmp)/libmpfr.a
if [ -f "$mpfr_a" ]; then gmp_libs=("$mpfr_a" "${gmp_libs[@]}"); else gmp_libs=(-lmpfr "${gmp_libs[@]}"); fi

# CGAL_USE_GMPXX: CGAL's exact number type is GMP's mpq_class, as the CMake
# target CGAL::CGAL sets it (the oracle converts from it).
common=(-std=c++20 "${cxxflags[@]}" "${gmp_cflags[@]}" -DCGAL_USE_GMPXX=1 -DBOOST_ALL_NO_LIB
  -I"$SRC/include" -I"$SRC/oracle/include")

# compile <source> <object> [extra flags...], in the background, at most $JOBS
# at once; a failure leaves $WORK/failed behind.
rm -f "$WORK/failed"
throttle() { while [ "$(jobs -rp | wc -l)" -ge "$JOBS" ]; do wait -n || true; done; }
compile() {
  local src=$1 obj=$2
  shift 2
  throttle
  echo "build.sh: $CXX ${src#"$SRC"/}"
  ("${launcher[@]}" "$CXX" "${common[@]}" "$@" -c "$src" -o "$obj" || touch "$WORK/failed") &
}
wait_all() {
  wait
  if [ -e "$WORK/failed" ]; then
    echo "build.sh: a compilation or link failed (messages above)" >&2
    exit 1
  fi
}

# The library and the oracle. Of the io module only the WKT reader is needed
# (fuzz_wkt, fuzz_batch); image.cpp would need libpng.
objects=()
for src in src/core/*.cpp src/clip/*.cpp src/tess/*.cpp src/raster/*.cpp src/io/wkt.cpp \
  oracle/src/*.cpp; do
  obj="$WORK/$(echo "$src" | tr '/' '_').o"
  extra=()
  # CGAL's arrangement handles downcast to a derived class with no members,
  # which UBSan's vptr check flags inside CGAL (as oracle/CMakeLists.txt).
  case "$src" in
    oracle/src/polygon_oracle.cpp | oracle/src/raster_oracle.cpp | oracle/src/boolean_oracle.cpp)
      extra=(-fno-sanitize=vptr) ;;
  esac
  compile "$SRC/$src" "$obj" "${extra[@]}"
  objects+=("$obj")
done
harnesses=()
for harness in fuzz/*.cpp; do
  name=$(basename "$harness" .cpp)
  compile "$SRC/$harness" "$WORK/$name.o"
  harnesses+=("$name")
done
wait_all

# One binary per harness, with its seed corpus and dictionary.
for name in "${harnesses[@]}"; do
  throttle
  ("$CXX" "${cxxflags[@]}" "$WORK/$name.o" "${objects[@]}" "${engine[@]}" "${gmp_libs[@]}" \
    -o "$OUT/$name" && echo "build.sh: built $OUT/$name" || touch "$WORK/failed") &
done
wait_all
for name in "${harnesses[@]}"; do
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
echo "build.sh: done; ${#harnesses[@]} harnesses in $OUT"
