#pragma once
// The verification report as one document that its sections fill in: what the sections read
// (options, case, units, sweep results, study results, figures) and which file writes each part.
// report.cpp builds the sections in order and writes the documents; each report_*.cpp is one
// section's computation, data files, figures and text. Internal to `slosh report`
// (verify/report/report.hpp is its interface).
#include <array>
#include <cstddef>
#include <filesystem>
#include <functional>
#include <future>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include "mesh/contour.hpp"
#include "mesh/text_stream.hpp"
#include "verify/analysis/comparison.hpp"
#include "verify/analysis/row_assessment.hpp"
#include "verify/analysis/sweep.hpp"
#include "verify/analysis/sweep_table.hpp"
#include "verify/analysis/tank_regions.hpp"
#include "verify/cases/tank_case.hpp"
#include "verify/output/number_text.hpp"
#include "verify/report/damping_section.hpp"
#include "verify/report/lagrange_section.hpp"
#include "verify/report/report.hpp"
#include "verify/report/section_numbers.hpp"
#include "verify/tables/table_check.hpp"

namespace slosh::verify::report_sections {

namespace fs = std::filesystem;

// The report's units: SI, or US customary as the NSTS 08209 tables print them. The factors are
// one report unit in SI.
struct Units {
    bool imperial;
    double L, M, V, I;
    std::string l, m, v, i;
    // Loads per g of lateral acceleration: mass times g0 (ft/s^2 as NSTS 08209 rounds it, or
    // m/s^2) is a force in `force` (lbf, N), mass times length times g0 a moment in `moment`.
    double g0;
    std::string force, moment;
};

// A number of the report's data files (full precision: they are for machines) and of its
// tables of computed values without an error bar. Values with an error bar, table values and
// numbers in running text go through verify/output/number_text (value_with_error,
// Report::table_value, prose_number and quantity).
inline std::string g(double v, int digits = 6) {
    return short_number(v, digits);
}

// One figure: a gnuplot script writing figures/<name>.png from data/ files.
struct Figure {
    std::string name, caption, script;
};

// A quantity of section 4's figures (the first lateral mode's lambda, slosh mass and XCG).
struct SweepQuantity {
    std::string fig;   // figure name: lambda, mass, xcg (and <fig>_diff)
    std::string stem;  // comparison.csv and geometry_band.csv: fem_<stem><unit>, ...
    std::string table; // table_rows.csv's column group: <table>_diff_percent, ...
    std::string unit;  // column-name suffix ("" for lambda, "_slug", "_in", ...)
    std::string label; // y axis of the value figure, with its unit
    std::string words; // the quantity in the captions
    double Triple::*get;
    double scale; // report unit in SI
};

// The convergence study at one fill: three meshes, six quantities.
struct Conv {
    std::string name, unit;
    double q1, q2, q3, order, error;
};
struct Level {
    double scale;
    int unknowns;
    std::vector<double> q;
};
struct ConvFill {
    double fill = 0, theory = 0;
    std::string region;
    std::vector<Level> levels;
    std::vector<Conv> conv;
};

// A column of the table under review, in report units.
struct TableColumnSpec {
    std::string key, label,
        unit;                // key: column stem in data/table_rows.csv; unit "" = dimensionless
    double scale, tolerance; // report unit in SI; the table's tolerance in report units
    std::function<double(const ComparisonRow&)> table, fem, error;
    double table_unit = 1; // the published table's unit in SI (slug, in: NSTS 08209 3.3.1.2)
};

// The geometry band at one fill: how far the table's thinning tolerances and the wall
// interpolation move the FEM values.
struct BandRow {
    std::size_t row;                      // index into the comparison rows
    Triple radius, height, interpolation; // largest |change| of each quantity, SI
    Triple total() const {
        return {radius.lambda + height.lambda + interpolation.lambda,
                radius.mass + height.mass + interpolation.mass,
                radius.xcg + height.xcg + interpolation.xcg};
    }
};

// One row of the sign-off table: a column of the table under review against the FEM, counted
// over the rows of data/table_rows.csv (or data/damping.csv) where the table has a value.
struct SignoffRow {
    std::string key, label, unit; // key: the column's stem in the data file; unit "" = [-]
    double tolerance = 0;         // report units; meaningful when has_tolerance
    bool has_tolerance = true;
    int compared = 0, within = 0, within_error = 0;
    double worst = 0, worst_percent = 0; // table - FEM at the largest |table - FEM|
    double worst_h = 0;                  // m
    std::string worst_region, worst_flag;
    int worst_row = 0, worst_line = 0;
    std::size_t decimals = 0; // of the table's values (verify/output/number_text)
    std::string consequence, finding;
    std::vector<std::string> failing_regions; // regions with a row beyond tolerance + error
};

class Report {
  public:
    explicit Report(const ReportOptions& o) : m_o(o) {}

