#!/usr/bin/env python3
"""gen_api.py — generate mygl's API layer from its own GL/gl.h.

Every GL entry point declared in gl.h gets one exported wrapper (api_wrappers.c).  The library's
implementations are compiled with exec_names.h force-included, which renames each `glFoo` to a hidden
`exec_glFoo`; the wrapper calls it.  This single table gives:
  * display lists: a compilable command is recorded while glNewList is open (GL 1.5 §5.4) and replayed by
    dlist_replay() calling the exec_ function directly;
  * honest stubs: an entry point with no implementation links (weak reference) and raises
    GL_INVALID_OPERATION with a one-time message instead of doing nothing silently.

Usage: gen_api.py GL/gl.h OUTDIR
"""
import re
import sys

# Commands executed immediately even while a list is being compiled (GL 1.5 §5.4, plus the list
# commands themselves and the draw-array commands, which are recorded as the vertices they produce).
NOT_COMPILED = set("""
glIsList glGenLists glDeleteLists glNewList glEndList glFeedbackBuffer glSelectBuffer glRenderMode
glVertexPointer glNormalPointer glColorPointer glSecondaryColorPointer glIndexPointer glEdgeFlagPointer
glFogCoordPointer glTexCoordPointer glInterleavedArrays glEnableClientState glDisableClientState
glPushClientAttrib glPopClientAttrib glReadPixels glPixelStoref glPixelStorei glGenTextures
glDeleteTextures glAreTexturesResident glIsTexture glFlush glFinish glIsEnabled glGetError glGetString
glClientActiveTexture glGenQueries glDeleteQueries glIsQuery glGenBuffers glDeleteBuffers glBindBuffer
glBufferData glBufferSubData glMapBuffer glUnmapBuffer glIsBuffer glGetPointerv
glDrawArrays glDrawElements glDrawRangeElements glArrayElement glMultiDrawArrays glMultiDrawElements
""".split())

# Hot entry points whose implementation also exists as exec_ctx_glFoo(ctx, args...): the wrapper hands it
# the context it has just fetched, saving the second lookup (exec_glFoo stays for display-list replay and
# internal calls).  Prototypes in generated/exec_ctx.h.
CTX_ENTRY = set("glLoadIdentity glRotatef".split())

# Pointer arguments of compilable commands whose element count the generator cannot infer from the
# name: C expressions over the parameters.  A helper in dlist_sizes.h gives pname-dependent counts.
POINTER_COUNTS = {
    "glLoadMatrixf": "16", "glLoadMatrixd": "16", "glMultMatrixf": "16", "glMultMatrixd": "16",
    "glLoadTransposeMatrixf": "16", "glLoadTransposeMatrixd": "16",
    "glMultTransposeMatrixf": "16", "glMultTransposeMatrixd": "16",
    "glClipPlane": "4",
    "glLightfv": "dl_light_count(pname)", "glLightiv": "dl_light_count(pname)",
    "glLightModelfv": "dl_light_model_count(pname)", "glLightModeliv": "dl_light_model_count(pname)",
    "glMaterialfv": "dl_material_count(pname)", "glMaterialiv": "dl_material_count(pname)",
    "glFogfv": "dl_fog_count(pname)", "glFogiv": "dl_fog_count(pname)",
    "glTexEnvfv": "dl_texenv_count(pname)", "glTexEnviv": "dl_texenv_count(pname)",
    "glTexParameterfv": "dl_texparam_count(pname)", "glTexParameteriv": "dl_texparam_count(pname)",
    "glTexGenfv": "dl_texgen_count(pname)", "glTexGeniv": "dl_texgen_count(pname)",
    "glTexGendv": "dl_texgen_count(pname)",
    "glPointParameterfv": "dl_point_param_count(pname)", "glPointParameteriv": "dl_point_param_count(pname)",
    "glPixelMapfv": "dl_nonneg(mapsize)", "glPixelMapuiv": "dl_nonneg(mapsize)",
    "glPixelMapusv": "dl_nonneg(mapsize)",
    "glPrioritizeTextures": "dl_nonneg(n)",
    "glColorTableParameterfv": "4", "glColorTableParameteriv": "4",
    "glConvolutionParameterfv": "dl_convolution_count(pname)",
    "glConvolutionParameteriv": "dl_convolution_count(pname)",
    "glCallLists": "dl_call_lists_bytes(n, type)",
}

