// slosh sweep's choice of discretisation: a sweep of the table's rows checks a printed table, the
// report's job, so it runs the report's preset unless told otherwise; other sweeps run medium.
#include <gtest/gtest.h>

#include "verify/commands/commands.hpp"

using namespace slosh::verify;

TEST(SweepCommand, TableRowsRunTheReportsPresetUnlessOneIsGiven) {
    SweepOptions o;
    o.fills = "1 m";
    EXPECT_EQ(sweep_preset(o), "medium");
    o.fills.clear();
    o.table_rows = true;
    EXPECT_EQ(sweep_preset(o), report_preset);
    EXPECT_NE(std::string(report_preset), "medium"); // else the test above proves nothing
    for (const char* asked : {"coarse", "medium", "fine"}) {
        o.preset = asked;
        EXPECT_EQ(sweep_preset(o), asked);
        o.table_rows = false;
        EXPECT_EQ(sweep_preset(o), asked);
        o.table_rows = true;
    }
}
