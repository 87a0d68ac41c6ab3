#pragma once
// The verification report of a case: inputs, mesh and mode pictures, fill sweeps of the analog
// against the legacy methods, convergence study, table findings, conclusions. One self-contained
// HTML file (images inline), a Markdown twin, the figures as PNG, and the data behind every figure
// as CSV and JSON.
#include <string>

namespace slosh::verify {

/// The report's default discretisation preset.
inline constexpr const char* report_preset = "coarse";

struct ReportOptions {
    std::string case_path, output_dir;
    /// The report checks printed tables: "coarse" (P2, estimates from P1 and P3) resolves
    /// them with a wide margin (docs/user-guide.md, "slosh report") at a tenth of medium's cost.
    std::string preset = report_preset;
    double tolerance = 0; // relative accuracy asked for (--tol); 0: the preset as it is
    int modes = 5;
    int jobs = 0;
    bool progress = false;
    /// Write into a non-empty folder that is not a previous report (its other files untouched).
    bool force = false;
    std::string units; // si or us; empty: the case's own
};

/// Builds the report in a staging folder and moves it to output_dir only when complete.
void build_report(const ReportOptions& o);

} // namespace slosh::verify
