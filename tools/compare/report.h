// report.h — folder mode: compare every scene's image pair, write OUTDIR/index.html, print a table.
#pragma once

#include "scene_table.h"

#include <string>
#include <vector>

struct ReportOptions {
    std::string outdir, mygl_dir, reference_dir;
    std::vector<SceneEntry> scenes;
};

// Returns 0 when every scene is within its tolerance, 1 otherwise, 2 when the report cannot be written.
int run_report(const ReportOptions &opt);
