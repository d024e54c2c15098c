// wide_diff.h — exact comparison of 16-bit and float images (the ushort and float buffer-type references):
// a pixel differs when any channel's stored value differs; sizes in units that mean something: ulps
// (for 16-bit data one step of 1/65535, for float the distance in representable floats) and the
// largest absolute difference.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

struct WideImage {
    int width = 0, height = 0;
    bool is_float = false;          // else unsigned 16-bit
    std::vector<uint32_t> bits;     // width * height * 4: the float bits or the 16-bit value, top row first
};

struct WideStats {
    long long pixels = 0, differing = 0;
    uint64_t max_ulps = 0;          // largest channel distance in ulps
    double max_abs = 0;             // largest channel |a - b| as a value (16-bit: steps / 65535)
    int max_x = 0, max_y = 0;       // where the largest ulp distance is (from the top left)
};

// Whether the file stores more than 8 bits per channel (then compare it with these functions).
bool image_is_wide(const std::string &path);
// Reads a 16-bit or float image with 1..4 channels as 4 (missing alpha: 65535 or 1.0).
std::string load_wide(const std::string &path, WideImage &out);
std::string diff_wide(const WideImage &a, const WideImage &b, WideStats &stats);
