// Issue 36 (hostile inputs, round three), command injection and data loss: the probes' inputs.
// A name with a line break never reaches a gnuplot script or a bulk-data file (it is refused
// where it is read, exit 2, one line); a name with quotes and commas is quoted for each output
// language; no output lands on an input or on another output, side files included; a failure
// leaves no output behind.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include "../cli_support.hpp"
#include "../report/report_support.hpp"
#include "expect_failure.hpp"
#include "verify/commands/exit_codes.hpp"
#include "verify/tables/csv_table.hpp"

namespace fs = std::filesystem;
using slosh::test::expect_failure;
namespace code = slosh::verify::exit_code;
using slosh::test::lines;
using slosh::test::run_slosh_in;
using slosh::test::ScratchDir;
using slosh::test::Sentinel;
using slosh::test::slurp;

namespace {

const std::string source = SLOSH_SOURCE_DIR;
const std::string cylinder = source + "/cases/cylinder-flat.toml";

// A payload that runs a command when a gnuplot script holds it raw, and adds a NASTRAN card.
const std::string gnuplot_payload = "c\\nsystem \\\"touch PWNED\\\"\\nx='";
const std::string nastran_payload = "y\\nGRID    9999\\nENDDATA";

// The flat cylinder case with another name (TOML basic-string text, escapes kept).
std::string cylinder_named(const std::string& toml_name) {
    std::string text = slurp(cylinder);
    const auto at = text.find("name = \"");
    const auto end = text.find('\n', at);
    return text.replace(at, end - at, "name = \"" + toml_name + "\"");
}

std::string one_tank_vehicle(const std::string& tank_name, const std::string& case_path) {
    return "name = \"probe\"\nlength_unit = \"m\"\naxial_acceleration = \"1 g0\"\n"
           "[[beam]]\nname = \"core\"\nz = [0.0, 10.0]\n"
           "mass_per_length = { unit = \"kg/m\", values = [100, 100] }\n"
           "bending_stiffness = { unit = \"N m^2\", values = [1e7, 1e7] }\n"
           "[[tank]]\nname = \"" +
           tank_name + "\"\ncase = \"" + case_path +
           "\"\nbeam = \"core\"\nz = 1.0\nfill = \"50 %\"\n";
}

const std::string two_times = "time_s,axial_acceleration_g0,fill_percent\n0,1,50\n10,2,50\n";

void write(const fs::path& p, const std::string& text) {
    std::ofstream(p, std::ios::binary) << text;
}

} // namespace

TEST(HostileRoundThree, LineBreakInACaseNameIsRefusedBeforeGnuplot) {
    const ScratchDir dir("r3_case");
    write(dir.path / "evil.toml", cylinder_named(gnuplot_payload));
    write(dir.path / "p.csv", two_times);
    const auto r = run_slosh_in(dir.str(), "profile --case evil.toml --profile p.csv --preset "
                                           "coarse --modes 1 --plot plot.png");
    expect_failure(r, code::input, "evil.toml:", "case name with a line break");
    EXPECT_NE(r.err.find("control character"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir.path / "PWNED"));
    EXPECT_EQ(dir.listing(), "evil.toml\np.csv\n"); // nothing written
}

