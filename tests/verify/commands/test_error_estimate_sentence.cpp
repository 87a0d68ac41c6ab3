// Issue 32: the error estimate was described four ways (the user guide and the report: element
// orders p - 1, p, p + 1 on one mesh, which is what the sweep does; sweep and profile JSON: "grid
// convergence index (safety factor 3) from a mesh 1.5 times coarser"; compare: "from a mesh 1.5
// times coarser"; lagrange: "three-mesh estimate (meshes 1.5 and 2.25 times coarser)"). Every
// output of sweep, profile, compare, lagrange, modes and report now states it in the estimator's
// one sentence (verify/analysis/error_estimate.hpp) and in no other words.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "../cli_support.hpp"
#include "verify/analysis/error_estimate.hpp"

namespace fs = std::filesystem;
using slosh::test::run_slosh;
using slosh::test::slurp;

namespace {

// The three stale descriptions, and the paraphrases of the order hierarchy that outputs used.
const std::vector<std::string> stale = {
    "times coarser",          "grid convergence index (safety factor 3)",
    "three-mesh estimate",    "2.25 times",
    "orders p - 1, p, p + 1", "order-2 values reported"};

int count(const std::string& text, const std::string& what) {
    int n = 0;
    for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1))
        ++n;
    return n;
}

// `text` says nothing stale, and every mention of the order hierarchy ("p - 1") is the
// sentence; `states`: the output states its estimate (at least once).
void expect_one_description(const std::string& text, const std::string& what, bool states) {
    SCOPED_TRACE(what);
    ASSERT_FALSE(text.empty());
    for (const auto& s : stale)
        EXPECT_EQ(text.find(s), std::string::npos) << "'" << s << "'";
    const std::string& sentence = slosh::verify::hierarchy_estimate_sentence();
    const int said = count(text, sentence);
    EXPECT_EQ(count(text, "p - 1"), said) << "the order hierarchy in other words";
    if (states)
        EXPECT_GE(said, 1);
    else
        EXPECT_EQ(said, 0);
}

// A JSON output: its "error_estimate" is the sentence (the raw text escapes its quotes).
void expect_json_sentence(const std::string& text, const std::string& what) {
    SCOPED_TRACE(what);
    for (const auto& s : stale)
        EXPECT_EQ(text.find(s), std::string::npos) << "'" << s << "'";
    const auto j = nlohmann::json::parse(text);
    ASSERT_TRUE(j.contains("error_estimate"));
    EXPECT_EQ(j["error_estimate"], slosh::verify::hierarchy_estimate_sentence());
}

std::string run(const std::string& args) {
    const auto r = run_slosh(args);
    EXPECT_EQ(r.status, 0) << args << "\n" << r.err;
    return r.out;
}

} // namespace

TEST(ErrorEstimateSentence, SweepProfileCompareLagrangeAndModes) {
    const std::string fill = " --case cases/cylinder-flat.toml --fills '1 m' --preset coarse";
    expect_json_sentence(run("sweep" + fill + " --modes 2 --format json"), "sweep json");
    expect_one_description(run("sweep" + fill + " --modes 2"), "sweep csv", false);
    expect_one_description(run("compare" + fill), "compare text", true);
    expect_json_sentence(run("compare" + fill + " --format json"), "compare json");
    expect_one_description(run("compare" + fill + " --format csv"), "compare csv", false);

    const std::string lagrange = "lagrange --case cases/cylinder-flat.toml --fill '1 m' --shapes "
                                 "cases/shapes/rigid-body.toml --preset coarse --modes 2";
    expect_one_description(run(lagrange), "lagrange table", true);
    expect_json_sentence(run(lagrange + " --format json"), "lagrange json");
    expect_one_description(run(lagrange + " --format csv"), "lagrange csv", false);

    // Only a tolerance run estimates errors.
    const std::string modes = "modes --case cases/cylinder-flat.toml --fill '1 m' --modes 2";
    expect_one_description(run(modes + " --tol 1e-3"), "modes --tol text", true);
    expect_json_sentence(run(modes + " --tol 1e-3 --format json"), "modes --tol json");
    expect_one_description(run(modes + " --preset coarse"), "modes text", false);

    const fs::path dir =
        fs::temp_directory_path() / ("slosh_sentence_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const std::string profile = "profile --case cases/et-lwt-lo2.toml --profile "
                                "cases/profiles/et-lwt-lo2-illustrative.csv --preset coarse "
                                "--modes 1 -q";
    expect_json_sentence(run(profile + " --format json"), "profile json");
    run(profile + " --plot " + (dir / "p.png").string() + " -o " + (dir / "p.csv").string());
    expect_one_description(slurp((dir / "p.csv").string()), "profile csv", false);
    // The figure's data says how its error bars were made.
    expect_one_description(slurp((dir / "p.dat").string()), "profile plot data", true);
    expect_one_description(slurp((dir / "p.gp").string()), "profile plot script", false);
    fs::remove_all(dir);
}

// The report: its documents state the hierarchy in the sentence, every data file and figure
// script says nothing stale, and the convergence study's three-mesh rule is named only in its
// own sentence.
TEST(ErrorEstimateSentence, Report) {
    const fs::path dir =
        fs::temp_directory_path() / ("slosh_sentence_report_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    run("report --case cases/cylinder-flat.toml --preset coarse -q -o " + dir.string());
    for (const char* doc : {"report.html", "report.md"}) {
        const std::string text = slurp((dir / doc).string());
        expect_one_description(text, doc, true);
        EXPECT_EQ(count(text, "grid convergence index"),
                  count(text, "The convergence study solves three meshes"))
            << doc;
        EXPECT_EQ(count(text, "The convergence study solves three meshes"), 1) << doc;
    }
    expect_json_sentence(slurp((dir / "data/sweep.json").string()), "data/sweep.json");
    int files = 0;
    for (const char* folder : {"data", "figures"})
        for (const auto& e : fs::directory_iterator(dir / folder)) {
            const std::string ext = e.path().extension().string();
            if (ext != ".csv" && ext != ".gp" && ext != ".dat")
                continue;
            ++files;
            expect_one_description(slurp(e.path().string()), e.path().filename().string(), false);
        }
    EXPECT_GE(files, 15);
    fs::remove_all(dir);
}

// The user guide quotes the sentence as the outputs print it (line breaks aside).
TEST(ErrorEstimateSentence, TheUserGuideQuotesIt) {
    std::string guide = slurp(std::string(SLOSH_SOURCE_DIR) + "/docs/user-guide.md");
    for (auto& c : guide)
        if (c == '\n')
            c = ' ';
    EXPECT_NE(guide.find("\"" + slosh::verify::hierarchy_estimate_sentence() + "\""),
              std::string::npos);
    for (const auto& s : stale)
        EXPECT_EQ(guide.find(s), std::string::npos) << "'" << s << "'";
}
