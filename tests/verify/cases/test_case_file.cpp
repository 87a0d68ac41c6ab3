// Case files are read strictly: an unknown key names itself and the nearest known key, a wrong
// type names the field and the type expected, a referenced file must exist, and nesting is
// bounded before the TOML parser runs. Each refusal: exit 2, one line, no file written.
#include <gtest/gtest.h>

#include "../cli_support.hpp"

using slosh::test::lines;
using slosh::test::run_slosh;
using slosh::test::slurp;
using slosh::test::TempFile;

namespace {

const std::string wall = "[[segment]]\ntype = \"line\"\nfrom = [0.0, 0.0]\nto = [1.0, 0.0]\n"
                         "[[segment]]\ntype = \"line\"\nto = [1.0, 4.0]\n";

std::string case_text(const std::string& extra_root, const std::string& tables = "") {
    return "name = \"probe\"\nlength_unit = \"m\"\n" + extra_root + tables + wall;
}

// Runs `command` on the case text and expects a refusal naming every fragment.
void expect_refused(const std::string& text, const std::string& command,
                    const std::vector<std::string>& fragments) {
    const TempFile c(text);
    const TempFile out("sentinel\n", ".out");
    const auto r = run_slosh(command + " --case " + c.path + " -o " + out.path);
    EXPECT_EQ(r.status, 2) << text << r.err;
    EXPECT_EQ(lines(r.err), 1) << r.err;
    for (const auto& f : fragments)
        EXPECT_NE(r.err.find(f), std::string::npos) << "no '" << f << "' in " << r.err;
    EXPECT_EQ(slurp(out.path), "sentinel\n");
}

const std::string modes = "modes --fill '1 m'";

} // namespace

TEST(CaseFile, UnknownKeysNameThemselvesAndTheNearestKnownKey) {
    expect_refused(case_text("axial_acceleraton = \"3 g0\"\n"), modes,
                   {":3: unknown key 'axial_acceleraton'", "did you mean 'axial_acceleration'"});
    expect_refused(case_text("", "[liquid]\nname = \"water\"\ndensty = \"1000 kg/m^3\"\n"), modes,
                   {":5: unknown key 'densty' in [liquid]", "did you mean 'density'"});
    expect_refused(case_text("", "[fill]\nhieghts = [1.0]\n"), modes,
                   {"unknown key 'hieghts' in [fill]", "'heights'"});
    // A key of another segment type is as unknown as a misspelling: a line has no center.
    expect_refused(
        "name = \"p\"\nlength_unit = \"m\"\n[[segment]]\ntype = \"line\"\nfrom = [0.0, 0.0]\n"
        "to = [1.0, 0.0]\ncenter = [0.0, 1.0]\n[[segment]]\ntype = \"line\"\nto = [1.0, 4.0]\n",
        modes, {":7: unknown key 'center' in segment 1 (type 'line')"});
}

TEST(CaseFile, WrongTypesNameTheFieldAndTheExpectedType) {
    expect_refused(case_text("liquid = \"water\"\n"), modes,
                   {":3: 'liquid' must be a table [liquid], not a string"});
    expect_refused(case_text("fill = 3\n"), modes,
                   {"'fill' must be a table [fill], not an integer"});
    expect_refused(case_text("axial_acceleration = 3\n"), modes,
                   {"'axial_acceleration' must be a string"});
    expect_refused("name = \"p\"\nlength_unit = \"m\"\nsegment = 1\n", modes,
                   {"'segment' must be an array of tables [[segment]]"});
}

TEST(CaseFile, AMissingReferencedTableIsAnErrorInEveryCommand) {
    for (const std::string& command : {modes, std::string("sweep --fills '1 m'")})
        expect_refused(case_text("table = \"nonexistent.csv\"\n"), command,
                       {":3: table 'nonexistent.csv' not found"});
}

TEST(CaseFile, DeepKeysAreRefusedBeforeParsing) {
    // 50,000 levels overflowed the parser's stack (SIGSEGV).
    std::string header = "[a";
    for (int k = 1; k < 50000; ++k)
        header += ".a";
    expect_refused(case_text("", header + "]\n"), modes,
                   {":3: a key or table header nested deeper than 32 levels"});
    std::string key = "b";
    for (int k = 1; k < 50000; ++k)
        key += ".b";
    expect_refused(case_text(key + " = 1\n"), modes, {":3: a key or table header nested deeper"});
    // Numbers and strings with many dots are not keys.
    const TempFile ok(case_text(
        "description = \"a.b.c.d.e.f.g.h.i.j.k.l.m.n.o.p.q.r.s.t.u.v.w.x.y.z.a.b.c.d.e.f.g.h\"\n",
        "[fill]\nheights = [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.1, 1.2, 1.3, 1.4, 1.5, "
        "1.6, 1.7, 1.8, 1.9, 2.1, 2.2, 2.3, 2.4, 2.5, 2.6, 2.7, 2.8, 2.9, 3.1, 3.2, 3.3, 3.4, "
        "3.5]\n"));
    const auto r = run_slosh("cases --show " + ok.path);
    EXPECT_EQ(r.status, 0) << r.err;
}

// [liquid] surface_tension, contact_angle and contact_line: each bad value is refused with the
// file's line; an angle or a line condition without a surface tension too (the flat surface has
// neither).
TEST(CaseFile, CapillaryInputsAreCheckedWithTheirLine) {
    const std::string liquid = "[liquid]\nname = \"water\"\n";
    expect_refused(case_text("", liquid + "surface_tension = \"-1 N/m\"\n"), modes,
                   {":5: liquid.surface_tension: surface tension must be positive"});
    expect_refused(case_text("", liquid + "surface_tension = \"1 N/cm\"\n"), modes,
                   {":5: liquid.surface_tension: unknown surface tension unit 'N/cm'"});
    expect_refused(case_text("", liquid + "surface_tension = 0.07\n"), modes,
                   {":5: 'surface_tension' must be a string"});
    expect_refused(case_text("", liquid + "surface_tension = \"0.07 N/m\"\ncontact_angle = "
                                          "\"180 deg\"\n"),
                   modes, {":6: liquid.contact_angle: contact angle must lie strictly between"});
    expect_refused(case_text("", liquid + "surface_tension = \"0.07 N/m\"\ncontact_line = "
                                          "\"sliding\"\n"),
                   modes,
                   {":6: liquid.contact_line must be \"free\" or \"pinned\", not 'sliding'"});
    expect_refused(case_text("", liquid + "contact_angle = \"30 deg\"\n"), modes,
                   {":5: liquid.contact_angle needs liquid.surface_tension"});
    expect_refused(case_text("", liquid + "contact_line = \"pinned\"\n"), modes,
                   {":5: liquid.contact_line needs liquid.surface_tension"});
    expect_refused(case_text("", liquid + "surface_tensoin = \"0.07 N/m\"\n"), modes,
                   {":5: unknown key 'surface_tensoin' in [liquid]", "'surface_tension'"});
}
