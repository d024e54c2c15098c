#!/usr/bin/env python3
"""Run one dump program built twice (reference: OSMesa+GLU, test: mygl) and compare their stdout.

Used by tests/matrix, tests/errors and tests/dropin. The dump programs print a line-oriented text format:

    ## <group header>            (context: a chain, a section)
    # <case description>         (context: the call whose result follows)
    <tag>:<kind> <tok> <tok> ...  data; kind f = float bits (8 hex digits), d = double bits (16 hex digits),
                                 i = int32 as 8 hex digits, e = GL error codes, anything else is compared raw
    summary <free text>          what was compared, echoed in the final message
    cases <N>                    last line, N > 0: the run completed

Modes:
    compare_outputs.py --name NAME --ref EXE --test EXE [--forbid-needed LIB ...] [--require-needed LIB ...]
        Runs both, compares line by line. Exit 0 when identical, 1 on any difference, 2 when a run failed
        (crash, non-zero exit, missing 'cases' line) or a linkage check failed.
    compare_outputs.py --name NAME --determinism EXE
        Runs EXE twice: it must complete and print the same output both times (tests the harness itself).
    compare_outputs.py --selftest
        Checks that this script detects differences, truncation and crashes.
"""

import argparse
import os
import re
import struct
import subprocess
import sys
import tempfile

MAX_REPORT = 20

GL_ERRORS = {
    0x0: "GL_NO_ERROR", 0x500: "GL_INVALID_ENUM", 0x501: "GL_INVALID_VALUE", 0x502: "GL_INVALID_OPERATION",
    0x503: "GL_STACK_OVERFLOW", 0x504: "GL_STACK_UNDERFLOW", 0x505: "GL_OUT_OF_MEMORY",
}


class RunError(Exception):
    pass


def run_program(exe, timeout):
    env = dict(os.environ)
    # Only llvmpipe reads it; it keeps the reference output independent of the CPU (no FMA).
    env.setdefault("GALLIUM_OVERRIDE_CPU_CAPS", "sse4.1")
    try:
        proc = subprocess.run([exe], stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=env, timeout=timeout)
    except subprocess.TimeoutExpired:
        raise RunError(f"{exe}: timed out after {timeout} s")
    except OSError as exc:
        raise RunError(f"{exe}: cannot run: {exc}")
    out = proc.stdout.decode("utf-8", errors="replace")
    lines = out.splitlines()
    problems = []
    if proc.returncode != 0:
        how = f"killed by signal {-proc.returncode}" if proc.returncode < 0 else f"exit status {proc.returncode}"
        problems.append(how)
    last = lines[-1] if lines else ""
    m = re.fullmatch(r"cases (\d+)", last)
    if not m or int(m.group(1)) <= 0:
        problems.append(f"output does not end with 'cases N' (N > 0); last line: {last[:120]!r}")
    if problems:
        err = proc.stderr.decode("utf-8", errors="replace").strip().splitlines()
        tail = "\n      ".join(err[-10:]) if err else "(no stderr)"
        raise RunError(f"{exe}: {'; '.join(problems)} after {len(lines)} lines of output\n"
                       f"    stderr tail:\n      {tail}")
    return lines, int(m.group(1))


def needed_libs(exe):
    """DT_NEEDED entries of an ELF file, read with the dynamic loader's listing (ldd)."""
    try:
        out = subprocess.run(["ldd", exe], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=60)
    except (OSError, subprocess.TimeoutExpired) as exc:
        raise RunError(f"ldd {exe} failed: {exc}")
    return [ln.strip().split()[0] for ln in out.stdout.decode(errors="replace").splitlines() if ln.strip()]


def check_linkage(exe, forbid, require):
    libs = needed_libs(exe)
    bad = [lib for lib in libs for f in forbid if os.path.basename(lib).startswith(f)]
    missing = [r for r in require if not any(os.path.basename(lib).startswith(r) for lib in libs)]
    if bad or missing:
        msg = []
        if bad:
            msg.append(f"links {', '.join(sorted(set(bad)))} (forbidden: the comparison would be OSMesa against itself)")
        if missing:
            msg.append(f"does not link {', '.join(missing)}")
        raise RunError(f"{exe}: " + "; ".join(msg))