# Compilable commands whose client data is an image (or control points) and that need a hand-written
# saver in dlist_save.c: they are recorded by calling dlist_save_<name>(ctx, args...).
CUSTOM_SAVE = set("""
glPolygonStipple glBitmap glDrawPixels glTexImage1D glTexImage2D glTexImage3D glTexSubImage1D
glTexSubImage2D glTexSubImage3D glMap1f glMap1d glMap2f glMap2d glColorTable glColorSubTable
glConvolutionFilter1D glConvolutionFilter2D glSeparableFilter2D glCompressedTexImage1D
glCompressedTexImage2D glCompressedTexImage3D glCompressedTexSubImage1D glCompressedTexSubImage2D
glCompressedTexSubImage3D
""".split())

VECTOR_RE = re.compile(r"^gl(Vertex|Color|Normal|TexCoord|RasterPos|WindowPos|SecondaryColor|FogCoord|Index|"
                       r"EvalCoord|Rect|MultiTexCoord|EdgeFlag)([1-4])?(b|s|i|f|d|ub|us|ui)?v$")

PROTO_RE = re.compile(r"^GLAPI\s+(.+?)\s*GLAPIENTRY\s+(gl\w+)\s*\((.*)\);\s*$")


def parse_params(text):
    text = text.strip()
    if text in ("", "void"):
        return []
    params = []
    for raw in text.split(","):
        raw = raw.strip()
        array = re.search(r"\[(\d*)\]\s*$", raw)
        if array:
            raw = raw[:array.start()].strip() + " *"  # T name[16] -> T *name
            raw = re.sub(r"(\w+)\s*\*$", r"* \1", raw)
        m = re.match(r"^(.*?)(\w+)$", raw)
        ctype, name = m.group(1).strip(), m.group(2)
        params.append((ctype, name))
    return params


def is_pointer(ctype):
    return "*" in ctype


def base_type(ctype):
    t = ctype.replace("const", "").replace("*", "").strip()
    return " ".join(t.split())


def vector_count(name, params):
    m = VECTOR_RE.match(name)
    if not m:
        return None
    kind, digit = m.group(1), m.group(2)
    if kind == "Rect":
        return "2"
    if kind in ("FogCoord", "Index", "EdgeFlag"):
        return "1"
    return digit


def write_ctx_prototypes(path, guard, what, funcs, names, prefix):
    """A header declaring void <prefix>glFoo(struct gl_context *ctx, args...) for each glFoo in names."""
    with open(path, "w") as f:
        f.write(f"/* Generated by mygl/src/api/gen_api.py from GL/gl.h: do not edit.\n * {what} */\n")
        f.write(f"#ifndef {guard}\n#define {guard}\n#include <GL/gl.h>\nstruct gl_context;\n")
        for _, name, params in funcs:
            if name in names:
                pp = "".join(f", {t} {n}" for t, n in params)
                f.write(f"void {prefix}{name}(struct gl_context *ctx{pp});\n")
        f.write("#endif\n")


