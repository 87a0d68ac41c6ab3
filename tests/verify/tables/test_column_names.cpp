// One naming scheme for every CSV the tool writes: each column carries a unit in its name or is
// dimensionless (or text) by declaration, every numeric field is a finite number or empty, and a
// missing value is never written as a number.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "../cli_support.hpp"
#include "../report/csv_checks.hpp"
#include "verify/tables/column_names.hpp"

using namespace slosh;

TEST(ColumnNames, UnitsAndDeclarations) {
    EXPECT_EQ(verify::column_unit("surface_height_in").unit, "in");
    EXPECT_EQ(verify::column_unit("slosh_mass_error_slug").unit, "slug");
    EXPECT_EQ(verify::column_unit("fixed_inertia_slug_ft2").unit, "slug_ft2");
    EXPECT_EQ(verify::column_unit("table_lambda_fcs").kind, verify::ColumnKind::dimensionless);
    EXPECT_EQ(verify::column_unit("lambda_m0_n1").kind, verify::ColumnKind::dimensionless);
    EXPECT_EQ(verify::column_unit("lambda_fcs_pass").kind, verify::ColumnKind::text);
    // The names the report used to write: no unit, not declared.
    for (const char* old : {"cylinder_mass", "table_mass", "fem_mass_error", "bessel_xcg"})
        EXPECT_EQ(verify::column_unit(old).kind, verify::ColumnKind::undeclared) << old;
    EXPECT_THROW(verify::csv_header({"h_in", "table_mass"}), std::logic_error);
}

TEST(ColumnNames, SweepCompareAndCheckTableWriteStrictCsv) {
    const auto dir = std::filesystem::temp_directory_path();
    const std::string tag = std::to_string(::getpid());
    const std::string sweep = (dir / ("slosh_cols_sweep_" + tag + ".csv")).string(),
                      cmp = (dir / ("slosh_cols_compare_" + tag + ".csv")).string(),
                      cmp_table = (dir / ("slosh_cols_compare_table_" + tag + ".csv")).string(),
                      check = (dir / ("slosh_cols_check_" + tag + ".csv")).string();
    ASSERT_EQ(test::run_slosh("sweep --case cases/cylinder-flat.toml --fills '0.5 m,1 m' --orders "
                              "0,1 --modes 2 --preset coarse -o " +
                              sweep)
                  .status,
              0);
    ASSERT_EQ(test::run_slosh("compare --case cases/cylinder-flat.toml --fills '0.5 m,1 m' "
                              "--preset coarse --format csv -o " +
                              cmp)
                  .status,
              0);
    ASSERT_EQ(test::run_slosh("compare --case cases/et-lwt-lo2.toml --fills '99 in,300 in' "
                              "--preset coarse --format csv -o " +
                              cmp_table)
                  .status,
              0);
    ASSERT_EQ(
        test::run_slosh("check-table --table tables/lwt-lo2-slosh.csv --format csv -o " + check)
            .status,
        0);
    for (const auto& f : {sweep, cmp, cmp_table, check})
        test::expect_strict_csv(f);

    // A case without a table: every table column is empty, never 0.
    const auto c = verify::read_csv(cmp);
    for (std::size_t k = 0; k < c.header.size(); ++k)
        if (c.header[k].starts_with("table_"))
            for (const auto& row : c.rows)
                EXPECT_EQ(row[k], "") << c.header[k];
    // With the table: fills between its rows have no row number.
    const auto t = verify::read_csv(cmp_table);
    for (const auto& row : t.rows) {
        EXPECT_EQ(row[t.column("table_row")], "");
        EXPECT_NE(row[t.column("table_lambda_fcs")], "");
    }
    // Table-wide findings have no row or line.
    const auto k = verify::read_csv(check);
    int table_wide = 0;
    for (const auto& row : k.rows)
        if (row[k.column("kind")] == "systematic" || row[k.column("kind")] == "note") {
            ++table_wide;
            EXPECT_EQ(row[k.column("row")], "");
            EXPECT_EQ(row[k.column("line")], "");
        }
    EXPECT_GT(table_wide, 0);
    for (const auto& f : {sweep, cmp, cmp_table, check})
        std::filesystem::remove(f);
}
