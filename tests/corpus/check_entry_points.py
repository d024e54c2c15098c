#!/usr/bin/env python3
"""check_entry_points.py — every GL 1.1 entry point of Mesa's GL/gl.h (the declarations before its
"OpenGL 1.2" section) and every GLU 1.3 entry point of GL/glu.h must be a defined dynamic symbol of
libmygl (nm -D --defined-only).  Prints the missing ones, grouped, and fails if there are any; also reports
(without failing) how many GL 1.2/1.3 entry points of gl.h libmygl exports."""
import argparse
import re
import subprocess
import sys

DECL = re.compile(r"GLAPI\s+[\w\s\*]*?GLAPIENTRY\s+(glu?[A-Za-z0-9_]+)\s*\(")


def names(text):
    return sorted(set(DECL.findall(text)))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--lib", required=True)
    ap.add_argument("--gl-h", required=True)
    ap.add_argument("--glu-h", required=True)
    a = ap.parse_args()

    gl = open(a.gl_h, encoding="utf-8", errors="replace").read()
    cut = gl.find(" * OpenGL 1.2")
    if cut < 0:
        sys.exit("check_entry_points: no 'OpenGL 1.2' section in " + a.gl_h)
    gl11 = [n for n in names(gl[:cut]) if n.startswith("gl")]
    end13 = gl.find(" * GL_ARB_multitexture")
    gl1213 = [n for n in names(gl[cut:end13 if end13 > 0 else len(gl)]) if n.startswith("gl")]
    glu = [n for n in names(open(a.glu_h, encoding="utf-8", errors="replace").read()) if n.startswith("glu")]
    if len(gl11) < 300 or len(glu) < 50:
        sys.exit("check_entry_points: found only %d GL 1.1 and %d GLU names: parser broken?" % (len(gl11), len(glu)))

    out = subprocess.run(["nm", "-D", "--defined-only", a.lib], check=True, capture_output=True, text=True).stdout
    exported = {line.split()[-1].split("@")[0] for line in out.splitlines() if line.strip()}

    failed = False
    for label, wanted in (("GL 1.1", gl11), ("GLU 1.3", glu)):
        missing = [n for n in wanted if n not in exported]
        print("%s: %d entry points, %d exported, %d missing" % (label, len(wanted), len(wanted) - len(missing),
                                                               len(missing)))
        if missing:
            failed = True
            print("  missing: " + " ".join(missing))
    extra = [n for n in gl1213 if n in exported]
    print("(info) GL 1.2/1.3 entry points of gl.h: %d, exported %d" % (len(gl1213), len(extra)))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
