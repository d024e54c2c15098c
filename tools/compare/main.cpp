// main.cpp — mygl-compare: the command line.  Pair mode compares two images; report mode compares
// two folders of scene images and writes an HTML report.
#include "image_diff.h"
#include "report.h"
#include "scene_table.h"
#include "wide_diff.h"

#include <cstdio>
#include <cstdlib>
#include <string>

static const char kUsage[] =
    "usage: mygl-compare A.png B.png [--diff OUT.png] [--heatmap OUT.png] [--fail N] [--failpercent P]\n"
    "                    [--warn N] [--warnpercent P]\n"
    "       mygl-compare --report OUTDIR --mygl DIR --reference DIR [--scenes-list FILE]\n"
    "\n"
    "Pair mode counts the pixels of A and B that differ in any channel, their share, the largest\n"
    "channel difference and the pixels differing by more than 1.  --diff writes an image with every\n"
    "differing pixel red (delta 1) to yellow (largest delta), ringed in blue, over a faint grey B.\n"
    "--heatmap writes each pixel's largest channel difference on a fixed ramp (black 0, blue 1, red 32,\n"
    "yellow 128, white 255).  Thresholds, as idiff's: the pair fails when more pixels differ than\n"
    "--fail N (a count, default 0) and than --failpercent P (a share of all pixels, default 0); it\n"
    "warns (result WARN, still exit 0) when, within the failure limit, more differ than --warn N and\n"
    "--warnpercent P allow.  Exit 0 on PASS or WARN, 1 on FAIL or when the sizes differ, 2 on bad\n"
    "arguments or unreadable files.  16-bit and float images (the ushort and float buffer types) are\n"
    "compared exactly, in their own type: the differing pixels, the largest difference in ulps (16-bit:\n"
    "steps of 1/65535; float: representable floats apart) and the largest absolute difference.\n"
    "\n"
    "Report mode compares DIR/NAME.png of mygl against the reference for every scene (those in the\n"
    "scenes list, which is `scene-runner --list` output carrying each scene's tolerance, or else every\n"
    "PNG in the reference folder), writes OUTDIR/index.html with the images side by side and prints\n"
    "the same table.  Exit 0 if every scene is within its tolerance, 1 otherwise, 2 on bad arguments.\n";

static int bad_args(const std::string &why)
{
    std::fprintf(stderr, "mygl-compare: %s (see --help)\n", why.c_str());
    return 2;
}

struct Thresholds {
    long long fail = 0, warn = -1;            // pixel counts; warn < 0: no warning threshold
    double fail_percent = 0, warn_percent = -1;
};

// The larger of a count and a share of the pixels, as a pixel count.
static long long limit(long long count, double percent, long long pixels)
{
    long long by_share = percent > 0 ? (long long)(percent / 100.0 * double(pixels)) : 0;
    return count > by_share ? count : by_share;
}

// Loads both images and compares them: returns -1 when that worked, else the exit code (2: unreadable,
// 1: not comparable, e.g. the sizes), having said why.
template <class Image, class Stats>
static int load_and_diff(const std::string &a_path, const std::string &b_path, Image &a, Image &b, Stats &s,
                         std::string (*load)(const std::string &, Image &),
                         std::string (*diff)(const Image &, const Image &, Stats &))
{
    std::string err = load(a_path, a);
    if (err.empty())
        err = load(b_path, b);
    if (!err.empty()) {
        std::fprintf(stderr, "mygl-compare: %s\n", err.c_str());
        return 2;
    }
    err = diff(a, b, s);
    if (!err.empty()) {
        std::printf("%s vs %s: %s\nresult: FAIL\n", a_path.c_str(), b_path.c_str(), err.c_str());
        return 1;
    }
    return -1;
}

// 16-bit and float images: exact, with the distance in ulps and as a value.
static int wide_pair_mode(const std::string &a_path, const std::string &b_path, const Thresholds &th)
{
    WideImage a, b;
    WideStats s;
    const int rc = load_and_diff(a_path, b_path, a, b, s, load_wide, diff_wide);
    if (rc >= 0)
        return rc;
    std::printf("%s vs %s (%s, compared exactly)\n", a_path.c_str(), b_path.c_str(),
                a.is_float ? "float" : "16-bit");
    std::printf("size:                %dx%d (%lld px)\n", a.width, a.height, s.pixels);
    std::printf("differing pixels:    %lld (%.4f%%)\n", s.differing,
                s.pixels ? 100.0 * double(s.differing) / double(s.pixels) : 0.0);
    if (s.differing)
        std::printf("max difference:      %llu ulps at (%d, %d) from the top left; max abs difference %.9g\n",
                    (unsigned long long)s.max_ulps, s.max_x, s.max_y, s.max_abs);
    else
        std::printf("max difference:      0 ulps, max abs difference 0\n");
    const long long allowed = limit(th.fail, th.fail_percent, s.pixels);
    const bool ok = s.differing <= allowed;
    std::printf("result:              %s (%lld %s %lld allowed)\n", ok ? "PASS" : "FAIL", s.differing,
                ok ? "<=" : ">", allowed);
    return ok ? 0 : 1;
}

