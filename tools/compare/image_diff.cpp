// image_diff.cpp — the comparison itself, on OpenImageIO ImageBufs: absdiff, maxchan, histogram.
#include "image_diff.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>

using OIIO::ImageBuf;
using OIIO::ImageSpec;
using OIIO::TypeDesc;
namespace IBA = OIIO::ImageBufAlgo;

std::string load_rgba8(const std::string &path, Rgba8Image &out)
{
    ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);  // keep colour under alpha < 255 as stored
    auto in = OIIO::ImageInput::open(path, &config);
    if (!in)
        return "cannot read " + path + ": " + OIIO::geterror();
    const ImageSpec &spec = in->spec();
    const int w = spec.width, h = spec.height, n = spec.nchannels;
    std::vector<uint8_t> raw(size_t(w) * h * n);
    if (n < 1 || n > 4 || !in->read_image(0, 0, 0, n, TypeDesc::UINT8, raw.data()))
        return "cannot read pixels of " + path + ": " + in->geterror();
    out.width = w;
    out.height = h;
    out.pixels.assign(size_t(w) * h * 4, 255);
    for (size_t i = 0; i < size_t(w) * h; ++i) {
        const uint8_t *s = &raw[i * n];
        uint8_t *d = &out.pixels[i * 4];
        if (n <= 2) {
            d[0] = d[1] = d[2] = s[0];
            if (n == 2) d[3] = s[1];
        } else {
            std::copy(s, s + n, d);
        }
    }
    return "";
}

static ImageBuf wrap(const Rgba8Image &img)
{
    return ImageBuf(ImageSpec(img.width, img.height, 4, TypeDesc::UINT8), const_cast<uint8_t *>(img.pixels.data()));
}

std::string diff_images(const Rgba8Image &a, const Rgba8Image &b, DiffStats &stats)
{
    if (a.width != b.width || a.height != b.height)
        return "sizes differ: " + std::to_string(a.width) + "x" + std::to_string(a.height) + " vs " +
               std::to_string(b.width) + "x" + std::to_string(b.height);
    stats = DiffStats{};
    stats.width = a.width;
    stats.height = a.height;
    stats.pixels = (long long)a.width * a.height;

    ImageBuf A = wrap(a), B = wrap(b);
    ImageBuf delta = IBA::absdiff(A, B);         // per channel |a - b|, in units of 1/255
    ImageBuf largest = IBA::maxchan(delta);      // per pixel, the largest channel difference
    // 256 bins centred on 0/255 .. 255/255: bin k counts the pixels whose largest delta is k.
    std::vector<OIIO::imagesize_t> hist = IBA::histogram(largest, 0, 256, -0.5f / 255.0f, 255.5f / 255.0f);
    if (hist.size() != 256)
        return "histogram failed: " + OIIO::geterror();
    stats.differing = stats.pixels - (long long)hist[0];
    stats.over_one = stats.differing - (long long)hist[1];
    for (int k = 255; k > 0; --k)
        if (hist[k]) {
            stats.max_delta = k;
            break;
        }
    if (stats.differing) {
        IBA::CompareResults r = IBA::compare(A, B, 0.0f, 0.0f);
        stats.max_x = r.maxx;
        stats.max_y = r.maxy;
    }
    return "";
}

std::string write_diff_image(const std::string &path, const Rgba8Image &ref, const Rgba8Image &other)
{
    const int w = ref.width, h = ref.height;
    ImageBuf delta = IBA::maxchan(IBA::absdiff(wrap(ref), wrap(other)));
    std::vector<uint8_t> d(size_t(w) * h);
    delta.get_pixels(delta.roi(), TypeDesc::UINT8, d.data());
    int max_delta = *std::max_element(d.begin(), d.end());

    std::vector<uint8_t> out(size_t(w) * h * 3);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const uint8_t *p = &ref.pixels[(size_t(y) * w + x) * 4];
            uint8_t grey = uint8_t((p[0] * 77 + p[1] * 150 + p[2] * 29) >> 10);  // a quarter of the luma
            uint8_t *o = &out[(size_t(y) * w + x) * 3];
            o[0] = o[1] = o[2] = grey;
        }
    for (int y = 0; y < h; ++y)  // halo first, then the differing pixels on top
        for (int x = 0; x < w; ++x)
            if (d[size_t(y) * w + x])
                for (int yy = std::max(0, y - 3); yy <= std::min(h - 1, y + 3); ++yy)
                    for (int xx = std::max(0, x - 3); xx <= std::min(w - 1, x + 3); ++xx) {
                        uint8_t *o = &out[(size_t(yy) * w + xx) * 3];
                        o[0] = 0, o[1] = 60, o[2] = 150;
                    }
    for (size_t i = 0; i < d.size(); ++i)
        if (d[i]) {
            uint8_t *o = &out[i * 3];
            o[0] = 255;
            o[1] = max_delta > 1 ? uint8_t(255 * (d[i] - 1) / (max_delta - 1)) : 0;
            o[2] = 0;
        }
    ImageBuf img(ImageSpec(w, h, 3, TypeDesc::UINT8), out.data());
    if (!img.write(path))
        return "cannot write " + path + ": " + img.geterror();
    return "";
}

// Heat map: each pixel's largest channel difference on a fixed ramp, black (0) -> blue (1) -> red
// (~32) -> yellow (~128) -> white (255), so that maps of different pairs read alike.
std::string write_heatmap(const std::string &path, const Rgba8Image &a, const Rgba8Image &b)
{
    const int w = a.width, h = a.height;
    ImageBuf delta = IBA::maxchan(IBA::absdiff(wrap(a), wrap(b)));
    std::vector<uint8_t> d(size_t(w) * h);
    delta.get_pixels(delta.roi(), TypeDesc::UINT8, d.data());
    static const struct { float at; float r, g, b; } kRamp[] = {
        {0, 0, 0, 0}, {1, 0, 0, 160}, {32, 255, 0, 0}, {128, 255, 230, 0}, {255, 255, 255, 255}};
    std::vector<uint8_t> out(size_t(w) * h * 3);
    for (size_t i = 0; i < d.size(); ++i) {
        float v = d[i];
        int k = 0;
        while (k < 3 && v > kRamp[k + 1].at)
            ++k;
        float t = v <= kRamp[k].at ? 0.0f : (v - kRamp[k].at) / (kRamp[k + 1].at - kRamp[k].at);
        if (t > 1.0f)
            t = 1.0f;
        out[i * 3 + 0] = uint8_t(kRamp[k].r + t * (kRamp[k + 1].r - kRamp[k].r) + 0.5f);
        out[i * 3 + 1] = uint8_t(kRamp[k].g + t * (kRamp[k + 1].g - kRamp[k].g) + 0.5f);
        out[i * 3 + 2] = uint8_t(kRamp[k].b + t * (kRamp[k + 1].b - kRamp[k].b) + 0.5f);
    }
    ImageBuf img(ImageSpec(w, h, 3, TypeDesc::UINT8), out.data());
    if (!img.write(path))
        return "cannot write " + path + ": " + img.geterror();
    return "";
}
