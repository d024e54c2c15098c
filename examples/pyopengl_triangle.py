#!/usr/bin/env python3
"""pyopengl_triangle.py OUT.png — a PyOpenGL program rendering off-screen through OSMesa.

PyOpenGL (pip install PyOpenGL) with PYOPENGL_PLATFORM=osmesa loads libOSMesa by name (dlopen of
libOSMesa.so), so the same script renders on Mesa's OSMesa or, with LD_LIBRARY_PATH pointing at mygl's
drop-in directory (build/dropin, libOSMesa.so.8 + libGLU.so.1 built from mygl), on mygl:

    PYOPENGL_PLATFORM=osmesa python3 examples/pyopengl_triangle.py mesa.png
    PYOPENGL_PLATFORM=osmesa LD_LIBRARY_PATH=build/dropin python3 examples/pyopengl_triangle.py mygl.png

It draws a smooth-shaded triangle over a depth-tested, rotated quad, saves the picture as PNG (with the
standard library's zlib, no imaging package needed) and prints which libOSMesa file the process loaded.
"""
import ctypes
import os
import struct
import sys
import zlib

os.environ.setdefault("PYOPENGL_PLATFORM", "osmesa")
os.environ.setdefault("GALLIUM_OVERRIDE_CPU_CAPS", "sse4.1")  # llvmpipe without FMA, as the references

from OpenGL import GL, GLU, osmesa  # noqa: E402  (after PYOPENGL_PLATFORM)

W, H = 128, 96


def write_png(path, width, height, rgba_top_first):
    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)
    raw = b"".join(b"\x00" + rgba_top_first[y * width * 4:(y + 1) * width * 4] for y in range(height))
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n")
        f.write(chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 6, 0, 0, 0)))
        f.write(chunk(b"IDAT", zlib.compress(raw, 9)))
        f.write(chunk(b"IEND", b""))


def loaded_osmesa():
    with open("/proc/self/maps") as f:
        paths = {line.split()[-1] for line in f if "libOSMesa" in line}
    return sorted(paths)


def main():
    if len(sys.argv) != 2:
        print("usage: pyopengl_triangle.py OUT.png", file=sys.stderr)
        return 2
    ctx = osmesa.OSMesaCreateContextExt(osmesa.OSMESA_RGBA, 24, 0, 0, None)
    buf = (ctypes.c_ubyte * (W * H * 4))()
    if not ctx or not osmesa.OSMesaMakeCurrent(ctx, buf, GL.GL_UNSIGNED_BYTE, W, H):
        print("pyopengl_triangle: cannot create an OSMesa context", file=sys.stderr)
        return 1

    GL.glClearColor(0.08, 0.1, 0.15, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GLU.gluPerspective(45.0, W / H, 0.5, 10.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GLU.gluLookAt(0.0, 0.0, 3.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)

    GL.glPushMatrix()
    GL.glRotatef(35.0, 1.0, 2.0, 0.5)
    GL.glBegin(GL.GL_QUADS)
    GL.glColor3f(0.9, 0.8, 0.2)
    for x, y in ((-0.8, -0.8), (0.8, -0.8), (0.8, 0.8), (-0.8, 0.8)):
        GL.glVertex3f(x, y, -0.2)
    GL.glEnd()
    GL.glPopMatrix()

    GL.glBegin(GL.GL_TRIANGLES)
    GL.glColor3f(1.0, 0.0, 0.0)
    GL.glVertex3f(-1.0, -0.7, 0.0)
    GL.glColor3f(0.0, 1.0, 0.0)
    GL.glVertex3f(1.0, -0.7, 0.0)
    GL.glColor3f(0.0, 0.0, 1.0)
    GL.glVertex3f(0.0, 0.9, 0.0)
    GL.glEnd()
    GL.glFinish()

    data = bytes(buf)  # bottom row first (OSMESA_Y_UP)
    rows = [data[y * W * 4:(y + 1) * W * 4] for y in range(H)]
    write_png(sys.argv[1], W, H, b"".join(reversed(rows)))
    for path in loaded_osmesa():
        print(f"libOSMesa: {path}")
    print(f"GL_RENDERER: {GL.glGetString(GL.GL_RENDERER).decode()}")
    osmesa.OSMesaDestroyContext(ctx)
    return 0


if __name__ == "__main__":
    sys.exit(main())