static int pair_mode(const std::string &a_path, const std::string &b_path, const std::string &diff_path,
                     const std::string &heatmap_path, const Thresholds &th)
{
    Rgba8Image a, b;
    DiffStats s;
    const int rc = load_and_diff(a_path, b_path, a, b, s, load_rgba8, diff_images);
    if (rc >= 0)
        return rc;
    std::string err;
    if (!diff_path.empty()) {
        err = write_diff_image(diff_path, b, a);
        if (!err.empty()) {
            std::fprintf(stderr, "mygl-compare: %s\n", err.c_str());
            return 2;
        }
    }
    if (!heatmap_path.empty()) {
        err = write_heatmap(heatmap_path, a, b);
        if (!err.empty()) {
            std::fprintf(stderr, "mygl-compare: %s\n", err.c_str());
            return 2;
        }
    }
    std::printf("%s vs %s\n", a_path.c_str(), b_path.c_str());
    std::printf("size:                %dx%d (%lld px)\n", s.width, s.height, s.pixels);
    std::printf("differing pixels:    %lld (%.4f%%)\n", s.differing, 100.0 * s.share());
    if (s.differing)
        std::printf("max channel delta:   %d at (%d, %d) from the top left\n", s.max_delta, s.max_x, s.max_y);
    else
        std::printf("max channel delta:   0\n");
    std::printf("pixels with delta>1: %lld\n", s.over_one);
    if (!diff_path.empty())
        std::printf("diff image:          %s\n", diff_path.c_str());
    if (!heatmap_path.empty())
        std::printf("heat map:            %s\n", heatmap_path.c_str());
    const long long allowed = limit(th.fail, th.fail_percent, s.pixels);
    bool ok = s.differing <= allowed;
    bool warn = ok && (th.warn >= 0 || th.warn_percent >= 0) &&
                s.differing > limit(th.warn < 0 ? 0 : th.warn, th.warn_percent, s.pixels);
    std::printf("result:              %s (%lld %s %lld allowed)\n", !ok ? "FAIL" : warn ? "WARN" : "PASS",
                s.differing, ok ? "<=" : ">", allowed);
    return ok ? 0 : 1;
}

int main(int argc, char **argv)
{
    std::string diff, heatmap, report, mygl, reference, scenes_list;
    std::string files[2];
    int nfiles = 0;
    Thresholds th;
    auto count_arg = [&](const std::string &opt, const std::string &n, long long &dst) {
        char *end = nullptr;
        dst = std::strtoll(n.c_str(), &end, 10);
        return !n.empty() && !*end && dst >= 0 ? std::string() : opt + " needs a count >= 0, not '" + n + "'";
    };
    auto percent_arg = [&](const std::string &opt, const std::string &n, double &dst) {
        char *end = nullptr;
        dst = std::strtod(n.c_str(), &end);
        return !n.empty() && !*end && dst >= 0 && dst <= 100 ? std::string()
                                                              : opt + " needs a percentage 0..100, not '" + n + "'";
    };
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        auto value = [&](std::string &dst) {
            if (i + 1 >= argc)
                return false;
            dst = argv[++i];
            return true;
        };
        bool ok = true;
        if (a == "--help" || a == "-h") {
            std::fputs(kUsage, stdout);
            return 0;
        } else if (a == "--diff") ok = value(diff);
        else if (a == "--heatmap") ok = value(heatmap);
        else if (a == "--warn" || a == "--failpercent" || a == "--warnpercent") {
            std::string n, err;
            ok = value(n);
            if (ok) {
                err = a == "--warn" ? count_arg(a, n, th.warn)
                      : percent_arg(a, n, a == "--failpercent" ? th.fail_percent : th.warn_percent);
                if (!err.empty())
                    return bad_args(err);
            }
        }
        else if (a == "--report") ok = value(report);
        else if (a == "--mygl") ok = value(mygl);
        else if (a == "--reference") ok = value(reference);
        else if (a == "--scenes-list") ok = value(scenes_list);
        else if (a == "--fail") {
            std::string n;
            char *end = nullptr;
            ok = value(n);
            if (ok) {
                th.fail = std::strtoll(n.c_str(), &end, 10);
                if (n.empty() || *end || th.fail < 0)
                    return bad_args("--fail needs a count >= 0, not '" + n + "'");
            }
        } else if (a.rfind("--", 0) == 0) return bad_args("unknown option " + a);
        else if (nfiles < 2) files[nfiles++] = a;
        else return bad_args("more than two images given");
        if (!ok)
            return bad_args(a + " needs a value");
    }

    if (!report.empty()) {
        if (mygl.empty() || reference.empty())
            return bad_args("--report needs --mygl DIR and --reference DIR");
        if (nfiles)
            return bad_args("--report takes folders, not image files");
        ReportOptions opt{report, mygl, reference, {}};
        std::string err = scenes_list.empty() ? scan_png_dir(reference, opt.scenes)
                                              : read_scene_table(scenes_list, opt.scenes);
        if (!err.empty()) {
            std::fprintf(stderr, "mygl-compare: %s\n", err.c_str());
            return 2;
        }
        if (opt.scenes.empty())
            return bad_args("no scenes to compare");
        return run_report(opt);
    }
    if (nfiles != 2)
        return bad_args("needs two images, or --report");
    if (image_is_wide(files[0]) || image_is_wide(files[1]))
        return wide_pair_mode(files[0], files[1], th);
    return pair_mode(files[0], files[1], diff, heatmap, th);
}