def describe_token(kind, tok):
    try:
        if kind == "f" and len(tok) == 8:
            v = struct.unpack("<f", struct.pack("<I", int(tok, 16)))[0]
            return f"0x{tok} ({v!r})"
        if kind == "d" and len(tok) == 16:
            v = struct.unpack("<d", struct.pack("<Q", int(tok, 16)))[0]
            return f"0x{tok} ({v!r})"
        if kind == "i" and len(tok) == 8:
            v = int(tok, 16)
            return f"0x{tok} ({v - (1 << 32) if v >= 1 << 31 else v})"
        if kind == "e":
            v = int(tok, 16)
            return f"0x{v:x} ({GL_ERRORS.get(v, 'unknown')})"
    except ValueError:
        pass
    return tok


def ulp_distance(tok_a, tok_b):
    """Distance in units in the last place between two float bit patterns (None if not comparable)."""
    try:
        a, b = int(tok_a, 16), int(tok_b, 16)
    except ValueError:
        return None

    def ordered(u):
        return -(u & 0x7FFFFFFF) if u & 0x80000000 else u
    return abs(ordered(a) - ordered(b))


def explain(ref_line, test_line):
    """One line per differing token, decoded according to the line's kind."""
    rt, tt = ref_line.split(), test_line.split()
    tag = rt[0] if rt else ""
    kind = tag.split(":", 1)[1] if ":" in tag else ""
    if not rt or not tt or rt[0] != tt[0] or len(rt) != len(tt) or kind not in ("f", "d", "i", "e"):
        return []
    out = []
    for idx, (a, b) in enumerate(zip(rt[1:], tt[1:])):
        if a != b:
            extra = ""
            if kind == "f":
                d = ulp_distance(a, b)
                if d is not None:
                    extra = f", {d} ulp apart"
            out.append(f"        [{idx}] osmesa {describe_token(kind, a)}  mygl {describe_token(kind, b)}{extra}")
    return out


def line_tag(line):
    if line.startswith("#"):
        return "(case header: control flow diverged)"
    return line.split(" ", 1)[0] if line else "(empty)"


def compare(name, ref_lines, test_lines, ref_cases, ref_label="osmesa", test_label="mygl"):
    """Returns (number of differing lines, report lines)."""
    report = []
    group, desc = "", ""
    ndiff = 0
    by_tag = {}
    first_of_tag = {}
    seen_tags = set()
    shown = 0
    summary = next((ln[len("summary "):] for ln in ref_lines if ln.startswith("summary ")), f"{ref_cases} cases")
    n = min(len(ref_lines), len(test_lines))
    for i in range(n):
        r, t = ref_lines[i], test_lines[i]
        if r.startswith("## "):
            group, desc = r, ""
        elif r.startswith("# "):
            desc = r
        if r == t:
            continue
        ndiff += 1
        tag = line_tag(r)
        by_tag[tag] = by_tag.get(tag, 0) + 1
        entry = [f"  line {i + 1}:"]
        if group:
            entry.append(f"    {group}")
        if desc:
            entry.append(f"    {desc}")
        entry.append(f"    {ref_label:>6}: {r}")
        entry.append(f"    {test_label:>6}: {t}")
        entry.extend(explain(r, t))
        if shown < MAX_REPORT:
            report.extend(entry)
            shown += 1
        elif tag not in seen_tags:
            first_of_tag[tag] = entry
        seen_tags.add(tag)
    if len(ref_lines) != len(test_lines):
        extra = abs(len(ref_lines) - len(test_lines))
        ndiff += extra
        longer = ref_label if len(ref_lines) > len(test_lines) else test_label
        report.append(f"  output lengths differ: {ref_label} {len(ref_lines)} lines, {test_label} {len(test_lines)} lines "
                      f"({extra} extra lines from {longer}, counted as differences)")
    if first_of_tag:
        report.append("  first difference of each further kind:")
        for e in first_of_tag.values():
            report.extend(e)
    if by_tag:
        report.append("  differing lines by kind: " + ", ".join(f"{k} {v}" for k, v in sorted(by_tag.items())))
    head = f"{name}: {summary} compared ({ref_cases} cases, {len(ref_lines)} lines), {ndiff} differences"
    return ndiff, [head] + report


