// slosh: finite-element verification of propellant slosh in axisymmetric tanks.
#include <CLI/CLI.hpp>

#include <iostream>
#include <new>

#include "fem/slosh_problem.hpp"
#include "mesh/mesher.hpp"
#include "verify/commands/commands.hpp"
#include "verify/cases/units.hpp"

int main(int argc, char** argv) {
    using namespace slosh;
    CLI::App app{"slosh: potential-flow slosh modes and mechanical analogs of axisymmetric tanks"};
    app.set_version_flag("--version", std::string("slosh ") + SLOSH_VERSION);
    app.require_subcommand(1);

    verify::ModesOptions mo;
    auto* modes = app.add_subcommand("modes", "slosh frequencies and mode shapes at fill levels");
    modes->add_option("--case", mo.case_path, "tank case file (TOML)");
    modes->add_option("--contour", mo.contour_path, "plain contour file ('unit <u>' then 'r z' rows)");
    modes->add_option("--fill", mo.fills, "fill height with unit, e.g. \"1.2 m\" (repeatable)");
    modes->add_option("--orders", mo.orders, "azimuthal orders m, e.g. 0,1,2")->delimiter(',');
    modes->add_option("--modes", mo.modes, "modes per order");
    modes->add_option("--preset", mo.preset, "discretisation: coarse, medium, fine");
    modes->add_option("--element-order", mo.element_order, "Lagrange element order 1..4 (overrides preset)");
    modes->add_option("--mesh-size", mo.mesh_size, "element size at the free surface, relative to its radius");
    modes->add_option("--accel", mo.acceleration, "axial acceleration with unit, e.g. \"3 g0\"");
    modes->add_option("--format", mo.format, "table or json");
    modes->add_option("-o,--output", mo.output, "write the result to this file instead of stdout");
    modes->add_option("--vtu", mo.vtu, "write mesh and mode shapes (VTK .vtu)");
    modes->add_option("--msh", mo.msh, "write the mesh (Gmsh 2.2 .msh)");

    verify::BenchOptions bo;
    auto* bench = app.add_subcommand("bench", "cost and accuracy on the flat-bottom cylinder");
    bench->add_option("--depth", bo.depth_ratio, "h/R");
    bench->add_option("--m", bo.m, "azimuthal order");
    bench->add_option("--modes", bo.modes, "number of modes");
    bench->add_option("--element-orders", bo.element_orders, "element orders")->delimiter(',');
    bench->add_option("--sizes", bo.sizes, "relative surface element sizes")->delimiter(',');
    bench->add_option("--repeats", bo.repeats, "runs per setting (best is reported)");
    bench->add_option("--sweep-case", bo.sweep_case, "time a full table sweep of this case instead");
    bench->add_option("-j,--jobs", bo.jobs, "threads for the sweep benchmark");

    verify::CasesOptions co;
    auto* cases = app.add_subcommand("cases", "list the tank cases, or describe one with its table checks");
    cases->add_option("--dir", co.dir, "folder of case files");
    cases->add_option("--show", co.show, "describe this case file");

    verify::SweepOptions so;
    auto* sweep = app.add_subcommand("sweep", "mechanical analog over fill levels (CSV or JSON)");
    sweep->add_option("--case", so.case_path, "tank case file")->required();
    sweep->add_option("--fills", so.fills, "fill heights with unit, comma-separated: \"10 in,20 in\"");
    sweep->add_option("--range", so.range, "\"<from>:<to>:<step>\" each with unit");
    sweep->add_flag("--table-rows", so.table_rows, "every kept row of the case's table");
    sweep->add_option("--orders", so.orders, "azimuthal orders (m = 1 always solved)")->delimiter(',');
    sweep->add_option("--modes", so.modes, "modes per order");
    sweep->add_option("--preset", so.preset, "coarse, medium, fine");
    sweep->add_option("--element-order", so.element_order, "Lagrange order 1..4");
    sweep->add_option("-j,--jobs", so.jobs, "threads (default: every core)");
    sweep->add_flag("-q,--quiet", so.quiet, "no progress on the terminal");
    sweep->add_option("--format", so.format, "csv or json");
    sweep->add_option("--columns", so.columns, "output only these columns, in this order");
    sweep->add_option("-o,--output", so.output, "output file (written only when complete)");

    verify::CheckTableOptions cto;
    auto* check = app.add_subcommand("check-table", "validate a slosh parameter table against its own columns");
    check->add_option("--table", cto.table, "tables/<name>.csv")->required();
    check->add_option("--format", cto.format, "text, csv or json");
    check->add_option("-o,--output", cto.output, "write the findings to this file");

    verify::CompareOptions cmo;
    auto* compare = app.add_subcommand("compare", "FEM against the equivalent cylinder, the table and the Bessel series");
    compare->add_option("--case", cmo.case_path, "tank case file")->required();
    compare->add_option("--fills", cmo.fills, "fill heights with unit, comma-separated (default: the case's)");
    compare->add_option("--range", cmo.range, "\"<from>:<to>:<step>\" each with unit");
    compare->add_flag("--table-rows", cmo.table_rows, "every kept row of the case's table");
    compare->add_option("--preset", cmo.preset, "FEM discretisation: coarse, medium, fine");
    compare->add_option("-j,--jobs", cmo.jobs, "threads (default: every core)");
    compare->add_flag("-q,--quiet", cmo.quiet, "no progress on the terminal");
    compare->add_option("--format", cmo.format, "text, csv or json");
    compare->add_option("-o,--output", cmo.output, "output file");

    verify::LayersOptions lo;
    auto* layers = app.add_subcommand("layers", "lateral force distribution over propellant layers (FEM and Ritz)");
    layers->add_option("--case", lo.case_path, "tank case file")->required();
    layers->add_option("--fill", lo.fill, "fill height with unit")->required();
    layers->add_option("--layers", lo.layers, "number of equal-height layers");
    layers->add_option("--modes", lo.modes, "modes (1..10)");
    layers->add_option("--preset", lo.preset, "coarse, medium, fine");
    layers->add_option("--format", lo.format, "text or csv");
    layers->add_option("-o,--output", lo.output, "output file");

    verify::ReportCommandOptions ro;
    auto* report = app.add_subcommand("report", "verification report of a case (HTML, Markdown, figures, data)");
    report->add_option("--case", ro.case_path, "tank case file")->required();
    report->add_option("-o,--output", ro.output_dir, "output folder")->required();
    report->add_option("--preset", ro.preset, "FEM discretisation: coarse, medium, fine");
    report->add_option("--modes", ro.modes, "m = 1 modes in the analog");
    report->add_option("-j,--jobs", ro.jobs, "threads (default: every core)");
    report->add_flag("-q,--quiet", ro.quiet, "no progress on the terminal");

    verify::ExportVtkOptions eo;
    auto* vtk = app.add_subcommand("export-vtk", "mode shapes revolved into 3-D (.vtu for ParaView)");
    vtk->add_option("--case", eo.case_path, "tank case file")->required();
    vtk->add_option("--fill", eo.fill, "fill height with unit")->required();
    vtk->add_option("-o,--output", eo.output, "output .vtu file")->required();
    vtk->add_option("--orders", eo.orders, "azimuthal orders")->delimiter(',');
    vtk->add_option("--modes", eo.modes, "modes per order");
    vtk->add_option("--segments", eo.segments, "segments around the axis");
    vtk->add_option("--preset", eo.preset, "coarse, medium, fine");

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e);
    }
    try {
        if (*modes) return verify::run_modes(mo, std::cout);
        if (*bench) return verify::run_bench(bo, std::cout);
        if (*cases) return verify::run_cases(co, std::cout);
        if (*sweep) return verify::run_sweep_command(so, std::cout);
        if (*check) return verify::run_check_table(cto, std::cout);
        if (*compare) return verify::run_compare(cmo, std::cout);
        if (*layers) return verify::run_layers(lo, std::cout);
        if (*report) return verify::run_report(ro, std::cout);
        if (*vtk) return verify::run_export_vtk(eo, std::cout);
    } catch (const verify::InputError& e) {
        std::cerr << "slosh: error: " << e.what() << "\n";
        return 2;
    } catch (const mesh::ContourError& e) {
        std::cerr << "slosh: error: contour: " << e.what() << "\n";
        return 2;
    } catch (const mesh::MeshError& e) {
        std::cerr << "slosh: error: mesh: " << e.what() << "\n";
        return 3;
    } catch (const fem::NumericalError& e) {
        std::cerr << "slosh: error: numerical failure: " << e.what() << "\n";
        return 4;
    } catch (const std::bad_alloc&) {
        const std::string command = app.get_subcommands().empty() ? "slosh" : app.get_subcommands().front()->get_name();
        std::cerr << "slosh: error: out of memory while running '" << command
                  << "' (the mesh or its matrices did not fit: use a coarser --preset or a fill further from the bottom)\n";
        return 4;
    } catch (const std::exception& e) {
        std::cerr << "slosh: error: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
