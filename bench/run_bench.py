#!/usr/bin/env python3
"""run_bench.py — mygl against OSMesa on the same workloads, in one run.

    python3 bench/run_bench.py --build build            # full run, table on stdout, results in build/bench/results
    python3 bench/run_bench.py --build build --out DIR  # results.json + results.md in DIR
    python3 bench/run_bench.py --build build --smoke    # correctness only (what the CTest test bench_smoke runs)

Every workload (bench/workloads/<name>.c) is built twice: bench_<name>_osmesa (system OSMesa + GLU) and
bench_<name>_mygl (mygl only).  For each workload this script

  1. checks the mygl build: it is linked with --warn-unresolved-symbols, so a workload needing an entry
     point mygl lacks still builds; `nm` on its object file finds those symbols and the workload is
     reported as skipped for mygl ("libmygl lacks glLightfv, ...") — OSMesa is still timed;
  2. renders a few frames with each build and byte-compares the final frames ("pixels identical: yes/no");
     a mygl run that ends with a GL error OSMesa does not give is reported and skipped;
  3. times it: every configuration in its own process, interleaved (A B C D A B C D ...), --reps rounds,
     each process timing frames for --min-time seconds after one untimed first frame; median, min, max
     and IQR of the per-process time per frame, and the ratio mygl/OSMesa of the medians.

Configurations: OSMesa with one thread (LP_NUM_THREADS=0) and with its default threads, both with
GALLIUM_OVERRIDE_CPU_CAPS=sse4.1 (the pixels mygl matches); OSMesa with default threads and no override
(labelled "native": how users run it); mygl with MYGL_NUM_THREADS=1 and with its default.
The startup executable is timed from spawn to its first finished frame and to exit; peak memory is the
child's VmHWM (/proc/self/status, printed by the child at its end).  Python 3 standard library only; timings never decide pass/fail.
"""
import argparse
import datetime
import json
import os
import platform
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

THREAD_VARS = ("LP_NUM_THREADS", "GALLIUM_OVERRIDE_CPU_CAPS", "MYGL_NUM_THREADS")

# name, build, environment, label
CONFIGS = [
    ("osmesa-1t", "osmesa", {"LP_NUM_THREADS": "0", "GALLIUM_OVERRIDE_CPU_CAPS": "sse4.1"},
     "OSMesa, LP_NUM_THREADS=0, sse4.1"),
    ("mygl-1t", "mygl", {"MYGL_NUM_THREADS": "1"}, "mygl, MYGL_NUM_THREADS=1"),
    ("osmesa-mt", "osmesa", {"GALLIUM_OVERRIDE_CPU_CAPS": "sse4.1"}, "OSMesa, default threads, sse4.1"),
    ("mygl-mt", "mygl", {}, "mygl, default threads"),
    ("osmesa-native", "osmesa", {}, "OSMesa, default threads, native CPU caps (no override)"),
]
CONFIG_BY_NAME = {c[0]: c for c in CONFIGS}
PAIRS = [("1t", "mygl-1t", "osmesa-1t"), ("mt", "mygl-mt", "osmesa-mt")]

DESCRIPTIONS = {
    "cube": "256x256 rotated smooth cube (per-frame overhead)",
    "triangles": "10 000 small random triangles, 512x512 (setup bound)",
    "fill": "200 full-screen depth-tested smooth quads, 1024x1024 (fill bound)",
    "sphere": "lit 64x32 sphere, 512x512 (vertex + lighting)",
    "textured": "textured background + cube, 512x512 (texturing)",
    "gears": "gears in display lists, lit, 640x480",
    "matrix": "1 000 000 glLoadIdentity+glRotatef per frame",
    "startup": "process start to first finished cube frame",
}
PREFIXES = ("gl", "OSMesa")
FORBIDDEN_NEEDED = ("libOSMesa", "libGLU", "libGL.", "libOpenGL", "libGLX", "libGLdispatch")


def env_for(extra):
    env = {k: v for k, v in os.environ.items() if k not in THREAD_VARS}
    env.update(extra)
    return env