def main():
    header, outdir = sys.argv[1], sys.argv[2]
    funcs = []
    raw_params = {}   # the parameter list exactly as gl.h writes it (arrays stay arrays)
    for line in open(header):
        m = PROTO_RE.match(line.strip())
        if m:
            ret, name, params = m.group(1).strip(), m.group(2), parse_params(m.group(3))
            raw_params[name] = m.group(3).strip() or "void"
            funcs.append((ret, name, params))

    # exec_names.h: force-included into the library's implementation files.
    with open(f"{outdir}/exec_names.h", "w") as f:
        f.write("/* Generated by mygl/src/api/gen_api.py from GL/gl.h: do not edit. */\n")
        f.write("#ifndef MYGL_EXEC_NAMES_H\n#define MYGL_EXEC_NAMES_H\n")
        f.write("/* Implementations are hidden (the exported symbols are the wrappers in api_wrappers.c). */\n")
        f.write("#define GLAPI extern\n")
        for _, name, _ in funcs:
            f.write(f"#define {name} exec_{name}\n")
        f.write("#endif\n")

    ops, wrappers, replay, exec_decls = [], [], [], []
    for ret, name, params in funcs:
        proto_params = raw_params[name]
        call_args = ", ".join(n for _, n in params)
        exec_decls.append(f"extern {ret} exec_{name}({proto_params}) __attribute__((weak, visibility(\"hidden\")));")
        compiled = (name not in NOT_COMPILED and ret == "void" and
                    not re.match(r"^gl(Get|Is|Gen|Delete)[A-Z]", name))
        if name in CTX_ENTRY and not compiled:
            raise SystemExit(f"gen_api.py: {name}: CTX_ENTRY takes compilable commands only")
        body = []
        if compiled:
            # The recording runs in a cold function of its own, so that the wrapper's usual path (not
            # compiling) needs no stack frame: two tests and a tail call of exec_.
            record_params = "struct gl_context *ctx" + ("" if proto_params == "void" else f", {proto_params}")
            body.append(f"static __attribute__((cold, noinline)) int record_{name}({record_params})")
            body.append("{")
            body.append("    {")
            if name in CUSTOM_SAVE:
                body.append(f"        dlist_save_{name}(ctx{', ' if call_args else ''}{call_args});")
            else:
                pointers = [(t, n) for t, n in params if is_pointer(t)]
                scalars = [(t, n) for t, n in params if not is_pointer(t)]
                if len(pointers) > 2:
                    raise SystemExit(f"gen_api.py: {name}: too many pointer arguments")
                counts = []
                for _, pn in pointers:
                    cnt = POINTER_COUNTS.get(name) or vector_count(name, params)
                    if cnt is None:
                        raise SystemExit(f"gen_api.py: {name}: compilable, pointer argument '{pn}' of unknown size")
                    counts.append(cnt)
                op = f"OP_{name[2:]}"
                ops.append(op)
                fields = [f"    {t} {n};" for t, n in scalars]
                for (t, n), c in zip(pointers, counts):
                    fields.append(f"    int {n}_count;")
                struct = f"struct dl_args_{name[2:]} {{\n" + ("\n".join(fields) if fields else "    char unused;") + "\n};"
                wrappers.insert(0, struct)
                body.append(f"        size_t extra = 0;")
                for (t, n), c in zip(pointers, counts):
                    elem = "1" if base_type(t) == "GLvoid" else f"sizeof({base_type(t)})"
                    body.append(f"        const int {n}_count = {n} ? (int)({c}) : 0;")
                    body.append(f"        extra += dl_align((size_t){n}_count * {elem});")
                body.append(f"        unsigned char *rec = dlist_append(ctx, {op}, sizeof(struct dl_args_{name[2:]}), extra);")
                body.append("        if (rec) {")
                body.append(f"            struct dl_args_{name[2:]} *a = (struct dl_args_{name[2:]} *)(void *)rec;")
                for t, n in scalars:
                    body.append(f"            a->{n} = {n};")
                body.append(f"            unsigned char *data = rec + dl_align(sizeof(*a));")
                for (t, n), c in zip(pointers, counts):
                    elem = "1" if base_type(t) == "GLvoid" else f"sizeof({base_type(t)})"
                    body.append(f"            a->{n}_count = {n} ? {n}_count : -1;   /* -1: the pointer was NULL */")
                    body.append(f"            if ({n}_count) memcpy(data, {n}, (size_t){n}_count * {elem});")
                    body.append(f"            data += dl_align((size_t){n}_count * {elem});")
                body.append("            (void)data;")
                body.append("        }")
                # replay
                rp = [f"    case {op}: {{",
                      f"        const struct dl_args_{name[2:]} *a = (const struct dl_args_{name[2:]} *)(const void *)rec;",
                      f"        const unsigned char *data = rec + dl_align(sizeof(*a));"]
                args = []
                for t, n in params:
                    if is_pointer(t):
                        bt = base_type(t)
                        elem = "1" if bt == "GLvoid" else f"sizeof({bt})"
                        rp.append(f"        const {bt} *{n} = a->{n}_count < 0 ? NULL : a->{n}_count == 0 ? (const {bt} *)(const void *)dl_zeros : (const {bt} *)(const void *)data;")
                        rp.append(f"        if (a->{n}_count > 0) data += dl_align((size_t)a->{n}_count * {elem});")
                        args.append(n)
                    else:
                        args.append(f"a->{n}")
                rp.append("        (void)data;")
                rp.append(f"        if (exec_{name}) exec_{name}({', '.join(args)});")
                rp.append("        return;")
                rp.append("    }")
                replay.extend(rp)
            body.append("    }")
            body.append("    return ctx->dlist.mode == GL_COMPILE;")
            body.append("}")
            body.append("")
            body.append(f"GLAPI {ret} GLAPIENTRY {name}({proto_params})")
            body.append("{")
            body.append("    struct gl_context *ctx = context_current();")
            if name in CTX_ENTRY:
                # The implementation would return at once without a context; it is given the one fetched.
                body.append("    if (!ctx)")
                body.append("        return;")
                body.append(f"    if (ctx->dlist.compiling && record_{name}(ctx{', ' if call_args else ''}{call_args}))")
                body.append("        return;")
                body.append(f"    exec_ctx_{name}(ctx{', ' if call_args else ''}{call_args});")
                body.append("}")
                wrappers.append("\n".join(body))
                continue
            body.append(f"    if (ctx && ctx->dlist.compiling && record_{name}(ctx{', ' if call_args else ''}{call_args}))")
            body.append("        return;")
        else:
            body.append(f"GLAPI {ret} GLAPIENTRY {name}({proto_params})")
            body.append("{")
            body.append("    struct gl_context *ctx = context_current();")
        body.append(f"    if (!exec_{name}) {{")
        body.append(f"        api_not_implemented(ctx, \"{name}\");")
        body.append("        return" + ("" if ret == "void" else " 0") + ";")
        body.append("    }")
        body.append(f"    {'return ' if ret != 'void' else ''}exec_{name}({call_args});")
        body.append("}")
        wrappers.append("\n".join(body))

    write_ctx_prototypes(f"{outdir}/exec_ctx.h", "MYGL_EXEC_CTX_H",
                         "The implementations that take the context from their wrapper (CTX_ENTRY).",
                         funcs, CTX_ENTRY, "exec_ctx_")
    write_ctx_prototypes(f"{outdir}/dlist_save_protos.h", "MYGL_DLIST_SAVE_PROTOS_H",
                         "Hand-written savers (dlist_save.c) of the commands whose client data needs special care.",
                         funcs, CUSTOM_SAVE, "dlist_save_")

    with open(f"{outdir}/dlist_opcodes.h", "w") as f:
        f.write("/* Generated by mygl/src/api/gen_api.py from GL/gl.h: do not edit. */\n")
        f.write("#ifndef MYGL_DLIST_OPCODES_H\n#define MYGL_DLIST_OPCODES_H\n")
        f.write("enum dl_generated_opcode {\n    OP_GENERATED_FIRST = 256,\n")
        for op in ops:
            f.write(f"    {op},\n")
        f.write("    OP_GENERATED_LAST\n};\n#endif\n")

    with open(f"{outdir}/api_wrappers.c", "w") as f:
        f.write("/* Generated by mygl/src/api/gen_api.py from GL/gl.h: do not edit.\n"
                " * The exported GL entry points: record for display lists, then call the implementation. */\n")
        f.write('#include "api/api.h"\n#include "dlist/dlist.h"\n#include "dlist/dlist_sizes.h"\n'
                '#include "generated/dlist_opcodes.h"\n#include "generated/dlist_save_protos.h"\n'
                '#include "generated/exec_ctx.h"\n#include <string.h>\n\n')
        f.write("\n".join(exec_decls) + "\n\n")
        f.write("\n\n".join(wrappers) + "\n\n")
        f.write("/* Replay of one recorded generated command. */\n")
        f.write("void dlist_replay_generated(struct gl_context *ctx, int op, const unsigned char *rec)\n{\n")
        f.write("    (void)ctx;\n    switch (op) {\n")
        f.write("\n".join(replay) + "\n")
        f.write("    default:\n        return;\n    }\n}\n")


if __name__ == "__main__":
    main()
