#include <gtest/gtest.h>

#include <cstdlib>
#include <sstream>

#include "../../support.hpp"
#include "verify/output/meniscus_csv.hpp"
#include "verify/output/output_error.hpp"

using namespace slosh;

// The CSV read back as its reader would: the header's columns with their units, one row a
// point, and the numbers the solver's to the last bit.
TEST(MeniscusCsv, RowsReadBackAsThePoints) {
    const auto loop = test::cylinder_loop(1.0, 2.0);
    mesh::MeniscusInput in;
    in.volume = mesh::pi;
    in.bond_number = 4.0;
    in.contact_angle = 0.7;
    in.points = 17;
    const mesh::Meniscus m = mesh::solve_meniscus(loop, in);
    ASSERT_TRUE(m.converged()) << m.message;
    std::istringstream csv(verify::meniscus_csv(m));
    std::string line;
    ASSERT_TRUE(std::getline(csv, line));
    EXPECT_EQ(line, "s_m,r_m,z_m,psi_rad,k1_per_m,k2_per_m");
    std::size_t row = 0;
    while (std::getline(csv, line)) {
        ASSERT_LT(row, m.points.size());
        std::istringstream fields(line);
        std::string f;
        std::vector<double> v;
        while (std::getline(fields, f, ','))
            v.push_back(std::strtod(f.c_str(), nullptr));
        ASSERT_EQ(v.size(), 6u) << line;
        const auto& p = m.points[row++];
        EXPECT_EQ(v[0], p.s);
        EXPECT_EQ(v[1], p.r);
        EXPECT_EQ(v[2], p.z);
        EXPECT_EQ(v[3], p.psi);
        EXPECT_EQ(v[4], p.k1);
        EXPECT_EQ(v[5], p.k2);
    }
    EXPECT_EQ(row, m.points.size());
}

TEST(MeniscusCsv, NoShapeWithoutAConvergedMeniscus) {
    mesh::Meniscus m;
    m.message = "no axisymmetric meniscus meets the wall at 0 deg";
    try {
        verify::meniscus_csv(m);
        FAIL() << "no error";
    } catch (const verify::OutputError& e) {
        EXPECT_NE(std::string(e.what()).find("0 deg"), std::string::npos);
    }
}
