#!/usr/bin/env bash
# Install everything mygl needs to build, test and compare against OSMesa on Debian 12 (bookworm).
#
# Usage (as root, or as a user with sudo):  scripts/install-deps.sh
#
# Idempotent: when every package is already installed (dpkg-query), apt is not touched at all,
# so reruns take well under a second. Any failure stops the script with a non-zero exit status.
# Then PyOpenGL from PyPI goes into a venv under the build tree (MYGL_PYVENV, default build/pyvenv;
# scripts/pyopengl-venv.sh), never into the system Python; MYGL_SKIP_PYOPENGL=1 skips that step, and
# without access to PyPI it only warns (the pyopengl_dropin test is then skipped).
set -euo pipefail

PACKAGES=(
  build-essential cmake ninja-build pkg-config python3   # toolchain
  libosmesa6-dev libglu1-mesa-dev                         # the oracle: Mesa 22.3.6 OSMesa (llvmpipe) + GLU
  libegl-dev libegl-mesa0                                 # second reference: llvmpipe through EGL (scene-runner-egl)
  python3-venv                                            # venv for PyOpenGL (scripts/pyopengl-venv.sh)
  libglm-dev libopenimageio-dev openimageio-tools         # harness: maths, image I/O and diffing
  libgtest-dev googletest libbenchmark-dev                # unit tests and benchmarks
  clang libclang-rt-14-dev                                # second compiler, its sanitizer runtimes
  git
)

die() { echo "install-deps: error: $*" >&2; exit 1; }

# A package counts as installed only when dpkg says "install ok installed".
is_installed() {
  local status
  status=$(dpkg-query -W -f='${Status}' "$1" 2>/dev/null) || return 1
  [[ "$status" == "install ok installed" ]]
}

missing_packages() {
  local pkg
  for pkg in "${PACKAGES[@]}"; do
    is_installed "$pkg" || printf '%s\n' "$pkg"
  done
}

command -v dpkg-query >/dev/null 2>&1 || die "dpkg-query not found: this script supports Debian 12 (bookworm) only"

# PyOpenGL into the project venv (after apt, which provides python3-venv).
install_pyopengl() {
  [[ "${MYGL_SKIP_PYOPENGL:-0}" == 1 ]] && return 0
  local repo
  repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
  "$repo/scripts/pyopengl-venv.sh" "${MYGL_PYVENV:-$repo/build/pyvenv}" \
    || echo "install-deps: warning: PyOpenGL not installed; the pyopengl_dropin test will be skipped" >&2
}

mapfile -t missing < <(missing_packages)
if [[ ${#missing[@]} -eq 0 ]]; then
  echo "install-deps: all ${#PACKAGES[@]} packages already installed; nothing to do"
  install_pyopengl
  exit 0
fi

echo "install-deps: missing ${#missing[@]} package(s): ${missing[*]}"

if [[ -r /etc/os-release ]]; then
  # shellcheck disable=SC1091
  . /etc/os-release
  if [[ "${ID:-}" != "debian" || "${VERSION_ID:-}" != "12" ]]; then
    echo "install-deps: warning: this is ${PRETTY_NAME:-an unknown system}, not Debian 12; the references are pinned to Debian 12's Mesa 22.3.6" >&2
  fi
fi

command -v apt-get >/dev/null 2>&1 || die "apt-get not found"

SUDO=()
if [[ $(id -u) -ne 0 ]]; then
  command -v sudo >/dev/null 2>&1 || die "must run as root (or have sudo) to install: ${missing[*]}"
  SUDO=(sudo)
fi

export DEBIAN_FRONTEND=noninteractive
APT_OPTS=(-y -q -o DPkg::Lock::Timeout=300)

"${SUDO[@]}" apt-get update -q -o DPkg::Lock::Timeout=300 || die "apt-get update failed"
"${SUDO[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install "${APT_OPTS[@]}" "${missing[@]}" \
  || die "apt-get install failed for: ${missing[*]}"

# Verify: apt can exit 0 and still leave a package half-configured.
mapfile -t still_missing < <(missing_packages)
if [[ ${#still_missing[@]} -ne 0 ]]; then
  die "still not installed after apt-get install: ${still_missing[*]}"
fi
echo "install-deps: installed ${missing[*]}"
install_pyopengl
