#!/usr/bin/env python3
"""Check mygl's public headers against the system (Mesa) headers.

Checks performed:

 1. Token values.  Every object-like macro defined in our gl.h, glu.h and
    osmesa.h that the system headers also define must have the same
    value.  Every token of OpenGL 1.0 - 1.5 found in the system headers
    (gl.h up to its extension sections; glext.h's GL_VERSION_1_2 ..
    GL_VERSION_1_5 and GL_ARB_imaging sections), a few later tokens that
    mygl supports, every GLU_ token of glu.h and every OSMESA_ token of
    osmesa.h must be present in ours.  The values are compared twice:
    by this script's own parser and by the C compiler (_Static_assert).

 2. Functions.  Every prototype in those same sections (plus glClampColor
    and glProvokingVertex) must be declared by our headers, and the system
    declarations are re-declared after including ours, so the C compiler
    rejects any signature that differs.

 3. Parsing.  A small C11 file and a small C++ file that include all three
    headers are compiled with -Wall -Wextra -Werror, once alone and once
    followed by the system <GL/glext.h> (if present).

Exit status: 0 on success, 1 on any failure, 77 when the system headers
needed for the comparison are not installed (CTest treats that as skip).
"""

import ast
import os
import re
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
OUR_INCLUDE = os.path.normpath(os.path.join(HERE, "..", "..", "mygl", "include"))
SYS_GL_DIR = os.environ.get("MYGL_SYSTEM_GL_DIR", "/usr/include/GL")

# Tokens beyond GL 1.5 that mygl declares and that must match.
EXTRA_GL_TOKENS = [
    "GL_CLAMP_VERTEX_COLOR", "GL_CLAMP_FRAGMENT_COLOR", "GL_CLAMP_READ_COLOR",
    "GL_FIXED_ONLY", "GL_PROVOKING_VERTEX", "GL_FIRST_VERTEX_CONVENTION",
    "GL_LAST_VERTEX_CONVENTION",
]
EXTRA_GL_FUNCTIONS = ["glClampColor", "glProvokingVertex"]

GLEXT_SECTIONS = ["GL_VERSION_1_2", "GL_VERSION_1_3", "GL_VERSION_1_4",
                  "GL_VERSION_1_5", "GL_ARB_imaging"]


# --------------------------------------------------------------------------
# Small C header parsing helpers
# --------------------------------------------------------------------------

def read(path):
    with open(path, encoding="utf-8", errors="replace") as f:
        return f.read()


def strip_comments(text):
    text = re.sub(r"/\*.*?\*/", lambda m: "\n" * m.group(0).count("\n"), text, flags=re.S)
    return re.sub(r"//[^\n]*", "", text)


def join_continuations(text):
    return text.replace("\\\n", " ")


def parse_defines(text):
    """Return {name: value-text} for object-like macros with a value."""
    out = {}
    for line in join_continuations(strip_comments(text)).splitlines():
        m = re.match(r"\s*#\s*define\s+([A-Za-z_]\w*)(?!\()\s+(.+?)\s*$", line)
        if m:
            out.setdefault(m.group(1), m.group(2))
    return out


def code_only(text):
    """Comments and preprocessor lines removed."""
    lines = join_continuations(strip_comments(text)).splitlines()
    return "\n".join(l for l in lines if not l.lstrip().startswith("#"))


def declarations(text):
    """Return {function name: declaration text} for GLAPI prototypes."""
    out = {}
    for m in re.finditer(r"\bGLAPI\b[^;{}]*?;", code_only(text)):
        decl = " ".join(m.group(0).split())
        name = re.match(r"GLAPI\b[^(]*?\b([A-Za-z_]\w*)\s*\(", decl)
        if name:
            out.setdefault(name.group(1), decl)
    return out


def typedefs(text):
    return [" ".join(m.group(0).split())
            for m in re.finditer(r"\btypedef\b[^;{}]*;", code_only(text))]


def section(text, macro):
    """Body of an '#ifndef MACRO ... #endif /* MACRO */' block (or '')."""
    m = re.search(r"#ifndef\s+%s\b(.*?)#endif\s*/\*\s*%s\s*\*/" % (macro, macro), text, re.S)
    return m.group(1) if m else ""


