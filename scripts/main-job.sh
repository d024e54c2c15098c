#!/usr/bin/env bash
# main-job.sh [BUILD_DIR] — render every scene with mygl and with OSMesa into BUILD_DIR/main-job/{mygl,osmesa},
# compare them into BUILD_DIR/main-job/report/index.html and print the table.  Assumes the project is
# built (default BUILD_DIR: build).  Exit 0 when every scene is within its tolerance.
set -uo pipefail

repo=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$repo/build}
[[ -d $build ]] && build=$(cd "$build" && pwd)
osmesa=$build/bin/scene-runner-osmesa
mygl=$build/bin/scene-runner-mygl
compare=$build/bin/mygl-compare
job=$build/main-job

for tool in "$osmesa" "$compare"; do
    if [[ ! -x $tool ]]; then
        echo "main-job: $tool not found; build the project first (cmake --build $build)" >&2
        exit 2
    fi
done
if [[ ! -x $mygl ]]; then
    echo "main-job: $mygl is missing: the mygl library or its headers did not build," >&2
    echo "  so there is nothing to compare. Build it with: cmake --build $build --target scene-runner-mygl" >&2
    exit 1
fi

export GALLIUM_OVERRIDE_CPU_CAPS=sse4.1
rm -rf "$job"
mkdir -p "$job/mygl" "$job/osmesa"
"$osmesa" --list > "$job/scenes.tsv" || exit 2
mapfile -t names < <(grep -v '^#' "$job/scenes.tsv" | cut -f1)

echo "main-job: rendering ${#names[@]} scenes with mygl and OSMesa into $job"
i=0
for name in "${names[@]}"; do
    i=$((i + 1))
    printf '[%2d/%d] %-22s' "$i" "${#names[@]}" "$name"
    for side in osmesa mygl; do
        runner=$osmesa
        [[ $side == mygl ]] && runner=$mygl
        timeout 300 "$runner" --scene "$name" --out "$job/$side/$name.png" 2>>"$job/$side.log"
        rc=$?
        case $rc in
            0) printf ' %s ok    ' "$side" ;;
            124) printf ' %s TIMEOUT' "$side" ;;
            *) printf ' %s FAILED (exit %d)' "$side" "$rc" ;;
        esac
    done
    echo
done

echo
"$compare" --report "$job/report" --mygl "$job/mygl" --reference "$job/osmesa" --scenes-list "$job/scenes.tsv"
status=$?

# The live OSMesa should still render the committed references; say so if it does not.
drift=0
for name in "${names[@]}"; do
    "$compare" "$job/osmesa/$name.png" "$repo/reference_images/$name.png" >/dev/null 2>&1 || drift=$((drift + 1))
done
if ((drift)); then
    echo "main-job: warning: $drift live OSMesa renders differ from reference_images/ (see references_match_osmesa)"
fi
[[ -s $job/mygl.log ]] && echo "main-job: mygl runner messages: $job/mygl.log"
exit $status
