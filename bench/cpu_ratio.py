#!/usr/bin/env python3
"""cpu_ratio.py — per-frame CPU time of each workload, mygl against OSMesa, one thread each, in one run.

    python3 bench/cpu_ratio.py --build build                 # every workload
    python3 bench/cpu_ratio.py --build build cube fill       # some

run_bench.py times frames by the wall clock, which a loaded machine inflates.  This tool measures the CPU
time (user + system, from the kernel's accounting of each child process) instead: a process that waits for
a core is not charged for the wait, so on a busy machine the ratio stays close to what an idle one shows.
It is only meaningful for one thread (MYGL_NUM_THREADS=1 against LP_NUM_THREADS=0), where CPU time and
wall time coincide on an idle machine.  Each configuration runs N1 and N2 frames in separate processes and
the per-frame time is (CPU(N2) - CPU(N1)) / (N2 - N1), so start-up (and llvmpipe's shader compiles, done
in the first frames) cancels; the median (or, with --stat min, the least) of --reps such differences, the configurations interleaved, is reported.  Standard library only.
Timings never decide pass/fail.
"""
import argparse
import json
import os
import resource
import statistics
import subprocess
import sys

# frames (N1, N2) per workload: enough for N2 - N1 of mygl's frames to take about 0.3 s, against a start-up
# whose CPU time varies by milliseconds (llvmpipe compiles its shaders in the first frames); 20 frames of
# gears, once 30 ms, were 6 ms, and the ratio swung from 0.43 to 0.85 between runs on a busy machine
FRAMES = {"cube": (20, 6020), "triangles": (2, 202), "fill": (1, 5), "sphere": (3, 253), "gears": (3, 1003),
          "textured": (3, 43), "matrix": (1, 31)}

CONFIGS = (("mygl", "mygl", {"MYGL_NUM_THREADS": "1"}),
           ("osmesa", "osmesa", {"LP_NUM_THREADS": "0", "GALLIUM_OVERRIDE_CPU_CAPS": "sse4.1"}))


def cpu_seconds(exe, frames, env):
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    subprocess.run([exe, "--frames", str(frames)], env=dict(os.environ, **env), stdout=subprocess.DEVNULL,
                   stderr=subprocess.DEVNULL, check=True)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", required=True, help="build directory (reads <build>/bench/bench_manifest.json)")
    ap.add_argument("--reps", type=int, default=3)
    ap.add_argument("--stat", choices=("median", "min"), default="median",
                    help="per-frame figure of the reps: median, or min (the least disturbed run, on a busy machine)")
    ap.add_argument("workloads", nargs="*", help=f"default: {' '.join(FRAMES)}")
    a = ap.parse_args()
    with open(os.path.join(a.build, "bench", "bench_manifest.json")) as f:
        manifest = json.load(f)
    names = a.workloads or list(FRAMES)
    unknown = [w for w in names if w not in FRAMES]
    if unknown:
        print(f"cpu_ratio: unknown workload(s): {' '.join(unknown)}", file=sys.stderr)
        return 2
    print("| workload | mygl CPU/frame 1t | OSMesa CPU/frame 1t | ratio |")
    print("|---|---|---|---|")
    for w in names:
        n1, n2 = FRAMES[w]
        diffs = {label: [] for label, _, _ in CONFIGS}
        for _ in range(a.reps):   # interleaved, so that a change of load hits both alike
            for label, build, env in CONFIGS:
                exe = manifest["workloads"][w][build]
                diffs[label].append((cpu_seconds(exe, n2, env) - cpu_seconds(exe, n1, env)) / (n2 - n1))
        pick = min if a.stat == "min" else statistics.median
        per_frame = {label: pick(d) for label, d in diffs.items()}
        ratio = per_frame["mygl"] / per_frame["osmesa"]
        print(f"| {w} | {per_frame['mygl'] * 1e3:.3f} ms | {per_frame['osmesa'] * 1e3:.3f} ms | {ratio:.2f} |",
              flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