def selftest():
    """The comparer must notice a changed token, a missing line, a crash and a truncated output."""
    failures = []
    ref = ["summary 2 things", "## group 1", "# case a", "m:f 3f800000 00000000", "err:e 0", "cases 2"]
    same_n, _ = compare("self", ref, list(ref), 2)
    if same_n != 0:
        failures.append("identical outputs reported as different")
    changed = list(ref)
    changed[3] = "m:f 3f800001 00000000"
    n1, rep1 = compare("self", ref, changed, 2)
    if n1 != 1 or not any("1 ulp apart" in ln for ln in rep1) or not any("# case a" in ln for ln in rep1):
        failures.append(f"a one-ulp change was not reported with its case: {rep1}")
    n2, _ = compare("self", ref, ref[:3] + ref[4:], 2)
    if n2 == 0:
        failures.append("a missing line was not reported")
    with tempfile.TemporaryDirectory() as tmp:
        crash = os.path.join(tmp, "crash.sh")
        with open(crash, "w") as f:
            f.write("#!/bin/sh\necho 'm:f 0'\necho 'cases 1'\nkill -SEGV $$\n")
        trunc = os.path.join(tmp, "trunc.sh")
        with open(trunc, "w") as f:
            f.write("#!/bin/sh\necho 'm:f 0'\n")
        good = os.path.join(tmp, "good.sh")
        with open(good, "w") as f:
            f.write("#!/bin/sh\necho 'm:f 0'\necho 'cases 1'\n")
        for p in (crash, trunc, good):
            os.chmod(p, 0o755)
        for p, what in ((crash, "a crash"), (trunc, "a truncated output")):
            try:
                run_program(p, 30)
                failures.append(f"{what} was accepted")
            except RunError:
                pass
        try:
            run_program(good, 30)
        except RunError as exc:
            failures.append(f"a good run was rejected: {exc}")
    if failures:
        print("compare_outputs selftest FAILED:\n  " + "\n  ".join(failures))
        return 1
    print("compare_outputs selftest: 6 checks passed")
    return 0


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--name", default="compare")
    ap.add_argument("--ref", help="reference executable (OSMesa + GLU)")
    ap.add_argument("--test", help="executable under test (mygl)")
    ap.add_argument("--determinism", metavar="EXE", help="run EXE twice and require identical complete output")
    ap.add_argument("--forbid-needed", action="append", default=[], metavar="LIB",
                    help="fail if --test links a library whose file name starts with LIB")
    ap.add_argument("--require-needed", action="append", default=[], metavar="LIB",
                    help="fail unless --test links a library whose file name starts with LIB")
    ap.add_argument("--timeout", type=int, default=600)
    ap.add_argument("--selftest", action="store_true")
    args = ap.parse_args()

    if args.selftest:
        return selftest()
    try:
        if args.determinism:
            a, na = run_program(args.determinism, args.timeout)
            b, _ = run_program(args.determinism, args.timeout)
            ndiff, report = compare(args.name + " (run 1 vs run 2 of the same build)", a, b, na, "run1", "run2")
            print("\n".join(report))
            return 0 if ndiff == 0 else 1
        if not args.ref or not args.test:
            ap.error("--ref and --test are required")
        if args.forbid_needed or args.require_needed:
            check_linkage(args.test, args.forbid_needed, args.require_needed)
        ref, nref = run_program(args.ref, args.timeout)
        test, _ = run_program(args.test, args.timeout)
    except RunError as exc:
        print(f"{args.name}: FAILED TO RUN: {exc}")
        return 2
    ndiff, report = compare(args.name, ref, test, nref)
    print("\n".join(report))
    return 0 if ndiff == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
