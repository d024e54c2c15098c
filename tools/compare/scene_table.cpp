// scene_table.cpp — the scenes list file and the folder scan behind `mygl-compare --report`.
#include "scene_table.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

static std::vector<std::string> split_tabs(const std::string &line)
{
    std::vector<std::string> cols;
    std::stringstream ss(line);
    std::string col;
    while (std::getline(ss, col, '\t'))
        cols.push_back(col);
    return cols;
}

std::string read_scene_table(const std::string &path, std::vector<SceneEntry> &out)
{
    std::ifstream in(path);
    if (!in)
        return "cannot read scenes list " + path;
    int name_col = 0, tol_col = -1, reason_col = -1, summary_col = -1;
    std::string line;
    for (int lineno = 1; std::getline(in, line); ++lineno) {
        if (line.empty())
            continue;
        if (line.rfind("# name", 0) == 0) {
            std::vector<std::string> head = split_tabs(line.substr(2));
            for (int i = 0; i < int(head.size()); ++i) {
                if (head[i] == "name") name_col = i;
                if (head[i] == "tolerance") tol_col = i;
                if (head[i] == "reason") reason_col = i;
                if (head[i] == "summary") summary_col = i;
            }
            continue;
        }
        if (line[0] == '#')
            continue;
        std::vector<std::string> cols = split_tabs(line);
        auto col = [&](int i) { return i >= 0 && i < int(cols.size()) ? cols[i] : std::string(); };
        SceneEntry e;
        e.name = col(name_col);
        e.summary = col(summary_col);
        e.reason = col(reason_col) == "-" ? "" : col(reason_col);
        std::string tol = col(tol_col);
        if (!tol.empty()) {
            char *end = nullptr;
            e.tolerance = std::strtoll(tol.c_str(), &end, 10);
            if (*end || e.tolerance < 0)
                return path + ":" + std::to_string(lineno) + ": bad tolerance '" + tol + "'";
        }
        if (e.name.empty())
            return path + ":" + std::to_string(lineno) + ": no scene name";
        out.push_back(e);
    }
    return "";
}

std::string scan_png_dir(const std::string &dir, std::vector<SceneEntry> &out)
{
    std::error_code ec;
    fs::directory_iterator it(dir, ec);
    if (ec)
        return "cannot list " + dir + ": " + ec.message();
    for (const fs::directory_entry &e : it)
        if (e.path().extension() == ".png")
            out.push_back(SceneEntry{e.path().stem().string(), "", 0, ""});
    std::sort(out.begin(), out.end(), [](const SceneEntry &a, const SceneEntry &b) { return a.name < b.name; });
    return "";
}
