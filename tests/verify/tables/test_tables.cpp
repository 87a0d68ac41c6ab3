// The NSTS 08209 tables in tables/ against the reference text: every data line is a row (none
// dropped), spot values match the printed digits, metadata carries the printed conditions.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>

#include "verify/tables/csv_table.hpp"

using namespace slosh::verify;

namespace {
const std::string tables = std::string(SLOSH_SOURCE_DIR) + "/tables/";
const std::string reference = std::string(SLOSH_SOURCE_DIR) +
                              "/../shared/references/nsts-08209-vol1-shuttle-performance-assessment-databook.txt";

struct Source {
    const char* stem;
    const char* title;
};
const Source sources[] = {
    {"lwt-lo2-slosh", "EXTERNAL LIGHTWEIGHT TANK LO2 SLOSH PARAMETER TABLE"},
    {"lwt-lh2-slosh", "EXTERNAL LIGHTWEIGHT TANK LH₂ SLOSH PARAMETER TABLE"},
    {"slwt-lo2-slosh", "EXTERNAL SUPER LIGHTWEIGHT TANK LO2 SLOSH PARAMETER TABLE"},
    {"slwt-lh2-slosh", "EXTERNAL SUPER LIGHTWEIGHT TANK LH₂ SLOSH PARAMETER TABLE"},
    {"four-baffle-lo2-damping", "FOUR BAFFLE LO₂ DAMPING TABLE"},
    {"lwt-lh2-damping", "LWT LH₂ DAMPING TABLE"},
    {"three-baffle-lo2-damping", "THREE BAFFLE LO₂ DAMPING TABLE"},
    {"slwt-lh2-damping", "SLWT LH₂ DAMPING TABLE"},
};

std::string trim(const std::string& s) {
    const auto b = s.find_first_not_of(" \t\r"), e = s.find_last_not_of(" \t\r");
    return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

// Data lines of each table in the reference: lines made of numbers only, between a table's
// title and the next table's title.
std::map<std::string, std::vector<std::pair<int, std::string>>> reference_rows() {
    std::ifstream in(reference);
    std::vector<std::string> lines;
    for (std::string l; std::getline(in, l);) lines.push_back(l);
    std::map<std::string, std::vector<std::pair<int, std::string>>> out;
    const std::regex numeric("[0-9.\\s/\\-]+");
    std::string current;
    for (std::size_t i = 0; i < lines.size(); ++i) {
        const std::string t = trim(lines[i]);
        for (const auto& s : sources)
            if (t == s.title) current = s.stem;
        if (t.rfind("ET LH₂ DEPLETION SEQUENCE", 0) == 0) current.clear();
        if (!current.empty() && !t.empty() && std::regex_match(t, numeric) &&
            t.find_first_of("0123456789") != std::string::npos)
            out[current].push_back({static_cast<int>(i) + 1, t});
    }
    return out;
}

std::vector<std::string> row_of(const CsvTable& t, const std::string& key_column, const std::string& key) {
    const std::size_t k = t.column(key_column);
    for (const auto& r : t.rows)
        if (r[k] == key) return r;
    return std::vector<std::string>(t.header.size());
}
} // namespace

TEST(Tables, EverySourceRowIsTranscribedOrMarkedUnreadable) {
    if (!std::filesystem::exists(reference)) GTEST_SKIP() << "reference text not found at " << reference;
    const auto ref = reference_rows();
    for (const auto& s : sources) {
        const CsvTable t = read_csv(tables + s.stem + ".csv");
        ASSERT_EQ(t.rows.size(), ref.at(s.stem).size()) << s.stem;
        const std::size_t line = t.column("source_line"), status = t.column("status");
        for (std::size_t i = 0; i < t.rows.size(); ++i) {
            EXPECT_EQ(std::stoi(t.rows[i][line]), ref.at(s.stem)[i].first) << s.stem << " row " << i + 1;
            const std::string st = t.rows[i][status];
            EXPECT_TRUE(st == "ok" || st == "suspect" || st == "unreadable") << st;
        }
    }
}

// Values typed from the printed tables (NSTS 08209 Tables 3.3.1.2.1-4 and 3.3.1.3.1-4).
TEST(Tables, SpotValuesMatchThePrintedDigits) {
    const CsvTable lwt_lo2 = read_csv(tables + "lwt-lo2-slosh.csv");
    const auto r79 = row_of(lwt_lo2, "surface_height_in", "79.0");
    EXPECT_EQ(std::vector<std::string>(r79.begin() + 2, r79.begin() + 10),
              (std::vector<std::string>{"1955.01", "79.0", "153.34", "3293.35", "44.60", "0.9593", "0.9593", "ok"}));
    EXPECT_EQ(row_of(lwt_lo2, "surface_height_in", "591.1")[4], "19.57");
    EXPECT_EQ(lwt_lo2.rows.size(), 118u);
    const CsvTable lwt_lh2 = read_csv(tables + "lwt-lh2-slosh.csv");
    EXPECT_EQ(row_of(lwt_lh2, "surface_height_in", "1157.5")[2], "53166.47");
    const CsvTable slwt_lo2 = read_csv(tables + "slwt-lo2-slosh.csv");
    EXPECT_EQ(row_of(slwt_lo2, "surface_height_in", "591.6")[5], "11.24");
    EXPECT_EQ(row_of(slwt_lo2, "surface_height_in", "0.0")[4], "15.66");
    const CsvTable slwt_lh2 = read_csv(tables + "slwt-lh2-slosh.csv");
    EXPECT_EQ(row_of(slwt_lh2, "surface_height_in", "1.0")[8], "0.4274");
    const CsvTable d4 = read_csv(tables + "four-baffle-lo2-damping.csv");
    EXPECT_EQ(row_of(d4, "tank_height_in", "186.00")[3], "10.75");
    const CsvTable d3 = read_csv(tables + "three-baffle-lo2-damping.csv");
    EXPECT_EQ(row_of(d3, "tank_height_in", "187.00")[3], "10.17");
    const CsvTable dl = read_csv(tables + "lwt-lh2-damping.csv");
    EXPECT_EQ(row_of(dl, "tank_height_in", "1052.00")[3], "2.89");
    const CsvTable ds = read_csv(tables + "slwt-lh2-damping.csv");
    EXPECT_EQ(row_of(ds, "tank_height_in", "106.00")[3], "3.97");
}

TEST(Tables, UnreadableRowsKeepTheirText) {
    const CsvTable t = read_csv(tables + "lwt-lh2-slosh.csv");
    const std::size_t status = t.column("status"), raw = t.column("raw");
    int unreadable = 0;
    for (const auto& r : t.rows)
        if (r[status] == "unreadable") {
            ++unreadable;
            EXPECT_FALSE(r[raw].empty());
        }
    EXPECT_GT(unreadable, 0); // the printed page 3 of Table 3.3.1.2.2 has merged rows
}

TEST(Tables, MetadataCarriesThePrintedConditions) {
    auto read = [](const std::string& stem) {
        std::ifstream in(tables + stem + ".meta.toml");
        return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    };
    EXPECT_NE(read("lwt-lo2-slosh").find("density_lb_per_ft3 = 71.19"), std::string::npos);
    EXPECT_NE(read("lwt-lh2-slosh").find("density_lb_per_ft3 = 4.414"), std::string::npos);
    EXPECT_NE(read("slwt-lo2-slosh").find("density_lb_per_ft3 = 71.11"), std::string::npos);
    EXPECT_NE(read("slwt-lh2-slosh").find("density_lb_per_ft3 = 4.4213"), std::string::npos);
    EXPECT_NE(read("lwt-lo2-slosh").find("sensor_location_in = 458.48"), std::string::npos);
    EXPECT_NE(read("slwt-lo2-slosh").find("Table 3.3.1.2.3"), std::string::npos);
    EXPECT_NE(read("lwt-lo2-slosh").find("feedline_adjustment"), std::string::npos);
}

TEST(Tables, EveryCorrectionHasOriginalProposalAndEvidence) {
    const CsvTable c = read_csv(tables + "corrections.csv");
    ASSERT_GT(c.rows.size(), 0u);
    for (const auto& r : c.rows) {
        EXPECT_FALSE(r[c.column("original")].empty());
        EXPECT_FALSE(r[c.column("proposed")].empty());
        EXPECT_FALSE(r[c.column("evidence")].empty());
        EXPECT_NE(r[c.column("original")], r[c.column("proposed")]);
    }
}
