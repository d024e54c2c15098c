// mygl-render — renders one scene or every scene of scenes/ with a chosen backend to PNG, EXR or TIFF
// (chosen by the file extension).
//
// One source, built once per backend against that backend's scene objects (see CMakeLists.txt):
//   mygl-render         backend mygl   (scenes_mygl, libmygl)
//   mygl-render-osmesa  backend osmesa (scenes_osmesa, Mesa's libOSMesa + libGLU)
//   mygl-render-egl     backend egl    (scenes_osmesa objects, llvmpipe through EGL; optional)
// The backends export the same gl* names, so they cannot share a process: `mygl-render --backend osmesa`
// runs mygl-render-osmesa (found next to itself) with the same arguments.
#ifndef MYGL_RENDER_BACKEND
#error "MYGL_RENDER_BACKEND must name the backend this build renders with"
#endif
#if MYGL_RENDER_EGL
#include "egl_osmesa_shim.h"
#endif
#include "scene_registry.h"

#include <OpenImageIO/imageio.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <unistd.h>
#include <vector>

namespace {

const char kUsage[] =
    "usage: mygl-render [--backend mygl|osmesa|egl] --scene NAME --out FILE.{png,exr,tif,tiff}\n"
    "       mygl-render [--backend mygl|osmesa|egl] --all --outdir DIR [--ext png|exr|tif|tiff] [--quiet]\n"
    "       mygl-render --list\n"
    "\n"
    "Renders scenes of scenes/ through the OSMesa context API of the chosen backend (default mygl):\n"
    "mygl (libmygl), osmesa (Mesa's libOSMesa, llvmpipe) or egl (llvmpipe through EGL, when built).\n"
    "The image format follows the file extension; PNG and TIFF keep the 8-bit RGBA values exactly,\n"
    "EXR stores them as half floats (value / 255).  --all prints one progress line per scene to stderr\n"
    "(count, name, time, estimated time left).  GALLIUM_OVERRIDE_CPU_CAPS=sse4.1 is set, as for the\n"
    "references.  Exit 0 on success, 1 if a scene fails to render or write, 2 on bad arguments.\n";

[[noreturn]] void die(int code, const std::string &msg)
{
    std::fprintf(stderr, "mygl-render: %s\n", msg.c_str());
    std::exit(code);
}

struct Layout {
    GLenum format;
    int bytes, r, g, b, a;
};
const Layout kLayouts[] = {{OSMESA_RGBA, 4, 0, 1, 2, 3}, {OSMESA_BGRA, 4, 2, 1, 0, 3},
                           {OSMESA_ARGB, 4, 1, 2, 3, 0}, {OSMESA_RGB, 3, 0, 1, 2, -1}};

std::string lower_ext(const std::string &path)
{
    std::string e = std::filesystem::path(path).extension().string();
    for (char &c : e)
        c = char(std::tolower((unsigned char)c));
    return e;
}

bool supported_ext(const std::string &e) { return e == ".png" || e == ".exr" || e == ".tif" || e == ".tiff"; }

// Renders s into rgba (top row first) like the scene runner: zeroed buffer, context, draw, glFinish.
std::string render(const scene &s, std::vector<unsigned char> &rgba)
{
    const GLenum f = s.format ? s.format : OSMESA_RGBA;
    const Layout *l = nullptr;
    for (const Layout &k : kLayouts)
        if (k.format == f)
            l = &k;
    if (!l)
        return "unsupported buffer format";
    const size_t w = size_t(s.width), h = size_t(s.height);
    std::vector<unsigned char> buf(w * h * size_t(l->bytes), 0x00);
    OSMesaContext ctx = OSMesaCreateContextExt(f, s.depth_bits, s.stencil_bits, s.accum_bits, NULL);
    if (!ctx)
        return "OSMesaCreateContextExt failed";
    if (!OSMesaMakeCurrent(ctx, buf.data(), GL_UNSIGNED_BYTE, s.width, s.height)) {
        OSMesaDestroyContext(ctx);
        return "OSMesaMakeCurrent failed";
    }
    s.draw();
    glFinish();
    OSMesaMakeCurrent(NULL, NULL, GL_UNSIGNED_BYTE, 0, 0);
    OSMesaDestroyContext(ctx);
    rgba.assign(w * h * 4, 0);
    for (size_t y = 0; y < h; ++y) {
        const unsigned char *src = &buf[(h - 1 - y) * w * size_t(l->bytes)];
        unsigned char *dst = &rgba[y * w * 4];
        for (size_t x = 0; x < w; ++x, src += l->bytes, dst += 4) {
            dst[0] = src[l->r];
            dst[1] = src[l->g];
            dst[2] = src[l->b];
            dst[3] = l->a < 0 ? 255 : src[l->a];
        }
    }
    return "";
}

std::string write_image(const std::string &path, int w, int h, const std::vector<unsigned char> &rgba)
{
    auto out = OIIO::ImageOutput::create(path);
    if (!out)
        return "cannot write " + path + ": " + OIIO::geterror();
    const bool exr = lower_ext(path) == ".exr";
    OIIO::ImageSpec spec(w, h, 4, exr ? OIIO::TypeDesc::HALF : OIIO::TypeDesc::UINT8);
    spec.attribute("oiio:UnassociatedAlpha", 1);  // store the values as rendered, never un-premultiply
    if (exr)
        spec.attribute("compression", "zip");
    if (!out->open(path, spec) || !out->write_image(OIIO::TypeDesc::UINT8, rgba.data()) || !out->close())
        return "cannot write " + path + ": " + out->geterror();
    return "";
}

const scene *find_scene(const std::string &name)
{
    for (int i = 0; i < all_scenes_count; ++i)
        if (name == all_scenes[i]->name)
            return all_scenes[i];
    return nullptr;
}

// Runs mygl-render-<backend> from this executable's directory with the same arguments.
[[noreturn]] void exec_backend(const std::string &backend, char **argv)
{
    char self[4096];
    ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
    if (n <= 0)
        die(1, "cannot find this executable's directory");
    self[n] = 0;
    std::string exe(self);
    exe = exe.substr(0, exe.rfind('/') + 1) + "mygl-render-" + backend;
    if (access(exe.c_str(), X_OK) != 0)
        die(2, "backend " + backend + " is not built (" + exe + " missing)");
    argv[0] = const_cast<char *>(exe.c_str());
    execv(exe.c_str(), argv);
    die(1, "cannot run " + exe + ": " + std::strerror(errno));
}

}  // namespace

