#!/usr/bin/env bash
# generate-references.sh [--backend osmesa|egl] [BUILD_DIR] — render every scene with Mesa's llvmpipe into
# reference_images/<name>.png and describe how in reference_images/MANIFEST.md.  With the osmesa backend it
# also renders the scenes named in scenes/buffer_type_scenes.txt into GL_UNSIGNED_SHORT and GL_FLOAT
# buffers: reference_images/ushort/<name>.png (16-bit PNG) and reference_images/float/<name>.exr (float
# OpenEXR, zip-compressed: lossless).
#   --backend osmesa (default)  bin/scene-runner-osmesa: Mesa's libOSMesa (Mesa <= 25.0)
#   --backend egl               bin/scene-runner-egl: llvmpipe through EGL (surfaceless platform, a pbuffer),
#                               for a Mesa without OSMesa; see tests/egl/known_differences.txt for the scenes
#                               where it does not draw OSMesa's pixels on Mesa 22.3.6.
# BUILD_DIR (default: build) must hold the runner.  Commit the result.
set -euo pipefail

repo=$(cd "$(dirname "$0")/.." && pwd)
backend=osmesa
while [[ $# -gt 0 ]]; do
    case $1 in
        --backend) [[ $# -ge 2 ]] || { echo "generate-references: --backend needs osmesa or egl" >&2; exit 2; }
                   backend=$2; shift 2 ;;
        --backend=*) backend=${1#--backend=}; shift ;;
        -h|--help) sed -n '2,8p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
        -*) echo "generate-references: unknown option $1 (see --help)" >&2; exit 2 ;;
        *) break ;;
    esac
done
case $backend in
    osmesa|egl) ;;
    *) echo "generate-references: unknown backend '$backend' (osmesa or egl)" >&2; exit 2 ;;
esac
build=${1:-$repo/build}
[[ -d $build ]] && build=$(cd "$build" && pwd)
runner=$build/bin/scene-runner-$backend
refs=$repo/reference_images
if [[ ! -x $runner ]]; then
    echo "generate-references: $runner not found; build it first:" >&2
    echo "  cmake --build $build --target scene-runner-$backend" >&2
    exit 1
fi

# No FMA: llvmpipe's output is then the same on every SSE4.1 x86-64 CPU (the runner sets it too).
export GALLIUM_OVERRIDE_CPU_CAPS=sse4.1
if [[ $backend == egl ]]; then
    # llvmpipe, never a GPU driver, on the surfaceless platform (no window system needed).
    export LIBGL_ALWAYS_SOFTWARE=1 EGL_PLATFORM=surfaceless
fi

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$runner" --all --outdir "$tmp"
mkdir -p "$refs"
rm -f "$refs"/*.png
cp "$tmp"/*.png "$refs"/

if [[ $backend == osmesa ]]; then
    # The buffer-type axis: 16-bit and float references for the scenes in scenes/buffer_type_scenes.txt.
    wide_list=$repo/scenes/buffer_type_scenes.txt
    for type in ushort float; do
        ext=png
        [[ $type == float ]] && ext=exr
        mkdir -p "$refs/$type"
        rm -f "$refs/$type"/*."$ext"
        while read -r name only _; do
            [[ -z $name || $name == \#* ]] && continue
            [[ -n $only && $only != "$type" ]] && continue
            "$runner" --type "$type" --scene "$name" --out "$refs/$type/$name.$ext"
        done < "$wide_list"
    done
fi

info=$("$runner" --info)
field() { sed -n "s/^$1: //p" <<<"$info"; }
pkgname=libosmesa6
[[ $backend == egl ]] && pkgname=libegl-mesa0
package=$(dpkg-query -W -f='${Version}' $pkgname 2>/dev/null || echo "unknown (dpkg-query failed)")
count=$(ls "$refs"/*.png | wc -l)
{
    echo "# Reference images"
    echo
    if [[ $backend == egl ]]; then
        echo "Rendered by \`scripts/generate-references.sh --backend egl\` with \`scene-runner-egl\` (llvmpipe through EGL, a pbuffer, and Mesa's libGLU)."
    else
        echo "Rendered by \`scripts/generate-references.sh\` with \`scene-runner-osmesa\` (Mesa's libOSMesa and libGLU)."
    fi
    echo "The test \`references_match_osmesa\` checks that the installed OSMesa still renders exactly these images,"
    echo "and refuses to judge when its GL_VERSION or GL_RENDERER differs from the ones below."
    echo
    echo "- GL_VERSION: \`$(field GL_VERSION)\`"
    echo "- GL_RENDERER: \`$(field GL_RENDERER)\`"
    echo "- GL_VENDOR: \`$(field GL_VENDOR)\`"
    echo "- $pkgname Debian package: \`$package\`"
    echo "- Environment: \`GALLIUM_OVERRIDE_CPU_CAPS=sse4.1\` (no AVX/FMA; also set by the runner before any context)$([[ $backend == egl ]] && echo ', `LIBGL_ALWAYS_SOFTWARE=1`, `EGL_PLATFORM=surfaceless`')"
    echo "- Machine: \`$(uname -m)\`"
    echo "- Date: $(date -u +%Y-%m-%d)"
    echo "- Scenes: $count"
    if [[ $backend == osmesa ]]; then
        echo "- Buffer types: \`ushort/\` (GL_UNSIGNED_SHORT, 16-bit PNG, $(ls "$refs"/ushort/*.png | wc -l) scenes) and \`float/\`"
        echo "  (GL_FLOAT, float OpenEXR, $(ls "$refs"/float/*.exr | wc -l) scenes): the scenes of \`scenes/buffer_type_scenes.txt\`"
    fi
    echo
    echo "| scene | size | format | depth bits | tolerance | summary |"
    echo "| --- | --- | --- | --- | --- | --- |"
    "$runner" --list | grep -v '^#' | awk -F'\t' '{ printf "| %s | %s | %s | %s | %s | %s |\n", $1, $2, $3, $4, $5, $7 }'
} > "$refs/MANIFEST.md"
echo "generate-references: $count images and MANIFEST.md in $refs"