TEST(HostileRoundThree, LineBreakInEveryVehicleNameFieldIsRefused) {
    const ScratchDir dir("r3_vehicle");
    // Each name field of a vehicle file in turn: the vehicle, a beam, a mass, a tank.
    const std::string base = one_tank_vehicle("T", cylinder);
    const std::vector<std::pair<std::string, std::string>> fields = {
        {"name = \"probe\"", "name = \"" + gnuplot_payload + "\""},
        {"[[beam]]\nname = \"core\"", "[[beam]]\nname = \"" + gnuplot_payload + "\""},
        {"[[tank]]\nname = \"T\"", "[[tank]]\nname = \"" + gnuplot_payload + "\""},
        {"[[tank]]", "[[mass]]\nname = \"" + gnuplot_payload +
                         "\"\nbeam = \"core\"\nz = 5.0\nmass = \"10 kg\"\n[[tank]]"}};
    for (const auto& [from, to] : fields) {
        std::string text = base;
        text.replace(text.find(from), from.size(), to);
        write(dir.path / "v.toml", text);
        const auto r =
            run_slosh_in(dir.str(), "vehicle --preset coarse --model v.toml --report rep");
        expect_failure(r, code::input, "control character", to);
        EXPECT_FALSE(fs::exists(dir.path / "PWNED")) << to;
        EXPECT_FALSE(fs::exists(dir.path / "rep")) << to;
    }
    // A tank whose case file carries the payload in its liquid's name.
    std::string liquid = slurp(cylinder);
    const auto at = liquid.find("[liquid]");
    ASSERT_NE(at, std::string::npos);
    liquid.insert(liquid.find('\n', at) + 1, "name = \"" + gnuplot_payload + "\"\n");
    write(dir.path / "liquid.toml", liquid);
    write(dir.path / "v.toml", one_tank_vehicle("T", (dir.path / "liquid.toml").string()));
    const auto r = run_slosh_in(dir.str(), "vehicle --preset coarse --model v.toml --report rep");
    expect_failure(r, code::input, "liquid.toml:", "liquid name");
    EXPECT_FALSE(fs::exists(dir.path / "PWNED"));
}

TEST(HostileRoundThree, LineBreakInAnOutputFileNameIsRefusedBeforeWork) {
    const ScratchDir dir("r3_chart");
    write(dir.path / "v.toml", one_tank_vehicle("T", cylinder));
    write(dir.path / "f.csv", "time_s,axial_acceleration_g0,T:fill_percent\n0,1,50\n");
    const std::string chart = "'c\nsystem \"touch PWNED\"\n.gp'";
    const auto r = run_slosh_in(dir.str(), "vehicle --preset coarse --model v.toml --profile "
                                           "f.csv --chart " +
                                               chart);
    expect_failure(r, code::output, "control character", "--chart with a line break");
    EXPECT_FALSE(fs::exists(dir.path / "PWNED"));
    EXPECT_EQ(dir.listing(), "f.csv\nv.toml\n");
    // The same for the plot of slosh profile and the -o of every verb that takes one.
    write(dir.path / "p.csv", two_times);
    for (const std::string args :
         {"profile --case " + cylinder +
              " --profile p.csv --plot 'c\nsystem \"touch PWNED\"\n.png'",
          "profile --case " + cylinder + " --profile p.csv -o " + chart,
          "modes --case " + cylinder + " --fill '1 m' -o " + chart,
          "lagrange --case " + cylinder + " --fill '1 m' --shapes " + source +
              "/cases/shapes/rigid-body.toml --nastran " + chart,
          "lagrange --case " + cylinder + " --fill '1 m' --shapes " + source +
              "/cases/shapes/rigid-body.toml --nastran-analog " + chart,
          "lagrange --case " + cylinder + " --fill '1 m' --shapes " + source +
              "/cases/shapes/rigid-body.toml -o " + chart,
          "modes --case " + cylinder + " --fill '1 m' --vtu " + chart,
          "modes --case " + cylinder + " --fill '1 m' --msh " + chart,
          "sweep --case " + cylinder + " --fills '1 m' -o " + chart,
          "compare --case " + cylinder + " --fills '1 m' -o " + chart,
          "layers --case " + cylinder + " --fill '1 m' -o " + chart,
          "export-vtk --case " + cylinder + " --fill '1 m' -o " + chart,
          "check-table --table " + source + "/tables/lwt-lo2-slosh.csv -o " + chart,
          "report --case " + cylinder + " -o " + chart, "vehicle --model v.toml --shapes " + chart,
          "vehicle --model v.toml --report " + chart}) {
        const bool has_preset = args.rfind("check-table", 0) != 0;
        const auto p = run_slosh_in(dir.str(), args + (has_preset ? " --preset coarse" : ""));
        expect_failure(p, code::output, "control character", args);
    }
    EXPECT_FALSE(fs::exists(dir.path / "PWNED"));
}