def run_process(cmd, env, timeout=600):
    """Run cmd in its own process; returns dict with rc, stdout, stderr, wall times and ru_maxrss (KiB)."""
    with tempfile.TemporaryFile() as err:
        t_spawn = time.monotonic_ns()
        p = subprocess.Popen(cmd, env=env, stdout=subprocess.PIPE, stderr=err)
        try:
            out = p.stdout.read()
        finally:
            p.stdout.close()
        _, status, ru = os.wait4(p.pid, 0)
        t_exit = time.monotonic_ns()
        p.returncode = os.waitstatus_to_exitcode(status)
        err.seek(0)
        stderr = err.read().decode(errors="replace")
    result = {"rc": p.returncode, "stdout": out.decode(errors="replace"), "stderr": stderr,
              "t_spawn_ns": t_spawn, "spawn_to_exit_ns": t_exit - t_spawn, "maxrss_kib": ru.ru_maxrss}
    line = [l for l in result["stdout"].splitlines() if l.startswith("{")]
    result["data"] = json.loads(line[-1]) if line else None
    return result


def symbols(path, defined, dynamic=True):
    cmd = ["nm"] + (["-D"] if dynamic else []) + ["--defined-only" if defined else "--undefined-only", path]
    out = subprocess.run(cmd, capture_output=True, text=True, check=True).stdout
    return {l.split()[-1].split("@")[0] for l in out.splitlines() if l.strip() and not l.endswith(":")}


def needed_libs(path):
    out = subprocess.run(["readelf", "-d", path], capture_output=True, text=True).stdout
    return [l.split("[")[1].rstrip("]") for l in out.splitlines() if "(NEEDED)" in l and "[" in l]


def mygl_problem(exe, objects, libmygl):
    """None when the mygl build can run, else a sentence saying why not.  The mygl executables are linked
    with --warn-unresolved-symbols (the project build must not break on a workload ahead of mygl), so the
    workload's object files, not the executable, say which entry points it needs."""
    if not exe or not os.path.exists(exe):
        return "no mygl build (mygl target or headers missing)"
    bad = [n for n in needed_libs(exe) if n.startswith(FORBIDDEN_NEEDED)]
    if bad:
        return "mygl build links Mesa libraries (%s): comparison meaningless" % ", ".join(bad)
    if shutil.which("nm") and libmygl and os.path.exists(libmygl):
        needed = set()
        for obj in [o for o in objects or [] if o] or [exe]:
            needed |= symbols(obj, False, dynamic=(obj == exe))
        missing = sorted(s for s in needed - symbols(libmygl, True) if s.startswith(PREFIXES))
        if missing:
            return "mygl build does not link: libmygl lacks %s" % ", ".join(missing)
    return None


def stats(values):
    v = sorted(values)
    if not v:
        return None
    q = statistics.quantiles(v, n=4, method="inclusive") if len(v) >= 2 else [v[0], v[0], v[0]]
    return {"median": statistics.median(v), "min": v[0], "max": v[-1], "q1": q[0], "q3": q[2], "n": len(v)}


def fmt_time(ns):
    if ns is None:
        return "—"
    for unit, scale in (("s", 1e9), ("ms", 1e6), ("µs", 1e3)):
        if ns >= scale:
            return "%.3g %s" % (ns / scale, unit)
    return "%.3g ns" % ns


def fmt_stat(s):
    if not s:
        return "—"
    return "%s [%s–%s]" % (fmt_time(s["median"]), fmt_time(s["min"]), fmt_time(s["max"]))


