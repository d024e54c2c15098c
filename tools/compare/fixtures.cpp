// fixtures.cpp — writes small PNG pairs with known differences, for mygl-compare's own tests.
#include <OpenImageIO/imageio.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

static bool write(const std::string &path, int w, int h, const std::vector<uint8_t> &px)
{
    auto out = OIIO::ImageOutput::create(path);
    OIIO::ImageSpec spec(w, h, 4, OIIO::TypeDesc::UINT8);
    spec.attribute("oiio:UnassociatedAlpha", 1);
    bool ok = out && out->open(path, spec) && out->write_image(OIIO::TypeDesc::UINT8, px.data()) && out->close();
    if (!ok)
        std::fprintf(stderr, "mygl-compare-fixtures: cannot write %s\n", path.c_str());
    return ok;
}

// 16-bit and float pairs for the exact (ulp) comparison.
template <class T>
static bool write_wide(const std::string &path, int w, int h, OIIO::TypeDesc type, const std::vector<T> &px)
{
    auto out = OIIO::ImageOutput::create(path);
    OIIO::ImageSpec spec(w, h, 4, type);
    spec.attribute("oiio:UnassociatedAlpha", 1);
    bool ok = out && out->open(path, spec) && out->write_image(type, px.data()) && out->close();
    if (!ok)
        std::fprintf(stderr, "mygl-compare-fixtures: cannot write %s\n", path.c_str());
    return ok;
}

static bool write_wide_fixtures(const std::string &dir, int w, int h)
{
    std::vector<float> f(size_t(w) * h * 4, 1.0f);
    std::vector<float> f_ulp = f, f_far = f;
    f_ulp[(size_t(3) * w + 2) * 4 + 1] = 0.99999994f;   // 1 ulp below 1 at (2, 3), green
    f_far[(size_t(4) * w + 5) * 4 + 0] = 0.5f;          // (5, 4): 0.5 away
    f_far[(size_t(4) * w + 6) * 4 + 2] = 1.0000001f;    // (6, 4): 1 ulp above
    std::vector<uint16_t> u(size_t(w) * h * 4, 40000), u_steps = u;
    u_steps[(size_t(1) * w + 1) * 4 + 0] = 40001;        // 1 step
    u_steps[(size_t(2) * w + 7) * 4 + 3] = 39700;        // 300 steps at (7, 2)
    return write_wide(dir + "/float_base.exr", w, h, OIIO::TypeDesc::FLOAT, f) &&
           write_wide(dir + "/float_same.exr", w, h, OIIO::TypeDesc::FLOAT, f) &&
           write_wide(dir + "/float_ulp.exr", w, h, OIIO::TypeDesc::FLOAT, f_ulp) &&
           write_wide(dir + "/float_far.exr", w, h, OIIO::TypeDesc::FLOAT, f_far) &&
           write_wide(dir + "/ushort_base.png", w, h, OIIO::TypeDesc::UINT16, u) &&
           write_wide(dir + "/ushort_steps.png", w, h, OIIO::TypeDesc::UINT16, u_steps);
}

int main(int argc, char **argv)
{
    if (argc != 2) {
        std::fprintf(stderr, "usage: mygl-compare-fixtures OUTDIR\n");
        return 2;
    }
    const std::string dir = argv[1];
    const int w = 64, h = 48;
    std::vector<uint8_t> base(size_t(w) * h * 4);
    uint32_t x = 2463534242u;
    for (uint8_t &b : base) {
        x ^= x << 13, x ^= x >> 17, x ^= x << 5;
        b = uint8_t(x >> 24);
    }
    auto at = [&](std::vector<uint8_t> &img, int px, int py, int c) -> uint8_t & {
        return img[(size_t(py) * w + px) * 4 + c];
    };
    at(base, 9, 9, 3) = 0;    // a pixel with alpha 0 whose colour must still count
    at(base, 5, 7, 0) = 100;
    at(base, 40, 30, 1) = 20;

    std::vector<uint8_t> one = base, alpha0 = base, two = base, small(size_t(w - 1) * h * 4, 7);
    at(one, 5, 7, 0) = 101;        // one pixel, delta 1
    at(alpha0, 9, 9, 1) ^= 0x10;   // colour under alpha 0, delta 16
    at(two, 5, 7, 0) = 99;         // delta 1
    at(two, 40, 30, 1) = 220;      // delta 200
    bool ok = write(dir + "/base.png", w, h, base) && write(dir + "/same.png", w, h, base) &&
              write(dir + "/one_delta1.png", w, h, one) && write(dir + "/alpha0.png", w, h, alpha0) &&
              write(dir + "/two.png", w, h, two) && write(dir + "/small.png", w - 1, h, small);
    ok = ok && write_wide_fixtures(dir, w, h);
    // Report mode: a.png equal, b.png one pixel off; scenes lists with and without a reason.
    std::filesystem::create_directories(dir + "/report-ref");
    std::filesystem::create_directories(dir + "/report-mygl");
    ok = ok && write(dir + "/report-ref/a.png", w, h, base) && write(dir + "/report-mygl/a.png", w, h, base) &&
         write(dir + "/report-ref/b.png", w, h, base) && write(dir + "/report-mygl/b.png", w, h, one);
    const char *head = "# name\tsize\tformat\tdepth\ttolerance\treason\tsummary\n";
    std::ofstream(dir + "/list-tolerance.tsv") << head << "a\t64x48\tRGBA\t0\t0\t-\tequal\n"
                                               << "b\t64x48\tRGBA\t0\t1\tknown 1-px rounding\tone off\n";
    std::ofstream(dir + "/list-noreason.tsv") << head << "a\t64x48\tRGBA\t0\t0\t-\tequal\n"
                                              << "b\t64x48\tRGBA\t0\t1\t-\tone off\n";
    return ok ? 0 : 1;
}
