// scene_table.h — which images the report compares, and each one's tolerance.
#pragma once

#include <string>
#include <vector>

struct SceneEntry {
    std::string name;
    std::string summary;
    long long tolerance = 0;  // max differing pixels allowed
    std::string reason;       // required when tolerance > 0
};

// Reads a scenes list: the tab-separated output of `scene-runner --list`, whose header line
// "# name<TAB>...<TAB>tolerance<TAB>reason<TAB>summary" names the columns.  Without a header, each
// line is just a scene name.  Blank lines and other '#' lines are skipped.  Returns "" or an error.
std::string read_scene_table(const std::string &path, std::vector<SceneEntry> &out);

// Every *.png in dir, by name, with no tolerance.
std::string scan_png_dir(const std::string &dir, std::vector<SceneEntry> &out);