def check_workload(name, paths, libmygl, problem, tmp, frames, log):
    """Render `frames` frames per configuration, compare final frames; returns the check record."""
    rec = {"mygl_problem": problem, "runs": {}}
    dumps = {}
    for cfg, build, extra, _ in CONFIGS:
        if build == "mygl" and problem:
            continue
        dump = os.path.join(tmp, "%s-%s.bin" % (name, cfg))
        args = ["--frames", "0"] if name == "startup" else ["--frames", str(frames)]
        r = run_process([paths[build]] + args + ["--dump", dump], env_for(extra))
        run = {"rc": r["rc"], "gl_error": (r["data"] or {}).get("gl_error"), "stderr": r["stderr"][-2000:]}
        rec["runs"][cfg] = run
        if r["rc"] == 0 and os.path.exists(dump):
            with open(dump, "rb") as f:
                dumps[cfg] = f.read()
        elif build == "mygl":
            if r["rc"] == 2:
                said = [l.strip() for l in r["stderr"].splitlines() if l.strip()][:8]
                rec["mygl_problem"] = "mygl renders a GL error (%s) where OSMesa gives %s%s" % (
                    run["gl_error"], rec["runs"].get("osmesa-1t", {}).get("gl_error"),
                    (": " + "; ".join(said)) if said else "")
            else:
                rec["mygl_problem"] = "mygl build fails (exit %d): %s" % (
                    r["rc"], (r["stderr"].strip().splitlines() or ["no message"])[-1])
            rec["mygl_failed_run"] = True
        else:
            rec["osmesa_problem"] = "OSMesa build fails (exit %d, %s): %s" % (
                r["rc"], cfg, (r["stderr"].strip().splitlines() or ["no message"])[-1])
    for tag, a, b in PAIRS:
        if a in dumps and b in dumps:
            rec["identical_" + tag] = dumps[a] == dumps[b]
            if dumps[a] != dumps[b] and len(dumps[a]) == len(dumps[b]):
                rec["differing_bytes_" + tag] = sum(1 for x, y in zip(dumps[a], dumps[b]) if x != y)
    if "osmesa-native" in dumps and "osmesa-mt" in dumps:
        rec["osmesa_native_identical_to_sse41"] = dumps["osmesa-native"] == dumps["osmesa-mt"]
    return rec


def time_workload(name, paths, configs, reps, min_time, log):
    samples = {c: [] for c in configs}
    for rnd in range(reps):
        for cfg in configs:
            build, extra = CONFIG_BY_NAME[cfg][1], CONFIG_BY_NAME[cfg][2]
            if name == "startup":
                cmd = [paths[build], "--frames", "0"]
            else:
                cmd = [paths[build], "--min-time", str(min_time)]
            r = run_process(cmd, env_for(extra))
            if r["rc"] != 0 or not r["data"]:
                log("  %s %s: run failed (exit %d)" % (name, cfg, r["rc"]))
                continue
            d = r["data"]
            # peak memory: VmHWM read by the child at its end (wait4's ru_maxrss also counts this
            # Python process's pages at spawn time, so it is kept only as a cross-check)
            s = {"maxrss_kib": d.get("vmhwm_kib", r["maxrss_kib"]), "wait4_maxrss_kib": r["maxrss_kib"], "spawn_to_exit_ns": r["spawn_to_exit_ns"], "frames": d["frames"],
                 "ns_per_frame": d["ns_per_frame"], "first_frame_ns": d["first_frame_ns"],
                 "spawn_to_main_ns": d["t_main_ns"] - r["t_spawn_ns"],
                 "spawn_to_first_frame_ns": d["t_first_frame_done_ns"] - r["t_spawn_ns"],
                 "context_ns": d["context_ns"]}
            samples[cfg].append(s)
        log("  %s: round %d/%d done" % (name, rnd + 1, reps))
    return samples


def time_glm(exe, reps, min_time):
    out = []
    for _ in range(reps):
        r = run_process([exe, "--min-time", str(min_time)], env_for({}))
        if r["rc"] == 0 and r["data"]:
            out.append(r["data"]["ns_per_frame"])
    return out


