// wide_diff.cpp — reading 16-bit and float images in their own type (no conversion) and counting ulps.
#include "wide_diff.h"

#include <OpenImageIO/imageio.h>

#include <cmath>
#include <cstring>

using OIIO::ImageSpec;
using OIIO::TypeDesc;

bool image_is_wide(const std::string &path)
{
    auto in = OIIO::ImageInput::open(path);
    if (!in)
        return false;
    const TypeDesc f = in->spec().format;
    return f != TypeDesc::UINT8;
}

std::string load_wide(const std::string &path, WideImage &out)
{
    ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    auto in = OIIO::ImageInput::open(path, &config);
    if (!in)
        return "cannot read " + path + ": " + OIIO::geterror();
    const ImageSpec &spec = in->spec();
    const int w = spec.width, h = spec.height, n = spec.nchannels;
    const bool is_float = spec.format == TypeDesc::FLOAT || spec.format == TypeDesc::HALF;
    if (!is_float && spec.format != TypeDesc::UINT16)
        return path + " is neither 16-bit nor float";
    if (n < 1 || n > 4)
        return path + ": unsupported channel count";
    out.width = w;
    out.height = h;
    out.is_float = is_float;
    out.bits.assign(size_t(w) * h * 4, 0);
    const size_t count = size_t(w) * h * n;
    std::vector<float> f;
    std::vector<uint16_t> u;
    bool ok;
    if (is_float) {
        f.resize(count);
        ok = in->read_image(0, 0, 0, n, TypeDesc::FLOAT, f.data());
    } else {
        u.resize(count);
        ok = in->read_image(0, 0, 0, n, TypeDesc::UINT16, u.data());
    }
    if (!ok)
        return "cannot read pixels of " + path + ": " + in->geterror();
    const float one = 1.0f;
    uint32_t one_bits;
    std::memcpy(&one_bits, &one, 4);
    for (size_t i = 0; i < size_t(w) * h; ++i) {
        uint32_t *d = &out.bits[i * 4];
        for (int c = 0; c < 4; ++c) {
            const int src = n <= 2 ? (c < 3 ? 0 : (n == 2 ? 1 : -1)) : (c < n ? c : -1);
            if (src < 0) {
                d[c] = is_float ? one_bits : 65535u;
            } else if (is_float) {
                std::memcpy(&d[c], &f[i * n + size_t(src)], 4);
            } else {
                d[c] = u[i * n + size_t(src)];
            }
        }
    }
    return "";
}

// Floats as integers in the order of their values, so that neighbours differ by 1.
static int64_t ordered(uint32_t bits)
{
    return (bits & 0x80000000u) ? -int64_t(bits & 0x7fffffffu) : int64_t(bits);
}

static float as_float(uint32_t bits)
{
    float f;
    std::memcpy(&f, &bits, 4);
    return f;
}

std::string diff_wide(const WideImage &a, const WideImage &b, WideStats &stats)
{
    if (a.width != b.width || a.height != b.height)
        return "sizes differ: " + std::to_string(a.width) + "x" + std::to_string(a.height) + " vs " +
               std::to_string(b.width) + "x" + std::to_string(b.height);
    if (a.is_float != b.is_float)
        return "channel types differ (16-bit vs float)";
    stats = WideStats{};
    stats.pixels = (long long)a.width * a.height;
    for (long long p = 0; p < stats.pixels; ++p) {
        bool differs = false;
        for (int c = 0; c < 4; ++c) {
            const uint32_t x = a.bits[size_t(p) * 4 + c], y = b.bits[size_t(p) * 4 + c];
            if (x == y)
                continue;
            differs = true;
            uint64_t ulps;
            double abs_diff;
            if (a.is_float) {
                const int64_t d = ordered(x) - ordered(y);
                ulps = uint64_t(d < 0 ? -d : d);
                abs_diff = std::fabs(double(as_float(x)) - double(as_float(y)));
                if (std::isnan(abs_diff))
                    abs_diff = INFINITY;
            } else {
                ulps = x > y ? x - y : y - x;
                abs_diff = double(ulps) / 65535.0;
            }
            if (ulps > stats.max_ulps) {
                stats.max_ulps = ulps;
                stats.max_x = int(p % a.width);
                stats.max_y = int(p / a.width);
            }
            if (abs_diff > stats.max_abs)
                stats.max_abs = abs_diff;
        }
        stats.differing += differs;
    }
    return "";
}
