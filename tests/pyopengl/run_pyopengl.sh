#!/usr/bin/env bash
# pyopengl_dropin: examples/pyopengl_triangle.py (PyOpenGL, PYOPENGL_PLATFORM=osmesa) renders on Mesa's
# OSMesa and, with LD_LIBRARY_PATH=DROPIN_DIR, on mygl's drop-in libOSMesa.so.8; the second run must have
# loaded the drop-in, and the two PNGs must have 0 differing pixels.
# Usage: run_pyopengl.sh REPO DROPIN_DIR COMPARE VENV OUTDIR.  Exit 77 (skipped) if PyOpenGL cannot be had.
set -uo pipefail
repo=$1 dropin=$(cd "$2" && pwd) compare=$3 venv=$4 out=$5
mkdir -p "$out"
if ! "$repo/scripts/pyopengl-venv.sh" "$venv"; then
    echo "pyopengl_dropin: SKIPPED: no PyOpenGL venv (run scripts/install-deps.sh with access to PyPI)"
    exit 77
fi
py=$venv/bin/python
export PYOPENGL_PLATFORM=osmesa GALLIUM_OVERRIDE_CPU_CAPS=sse4.1
unset LD_LIBRARY_PATH

echo "== Mesa"
mesa=$("$py" "$repo/examples/pyopengl_triangle.py" "$out/mesa.png") || { echo "FAIL: Mesa run failed"; exit 1; }
echo "$mesa"
echo "== mygl (LD_LIBRARY_PATH=$dropin)"
mygl=$(LD_LIBRARY_PATH=$dropin "$py" "$repo/examples/pyopengl_triangle.py" "$out/mygl.png") \
    || { echo "FAIL: mygl run failed"; exit 1; }
echo "$mygl"
grep -q "^libOSMesa: /usr/" <<<"$mesa" || { echo "FAIL: the Mesa run did not load the system libOSMesa"; exit 1; }
grep -q "^libOSMesa: $dropin/" <<<"$mygl" || { echo "FAIL: the mygl run did not load $dropin/libOSMesa"; exit 1; }
grep -q "^libOSMesa: /usr/" <<<"$mygl" && { echo "FAIL: the mygl run also loaded Mesa's libOSMesa"; exit 1; }
"$compare" "$out/mesa.png" "$out/mygl.png" --fail 0