def run_micro(manifest, min_time):
    res = {}
    for build, extra in (("mygl", {"MYGL_NUM_THREADS": "1"}),
                         ("osmesa", {"LP_NUM_THREADS": "0", "GALLIUM_OVERRIDE_CPU_CAPS": "sse4.1"})):
        exe = manifest.get("micro", {}).get(build)
        if not exe or not os.path.exists(exe):
            continue
        r = subprocess.run([exe, "--benchmark_format=json", "--benchmark_min_time=%g" % min_time],
                           capture_output=True, text=True, env=env_for(extra))
        if r.returncode != 0:
            res[build] = {"error": r.stderr[-500:]}
            continue
        data = json.loads(r.stdout)
        res[build] = {b["name"]: {"real_time": b["real_time"], "cpu_time": b["cpu_time"],
                                  "time_unit": b["time_unit"], "iterations": b["iterations"]}
                      for b in data["benchmarks"]}
    return res


def machine_info():
    info = {"python": platform.python_version(), "kernel": platform.release(), "cpus": os.cpu_count()}
    try:
        out = subprocess.run(["lscpu"], capture_output=True, text=True).stdout
        for l in out.splitlines():
            k, _, v = l.partition(":")
            if k.strip() in ("Model name", "CPU(s)", "Thread(s) per core", "Core(s) per socket",
                             "Hypervisor vendor", "L2 cache", "L3 cache"):
                info[k.strip()] = v.strip()
    except OSError:
        pass
    try:
        info["loadavg_start"] = open("/proc/loadavg").read().split()[:3]
    except OSError:
        pass
    return info


def summarise(name, check, samples):
    """Per-configuration statistics and the mygl/OSMesa ratios."""
    key = "spawn_to_first_frame_ns" if name == "startup" else "ns_per_frame"
    summ = {"metric": key, "configs": {}, "ratios": {}}
    for cfg, runs in samples.items():
        if not runs:
            continue
        summ["configs"][cfg] = {
            "time": stats([r[key] for r in runs]),
            "maxrss_kib": stats([r["maxrss_kib"] for r in runs]),
            "spawn_to_exit": stats([r["spawn_to_exit_ns"] for r in runs]),
            "spawn_to_main": stats([r["spawn_to_main_ns"] for r in runs]),
            "first_frame": stats([r["first_frame_ns"] for r in runs]),
            "frames_per_run": stats([r["frames"] for r in runs]),
        }
    for tag, a, b in PAIRS:
        ca, cb = summ["configs"].get(a), summ["configs"].get(b)
        if ca and cb:
            summ["ratios"][tag] = ca["time"]["median"] / cb["time"]["median"]
            # the spread of the ratio: slowest mygl over fastest OSMesa and the reverse
            summ["ratios"][tag + "_range"] = [ca["time"]["min"] / cb["time"]["max"],
                                              ca["time"]["max"] / cb["time"]["min"]]
    return summ


def yes_no(v):
    return "—" if v is None else ("yes" if v else "no")


