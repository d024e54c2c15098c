#!/usr/bin/env bash
# pyopengl-venv.sh [VENV_DIR] — a Python virtual environment with PyOpenGL from PyPI, for
# examples/pyopengl_triangle.py and the pyopengl_dropin test.  Default VENV_DIR: build/pyvenv.
# System Python stays untouched.  Idempotent: does nothing when the venv already imports OpenGL.
# Needs python3-venv (scripts/install-deps.sh installs it) and, the first time, access to PyPI.
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)
venv=${1:-$repo/build/pyvenv}
py=/usr/bin/python3
[[ -x $py ]] || py=$(command -v python3)

if [[ -x $venv/bin/python ]] && "$venv/bin/python" -c "import OpenGL" 2>/dev/null; then
    echo "pyopengl-venv: $venv already has PyOpenGL; nothing to do"
    exit 0
fi
"$py" -m venv "$venv" || { echo "pyopengl-venv: error: '$py -m venv' failed (install python3-venv)" >&2; exit 1; }
"$venv/bin/python" -m pip install --quiet --disable-pip-version-check PyOpenGL \
    || { echo "pyopengl-venv: error: pip install PyOpenGL failed (no access to PyPI?)" >&2; exit 1; }
echo "pyopengl-venv: PyOpenGL $("$venv/bin/python" -c 'import OpenGL; print(OpenGL.__version__)') in $venv"
