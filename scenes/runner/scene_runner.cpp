// scene_runner.cpp — renders the scenes of scenes/ through the OSMesa context API and saves PNGs.
//
// One source, two executables: scene-runner-osmesa (Mesa's libOSMesa + libGLU, system headers) and
// scene-runner-mygl (libmygl, mygl's headers).  For each scene: fill a user buffer with 0x00,
// OSMesaCreateContextExt(format, depth, stencil, accum, NULL), OSMesaMakeCurrent(type), draw(), glFinish(),
// then write the buffer (bottom row first, OSMESA_Y_UP) top row first.  The buffer type is an axis:
// --type ubyte (GL_UNSIGNED_BYTE, the default: an RGBA8 PNG), ushort (GL_UNSIGNED_SHORT: a 16-bit RGBA PNG)
// or float (GL_FLOAT: a 32-bit float RGBA OpenEXR).  OSMesa lays out 16-bit and float buffers as R, G, B, A
// whatever the format (RGBA, BGRA, ARGB), and RGB as R, G, B (alpha saved as 1).
#include "scene_registry.h"

#include <OpenImageIO/imageio.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

namespace {

// Byte layout of one pixel in the user buffer; a < 0 means no alpha byte (alpha saved as 255).
struct PixelLayout {
    GLenum format;
    const char *name;
    int bytes, r, g, b, a;
};

const PixelLayout kLayouts[] = {
    {OSMESA_RGBA, "RGBA", 4, 0, 1, 2, 3},
    {OSMESA_BGRA, "BGRA", 4, 2, 1, 0, 3},
    {OSMESA_ARGB, "ARGB", 4, 1, 2, 3, 0},
    {OSMESA_RGB, "RGB", 3, 0, 1, 2, -1},
};

const PixelLayout *layout_of(const scene &s)
{
    GLenum f = s.format ? s.format : OSMESA_RGBA;
    for (const PixelLayout &l : kLayouts)
        if (l.format == f)
            return &l;
    return nullptr;
}

const char *str_or(const char *s, const char *fallback) { return s && *s ? s : fallback; }

// Every scene must be well formed before anything is rendered; a tolerance needs a written reason.
bool validate_scenes()
{
    bool ok = true;
    std::set<std::string> names;
    for (int i = 0; i < all_scenes_count; ++i) {
        const scene &s = *all_scenes[i];
        const char *n = str_or(s.name, "(unnamed)");
        auto bad = [&](const char *why) {
            std::fprintf(stderr, "scene-runner: scene %s: %s\n", n, why);
            ok = false;
        };
        if (!s.name || !*s.name) bad("has no name");
        else if (!names.insert(s.name).second) bad("name registered twice");
        if (!s.draw) bad("has no draw()");
        if (s.width <= 0 || s.height <= 0) bad("has a non-positive size");
        if (!layout_of(s)) bad("has an unsupported format (RGBA, BGRA, ARGB, RGB only)");
        if (s.max_diff_pixels < 0) bad("has a negative max_diff_pixels");
        if (s.max_diff_pixels > 0 && !(s.tolerance_reason && *s.tolerance_reason))
            bad("has max_diff_pixels > 0 but no tolerance_reason (a tolerance needs a written reason)");
    }
    return ok;
}

const scene *find_scene(const std::string &name)
{
    for (int i = 0; i < all_scenes_count; ++i)
        if (name == all_scenes[i]->name)
            return all_scenes[i];
    return nullptr;
}

// The buffer type axis.
struct BufferType {
    const char *name;
    GLenum gl;
    int channel_bytes;
    OIIO::TypeDesc desc;
};

const BufferType kTypes[] = {
    {"ubyte", GL_UNSIGNED_BYTE, 1, OIIO::TypeDesc::UINT8},
    {"ushort", GL_UNSIGNED_SHORT, 2, OIIO::TypeDesc::UINT16},
    {"float", GL_FLOAT, 4, OIIO::TypeDesc::FLOAT},
};

const BufferType *g_type = &kTypes[0];

// Renders one scene into rgba (top row first, 4 channels of g_type's size).  Returns an error text or "".
std::string render(const scene &s, std::vector<unsigned char> &rgba)
{
    const PixelLayout &l = *layout_of(s);
    const size_t w = size_t(s.width), h = size_t(s.height);
    const size_t cb = size_t(g_type->channel_bytes);
    // Bytes per pixel in the user buffer and where R, G, B, A are (in channels).
    const bool byte_layout = g_type->gl == GL_UNSIGNED_BYTE;
    const int channels = l.format == OSMESA_RGB ? 3 : 4;
    const size_t bpp = byte_layout ? size_t(l.bytes) : size_t(channels) * cb;
    const int pos[4] = {byte_layout ? l.r : 0, byte_layout ? l.g : 1, byte_layout ? l.b : 2,
                        byte_layout ? l.a : (channels == 4 ? 3 : -1)};
    std::vector<unsigned char> buf(w * h * bpp, 0x00);

    OSMesaContext ctx = OSMesaCreateContextExt(l.format, s.depth_bits, s.stencil_bits, s.accum_bits, NULL);
    if (!ctx)
        return "OSMesaCreateContextExt failed";
    if (!OSMesaMakeCurrent(ctx, buf.data(), g_type->gl, s.width, s.height)) {
        OSMesaDestroyContext(ctx);
        return "OSMesaMakeCurrent failed";
    }
    s.draw();
    glFinish();
    GLenum err = glGetError();
    if (err != GL_NO_ERROR)
        std::fprintf(stderr, "scene-runner: warning: scene %s left GL error 0x%04x\n", s.name, unsigned(err));
    OSMesaMakeCurrent(NULL, NULL, GL_UNSIGNED_BYTE, 0, 0);
    OSMesaDestroyContext(ctx);

    // The value of alpha where the buffer has none: 255, 65535 or 1.0f.
    unsigned char opaque[4];
    const uint16_t one16 = 65535;
    const float one_f = 1.0f;
    if (cb == 1) opaque[0] = 255;
    else if (cb == 2) std::memcpy(opaque, &one16, 2);
    else std::memcpy(opaque, &one_f, 4);

    rgba.assign(w * h * 4 * cb, 0);
    for (size_t y = 0; y < h; ++y) {
        const unsigned char *src = &buf[(h - 1 - y) * w * bpp];  // buffer row 0 = bottom
        unsigned char *dst = &rgba[y * w * 4 * cb];
        for (size_t x = 0; x < w; ++x, src += bpp, dst += 4 * cb)
            for (int c = 0; c < 4; ++c)
                std::memcpy(dst + size_t(c) * cb, pos[c] < 0 ? opaque : src + size_t(pos[c]) * cb, cb);
    }
    return "";
}

std::string write_image(const std::string &path, int w, int h, const std::vector<unsigned char> &rgba)
{
    auto out = OIIO::ImageOutput::create(path);
    if (!out)
        return "cannot create an image writer for " + path + ": " + OIIO::geterror();
    OIIO::ImageSpec spec(w, h, 4, g_type->desc);
    spec.attribute("oiio:UnassociatedAlpha", 1);  // store the values as they are, never un-premultiply
    if (g_type->gl == GL_FLOAT) {
        spec.attribute("compression", "zip");     // lossless
        spec.attribute("DateTime", "");           // no time stamp: regenerating gives the same file
    }
    if (!out->open(path, spec) || !out->write_image(g_type->desc, rgba.data()) || !out->close())
        return "cannot write " + path + ": " + out->geterror();
    return "";
}

bool render_to_file(const scene &s, const std::string &path)
{
    std::vector<unsigned char> rgba;
    std::string err = render(s, rgba);
    if (err.empty())
        err = write_image(path, s.width, s.height, rgba);
    if (!err.empty())
        std::fprintf(stderr, "scene-runner: scene %s: %s\n", s.name, err.c_str());
    return err.empty();
}

// Tab-separated, one scene a line; mygl-compare --scenes-list reads the same columns.
void list_scenes()
{
    std::printf("# name\tsize\tformat\tdepth\ttolerance\treason\tsummary\n");
    for (int i = 0; i < all_scenes_count; ++i) {
        const scene &s = *all_scenes[i];
        std::printf("%s\t%dx%d\t%s\t%d\t%d\t%s\t%s\n", s.name, s.width, s.height, layout_of(s)->name,
                    s.depth_bits, s.max_diff_pixels, str_or(s.tolerance_reason, "-"), str_or(s.summary, "-"));
    }
}

int print_info()
{
    std::vector<unsigned char> buf(4, 0);
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, buf.data(), GL_UNSIGNED_BYTE, 1, 1)) {
        std::fprintf(stderr, "scene-runner: cannot create a context\n");
        return 1;
    }
    std::printf("GL_VERSION: %s\n", str_or((const char *)glGetString(GL_VERSION), "(null)"));
    std::printf("GL_RENDERER: %s\n", str_or((const char *)glGetString(GL_RENDERER), "(null)"));
    std::printf("GL_VENDOR: %s\n", str_or((const char *)glGetString(GL_VENDOR), "(null)"));
    std::printf("GALLIUM_OVERRIDE_CPU_CAPS: %s\n", str_or(std::getenv("GALLIUM_OVERRIDE_CPU_CAPS"), "(unset)"));
    std::printf("scenes: %d\n", all_scenes_count);
    OSMesaMakeCurrent(NULL, NULL, GL_UNSIGNED_BYTE, 0, 0);
    OSMesaDestroyContext(ctx);
    return 0;
}

