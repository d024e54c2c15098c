#!/usr/bin/env python3
"""egl_matches_osmesa: every scene rendered by scene-runner-egl (llvmpipe through EGL) against the OSMesa
references (reference_images/, which references_match_osmesa ties to the live OSMesa).

Prints one line per scene (differing pixels), then a summary.  Passes when every scene has 0 differing
pixels, except the scenes in known_differences.txt, which may differ by at most the measured count.
With --target fbo it renders into a framebuffer object instead of a pbuffer (measurement only: --report).
"""
import argparse
import os
import re
import subprocess
import sys


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--runner", required=True)
    ap.add_argument("--compare", required=True)
    ap.add_argument("--references", required=True)
    ap.add_argument("--outdir", required=True)
    ap.add_argument("--known", required=True)
    ap.add_argument("--target", default="pbuffer", choices=["pbuffer", "fbo"])
    ap.add_argument("--report", action="store_true", help="only print the table, always exit 0")
    a = ap.parse_args()

    known = {}
    with open(a.known) as f:
        for line in f:
            if line.strip() and not line.startswith("#"):
                name, count, reason = line.rstrip("\n").split("\t", 2)
                known[name] = (int(count), reason)

    env = dict(os.environ, GALLIUM_OVERRIDE_CPU_CAPS="sse4.1", LIBGL_ALWAYS_SOFTWARE="1",
               EGL_PLATFORM="surfaceless", SCENE_RUNNER_EGL_TARGET=a.target)
    os.makedirs(a.outdir, exist_ok=True)
    info = subprocess.run([a.runner, "--info"], env=env, capture_output=True, text=True)
    print(info.stdout.rstrip())
    if info.returncode != 0 or "llvmpipe" not in info.stdout:
        print(f"egl_matches_osmesa: FAIL: the EGL context is not llvmpipe: {info.stderr.strip()}")
        return 1
    r = subprocess.run([a.runner, "--all", "--outdir", a.outdir], env=env, capture_output=True, text=True)
    if r.returncode != 0:
        print(r.stdout + r.stderr)
        print("egl_matches_osmesa: FAIL: scene-runner-egl failed")
        return 1

    names = sorted(n[:-4] for n in os.listdir(a.references) if n.endswith(".png"))
    bad, identical, differing = [], 0, []
    for name in names:
        c = subprocess.run([a.compare, os.path.join(a.references, name + ".png"),
                            os.path.join(a.outdir, name + ".png")], capture_output=True, text=True)
        m = re.search(r"differing pixels:\s+(\d+)", c.stdout)
        if not m:
            bad.append(f"{name}: cannot compare: {c.stdout.strip()} {c.stderr.strip()}")
            continue
        n = int(m.group(1))
        limit, reason = known.get(name, (0, ""))
        status = "ok" if n <= limit else "FAIL"
        print(f"{name:28s} {n:6d} differing pixels  {status}{'  (known: ' + reason + ')' if n and name in known else ''}")
        if n == 0:
            identical += 1
        else:
            differing.append(name)
        if n > limit:
            bad.append(f"{name}: {n} differing pixels, {limit} allowed")
    print(f"EGL ({a.target}) vs OSMesa: {identical} of {len(names)} scenes identical; "
          f"differing: {', '.join(differing) or 'none'}")
    if a.report:
        return 0
    for b in bad:
        print("egl_matches_osmesa: FAIL: " + b)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
