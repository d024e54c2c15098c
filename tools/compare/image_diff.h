// image_diff.h — load an image as RGBA8, count how two images differ, draw a diff image.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

struct Rgba8Image {
    int width = 0, height = 0;
    std::vector<uint8_t> pixels;  // width * height * 4, top row first
};

struct DiffStats {
    int width = 0, height = 0;
    long long pixels = 0;       // width * height
    long long differing = 0;    // pixels where any channel differs
    long long over_one = 0;     // pixels where some channel differs by more than 1
    int max_delta = 0;          // largest channel difference, 0..255
    int max_x = 0, max_y = 0;   // where it is (x right, y down from the top row)
    double share() const { return pixels ? double(differing) / double(pixels) : 0.0; }
};

// Reads any OIIO-readable file as 8-bit RGBA without touching alpha (no premultiplication).
// 1 channel is grey, 2 grey+alpha, 3 RGB with alpha 255.  Returns "" or an error text.
std::string load_rgba8(const std::string &path, Rgba8Image &out);

// Compares two images of the same size.  Returns "" or why they cannot be compared (size).
std::string diff_images(const Rgba8Image &a, const Rgba8Image &b, DiffStats &stats);

// Writes an RGB diff image: a faint grey copy of the reference, every differing pixel red (delta 1)
// to yellow (largest delta), ringed by a dim blue halo so that one lone pixel stands out.
std::string write_diff_image(const std::string &path, const Rgba8Image &reference, const Rgba8Image &other);

// Writes an RGB heat map of the largest channel difference per pixel on a fixed ramp: black 0, blue 1,
// red 32, yellow 128, white 255.
std::string write_heatmap(const std::string &path, const Rgba8Image &a, const Rgba8Image &b);