def markdown(results):
    m = results["machine"]
    lines = ["# mygl vs OSMesa benchmark", "",
             "%s, %s CPUs, %s; %s rounds x %s s per process; %s." % (
                 m.get("Model name", "?"), m.get("CPU(s)", "?"), m.get("Hypervisor vendor", "bare metal"),
                 results["reps"], results["min_time"], results["date"]), "",
             "Time per frame: median [min–max] over processes. Ratio = mygl / OSMesa (median; >1 means mygl "
             "is slower). 1t: OSMesa LP_NUM_THREADS=0 vs mygl MYGL_NUM_THREADS=1; mt: both default threads. "
             "OSMesa with GALLIUM_OVERRIDE_CPU_CAPS=sse4.1 except the 'native' column.", "",
             "| workload | mygl 1t | OSMesa 1t | ratio 1t | mygl mt | OSMesa mt | ratio mt | OSMesa native "
             "| peak RSS mygl / OSMesa | pixels identical |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    notes = []
    for name, w in results["workloads"].items():
        c = w["summary"]["configs"]
        r = w["summary"]["ratios"]

        def t(cfg):
            return fmt_stat(c[cfg]["time"]) if cfg in c else "—"

        def rss(cfg):
            return "%.1f" % (c[cfg]["maxrss_kib"]["median"] / 1024) if cfg in c else "—"

        ident = w["check"].get("identical_1t")
        ident_s = yes_no(ident)
        if w["check"].get("identical_mt") is not None and w["check"].get("identical_mt") != ident:
            ident_s += " (mt: %s)" % yes_no(w["check"].get("identical_mt"))
        lines.append("| %s | %s | %s | %s | %s | %s | %s | %s | %s / %s MiB | %s |" % (
            name, t("mygl-1t"), t("osmesa-1t"), ("%.2f" % r["1t"]) if "1t" in r else "—",
            t("mygl-mt"), t("osmesa-mt"), ("%.2f" % r["mt"]) if "mt" in r else "—", t("osmesa-native"),
            rss("mygl-1t"), rss("osmesa-1t"), ident_s))
        if w["check"].get("mygl_problem"):
            notes.append("- **%s**: mygl skipped — %s" % (name, w["check"]["mygl_problem"]))
        if w["check"].get("osmesa_native_identical_to_sse41") is False:
            notes.append("- %s: OSMesa without GALLIUM_OVERRIDE_CPU_CAPS gives different pixels "
                         "(that is why the override is set)" % name)
    if "glm" in results:
        g = results["glm"]
        lines += ["", "matrix workload with glm::rotate (same 1 000 000 pairs): %s; mygl 1t / glm = %s." % (
            fmt_stat(g["time"]), ("%.2f" % g["ratio_mygl_1t"]) if g.get("ratio_mygl_1t") else "—")]
    st = results["workloads"].get("startup")
    if st:
        lines += ["", "Startup (spawn to first finished frame; spawn to exit), median [min–max]:"]
        for cfg, c in st["summary"]["configs"].items():
            lines.append("- %s: first frame %s; exit %s; spawn→main %s" % (
                cfg, fmt_stat(c["time"]), fmt_stat(c["spawn_to_exit"]), fmt_stat(c["spawn_to_main"])))
    if results.get("micro"):
        lines += ["", "Google Benchmark micro-benchmarks (one thread, real time per iteration):", "",
                  "| benchmark | mygl | OSMesa |", "|---|---|---|"]
        mm, mo = results["micro"].get("mygl", {}), results["micro"].get("osmesa", {})
        for b in sorted(set(mm) | set(mo)):
            if b == "error":
                continue

            def f(d):
                return "%.4g %s" % (d[b]["real_time"], d[b]["time_unit"]) if b in d else "—"
            lines.append("| %s | %s | %s |" % (b, f(mm), f(mo)))
    if notes:
        lines += ["", "Notes:"] + notes
    return "\n".join(lines) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", help="build directory (reads <build>/bench/bench_manifest.json)")
    ap.add_argument("--manifest", help="path of bench_manifest.json (instead of --build)")
    ap.add_argument("--out", help="output directory for results.json and results.md "
                                  "(default <build>/bench/results)")
    ap.add_argument("--reps", type=int, default=5, help="rounds of interleaved processes (default 5)")
    ap.add_argument("--min-time", type=float, default=0.5, help="seconds of timed frames per process (0.5)")
    ap.add_argument("--workloads", help="comma-separated subset")
    ap.add_argument("--no-native", action="store_true", help="skip the OSMesa run without the sse4.1 override")
    ap.add_argument("--no-micro", action="store_true", help="skip the Google Benchmark micro-benchmarks")
    ap.add_argument("--smoke", action="store_true",
                    help="correctness only: every workload once per build, identical pixels required "
                         "where mygl has what the workload needs; exit 1 otherwise")
    args = ap.parse_args()
    if not args.manifest:
        if not args.build:
            ap.error("give --build or --manifest")
        args.manifest = os.path.join(args.build, "bench", "bench_manifest.json")
    with open(args.manifest) as f:
        manifest = json.load(f)
    out_dir = args.out or os.path.join(os.path.dirname(os.path.abspath(args.manifest)), "results")
    names = list(manifest["workloads"])
    if args.workloads:
        names = [n for n in args.workloads.split(",") if n in manifest["workloads"]]
    libmygl = manifest.get("libmygl")

    def log(msg):
        print(msg, file=sys.stderr, flush=True)

    failures = []
    results = {"date": datetime.datetime.now().isoformat(timespec="seconds"), "machine": machine_info(),
               "reps": args.reps, "min_time": args.min_time,
               "configs": {c[0]: {"build": c[1], "env": c[2], "label": c[3]} for c in CONFIGS},
               "workloads": {}}
    with tempfile.TemporaryDirectory(prefix="mygl-bench-") as tmp:
        for name in names:
            paths = manifest["workloads"][name]
            problem = mygl_problem(paths.get("mygl"), paths.get("mygl_objects"), libmygl)
            log("%s: checking pixels%s" % (name, "" if not problem else " (OSMesa only: %s)" % problem))
            check = check_workload(name, paths, libmygl, problem, tmp, 1 if args.smoke else 2, log)
            mygl_ok = not check.get("mygl_problem")
            line = "%-10s pixels identical: %s" % (name, yes_no(check.get("identical_1t")) if mygl_ok else "—")
            if mygl_ok and check.get("identical_mt") is not None:
                line += " (default threads: %s)" % yes_no(check.get("identical_mt"))
            if check.get("mygl_problem"):
                line += "   [mygl skipped: %s]" % check["mygl_problem"]
            print(line, flush=True)
            if check.get("osmesa_problem"):
                failures.append("%s: %s" % (name, check["osmesa_problem"]))
            if mygl_ok and not (check.get("identical_1t") and check.get("identical_mt", True)):
                failures.append("%s: mygl and OSMesa final frames differ (%s bytes)" % (
                    name, check.get("differing_bytes_1t", "?")))
            if check.get("mygl_failed_run") and not check["mygl_problem"].startswith("mygl renders a GL error"):
                failures.append("%s: %s" % (name, check["mygl_problem"]))
            rec = {"description": DESCRIPTIONS.get(name, ""), "check": check}
            if not args.smoke:
                configs = [c[0] for c in CONFIGS if not (c[1] == "mygl" and not mygl_ok)
                           and not (args.no_native and c[0] == "osmesa-native")]
                rec["samples"] = time_workload(name, paths, configs, args.reps * (2 if name == "startup" else 1),
                                               args.min_time, log)
                rec["summary"] = summarise(name, check, rec["samples"])
            results["workloads"][name] = rec

    if args.smoke:
        if failures:
            print("\nFAILED:\n  " + "\n  ".join(failures))
            return 1
        print("\nbench_smoke: every build ran; pixels identical wherever mygl supports the workload")
        return 0

    if manifest.get("glm") and os.path.exists(manifest["glm"]) and "matrix" in results["workloads"]:
        log("matrix: glm::rotate")
        g = time_glm(manifest["glm"], args.reps, args.min_time)
        results["glm"] = {"samples": g, "time": stats(g)}
        mc = results["workloads"]["matrix"]["summary"]["configs"].get("mygl-1t")
        if g and mc:
            results["glm"]["ratio_mygl_1t"] = mc["time"]["median"] / statistics.median(g)
        oc = results["workloads"]["matrix"]["summary"]["configs"].get("osmesa-1t")
        if g and oc:
            results["glm"]["ratio_osmesa_1t"] = oc["time"]["median"] / statistics.median(g)
    if not args.no_micro:
        log("micro-benchmarks")
        results["micro"] = run_micro(manifest, 0.2)
    results["machine"]["loadavg_end"] = open("/proc/loadavg").read().split()[:3]

    md = markdown(results)
    os.makedirs(out_dir, exist_ok=True)
    with open(os.path.join(out_dir, "results.json"), "w") as f:
        json.dump(results, f, indent=1)
    with open(os.path.join(out_dir, "results.md"), "w") as f:
        f.write(md)
    print()
    print(md)
    print("results written to %s/results.{json,md}" % out_dir)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
