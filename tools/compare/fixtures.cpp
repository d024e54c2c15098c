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
