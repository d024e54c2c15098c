#!/usr/bin/env bash
# The main job: install dependencies, build into build/, then render every scene with mygl and with
# OSMesa and write the comparison report (scripts/main-job.sh).
#
# Usage (as root on a fresh Debian 12): scripts/run-main.sh [args passed on to scripts/main-job.sh]
set -euo pipefail

REPO_ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$REPO_ROOT"

scripts/install-deps.sh
scripts/build.sh "$REPO_ROOT/build"

if [[ ! -f scripts/main-job.sh ]]; then
  echo "run-main: error: scripts/main-job.sh does not exist yet, so no scenes were rendered or compared" >&2
  exit 2
fi
exec bash scripts/main-job.sh build "$@"
