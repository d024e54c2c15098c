#!/usr/bin/env bash
# The test job: install dependencies, then for each of two build trees configure, build and run
# every CTest test:
#   build/       RelWithDebInfo
#   build-asan/  RelWithDebInfo with -DMYGL_SANITIZE=ON (AddressSanitizer + UBSan, leaks checked)
# Both trees are always attempted; the exit status is non-zero if any step of either failed.
#
# Usage (as root on a fresh Debian 12): scripts/run-tests.sh
# Environment: JOBS (build jobs), CTEST_PARALLEL_LEVEL (test jobs; default: all cores),
#              MYGL_TEST_TIMEOUT (seconds, for tests without a TIMEOUT of their own; default 1200).
# In build-asan/, leaks from inside Mesa's libOSMesa, and those listed in tests/lsan.supp (if
# present), are suppressed.
set -uo pipefail

REPO_ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$REPO_ROOT" || exit 1

scripts/install-deps.sh || { echo "run-tests: error: scripts/install-deps.sh failed" >&2; exit 1; }

export CTEST_PARALLEL_LEVEL=${CTEST_PARALLEL_LEVEL:-$(nproc 2>/dev/null || echo 2)}
TEST_TIMEOUT=${MYGL_TEST_TIMEOUT:-1200}
LOG_DIR=$(mktemp -d "${TMPDIR:-/tmp}/mygl-run-tests.XXXXXX")
trap 'rm -rf "$LOG_DIR"' EXIT

SUMMARY=()
FAILED=0
TOTAL_PASSED=0
TOTAL_FAILED=0
BUILD_FAILURES=0

# TREE_ENV: VAR=value pairs in force while building and testing the next tree.
TREE_ENV=()

# run_tree NAME [extra cmake args...]: build REPO_ROOT/NAME and run its tests.
run_tree() {
  local name=$1; shift
  local dir=$REPO_ROOT/$name
  local log=$LOG_DIR/$name.ctest.log

  echo
  echo "=== $name: configure + build ==="
  if ! env "${TREE_ENV[@]}" scripts/build.sh "$dir" "$@"; then
    SUMMARY+=("$name: FAIL (configure or build failed; no test ran)")
    BUILD_FAILURES=$((BUILD_FAILURES + 1))
    FAILED=1
    return
  fi

  echo
  echo "=== $name: ctest ==="
  local rc=0
  env "${TREE_ENV[@]}" ctest --test-dir "$dir" --output-on-failure --no-tests=error --timeout "$TEST_TIMEOUT" 2>&1 | tee "$log" || rc=$?

  # ctest closes with "NN% tests passed, F tests failed out of T".
  local line passed failed total
  line=$(grep -E '^[0-9]+% tests passed, [0-9]+ tests? failed out of [0-9]+' "$log" | tail -n 1 || true)
  if [[ -n "$line" ]]; then
    failed=$(sed -E 's/^.* passed, ([0-9]+) tests? failed out of ([0-9]+).*$/\1/' <<<"$line")
    total=$(sed -E 's/^.* failed out of ([0-9]+).*$/\1/' <<<"$line")
    passed=$((total - failed))
    TOTAL_PASSED=$((TOTAL_PASSED + passed))
    TOTAL_FAILED=$((TOTAL_FAILED + failed))
    if [[ $rc -eq 0 ]]; then
      SUMMARY+=("$name: PASS ($passed passed, $failed failed)")
    else
      SUMMARY+=("$name: FAIL ($passed passed, $failed failed; ctest exit $rc)")
      FAILED=1
    fi
  else
    SUMMARY+=("$name: FAIL (ctest exit $rc, ran no test)")
    FAILED=1
  fi
}

run_tree build

TREE_ENV=(ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1)
# Mesa's libOSMesa (the oracle, not ours) leaks the buffers made by OSMesaMakeCurrent; suppress
# leaks allocated from inside it, plus anything listed in tests/lsan.supp.
{
  echo "leak:libOSMesa.so"
  if [[ -f "$REPO_ROOT/tests/lsan.supp" ]]; then cat "$REPO_ROOT/tests/lsan.supp"; fi
} >"$LOG_DIR/lsan.supp"
TREE_ENV+=("LSAN_OPTIONS=suppressions=$LOG_DIR/lsan.supp:print_suppressions=0")
run_tree build-asan -DMYGL_SANITIZE=ON

# ThreadSanitizer: contexts rendering on several threads at once (tests/threads).  Only mygl's build of
# the tests run under TSan: the OSMesa-linked tests would run Mesa's uninstrumented threads.
echo
echo "=== build-tsan: threads_concurrent and raster_threads under ThreadSanitizer ==="
if cmake -S "$REPO_ROOT" -B "$REPO_ROOT/build-tsan" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
     -DCMAKE_C_FLAGS=-fsanitize=thread -DCMAKE_CXX_FLAGS=-fsanitize=thread \
     -DCMAKE_EXE_LINKER_FLAGS=-fsanitize=thread -DCMAKE_SHARED_LINKER_FLAGS=-fsanitize=thread \
     -DMYGL_LIBFUZZER=OFF -DMYGL_DROPIN=OFF >"$LOG_DIR/build-tsan.configure.log" 2>&1 \
   && cmake --build "$REPO_ROOT/build-tsan" --target threads_concurrent_mygl raster_threads_mygl >"$LOG_DIR/build-tsan.build.log" 2>&1 \
   && TSAN_OPTIONS=halt_on_error=1 ctest --test-dir "$REPO_ROOT/build-tsan" -R '^(threads_concurrent|raster_threads)$' --output-on-failure; then
  SUMMARY+=("build-tsan: PASS (threads_concurrent, raster_threads)")
else
  SUMMARY+=("build-tsan: FAIL (threads_concurrent or raster_threads under TSan; logs in $LOG_DIR)")
  FAILED=1
fi

echo
echo "=== summary ==="
printf '%s\n' "${SUMMARY[@]}"
if [[ $BUILD_FAILURES -eq 0 ]]; then
  echo "total: $TOTAL_PASSED passed, $TOTAL_FAILED failed"
else
  echo "total: $TOTAL_PASSED passed, $TOTAL_FAILED failed, and $BUILD_FAILURES build tree(s) failed to build"
fi
exit "$FAILED"