    void build();

  private:
    // ---- report.cpp: the order of the stages and of the documents' sections ----
    template <class F> void stage(const char* name, F&& run);
    void plan_sections();
    void heading(slosh::mesh::TextStream& h, slosh::mesh::TextStream& md, const std::string& id,
                 bool new_page = true) const;
    void start_sections();
    void print_pdf() const;
    void plots();
    void write_documents();

    // ---- report_figures.cpp: gnuplot scripts, their drawing, and the columns they plot ----
    void plot(const std::string& name, const std::string& caption, const std::string& body,
              int key_entries);
    void draw_figures();
    void figure(slosh::mesh::TextStream& h, slosh::mesh::TextStream& md,
                const std::string& name) const;
    std::string fill_axis() const;
    static std::string six_styles();
    static std::string sweep_styles();
    std::string comparison_ref(const std::string& name) const;
    std::string header_of(const std::string& file) const;
    std::string csv_ref(const std::string& file, const std::string& name) const;
    std::string row_ref(const std::string& name) const;
    std::string band_ref(const std::string& name) const;

    // ---- report_inputs.cpp: the case and the settings; the case file in an appendix ----
    std::string table_path() const;
    std::string tolerance_statement() const;
    std::string acceleration_text() const;
    /// The Bond number (bond_number_text) at the fills' smallest free-surface radius.
    std::string bond_text() const;
    std::string density_text() const;
    void write_inputs(slosh::mesh::TextStream& h, slosh::mesh::TextStream& md) const;
    void write_case_file(slosh::mesh::TextStream& h, slosh::mesh::TextStream& md) const;

    // ---- report_mode_shapes.cpp: section 3, mesh and mode shapes at the middle fill ----
    void modes_and_mesh();
    void plot_mode_figures();
    void write_mesh_and_modes(slosh::mesh::TextStream& h, slosh::mesh::TextStream& md) const;

    // ---- report_sweeps.cpp: section 4, the fill sweep against the legacy methods ----
    void sweep();
    std::vector<SweepQuantity> sweep_quantities() const;
    void plot_sweep_figures();
    void write_sweeps(slosh::mesh::TextStream& h, slosh::mesh::TextStream& md) const;

    // ---- report_difference_figures.cpp: section 4, each quantity's difference from the FEM ----
    void plot_difference_figure(const SweepQuantity& q);

    // ---- report_geometry_band.cpp: section 4, the uncertainty of the geometry ----
    void geometry_band();
    void band_table(slosh::mesh::TextStream& h, slosh::mesh::TextStream& md) const;

    // ---- report_rows.cpp: section 5, every compared fill against the table's tolerances ----
    double mass_tolerance() const;
    double xcg_tolerance() const;
    std::vector<TableColumnSpec> table_columns() const;
    static bool passes(const TableColumnSpec& c, const ComparisonRow& r);
    std::size_t table_decimals(const TableColumnSpec& c) const;
    std::string table_value(const TableColumnSpec& c, double v) const;
    bool has_table_values() const;
    std::string flag_text(std::size_t k) const;
    void write_row_data();
    void row_table(slosh::mesh::TextStream& h, slosh::mesh::TextStream& md) const;

