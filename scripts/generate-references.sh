#!/usr/bin/env bash
# generate-references.sh [BUILD_DIR] — render every scene with Mesa's OSMesa (llvmpipe) into
# reference_images/<name>.png and describe how in reference_images/MANIFEST.md.
# BUILD_DIR (default: build) must hold bin/scene-runner-osmesa.  Commit the result.
set -euo pipefail

repo=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$repo/build}
[[ -d $build ]] && build=$(cd "$build" && pwd)
runner=$build/bin/scene-runner-osmesa
refs=$repo/reference_images
if [[ ! -x $runner ]]; then
    echo "generate-references: $runner not found; build it first:" >&2
    echo "  cmake --build $build --target scene-runner-osmesa" >&2
    exit 1
fi

# No FMA: llvmpipe's output is then the same on every SSE4.1 x86-64 CPU (the runner sets it too).
export GALLIUM_OVERRIDE_CPU_CAPS=sse4.1

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$runner" --all --outdir "$tmp"
mkdir -p "$refs"
rm -f "$refs"/*.png
cp "$tmp"/*.png "$refs"/

info=$("$runner" --info)
field() { sed -n "s/^$1: //p" <<<"$info"; }
package=$(dpkg-query -W -f='${Version}' libosmesa6 2>/dev/null || echo "unknown (dpkg-query failed)")
count=$(ls "$refs"/*.png | wc -l)
{
    echo "# Reference images"
    echo
    echo "Rendered by \`scripts/generate-references.sh\` with \`scene-runner-osmesa\` (Mesa's libOSMesa and libGLU)."
    echo "The test \`references_match_osmesa\` checks that the installed OSMesa still renders exactly these images,"
    echo "and refuses to judge when its GL_VERSION or GL_RENDERER differs from the ones below."
    echo
    echo "- GL_VERSION: \`$(field GL_VERSION)\`"
    echo "- GL_RENDERER: \`$(field GL_RENDERER)\`"
    echo "- GL_VENDOR: \`$(field GL_VENDOR)\`"
    echo "- libosmesa6 Debian package: \`$package\`"
    echo "- Environment: \`GALLIUM_OVERRIDE_CPU_CAPS=sse4.1\` (no AVX/FMA; also set by the runner before any context)"
    echo "- Machine: \`$(uname -m)\`"
    echo "- Date: $(date -u +%Y-%m-%d)"
    echo "- Scenes: $count"
    echo
    echo "| scene | size | format | depth bits | tolerance | summary |"
    echo "| --- | --- | --- | --- | --- | --- |"
    "$runner" --list | grep -v '^#' | awk -F'\t' '{ printf "| %s | %s | %s | %s | %s | %s |\n", $1, $2, $3, $4, $5, $7 }'
} > "$refs/MANIFEST.md"
echo "generate-references: $count images and MANIFEST.md in $refs"