int main(int argc, char **argv)
{
    setenv("GALLIUM_OVERRIDE_CPU_CAPS", "sse4.1", 1);
    std::string backend = MYGL_RENDER_BACKEND, scene_name, out, outdir, ext = "png";
    bool all = false, list = false, quiet = false;
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= argc)
                die(2, a + " needs a value (see --help)");
            return argv[++i];
        };
        if (a == "--help" || a == "-h") {
            std::fputs(kUsage, stdout);
            return 0;
        } else if (a == "--backend") backend = value();
        else if (a == "--scene") scene_name = value();
        else if (a == "--out") out = value();
        else if (a == "--outdir") outdir = value();
        else if (a == "--ext") ext = value();
        else if (a == "--all") all = true;
        else if (a == "--list") list = true;
        else if (a == "--quiet") quiet = true;
        else die(2, "unknown argument '" + a + "' (see --help)");
    }
    if (backend != "mygl" && backend != "osmesa" && backend != "egl")
        die(2, "unknown backend '" + backend + "': use mygl, osmesa or egl");
    if (backend != MYGL_RENDER_BACKEND)
        exec_backend(backend, argv);

    if (list) {
        for (int i = 0; i < all_scenes_count; ++i)
            std::printf("%s\t%dx%d\t%s\n", all_scenes[i]->name, all_scenes[i]->width, all_scenes[i]->height,
                        all_scenes[i]->summary ? all_scenes[i]->summary : "");
        return 0;
    }
    if (all == !scene_name.empty())
        die(2, "give either --scene NAME --out FILE or --all --outdir DIR (see --help)");

    if (!all) {
        if (out.empty())
            die(2, "--scene needs --out FILE");
        if (!supported_ext(lower_ext(out)))
            die(2, "unsupported output extension '" + lower_ext(out) + "' (png, exr, tif, tiff)");
        const scene *s = find_scene(scene_name);
        if (!s)
            die(2, "no scene named '" + scene_name + "' (see --list)");
        std::vector<unsigned char> rgba;
        std::string err = render(*s, rgba);
        if (err.empty())
            err = write_image(out, s->width, s->height, rgba);
        if (!err.empty())
            die(1, "scene " + scene_name + ": " + err);
        return 0;
    }

    if (outdir.empty())
        die(2, "--all needs --outdir DIR");
    if (!ext.empty() && ext[0] == '.')
        ext.erase(0, 1);
    if (!supported_ext("." + ext))
        die(2, "unsupported --ext '" + ext + "' (png, exr, tif, tiff)");
    std::error_code ec;
    std::filesystem::create_directories(outdir, ec);
    if (ec)
        die(1, "cannot create " + outdir + ": " + ec.message());
    int failed = 0;
    const auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < all_scenes_count; ++i) {
        const scene &s = *all_scenes[i];
        const auto t0 = std::chrono::steady_clock::now();
        std::vector<unsigned char> rgba;
        std::string err = render(s, rgba);
        if (err.empty())
            err = write_image(outdir + "/" + s.name + "." + ext, s.width, s.height, rgba);
        const auto t1 = std::chrono::steady_clock::now();
        if (!err.empty()) {
            std::fprintf(stderr, "mygl-render: scene %s: %s\n", s.name, err.c_str());
            ++failed;
        }
        if (!quiet) {
            const double ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
            const double elapsed = std::chrono::duration<double>(t1 - start).count();
            const double left = elapsed / (i + 1) * (all_scenes_count - i - 1);
            std::fprintf(stderr, "[%3d/%d] %3d%% %-28s %8.1f ms  (%.1f s elapsed, ~%.1f s left)\n", i + 1,
                         all_scenes_count, (i + 1) * 100 / all_scenes_count, s.name, ms, elapsed, left);
        }
    }
    if (!quiet)
        std::fprintf(stderr, "mygl-render: %d scenes with %s into %s, %d failed\n", all_scenes_count,
                     MYGL_RENDER_BACKEND, outdir.c_str(), failed);
    return failed ? 1 : 0;
}