    // ---- report_higher_modes.cpp: section 6, higher modes and the full analog ----
    std::string mass_tag() const;
    std::string inertia_tag() const;
    std::vector<std::string> sweep_header() const;
    std::string column_ref(const std::string& name) const;
    std::string higher_mode_plots(const std::string& sw) const;
    void plot_higher_mode_figures();
    void write_higher_modes(slosh::mesh::TextStream& h, slosh::mesh::TextStream& md) const;

    // ---- report_low_gravity.cpp: with a surface tension, the sweep over the Bond number ----
    bool has_low_gravity() const;
    std::vector<SweepColumn> bond_columns() const;
    void bond_sweep();
    void plot_bond_figure();
    void static_menisci();
    void plot_meniscus_figure();
    void write_low_gravity(slosh::mesh::TextStream& h, slosh::mesh::TextStream& md) const;

    // ---- report_convergence.cpp: section 7, the convergence study ----
    std::string order_sentence(const ConvFill& cf) const;
    std::vector<double> convergence_fills() const;
    void convergence();
    void write_convergence(slosh::mesh::TextStream& h, slosh::mesh::TextStream& md) const;

    // ---- report_validation.cpp: section 8, the table's own consistency ----
    bool check();
    void write_table_validation(slosh::mesh::TextStream& h, slosh::mesh::TextStream& md) const;

    // ---- report_verdict.cpp: the findings column by column, the legacy methods ----
    std::string ranges_with_regions(const std::function<bool(std::size_t)>& keep) const;
    std::string verdict() const;
    double max_relative_error() const;
    std::string volume_finding(const std::string& where) const;
    std::string conclusions() const;
    void write_verdict(slosh::mesh::TextStream& h, slosh::mesh::TextStream& md) const;

    // ---- report_assumptions.cpp: the assumptions of this run ----
    std::string assumptions() const;
    void write_assumptions(slosh::mesh::TextStream& h, slosh::mesh::TextStream& md) const;

    // ---- report_signoff.cpp: section 1, the sign-off table ----
    std::vector<SignoffRow> signoff_rows(const DampingSection& damping) const;
    std::string consequence(const TableColumnSpec& c, const ComparisonRow& r) const;
    std::vector<std::string> look_at(const std::vector<SignoffRow>& rows) const;
    void write_signoff(slosh::mesh::TextStream& h, slosh::mesh::TextStream& md,
                       const DampingSection& damping) const;

    ReportOptions m_o;
    TankCase m_tank;
    mesh::BoundaryLoop m_loop;
    Units m_u{};
    fs::path m_stage;
    SectionNumbers m_sec;
    std::vector<double> m_fills;
    std::string m_fill_source; // how the fills were chosen, for the settings
    SweepSettings m_settings;
    std::vector<FillResult> m_results;
    std::vector<ComparisonRow> m_rows;
    // With a surface tension: the representative fill over the accelerations, and at zero g.
    std::vector<FillResult> m_bond_results, m_zero_gravity;
    // Its static meniscus at some of those accelerations (m_meniscus_accelerations, m/s^2), none
    // where the flat surface is the equilibrium at the fill (m_flat_meniscus).
    std::vector<mesh::Meniscus> m_menisci;
    std::vector<double> m_meniscus_accelerations;
    bool m_flat_meniscus = false;
    double m_rep = 0;
    std::size_t m_rep_triangles = 0;
    int m_rep_unknowns = 0;
    std::vector<ConvFill> m_conv_fills;
    std::vector<std::tuple<int, int, double>> m_mode_list;
    TableCheck m_findings;
    bool m_check_done = false;
    std::vector<Figure> m_figures;
    std::vector<ComparisonColumn> m_columns;
    std::unique_ptr<TankRegions> m_regions;
    std::vector<RowAssessment> m_assess;
    Tolerances m_tol;
    std::vector<BandRow> m_band;
    std::string m_band_note;
    // Last: destroyed first, so a report that fails while they run waits for them (their
    // destructors) before the members they read are gone.
    std::future<DampingSection> m_damping;
    std::future<LagrangeSection> m_lagrange;
};

} // namespace slosh::verify::report_sections
