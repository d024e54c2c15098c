// report.cpp — `mygl-compare --report`: per scene, load mygl and reference images, count differences,
// write a diff image, then one HTML page (table + the three images side by side) and a text table.
#include "report.h"

#include "image_diff.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;

namespace {

struct Row {
    SceneEntry scene;
    DiffStats stats;
    std::string status;  // PASS, FAIL, MISSING, ERROR
    std::string note;    // why, for anything but PASS
};

std::string html_escape(const std::string &s)
{
    std::string o;
    for (char c : s) {
        if (c == '<') o += "&lt;";
        else if (c == '>') o += "&gt;";
        else if (c == '&') o += "&amp;";
        else if (c == '"') o += "&quot;";
        else o += c;
    }
    return o;
}

std::string percent(double share)
{
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.4f%%", 100.0 * share);
    return buf;
}

Row compare_scene(const ReportOptions &opt, const SceneEntry &scene)
{
    Row row{scene, {}, "PASS", ""};
    const std::string file = scene.name + ".png";
    if (scene.tolerance > 0 && scene.reason.empty()) {
        row.status = "ERROR";
        row.note = "tolerance without a written reason";
    }
    Rgba8Image ref, mine;
    std::string err = load_rgba8(opt.reference_dir + "/" + file, ref);
    if (!err.empty()) {
        row.status = "MISSING";
        row.note = "reference: " + err;
        return row;
    }
    row.stats.width = ref.width;
    row.stats.height = ref.height;
    std::error_code ec;
    fs::copy_file(opt.reference_dir + "/" + file, opt.outdir + "/reference/" + file,
                  fs::copy_options::overwrite_existing, ec);
    err = load_rgba8(opt.mygl_dir + "/" + file, mine);
    if (!err.empty()) {
        row.status = "MISSING";
        row.note = "mygl: " + err;
        return row;
    }
    fs::copy_file(opt.mygl_dir + "/" + file, opt.outdir + "/mygl/" + file, fs::copy_options::overwrite_existing, ec);
    err = diff_images(mine, ref, row.stats);
    if (err.empty())
        err = write_diff_image(opt.outdir + "/diff/" + file, ref, mine);
    if (!err.empty()) {
        row.status = "FAIL";
        row.note = err;
        return row;
    }
    if (row.status == "PASS" && row.stats.differing > scene.tolerance) {
        row.status = "FAIL";
        row.note = std::to_string(row.stats.differing) + " > " + std::to_string(scene.tolerance) + " allowed";
    }
    return row;
}

void print_table(const std::vector<Row> &rows)
{
    std::printf("\n%-22s %9s %10s %9s %5s %7s %5s %-8s %s\n", "scene", "size", "diff px", "share", "maxD",
                "D>1 px", "tol", "status", "note / tolerance reason");
    for (const Row &r : rows) {
        std::string size = std::to_string(r.stats.width) + "x" + std::to_string(r.stats.height);
        std::string note = r.note.empty() ? r.scene.reason : r.note;
        std::printf("%-22s %9s %10lld %9s %5d %7lld %5lld %-8s %s\n", r.scene.name.c_str(), size.c_str(),
                    r.stats.differing, percent(r.stats.share()).c_str(), r.stats.max_delta, r.stats.over_one,
                    r.scene.tolerance, r.status.c_str(), note.c_str());
    }
}

void write_html(const ReportOptions &opt, const std::vector<Row> &rows, int failed)
{
    std::ofstream h(opt.outdir + "/index.html");
    h << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>mygl vs OSMesa</title>\n<style>\n"
         "body{font-family:sans-serif;background:#181818;color:#ddd;margin:1.5em}\n"
         "table{border-collapse:collapse}td,th{padding:2px 8px;border-bottom:1px solid #333;text-align:right}\n"
         "td.l,th.l{text-align:left}.PASS{color:#6c6}.FAIL,.MISSING,.ERROR{color:#f55;font-weight:bold}\n"
         "img{image-rendering:pixelated;border:1px solid #444;background:repeating-conic-gradient(#555 0 25%,#333 0 50%) 0 0/16px 16px}\n"
         "figure{display:inline-block;margin:0 12px 0 0}figcaption{font-size:small;color:#999}\n"
         "a{color:#8bf}</style></head><body>\n";
    h << "<h1>mygl vs OSMesa (llvmpipe)</h1>\n<p>" << rows.size() << " scenes, " << rows.size() - failed
      << " within tolerance, " << failed << " not.</p>\n<p>mygl: " << html_escape(opt.mygl_dir)
      << "<br>reference: " << html_escape(opt.reference_dir) << "</p>\n";
    h << "<table><tr><th class=l>scene</th><th>size</th><th>differing px</th><th>share</th><th>max &Delta;</th>"
         "<th>px &Delta;&gt;1</th><th>tolerance</th><th class=l>status</th><th class=l>reason / note</th></tr>\n";
    for (const Row &r : rows)
        h << "<tr><td class=l><a href=\"#" << r.scene.name << "\">" << r.scene.name << "</a></td><td>"
          << r.stats.width << "x" << r.stats.height << "</td><td>" << r.stats.differing << "</td><td>"
          << percent(r.stats.share()) << "</td><td>" << r.stats.max_delta << "</td><td>" << r.stats.over_one
          << "</td><td>" << r.scene.tolerance << "</td><td class=\"l " << r.status << "\">" << r.status
          << "</td><td class=l>" << html_escape(r.note.empty() ? r.scene.reason : r.note) << "</td></tr>\n";
    h << "</table>\n";
    for (const Row &r : rows) {
        const int big = std::max(r.stats.width, r.stats.height);
        const int scale = big > 0 ? std::clamp(320 / big, 1, 256) : 1;
        const std::string dims = big > 0 ? " width=" + std::to_string(r.stats.width * scale) + " height=" +
                                               std::to_string(r.stats.height * scale)
                                         : "";
        h << "<h2 id=\"" << r.scene.name << "\">" << r.scene.name << " <span class=\"" << r.status << "\">"
          << r.status << "</span></h2>\n<p>" << html_escape(r.scene.summary) << "<br>" << r.stats.differing
          << " differing px, max &Delta; " << r.stats.max_delta;
        if (r.stats.differing)
            h << " at (" << r.stats.max_x << ", " << r.stats.max_y << ")";
        h << (scale > 1 ? ", shown " + std::to_string(scale) + "&times;" : std::string()) << "</p>\n";
        for (const char *kind : {"mygl", "reference", "diff"})
            h << "<figure><img src=\"" << kind << "/" << r.scene.name << ".png\"" << dims << " alt=\"" << kind
              << "\"><figcaption>" << kind << "</figcaption></figure>";
        h << "\n";
    }
    h << "</body></html>\n";
}

}  // namespace

int run_report(const ReportOptions &opt)
{
    std::error_code ec;
    for (const char *sub : {"", "/mygl", "/reference", "/diff"})
        fs::create_directories(opt.outdir + sub, ec);
    if (ec) {
        std::fprintf(stderr, "mygl-compare: cannot create %s: %s\n", opt.outdir.c_str(), ec.message().c_str());
        return 2;
    }
    std::vector<Row> rows;
    int failed = 0;
    const int n = int(opt.scenes.size());
    for (int i = 0; i < n; ++i) {
        Row row = compare_scene(opt, opt.scenes[i]);
        failed += row.status != "PASS";
        std::printf("[%*d/%d] %-22s %-7s %lld px differ%s%s\n", n >= 10 ? 2 : 1, i + 1, n, row.scene.name.c_str(),
                    row.status.c_str(), row.stats.differing, row.note.empty() ? "" : ": ", row.note.c_str());
        std::fflush(stdout);
        rows.push_back(row);
    }
    print_table(rows);
    write_html(opt, rows, failed);
    std::printf("\n%d of %d scenes within tolerance\nreport: %s/index.html\n", n - failed, n, opt.outdir.c_str());
    return failed ? 1 : 0;
}
