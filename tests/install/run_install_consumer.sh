#!/usr/bin/env bash
# Driver for the install_consumer test (see CMakeLists.txt beside it).
#
# Usage: run_install_consumer.sh BUILD_DIR SOURCE_DIR C_COMPILER
#   BUILD_DIR   the configured and built mygl tree to install
#   SOURCE_DIR  this folder (tests/install), which holds consumer/
#   C_COMPILER  the compiler the mygl tree was built with
# Environment:
#   MYGL_INSTALL_WORK_DIR  scratch folder (default BUILD_DIR/tests/install); gets prefix/ and the builds
#   CMAKE_COMMAND          cmake to use (default: cmake on PATH)
#   MYGL_CONSUMER_FLAGS    extra compile+link flags for the consumers (the sanitizer flags in an
#                          -DMYGL_SANITIZE=ON tree)
set -euo pipefail

if [[ $# -ne 3 ]]; then
  echo "usage: $0 BUILD_DIR SOURCE_DIR C_COMPILER" >&2
  exit 2
fi
BUILD_DIR=$1
SOURCE_DIR=$2
CC_BIN=$3
WORK_DIR=${MYGL_INSTALL_WORK_DIR:-$BUILD_DIR/tests/install}
CMAKE=${CMAKE_COMMAND:-cmake}
read -r -a EXTRA_FLAGS <<<"${MYGL_CONSUMER_FLAGS:-}"

PREFIX=$WORK_DIR/prefix
step() { echo "--- install_consumer: $*"; }
fail() { echo "install_consumer: FAIL: $*" >&2; exit 1; }

rm -rf "$PREFIX" "$WORK_DIR/consumer-cmake" "$WORK_DIR/consumer-pkgconfig"
mkdir -p "$WORK_DIR/consumer-pkgconfig"

step "cmake --install $BUILD_DIR --prefix $PREFIX"
"$CMAKE" --install "$BUILD_DIR" --prefix "$PREFIX"

# Installed libraries live in lib/ or, with a multiarch CMAKE_INSTALL_LIBDIR, below it.
PC_FILE=$(find "$PREFIX" -name mygl.pc -path '*/pkgconfig/*' | head -n 1)
[[ -n "$PC_FILE" ]] || fail "mygl.pc was not installed under $PREFIX"
PC_DIR=$(dirname "$PC_FILE")
LIB_DIR=$(dirname "$PC_DIR")
for f in "$LIB_DIR/libmygl.so" "$LIB_DIR/libmygl.a" "$LIB_DIR/cmake/mygl/myglConfig.cmake" \
         "$LIB_DIR/cmake/mygl/myglConfigVersion.cmake" "$LIB_DIR/cmake/mygl/myglTargets.cmake" \
         "$PREFIX/include/GL/gl.h" "$PREFIX/include/GL/osmesa.h"; do
  [[ -e "$f" ]] || fail "not installed: $f"
done
export LD_LIBRARY_PATH=$LIB_DIR${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}

# run_consumer EXE: run it, demand OK, and check it used the installed libmygl when linked shared.
run_consumer() {
  local exe=$1 out
  out=$("$exe") || fail "$exe exited with status $?: $out"
  echo "$out"
  [[ "$(tail -n 1 <<<"$out")" == "OK" ]] || fail "$exe did not print OK"
  if command -v ldd >/dev/null 2>&1 && ldd "$exe" | grep -q 'libmygl\.so'; then
    ldd "$exe" | grep 'libmygl\.so' | grep -qF "$LIB_DIR/" \
      || fail "$exe did not load libmygl from $LIB_DIR: $(ldd "$exe" | grep libmygl)"
  fi
}

step "find_package(mygl) consumer"
GEN_ARGS=()
if command -v ninja >/dev/null 2>&1; then GEN_ARGS=(-G Ninja); fi
"$CMAKE" -S "$SOURCE_DIR/consumer" -B "$WORK_DIR/consumer-cmake" "${GEN_ARGS[@]}" \
  -DCMAKE_C_COMPILER="$CC_BIN" \
  -DCMAKE_PREFIX_PATH="$PREFIX" \
  -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF \
  -DCMAKE_C_FLAGS="${EXTRA_FLAGS[*]}" \
  -DCMAKE_EXE_LINKER_FLAGS="${EXTRA_FLAGS[*]}"
found_dir=$(sed -n 's/^mygl_DIR:[A-Z]*=//p' "$WORK_DIR/consumer-cmake/CMakeCache.txt")
[[ "$found_dir" == "$PREFIX"/* ]] || fail "find_package(mygl) found $found_dir, not the copy in $PREFIX"
"$CMAKE" --build "$WORK_DIR/consumer-cmake"
run_consumer "$WORK_DIR/consumer-cmake/consumer"
run_consumer "$WORK_DIR/consumer-cmake/consumer_static"

step "pkg-config consumer"
export PKG_CONFIG_PATH=$PC_DIR
command -v pkg-config >/dev/null 2>&1 || fail "pkg-config not found"
pkg-config --exists --print-errors mygl || fail "pkg-config cannot find mygl in $PC_DIR"
echo "pkg-config --cflags --libs mygl: $(pkg-config --cflags --libs mygl)"
# shellcheck disable=SC2046  # word splitting of pkg-config output is intended
"$CC_BIN" -std=c11 -Wall -Wextra -Werror "${EXTRA_FLAGS[@]}" \
  -o "$WORK_DIR/consumer-pkgconfig/consumer" "$SOURCE_DIR/consumer/consumer.c" \
  $(pkg-config --cflags --libs mygl)
run_consumer "$WORK_DIR/consumer-pkgconfig/consumer"

step "all consumers passed"
