#!/usr/bin/env python3
"""Differential fuzzing driver: runs the same generated GL call sequences on mygl and on OSMesa, compares.

    fuzz_driver.py --ref fuzz_run_osmesa --test fuzz_run_mygl --seeds 0 300 [--reduce N] [--out DIR]
    fuzz_driver.py --ref ... --test ... --calls FILE [FILE...]      (regression call lists: each must agree)
    fuzz_driver.py --ref ... --test ... --reduce-seed S             (print the minimal diverging call list)

Generator options after '--' are passed to both runners (e.g. -- --disable specials --max-calls 120).

Each seed's output is split into classes, compared separately:
    crash   a runner died (signal, exit status, no 'end' line) on that seed
    error   the glGetError sequence (lines 'E', 'F')
    state   query results during the sequence ('Q') and the final state ('S')
    image   the final colour buffer digest ('I')
    depth   the final depth buffer digest ('D')
A divergent seed is reported with its classes and the first differing line of each; with --reduce N the first N
divergent seeds are reduced (delta debugging, ddmin, over the call list, keeping the same class diverging) and
the minimal call list is printed and written to DIR/seed<S>.<class>.calls, ready for tests/fuzz/regressions/.
Exit status: 0 all agree, 1 divergences, 2 a runner could not be used.
"""

import argparse
import os
import subprocess
import sys
import tempfile
import time

CLASSES = ("crash", "error", "state", "image", "depth")
CLASS_OF = {"E": "error", "F": "error", "Q": "state", "S": "state", "I": "image", "D": "depth", "X": "crash",
            "P": "image", "Z": "depth"}

ENV = dict(os.environ)
ENV.setdefault("GALLIUM_OVERRIDE_CPU_CAPS", "sse4.1")
ENV.setdefault("LP_NUM_THREADS", "0")   # tiny buffers: llvmpipe's rasterizer threads only cost time


def run(exe, args, timeout=600):
    try:
        p = subprocess.run([exe] + args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=ENV, timeout=timeout)
        return p.returncode, p.stdout.decode("utf-8", "replace").splitlines(), p.stderr.decode("utf-8", "replace")
    except subprocess.TimeoutExpired:
        return -999, [], "timeout"


def split_blocks(lines):
    """{seed: [lines]} for complete blocks, plus the seed of an unterminated block (a crash), or None."""
    blocks, cur, name = {}, None, None
    for ln in lines:
        if ln.startswith("seed "):
            name, cur = ln[5:], []
        elif ln.startswith("end ") and cur is not None:
            blocks[name] = cur
            cur = None
        elif cur is not None:
            cur.append(ln)
    return blocks, (name if cur is not None else None)


def classify(ref, test):
    """{class: (ref line, test line)} for each class whose lines differ."""
    out = {}
    for cls in CLASSES[1:]:
        r = [ln for ln in ref if CLASS_OF.get(ln[:1]) == cls]
        t = [ln for ln in test if CLASS_OF.get(ln[:1]) == cls]
        if r != t:
            for k in range(max(len(r), len(t))):
                a = r[k] if k < len(r) else "<missing>"
                b = t[k] if k < len(t) else "<missing>"
                if a != b:
                    out[cls] = (a, b)
                    break
    x = [ln for ln in test if ln.startswith("X")] + [ln for ln in ref if ln.startswith("X")]
    if x:
        out["crash"] = (x[0], x[0])
    return out


def run_range(exe, first, count, gen_args):
    """Run seeds [first, first+count) on exe; a crash is recorded and the run resumes after the crashing seed."""
    blocks, crashes = {}, {}
    s = first
    while s < first + count:
        rc, lines, err = run(exe, gen_args + ["--seeds", str(s), str(first + count - s)])
        b, open_seed = split_blocks(lines)
        blocks.update(b)
        if rc == 0 and open_seed is None:
            break
        bad = int(open_seed) if open_seed is not None else (max(map(int, b)) + 1 if b else s)
        crashes[str(bad)] = f"exit {rc}: " + (err.strip().splitlines() or ["(no stderr)"])[-1][:200]
        s = bad + 1
    return blocks, crashes


