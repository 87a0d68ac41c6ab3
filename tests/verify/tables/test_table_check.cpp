// Table validation: the equivalent-cylinder recomputation reproduces the LWT LO2 table within
// its tolerances wherever it raises no flag, and the findings of all four tables are pinned.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include "verify/tables/csv_table.hpp"
#include "verify/legacy/equivalent_cylinder.hpp"
#include "verify/tables/table_check.hpp"

using namespace slosh::verify;

namespace {
const std::string tables = std::string(SLOSH_SOURCE_DIR) + "/tables/";
}

// The closed form at one printed row (LWT LO2, 1955.01 ft^3, R 153.34 in: NSTS 08209 prints
// Ms 3293.35 slug, Hs 44.60 in, lambda 0.9593). Tolerances: the printed rounding of the output
// plus that of the inputs (R to 0.005 in moves Ms by up to 3 dR/R = 1e-4 relative).
TEST(EquivalentCylinder, ReproducesAPrintedRow) {
    const auto ec = equivalent_cylinder(1955.01, 153.34, 71.19);
    EXPECT_NEAR(ec.slosh_mass, 3293.35, 0.005 + 1e-4 * 3293.35);
    EXPECT_NEAR(ec.xcg, 44.60, 0.005 + 0.005);
    EXPECT_NEAR(ec.lambda, 0.9593, 0.00005 + 1e-5);
}

TEST(TableCheck, LwtLo2IsReproducedWithinTolerancesWhereverUnflagged) {
    const auto c = check_table(tables + "lwt-lo2-slosh.csv");
    std::set<std::pair<int, std::string>> flagged;
    for (const auto& f : c.findings) {
        EXPECT_FALSE(f.reason.empty()) << f.kind << " row " << f.row;
        flagged.insert({f.row, f.column});
    }
    const CsvTable t = read_csv(tables + "lwt-lo2-slosh.csv");
    int compared = 0;
    for (std::size_t i = 0; i < t.rows.size(); ++i) {
        const auto& r = t.rows[i];
        const int row = static_cast<int>(i) + 1;
        const auto ec = equivalent_cylinder(std::stod(r[t.column("fluid_volume_ft3")]),
                                            std::stod(r[t.column("surface_radius_in")]), 71.19);
        const struct {
            const char* col;
            double recomputed, tol;
        } q[] = {{"slosh_mass_slug", ec.slosh_mass, 2.0},
                 {"slosh_xcg_from_surface_in", ec.xcg, 0.1},
                 {"lambda_fcs", ec.lambda, 0.001}};
        for (const auto& x : q) {
            if (flagged.count({row, x.col})) continue;
            EXPECT_NEAR(std::stod(r[t.column(x.col)]), x.recomputed, x.tol) << "row " << row << " " << x.col;
            ++compared;
        }
    }
    EXPECT_GE(compared, 3 * 118 - 1);
    EXPECT_EQ(c.count("out-of-tolerance"), 1); // the empty-tank row: He = 0
    EXPECT_EQ(c.count("systematic"), 0);
}

struct Expected {
    const char* stem;
    int garbled, non_monotone, out_of_tolerance, systematic, volume_contour, notes;
};

TEST(TableCheck, FindingsOfTheFourTablesArePinned) {
    const Expected expected[] = {
        {"lwt-lo2-slosh", 0, 0, 1, 0, 1, 1},
        {"lwt-lh2-slosh", 35, 0, 1, 0, 3, 1},
        {"slwt-lo2-slosh", 0, 0, 1, 1, 1, 1},
        {"slwt-lh2-slosh", 15, 0, 0, 1, 1, 1},
    };
    for (const auto& e : expected) {
        const auto c = check_table(tables + e.stem + ".csv");
        EXPECT_EQ(c.count("garbled"), e.garbled) << e.stem;
        EXPECT_EQ(c.count("non-monotone"), e.non_monotone) << e.stem;
        EXPECT_EQ(c.count("out-of-tolerance"), e.out_of_tolerance) << e.stem;
        EXPECT_EQ(c.count("systematic"), e.systematic) << e.stem;
        EXPECT_EQ(c.count("volume-contour"), e.volume_contour) << e.stem;
        EXPECT_EQ(c.count("note"), e.notes) << e.stem;
    }
}

