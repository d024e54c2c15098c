#!/usr/bin/env bash
# Configure and build mygl (library, scenes, tools, tests, benchmarks) with CMake.
#
# Usage: scripts/build.sh [BUILD_DIR] [extra cmake configure args...]
#   BUILD_DIR  defaults to build/ in the repository root; a relative path is taken from the
#              current directory.
#   e.g.       scripts/build.sh build-asan -DMYGL_SANITIZE=ON
#              scripts/build.sh build-clang -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++
#
# Build type RelWithDebInfo (an extra -DCMAKE_BUILD_TYPE=... wins), Ninja when installed, all cores
# (override with JOBS=N).
set -euo pipefail

REPO_ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)

BUILD_DIR=${1:-$REPO_ROOT/build}
if [[ $# -gt 0 ]]; then shift; fi
case "$BUILD_DIR" in
  /*) ;;
  *) BUILD_DIR=$PWD/$BUILD_DIR ;;
esac

JOBS=${JOBS:-$(nproc 2>/dev/null || echo 2)}

command -v cmake >/dev/null 2>&1 || { echo "build: error: cmake not found (run scripts/install-deps.sh)" >&2; exit 1; }

GENERATOR_ARGS=()
# The generator of an existing build tree cannot be changed; only choose one for a new tree.
if [[ ! -f "$BUILD_DIR/CMakeCache.txt" ]] && command -v ninja >/dev/null 2>&1; then
  GENERATOR_ARGS=(-G Ninja)
fi

echo "build: configuring $BUILD_DIR"
cmake -S "$REPO_ROOT" -B "$BUILD_DIR" "${GENERATOR_ARGS[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo "$@"

echo "build: building $BUILD_DIR with $JOBS job(s)"
cmake --build "$BUILD_DIR" --parallel "$JOBS"
