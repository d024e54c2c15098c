// main.cpp — mygl-compare: the command line.  Pair mode compares two images; report mode compares
// two folders of scene images and writes an HTML report.
#include "image_diff.h"
#include "report.h"
#include "scene_table.h"

#include <cstdio>
#include <cstdlib>
#include <string>

static const char kUsage[] =
    "usage: mygl-compare A.png B.png [--diff OUT.png] [--fail N]\n"
    "       mygl-compare --report OUTDIR --mygl DIR --reference DIR [--scenes-list FILE]\n"
    "\n"
    "Pair mode counts the pixels of A and B that differ in any channel, their share, the largest\n"
    "channel difference and the pixels differing by more than 1.  --diff writes an image with every\n"
    "differing pixel red (delta 1) to yellow (largest delta), ringed in blue, over a faint grey B.\n"
    "Exit 0 if at most N pixels differ (default 0), 1 if more or the sizes differ, 2 on bad\n"
    "arguments or unreadable files.\n"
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

static int pair_mode(const std::string &a_path, const std::string &b_path, const std::string &diff_path,
                     long long allowed)
{
    Rgba8Image a, b;
    std::string err = load_rgba8(a_path, a);
    if (err.empty())
        err = load_rgba8(b_path, b);
    if (!err.empty()) {
        std::fprintf(stderr, "mygl-compare: %s\n", err.c_str());
        return 2;
    }
    DiffStats s;
    err = diff_images(a, b, s);
    if (!err.empty()) {
        std::printf("%s vs %s: %s\nresult: FAIL\n", a_path.c_str(), b_path.c_str(), err.c_str());
        return 1;
    }
    if (!diff_path.empty()) {
        err = write_diff_image(diff_path, b, a);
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
    bool ok = s.differing <= allowed;
    std::printf("result:              %s (%lld %s %lld allowed)\n", ok ? "PASS" : "FAIL", s.differing,
                ok ? "<=" : ">", allowed);
    return ok ? 0 : 1;
}

int main(int argc, char **argv)
{
    std::string diff, report, mygl, reference, scenes_list;
    std::string files[2];
    int nfiles = 0;
    long long allowed = 0;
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
        else if (a == "--report") ok = value(report);
        else if (a == "--mygl") ok = value(mygl);
        else if (a == "--reference") ok = value(reference);
        else if (a == "--scenes-list") ok = value(scenes_list);
        else if (a == "--fail") {
            std::string n;
            char *end = nullptr;
            ok = value(n);
            if (ok) {
                allowed = std::strtoll(n.c_str(), &end, 10);
                if (n.empty() || *end || allowed < 0)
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
    return pair_mode(files[0], files[1], diff, allowed);
}