_NUM_RE = re.compile(r"^(0[xX][0-9a-fA-F]+|\d+)[uUlL]*$")
_FLOAT_RE = re.compile(r"^(\d+\.\d*|\.\d+|\d+)([eE][-+]?\d+)?[fFlL]?$")


def _eval_expr(node):
    if isinstance(node, ast.Expression):
        return _eval_expr(node.body)
    if isinstance(node, ast.Constant) and isinstance(node.value, (int, float)):
        return node.value
    if isinstance(node, ast.UnaryOp) and isinstance(node.op, (ast.Invert, ast.USub, ast.UAdd)):
        v = _eval_expr(node.operand)
        return ~v if isinstance(node.op, ast.Invert) else (-v if isinstance(node.op, ast.USub) else v)
    if isinstance(node, ast.BinOp):
        a, b = _eval_expr(node.left), _eval_expr(node.right)
        ops = {ast.BitOr: lambda: a | b, ast.BitAnd: lambda: a & b, ast.BitXor: lambda: a ^ b,
               ast.LShift: lambda: a << b, ast.RShift: lambda: a >> b,
               ast.Add: lambda: a + b, ast.Sub: lambda: a - b, ast.Mult: lambda: a * b}
        if type(node.op) in ops:
            return ops[type(node.op)]()
    raise ValueError("unsupported expression")


def resolve(name, table, depth=0):
    """Numeric value of macro NAME using TABLE, or None."""
    if depth > 20 or name not in table:
        return None
    raw = table[name].strip()
    while raw.startswith("(") and raw.endswith(")") and raw.count("(") == 1:
        raw = raw[1:-1].strip()
    if _NUM_RE.match(raw):
        return int(re.sub(r"[uUlL]+$", "", raw), 0) if not re.match(r"^0\d", raw) \
            else int(re.sub(r"[uUlL]+$", "", raw), 8)
    if _FLOAT_RE.match(raw):
        return float(raw.rstrip("fFlL"))
    if re.match(r"^[A-Za-z_]\w*$", raw):
        return resolve(raw, table, depth + 1)
    # Simple constant expression: substitute identifiers, drop suffixes.
    expr = raw
    for ident in set(re.findall(r"\b[A-Za-z_]\w*\b", raw)):
        v = resolve(ident, table, depth + 1)
        if v is None:
            return None
        expr = re.sub(r"\b%s\b" % ident, repr(v), expr)
    expr = re.sub(r"\b(0[xX][0-9a-fA-F]+|\d+)[uUlL]+\b", r"\1", expr)
    try:
        return _eval_expr(ast.parse(expr, mode="eval"))
    except (SyntaxError, ValueError):
        return None


def c_literal(value):
    if isinstance(value, float):
        return repr(value)
    return "%dULL" % value if value >= 0 else "(%d)" % value


# --------------------------------------------------------------------------
# Compiler helpers
# --------------------------------------------------------------------------

def compile_source(compiler, flags, source, suffix, tmpdir):
    path = os.path.join(tmpdir, "check%s" % suffix)
    with open(path, "w") as f:
        f.write(source)
    cmd = [compiler] + flags + [path]
    proc = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                          universal_newlines=True)
    return proc.returncode == 0, " ".join(cmd), proc.stdout


def find_compiler(env_name, default):
    name = os.environ.get(env_name, default)
    return shutil.which(name.split()[0]) and name


PARSE_TEST_BODY = r"""
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
%(extra)s

/* Tokens must be usable as integer constant expressions. */
static int classify(GLenum e)
{
    switch (e) {
    case GL_TRIANGLES:        return 1;
    case GL_TEXTURE_CUBE_MAP: return 2;
    case GL_ARRAY_BUFFER:     return 3;
    case GLU_TESS_WINDING_ODD: return 4;
    case OSMESA_RGBA:         return 5;
    default:                  return 0;
    }
}

int main(void)
{
    GLUquadric *q = (GLUquadric *)0;
    OSMesaContext ctx = (OSMesaContext)0;
    PFNGLACTIVETEXTUREPROC active = glActiveTexture;
    OSMESAproc proc = (OSMESAproc)0;
    void (GLAPIENTRY *draw)(GLenum, GLint, GLsizei) = glDrawArrays;
    (void)q; (void)ctx; (void)active; (void)proc; (void)draw;
    return classify(GL_TRIANGLES) + (int)sizeof(GLintptr) + (int)sizeof(GLUnurbsObj *);
}
"""


