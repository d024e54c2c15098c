#!/usr/bin/env python3
"""tests/dropin_binary driver: one binary linked against Mesa (-lOSMesa -lGLU), run twice.

1. as it is: it must load Mesa's libOSMesa/libGLU (from the system library directory);
2. with LD_LIBRARY_PATH=DROPIN_DIR: ldd and the program's own /proc/self/maps must show libOSMesa.so.8
   and libGLU.so.1 from DROPIN_DIR and nothing of Mesa (no libgallium, libglapi, libOpenGL).
The two PAM images must then have 0 differing pixels.  Exit 0 on success, 1 on any failure.
"""
import argparse
import os
import subprocess
import sys


def fail(msg):
    print(f"dropin_binary: FAIL: {msg}")
    sys.exit(1)


def read_pam(path):
    with open(path, "rb") as f:
        data = f.read()
    head, _, body = data.partition(b"ENDHDR\n")
    fields = dict(l.split(b" ", 1) for l in head.split(b"\n")[1:] if b" " in l)
    w, h = int(fields[b"WIDTH"]), int(fields[b"HEIGHT"])
    if len(body) != w * h * 4:
        fail(f"{path}: truncated image")
    return w, h, body


def run(prog, out, env):
    p = subprocess.run([prog, out], env=env, capture_output=True, text=True)
    sys.stdout.write(p.stdout)
    if p.returncode != 0:
        fail(f"{prog} exited {p.returncode}: {p.stderr.strip()}")
    return [l.split(": ", 1)[1] for l in p.stdout.splitlines() if l.startswith("loaded: ")]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--program", required=True)
    ap.add_argument("--dropin-dir", required=True)
    ap.add_argument("--outdir", required=True)
    a = ap.parse_args()
    dropin = os.path.realpath(a.dropin_dir)
    os.makedirs(a.outdir, exist_ok=True)

    base_env = {k: v for k, v in os.environ.items() if k != "LD_LIBRARY_PATH"}
    base_env["GALLIUM_OVERRIDE_CPU_CAPS"] = "sse4.1"
    mygl_env = dict(base_env, LD_LIBRARY_PATH=dropin)

    print("== Mesa (no LD_LIBRARY_PATH)")
    mesa_libs = run(a.program, os.path.join(a.outdir, "mesa.pam"), base_env)
    if not any("libOSMesa" in l and not l.startswith(dropin) for l in mesa_libs):
        fail("the plain run did not load Mesa's libOSMesa")

    print(f"== mygl (LD_LIBRARY_PATH={dropin})")
    ldd = subprocess.run(["ldd", a.program], env=mygl_env, capture_output=True, text=True).stdout
    print("ldd:\n" + ldd.rstrip())
    for soname in ("libOSMesa.so.8", "libGLU.so.1"):
        line = next((l for l in ldd.splitlines() if l.strip().startswith(soname)), "")
        if dropin not in line:
            fail(f"ldd resolves {soname} outside {dropin}: {line.strip()!r}")
    mygl_libs = run(a.program, os.path.join(a.outdir, "mygl.pam"), mygl_env)
    for soname in ("libOSMesa.so.8", "libGLU.so.1"):
        if not any(os.path.basename(l).startswith(soname) and l.startswith(dropin) for l in mygl_libs):
            fail(f"/proc/self/maps shows no {soname} from {dropin}")
    mesa_left = [l for l in mygl_libs if not l.startswith(dropin)]
    if mesa_left:
        fail(f"Mesa libraries still mapped in the mygl run: {mesa_left}")

    w1, h1, p1 = read_pam(os.path.join(a.outdir, "mesa.pam"))
    w2, h2, p2 = read_pam(os.path.join(a.outdir, "mygl.pam"))
    if (w1, h1) != (w2, h2):
        fail("image sizes differ")
    colours = len({p1[i:i + 4] for i in range(0, len(p1), 4)})
    if colours < 100:
        fail(f"the Mesa image has only {colours} colours: the scene did not render")
    differing = sum(1 for i in range(0, len(p1), 4) if p1[i:i + 4] != p2[i:i + 4])
    print(f"differing pixels: {differing} of {w1 * h1} (Mesa image: {colours} colours)")
    if differing:
        fail(f"{differing} pixels differ between Mesa and the mygl drop-in")
    print("dropin_binary: PASS")


if __name__ == "__main__":
    main()