def compare_calls(ref, test, path, gen_args):
    """Classes diverging on one call-list file ('crash' when either runner fails)."""
    rr, rl, re_ = run(ref, gen_args + ["--calls", path])
    tr, tl, te = run(test, gen_args + ["--calls", path])
    if rr != 0:
        return None   # the reference itself fails: not a usable case
    if tr != 0:
        return {"crash": ("reference ok", f"mygl exit {tr}: {te.strip()[-200:]}")}
    rb, _ = split_blocks(rl)
    tb, _ = split_blocks(tl)
    return classify(rb.get("file", []), tb.get("file", []))


def read_calls(path):
    with open(path) as f:
        lines = [ln.rstrip("\n") for ln in f if ln.strip() and not ln.startswith("#")]
    header = [ln for ln in lines if ln.startswith("buffer")]
    calls = [ln for ln in lines if ln.startswith("call")]
    return (header[0] if header else "buffer 16 16 24"), calls


def write_calls(path, header, calls, comment=None):
    with open(path, "w") as f:
        if comment:
            for c in comment.splitlines():
                f.write(f"# {c}\n")
        f.write(header + "\n")
        for c in calls:
            f.write(c + "\n")


def ddmin(calls, diverges):
    """Zeller's ddmin: a 1-minimal sub-list of calls for which diverges() holds."""
    n = 2
    while len(calls) >= 2:
        chunk = max(1, len(calls) // n)
        subsets = [calls[i:i + chunk] for i in range(0, len(calls), chunk)]
        reduced = False
        for k, sub in enumerate(subsets):
            if diverges(sub):
                calls, n, reduced = sub, 2, True
                break
        if not reduced:
            for k in range(len(subsets)):
                comp = [c for j, s in enumerate(subsets) if j != k for c in s]
                if diverges(comp):
                    calls, n, reduced = comp, max(n - 1, 2), True
                    break
        if not reduced:
            if n >= len(calls):
                break
            n = min(len(calls), 2 * n)
    if len(calls) == 1:
        return calls
    return calls


def reduce_seed(ref, test, seed, cls, gen_args, tmpdir):
    rc, lines, err = run(ref, gen_args + ["--seed", str(seed), "--dump"])
    if rc != 0:
        return None, None
    header = lines[0]
    calls = [ln for ln in lines[1:] if ln.startswith("call")]
    path = os.path.join(tmpdir, "try.calls")
    tries = [0]

    def diverges(sub):
        tries[0] += 1
        write_calls(path, header, sub)
        d = compare_calls(ref, test, path, gen_args)
        return d is not None and cls in d

    if not diverges(calls):
        return header, None
    small = ddmin(calls, diverges)
    # Smaller buffer, when the divergence survives it.
    for hdr in ("buffer 16 16 " + header.split()[3], header):
        write_calls(path, hdr, small)
        d = compare_calls(ref, test, path, gen_args)
        if d is not None and cls in d:
            header = hdr
            break
    return header, small


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--ref", required=True)
    ap.add_argument("--test", required=True)
    ap.add_argument("--seeds", nargs=2, type=int, metavar=("FIRST", "COUNT"))
    ap.add_argument("--calls", nargs="+")
    ap.add_argument("--reduce", type=int, default=0, help="reduce the first N divergent seeds")
    ap.add_argument("--reduce-seed", type=int)
    ap.add_argument("--out", default=None, help="directory for reduced call lists")
    ap.add_argument("--chunk", type=int, default=500, help="seeds per runner process")
    ap.add_argument("gen_args", nargs="*", help="after --: generator options for both runners")
    a = ap.parse_args()
    gen_args = a.gen_args
    tmpdir = tempfile.mkdtemp(prefix="mygl-fuzz.")
    outdir = a.out or tmpdir
    os.makedirs(outdir, exist_ok=True)

    if a.calls:
        bad = 0
        for path in a.calls:
            d = compare_calls(a.ref, a.test, path, gen_args)
            name = os.path.basename(path)
            if d is None:
                print(f"{name}: the reference runner fails on this call list")
                bad = max(bad, 2)
            elif d:
                bad = max(bad, 1)
                for cls, (r, t) in d.items():
                    print(f"{name}: DIVERGES ({cls})\n    osmesa: {r}\n    mygl:   {t}")
            else:
                print(f"{name}: agrees")
        print(f"regressions: {len(a.calls)} call list(s), {'all agree' if bad == 0 else 'FAILED'}")
        return bad

    if a.reduce_seed is not None:
        rb, _ = run_range(a.ref, a.reduce_seed, 1, gen_args)
        tb, tc = run_range(a.test, a.reduce_seed, 1, gen_args)
        d = classify(rb.get(str(a.reduce_seed), []), tb.get(str(a.reduce_seed), []))
        if tc:
            d["crash"] = ("", tc[str(a.reduce_seed)])
        if not d:
            print(f"seed {a.reduce_seed}: no divergence")
            return 0
        for cls in d:
            header, small = reduce_seed(a.ref, a.test, a.reduce_seed, cls, gen_args, tmpdir)
            report_reduced(a.reduce_seed, cls, header, small, outdir, gen_args)
        return 1

    first, count = a.seeds
    t0 = time.time()
    ref_blocks, ref_crashes, test_blocks, test_crashes = {}, {}, {}, {}
    for s in range(first, first + count, a.chunk):
        n = min(a.chunk, first + count - s)
        b, c = run_range(a.ref, s, n, gen_args)
        ref_blocks.update(b); ref_crashes.update(c)
        b, c = run_range(a.test, s, n, gen_args)
        test_blocks.update(b); test_crashes.update(c)
    if ref_crashes:
        print(f"note: the reference (OSMesa) failed on {len(ref_crashes)} seed(s), not compared: "
              + ", ".join(sorted(ref_crashes, key=int)[:20]))
    divergent = []
    counts = {c: 0 for c in CLASSES}
    for s in range(first, first + count):
        key = str(s)
        if key in ref_crashes:
            continue
        if key in test_crashes:
            d = {"crash": ("(runs)", test_crashes[key])}
        else:
            d = classify(ref_blocks.get(key, []), test_blocks.get(key, []))
        if d:
            divergent.append((s, d))
            for cls in d:
                counts[cls] += 1
    dt = time.time() - t0
    print(f"fuzz_vs_osmesa: {count} seeds from {first} in {dt:.1f} s: {len(divergent)} divergent "
          f"({', '.join(f'{c} {n}' for c, n in counts.items() if n) or 'none'})")
    for s, d in divergent[:50]:
        for cls, (r, t) in d.items():
            print(f"  seed {s}: {cls}\n      osmesa: {r[:160]}\n      mygl:   {t[:160]}")
    if len(divergent) > 50:
        print(f"  ... and {len(divergent) - 50} more")
    for s, d in divergent[:a.reduce]:
        cls = next(c for c in CLASSES if c in d)
        header, small = reduce_seed(a.ref, a.test, s, cls, gen_args, tmpdir)
        report_reduced(s, cls, header, small, outdir, gen_args)
    if divergent:
        print(f"reproduce one seed: fuzz_driver.py --ref ... --test ... --reduce-seed S"
              + (" -- " + " ".join(gen_args) if gen_args else ""))
    return 1 if divergent else 0


def report_reduced(seed, cls, header, small, outdir, gen_args):
    if small is None:
        print(f"  seed {seed} ({cls}): not reproducible from its call list (needs the context or a runner fault)")
        return
    path = os.path.join(outdir, f"seed{seed}.{cls}.calls")
    write_calls(path, header, small, comment=f"fuzz seed {seed}, diverging class: {cls}, reduced by ddmin"
                + (f"\ngenerator options: {' '.join(gen_args)}" if gen_args else ""))
    print(f"  seed {seed} ({cls}) reduced to {len(small)} call(s), written to {path}:")
    print("      " + header)
    for c in small:
        print("      " + c)


if __name__ == "__main__":
    sys.exit(main())