// The SLWT tables print their own densities (71.11 and 4.4213 lb/ft^3) but their slosh masses
// follow the LWT densities printed on the LWT tables (71.19 and 4.414): the check must find the
// density actually used, independently of the LWT tables.
TEST(TableCheck, SystematicFactorRevealsTheDensityActuallyUsed) {
    EXPECT_NEAR(check_table(tables + "slwt-lo2-slosh.csv").implied_density, 71.19, 0.005);
    EXPECT_NEAR(check_table(tables + "slwt-lh2-slosh.csv").implied_density, 4.414, 0.0005);
    EXPECT_EQ(check_table(tables + "lwt-lo2-slosh.csv").implied_density, 71.19);
}

namespace {
// A copy of the LWT LO2 table with some fields replaced, and its metadata beside it.
struct EditedTable {
    std::string csv, meta;
    EditedTable(const std::map<std::pair<int, std::string>, std::string>& edits,
                const std::string& tag) {
        CsvTable t = read_csv(tables + "lwt-lo2-slosh.csv");
        const auto dir = std::filesystem::temp_directory_path();
        csv = (dir / ("slosh_strict_" + std::to_string(::getpid()) + "_" + tag + ".csv")).string();
        meta = std::filesystem::path(csv).replace_extension(".meta.toml").string();
        std::filesystem::copy_file(tables + "lwt-lo2-slosh.meta.toml", meta,
                                   std::filesystem::copy_options::overwrite_existing);
        std::ofstream out(csv);
        auto line = [&out](const std::vector<std::string>& fields) {
            for (std::size_t k = 0; k < fields.size(); ++k) {
                const bool quote = fields[k].find_first_of(",\"") != std::string::npos;
                out << (k ? "," : "") << (quote ? "\"" + fields[k] + "\"" : fields[k]);
            }
            out << "\n";
        };
        line(t.header);
        for (std::size_t i = 0; i < t.rows.size(); ++i) {
            auto f = t.rows[i];
            for (const auto& [key, value] : edits)
                if (key.first == static_cast<int>(i) + 1)
                    f[t.column(key.second)] = value;
            line(f);
        }
    }
    ~EditedTable() {
        std::filesystem::remove(csv);
        std::filesystem::remove(meta);
    }
};
} // namespace

// "4.67abc" read as 4.67, a quoted "4,67" as 4, one inf volume gave 114 non-monotone findings,
// NaN, zero and negative radii were not flagged: every such field is now one "unreadable"
// finding naming its row and column, and the rest of the table is checked as before.
TEST(TableCheck, FieldsAreReadWholeAndBadOnesFlaggedWithRowAndColumn) {
    const std::map<std::pair<int, std::string>, std::string> edits = {
        {{20, "fluid_volume_ft3"}, "4.67abc"}, {{30, "surface_radius_in"}, "4,67"},
        {{40, "fluid_volume_ft3"}, "inf"},     {{50, "surface_radius_in"}, "nan"},
        {{60, "surface_radius_in"}, "0"},      {{70, "surface_radius_in"}, "-1"}};
    const EditedTable clean({}, "clean"), edited(edits, "edited");
    const TableCheck before = check_table(clean.csv), after = check_table(edited.csv);
    std::map<int, std::string> unreadable;
    for (const auto& f : after.findings)
        if (f.kind == "unreadable")
            unreadable[f.row] = f.column;
    ASSERT_EQ(unreadable.size(), edits.size());
    for (const auto& [key, value] : edits)
        EXPECT_EQ(unreadable[key.first], key.second) << "row " << key.first;
    EXPECT_EQ(after.checked, before.checked - static_cast<int>(edits.size()));
    EXPECT_EQ(after.count("non-monotone"), before.count("non-monotone"));
    EXPECT_EQ(before.count("unreadable"), 0);
}