# --------------------------------------------------------------------------
# Main
# --------------------------------------------------------------------------

def main():
    ours_paths = {h: os.path.join(OUR_INCLUDE, "GL", h) for h in ("gl.h", "glu.h", "osmesa.h")}
    sys_paths = {h: os.path.join(SYS_GL_DIR, h) for h in ("gl.h", "glext.h", "glu.h", "osmesa.h")}
    for p in ours_paths.values():
        if not os.path.isfile(p):
            print("FAIL: missing our header %s" % p)
            return 1
    missing_sys = [p for p in sys_paths.values() if not os.path.isfile(p)]
    if missing_sys:
        print("SKIP: system headers not found: %s" % ", ".join(missing_sys))
        return 77

    ours_text = {h: read(p) for h, p in ours_paths.items()}
    sys_text = {h: read(p) for h, p in sys_paths.items()}
    failures = []

    # ---- token tables ---------------------------------------------------
    ours_defs = {}
    for h in ("gl.h", "glu.h", "osmesa.h"):
        for k, v in parse_defines(ours_text[h]).items():
            ours_defs.setdefault(k, v)
    sys_defs = {}
    for h in ("gl.h", "glext.h", "glu.h", "osmesa.h"):
        for k, v in parse_defines(sys_text[h]).items():
            sys_defs.setdefault(k, v)

    gl_core = sys_text["gl.h"]
    cut = gl_core.find("#ifndef GL_ARB_multitexture")
    if cut < 0:
        failures.append("cannot locate the end of the core part of system gl.h")
    else:
        gl_core = gl_core[:cut]
    glext_core = "\n".join(section(sys_text["glext.h"], s) for s in GLEXT_SECTIONS)
    if not all(section(sys_text["glext.h"], s) for s in GLEXT_SECTIONS):
        failures.append("cannot locate all GL_VERSION_1_x sections in system glext.h")

    required = {}  # name -> where it comes from
    for name in parse_defines(gl_core):
        if name.startswith("GL_"):
            required.setdefault(name, "gl.h")
    for name in parse_defines(glext_core):
        if name.startswith("GL_"):
            required.setdefault(name, "glext.h")
    for name in EXTRA_GL_TOKENS:
        required.setdefault(name, "glext.h (extra)")
    for name in parse_defines(sys_text["glu.h"]):
        if name.startswith("GLU_"):
            required.setdefault(name, "glu.h")
    for name in parse_defines(sys_text["osmesa.h"]):
        if name.startswith("OSMESA_"):
            required.setdefault(name, "osmesa.h")

    missing = sorted(n for n in required if n not in ours_defs)
    for n in missing:
        failures.append("missing token %s (from system %s)" % (n, required[n]))

    compared = 0
    static_asserts = []
    for name in sorted(ours_defs):
        if name not in sys_defs:
            continue
        mine = resolve(name, ours_defs)
        theirs = resolve(name, sys_defs)
        if theirs is None:
            continue          # not a numeric token in the system headers
        compared += 1
        if mine is None or mine != theirs:
            failures.append("value mismatch %s: ours %r (%s), system %r (%s)"
                            % (name, mine, ours_defs[name], theirs, sys_defs[name]))
        elif not isinstance(theirs, float):
            static_asserts.append("_Static_assert((%s) == %s, \"%s\");"
                                  % (name, c_literal(theirs), name))

    unknown = sorted(n for n in ours_defs if n not in sys_defs
                     and re.match(r"^(GL|GLU|OSMESA)_", n))

    # ---- functions ----------------------------------------------------------
    ours_funcs = {}
    for h in ("gl.h", "glu.h", "osmesa.h"):
        ours_funcs.update(declarations(ours_text[h]))
    sys_decls = {}
    sys_decls.update(declarations(gl_core))
    sys_decls.update(declarations(glext_core))
    all_glext = declarations(sys_text["glext.h"])
    for name in EXTRA_GL_FUNCTIONS:
        if name in all_glext:
            sys_decls[name] = all_glext[name]
        else:
            failures.append("system glext.h lacks %s" % name)
    sys_decls.update(declarations(sys_text["glu.h"]))
    sys_decls.update(declarations(sys_text["osmesa.h"]))

    for name in sorted(sys_decls):
        if name not in ours_funcs:
            failures.append("missing function %s" % name)
    for name in EXTRA_GL_FUNCTIONS:
        if name not in ours_funcs:
            failures.append("missing function %s" % name)

    # ---- compiler checks ------------------------------------------------------
    cc = find_compiler("CC", "cc")
    cxx = find_compiler("CXX", "c++")
    inc = "-I" + OUR_INCLUDE
    strict_c = ["-std=c11", "-Wall", "-Wextra", "-Werror", "-fsyntax-only", inc]
    strict_cxx = ["-std=c++11", "-Wall", "-Wextra", "-Werror", "-fsyntax-only", inc]
    compiles = 0
    with tempfile.TemporaryDirectory() as tmp:
        if not cc:
            failures.append("no C compiler found (set CC)")
        else:
            # Values, as the compiler sees them.
            src = "#include <GL/gl.h>\n#include <GL/glu.h>\n#include <GL/osmesa.h>\n" + \
                  "\n".join(static_asserts) + "\nint main(void) { return 0; }\n"
            ok, cmd, out = compile_source(cc.split()[0], cc.split()[1:] + strict_c, src, "_values.c", tmp)
            compiles += 1
            if not ok:
                failures.append("compiler value check failed: %s\n%s" % (cmd, out))

            # Signatures and types: re-declare the system's declarations.
            khr = os.path.isfile(os.path.join(os.path.dirname(SYS_GL_DIR), "KHR", "khrplatform.h"))
            lines = ["#include <GL/gl.h>", "#include <GL/glu.h>", "#include <GL/osmesa.h>"]
            if khr:
                lines.append("#include <KHR/khrplatform.h>")
            for td in typedefs(gl_core) + typedefs(sys_text["glu.h"]) + typedefs(sys_text["osmesa.h"]):
                if re.search(r"\b(GL\w+|_GLUfuncptr|OSMesaContext|OSMESAproc)\s*;$", td) \
                        or "_GLUfuncptr" in td or "OSMESAproc" in td:
                    if "PFN" not in td:
                        lines.append(td)
            if khr:
                for td in typedefs(glext_core + section(sys_text["glext.h"], "GL_VERSION_2_0")):
                    if "PFN" not in td:
                        lines.append(td)
            lines += [sys_decls[n] for n in sorted(sys_decls)]
            lines.append("int main(void) { return 0; }")
            ok, cmd, out = compile_source(cc.split()[0], cc.split()[1:] + ["-std=c11", "-fsyntax-only", inc],
                                          "\n".join(lines) + "\n", "_signatures.c", tmp)
            compiles += 1
            if not ok:
                failures.append("system declarations conflict with ours: %s\n%s" % (cmd, out))

        have_glext = os.path.isfile(sys_paths["glext.h"])
        variants = [("", "alone")]
        if have_glext:
            variants.append(("#include <GL/glext.h>", "followed by <GL/glext.h>"))
        for extra, what in variants:
            src = PARSE_TEST_BODY % {"extra": extra}
            if cc:
                ok, cmd, out = compile_source(cc.split()[0], cc.split()[1:] + strict_c, src, ".c", tmp)
                compiles += 1
                if not ok:
                    failures.append("C parse check (%s) failed: %s\n%s" % (what, cmd, out))
            if cxx:
                ok, cmd, out = compile_source(cxx.split()[0], cxx.split()[1:] + strict_cxx, src, ".cpp", tmp)
                compiles += 1
                if not ok:
                    failures.append("C++ parse check (%s) failed: %s\n%s" % (what, cmd, out))
            else:
                print("note: no C++ compiler found, C++ parse check skipped")

    # ---- report -------------------------------------------------------------
    print("our headers:    %s" % OUR_INCLUDE)
    print("system headers: %s" % SYS_GL_DIR)
    print("tokens required from system headers: %d" % len(required))
    print("token values compared:               %d" % compared)
    print("functions required / declared:       %d / %d" % (len(sys_decls), len(ours_funcs)))
    print("signatures checked by the compiler:  %d" % len(sys_decls))
    print("compilations run:                    %d" % compiles)
    if unknown:
        print("our tokens unknown to the system headers (not compared): %s" % " ".join(unknown))
    if failures:
        print("\nFAILED (%d problems):" % len(failures))
        for f in failures:
            print("  " + f)
        return 1
    print("OK")
    return 0


if __name__ == "__main__":
    sys.exit(main())