TEST(HostileRoundThree, ShapeNameWithALineBreakNeverBecomesACard) {
    const ScratchDir dir("r3_nastran");
    write(dir.path / "s.toml", "length_unit = \"m\"\n[[shape]]\ntype = \"translation\"\nname = \"" +
                                   nastran_payload + "\"\n");
    const auto r = run_slosh_in(dir.str(), "lagrange --case " + cylinder +
                                               " --fill '1 m' --preset coarse --shapes s.toml "
                                               "--nastran inj.bdf");
    expect_failure(r, code::input, "s.toml:", "shape name with a line break");
    EXPECT_FALSE(fs::exists(dir.path / "inj.bdf"));
}

// A name of printable characters with the syntax of every output language in it is written
// quoted: no injected line in the gnuplot script, no extra CSV field, no extra card.
TEST(HostileRoundThree, PrintableNamesAreQuotedForEachLanguage) {
    const ScratchDir dir("r3_quoted");
    const std::string name = "a,b\\\"c'd <e> & f"; // TOML text for: a,b"c'd <e> & f
    write(dir.path / "q.toml", cylinder_named(name));
    write(dir.path / "p.csv", two_times);
    const auto r = run_slosh_in(dir.str(), "profile --case q.toml --profile p.csv --preset coarse "
                                           "--modes 1 --plot plot.png -o out.csv");
    ASSERT_EQ(r.status, code::success) << r.err;
    const std::string gp = slurp((dir.path / "plot.gp").string());
    EXPECT_NE(gp.find("set title 'a,b\"c''d <e> & f: m = 1"), std::string::npos) << gp;
    EXPECT_GT(fs::file_size(dir.path / "plot.png"), 0u);

    // Shape names with a comma and a quote: every CSV record has the header's 8 fields when read
    // by the strict RFC 4180 reader; the NASTRAN map holds the name on a comment line.
    write(dir.path / "s.toml", "length_unit = \"m\"\n[[shape]]\ntype = \"translation\"\nname = "
                               "\"a,b\\\"c\"\n[[shape]]\ntype = \"rotation\"\nabout = 0.0\nname "
                               "= \"GRID    9\"\n");
    const auto l = run_slosh_in(dir.str(), "lagrange --case " + cylinder +
                                               " --fill '1 m' --preset coarse --shapes s.toml "
                                               "--format csv -o l.csv --nastran l.bdf");
    ASSERT_EQ(l.status, code::success) << l.err;
    const auto table = slosh::verify::read_csv((dir.path / "l.csv").string()); // throws if ragged
    EXPECT_EQ(table.header.size(), 9u);
    bool quoted_name = false;
    for (const auto& row : table.rows)
        quoted_name = quoted_name || row[1] == "a,b\"c";
    EXPECT_TRUE(quoted_name);
    std::istringstream bdf(slurp((dir.path / "l.bdf").string()));
    for (std::string line; std::getline(bdf, line);) {
        EXPECT_LE(line.size(), 80u) << line;
        // The file's one GRID is its own tank grid (large field, ID 1000): the name's "GRID 9"
        // stays on a comment line.
        if (line.rfind("GRID", 0) == 0)
            EXPECT_EQ(line.rfind("GRID*   1000 ", 0), 0u) << "a GRID card from a name: " << line;
    }
}

TEST(HostileRoundThree, VehicleOutputsNeverLandOnInputs) {
    const ScratchDir dir("r3_vehicle_out");
    write(dir.path / "tank.toml", slurp(cylinder));
    const Sentinel model(dir.path / "v.toml",
                         one_tank_vehicle("T", (dir.path / "tank.toml").string()));
    const Sentinel tank(dir.path / "tank.toml", slurp(cylinder));
    fs::create_symlink("v.toml", dir.path / "link.toml");
    for (const std::string args : {"-o v.toml", "--shapes v.toml", "-o link.toml",
                                   "--shapes tank.toml", "-o same.csv --shapes same.csv"}) {
        const auto r = run_slosh_in(dir.str(), "vehicle --preset coarse --model v.toml " + args);
        expect_failure(r, code::output, "", args);
        EXPECT_TRUE(model.unchanged()) << args;
        EXPECT_TRUE(tank.unchanged()) << args;
        EXPECT_FALSE(fs::exists(dir.path / "same.csv")) << args;
    }
}