void usage(FILE *f)
{
    std::fprintf(f,
                 "usage: scene-runner --list                       list scenes (tab-separated)\n"
                 "       scene-runner --info                       print GL_VERSION, GL_RENDERER, GL_VENDOR\n"
                 "       scene-runner --scene NAME --out FILE.png  render one scene\n"
                 "       scene-runner --all --outdir DIR           render every scene to DIR/NAME.png\n"
                 "       [--type ubyte|ushort|float]               the buffer type (default ubyte); ushort\n"
                 "                                                 writes 16-bit PNGs, float OpenEXR (.exr)\n");
}

}  // namespace

int main(int argc, char **argv)
{
    // Before any context exists: no FMA, so llvmpipe renders alike on every SSE4.1 CPU (harmless for mygl).
    setenv("GALLIUM_OVERRIDE_CPU_CAPS", "sse4.1", 1);

    std::string mode, scene_name, out, outdir;
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        auto value = [&](std::string &dst) {
            if (i + 1 >= argc) {
                std::fprintf(stderr, "scene-runner: %s needs a value\n", a.c_str());
                std::exit(2);
            }
            dst = argv[++i];
        };
        if (a == "--list" || a == "--info" || a == "--all") mode = a;
        else if (a == "--scene") { mode = "--scene"; value(scene_name); }
        else if (a == "--out") value(out);
        else if (a == "--outdir") value(outdir);
        else if (a == "--type") {
            std::string t;
            value(t);
            g_type = nullptr;
            for (const BufferType &bt : kTypes)
                if (t == bt.name)
                    g_type = &bt;
            if (!g_type) {
                std::fprintf(stderr, "scene-runner: unknown --type %s (ubyte, ushort or float)\n", t.c_str());
                return 2;
            }
        }
        else if (a == "--help" || a == "-h") { usage(stdout); return 0; }
        else {
            std::fprintf(stderr, "scene-runner: unknown argument %s\n", a.c_str());
            usage(stderr);
            return 2;
        }
    }
    if (!validate_scenes())
        return 2;

    if (mode == "--list") {
        list_scenes();
        return 0;
    }
    if (mode == "--info")
        return print_info();
    if (mode == "--scene" && !out.empty()) {
        const scene *s = find_scene(scene_name);
        if (!s) {
            std::fprintf(stderr, "scene-runner: no scene named %s (see --list)\n", scene_name.c_str());
            return 2;
        }
        return render_to_file(*s, out) ? 0 : 1;
    }
    if (mode == "--all" && !outdir.empty()) {
        std::error_code ec;
        std::filesystem::create_directories(outdir, ec);
        int failed = 0;
        for (int i = 0; i < all_scenes_count; ++i) {
            const scene &s = *all_scenes[i];
            std::printf("[%d/%d] %s %dx%d\n", i + 1, all_scenes_count, s.name, s.width, s.height);
            std::fflush(stdout);
            failed += !render_to_file(s, outdir + "/" + s.name + (g_type->gl == GL_FLOAT ? ".exr" : ".png"));
        }
        return failed ? 1 : 0;
    }
    usage(stderr);
    return 2;
}