TEST(HostileRoundThree, ProfileOutputsAndPlotSideFilesNeverLandOnInputs) {
    const ScratchDir dir("r3_profile_out");
    const Sentinel tank(dir.path / "tank.gp", slurp(cylinder)); // a case named *.gp
    const Sentinel prof(dir.path / "prof.dat", two_times);      // a profile named *.dat
    const Sentinel mine(dir.path / "u.dat", "a user's data\n"); // not slosh's
    const std::string common = "profile --preset coarse --modes 1 ";
    const std::vector<std::pair<std::string, std::string>> probes = {
        {"--case tank.gp --profile prof.dat -o prof.dat", "is the input"},
        {"--case tank.gp --profile prof.dat -o tank.gp", "is the input"},
        {"--case tank.gp --profile prof.dat --plot prof.png", "is the input"},
        {"--case tank.gp --profile prof.dat --plot tank.png", "is the input"},
        {"--case tank.gp --profile prof.dat --plot u.png", "not written by slosh"},
        {"--case tank.gp --profile prof.dat -o o.dat --plot o.png", "also the output"}};
    for (const auto& [args, needle] : probes) {
        const auto r = run_slosh_in(dir.str(), common + args);
        expect_failure(r, code::output, needle, args);
        EXPECT_TRUE(tank.unchanged()) << args;
        EXPECT_TRUE(prof.unchanged()) << args;
        EXPECT_TRUE(mine.unchanged()) << args;
    }
    EXPECT_EQ(dir.listing(), "prof.dat\ntank.gp\nu.dat\n");
    // slosh's own side files of an earlier plot are replaced.
    const auto first = run_slosh_in(dir.str(), common + "--case tank.gp --profile prof.dat "
                                                        "--plot mine.png");
    ASSERT_EQ(first.status, code::success) << first.err;
    const auto again = run_slosh_in(dir.str(), common + "--case tank.gp --profile prof.dat "
                                                        "--plot mine.png");
    EXPECT_EQ(again.status, code::success) << again.err;
}

TEST(HostileRoundThree, ProfileWithNoSolvedTimeIsRefused) {
    const ScratchDir dir("r3_profile_empty");
    write(dir.path / "p.csv", "time_s,axial_acceleration_g0,fill_percent\n0,1,0\n10,1,0\n");
    const auto r = run_slosh_in(dir.str(), "profile --case " + cylinder +
                                               " --profile p.csv --preset coarse -o out.csv");
    EXPECT_EQ(r.status, code::input) << r.err;
    EXPECT_NE(r.err.find("no time of the profile leaves a free surface"), std::string::npos)
        << r.err;
    EXPECT_FALSE(fs::exists(dir.path / "out.csv"));
}

// A gnuplot that fails: the drawing's failure leaves no output of the run.
TEST(HostileRoundThree, AFailedDrawingLeavesNoOutput) {
    const ScratchDir dir("r3_partial");
    fs::create_directory(dir.path / "bin");
    write(dir.path / "bin" / "gnuplot",
          "#!/bin/sh\n[ \"$1\" = --version ] && { echo 'gnuplot 5.4'; exit 0; }\n"
          "echo 'no memory' >&2; : > never.png; exit 1\n");
    ::chmod((dir.path / "bin" / "gnuplot").c_str(), 0755);
    write(dir.path / "p.csv", two_times);
    write(dir.path / "v.toml", one_tank_vehicle("T", cylinder));
    const std::string path = "PATH=" + (dir.path / "bin").string() + ":$PATH; ";
    const auto r = run_slosh_in(dir.str(),
                                "profile --case " + cylinder +
                                    " --profile p.csv --preset coarse --modes 1 --plot "
                                    "x.png -o x.csv",
                                path);
    expect_failure(r, code::output, "gnuplot could not draw", "profile --plot");
    const auto v = run_slosh_in(
        dir.str(), "vehicle --preset coarse --model v.toml --shapes s.csv --report rep", path);
    EXPECT_EQ(v.status, code::output) << v.err;
    EXPECT_EQ(dir.listing(), "bin\np.csv\nv.toml\n");
}
