// NASTRAN bulk data of the propellant matrices and the analog: the strict fixed-field reader
// (nastran_reader.hpp) parses every card and reproduces the values written, to the 10
// significant digits of the 16-character fields.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "nastran_reader.hpp"
#include "verify/report/nastran_bulk.hpp"

using namespace slosh;
using slosh::test::bulk_integer;
using slosh::test::bulk_is_blank;
using slosh::test::bulk_real;
using slosh::test::read_bulk;
using slosh::test::read_dmig;

namespace {
// A 16-character field keeps 10 significant digits: the value read back is within half a unit
// of the 10th digit, 5e-10 of the value (plus the double's own rounding).
constexpr double printed_digits = 5e-10 + 1e-15;

void expect_printed(double read, double value, const std::string& what) {
    EXPECT_NEAR(read, value, printed_digits * std::abs(value)) << what;
}
} // namespace

TEST(NastranBulk, RealsFillSixteenColumnsWithTenDigits) {
    EXPECT_EQ(verify::nastran_real16(-1234.5678901234), "-1.234567890E+03");
    EXPECT_EQ(verify::nastran_real16(0.0), "0.000000000E+00");
    EXPECT_EQ(verify::nastran_real16(-0.0), "0.000000000E+00");
    // A three-digit exponent costs one digit.
    EXPECT_EQ(verify::nastran_real16(-1.25e-200), "-1.25000000E-200");
    EXPECT_THROW(verify::nastran_real16(NAN), std::runtime_error);
    EXPECT_THROW(verify::nastran_real16(INFINITY), std::runtime_error);
}

TEST(NastranBulk, DmigReproducesTheMatricesOnGridAndScalarPoints) {
    const std::vector<fem::DeflectionShape> shapes = {
        fem::rigid_translation("y"), fem::rigid_rotation(0.25, "pitch"),
        fem::beam_end(true, -1.0, 6.0, "beam_u_r"), fem::rigid_translation("y2")};
    const int nx = 2, n = 6;
    const verify::NastranIds ids;
    verify::NastranMatrices m;
    m.header = {"a test"};
    m.labels = {"y", "pitch", "beam_u_r", "y2", "xi_1", "xi_2"};
    m.units = {"m", "rad", "m", "m", "m", "m"};
    m.dofs = verify::nastran_dofs(shapes, nx, ids);
    // Values over many decades, of both signs, with exact zeros (left out of the file).
    m.A.resize(n, n);
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
            m.A(i, j) = (i == j ? 3141.592653589793 : -0.1234567890123 * (i + j)) *
                        std::pow(10.0, i - j + (i + j) % 3);
    m.A = (m.A + m.A.transpose()).eval();
    m.A(4, 5) = m.A(5, 4) = 0.0;
    m.B = Eigen::MatrixXd::Zero(n, n);
    m.B(4, 4) = 5.8e4, m.B(5, 5) = 2.9e5;
    m.B_g = Eigen::MatrixXd::Zero(4, 4);
    m.B_g(1, 1) = -9806.65 * 0.75, m.B_g(0, 1) = m.B_g(1, 0) = 1e-3;

    const std::string text = verify::nastran_matrices(m, ids);
    const auto bulk = read_bulk(text);
    // The first translation and rotation are the tank grid's x and pitch; the rest scalar points.
    const std::vector<std::pair<int, int>> expected = {
        {ids.tank_grid, 1},        {ids.tank_grid, 5},        {ids.first_spoint, 0},
        {ids.first_spoint + 1, 0}, {ids.first_spoint + 2, 0}, {ids.first_spoint + 3, 0}};
    std::set<int> declared;
    for (const auto& c : bulk.cards)
        if (c.name == "SPOINT")
            for (std::size_t k = 0; k < c.fields.size() && !bulk_is_blank(c, k); ++k)
                declared.insert(bulk_integer(c, k));
    EXPECT_EQ(declared, (std::set<int>{ids.first_spoint, ids.first_spoint + 1, ids.first_spoint + 2,
                                       ids.first_spoint + 3}));
    // The header names every coordinate's degree of freedom.
    int named = 0;
    for (const auto& line : bulk.comments)
        for (int i = 0; i < n; ++i)
            if (line.find(" coordinate " + std::to_string(i + 1) + " " + m.labels[i]) == 0 ||
                line.find(" coordinate  " + std::to_string(i + 1) + " " + m.labels[i]) == 0) {
                ++named;
                const std::string dof = expected[i].second
                                            ? "GRID " + std::to_string(expected[i].first) +
                                                  " component " + std::to_string(expected[i].second)
                                            : "SPOINT " + std::to_string(expected[i].first);
                EXPECT_NE(line.find(dof), std::string::npos) << line;
            }
    EXPECT_EQ(named, n);

    const auto dmig = read_dmig(bulk);
    ASSERT_EQ(dmig.size(), 3u);
    auto check = [&](const std::string& name, const Eigen::MatrixXd& M) {
        const auto& d = dmig.at(name);
        EXPECT_EQ(d.form, 6) << name; // symmetric
        EXPECT_EQ(d.type, 2) << name; // double precision
        std::size_t nonzero = 0;
        for (int j = 0; j < M.cols(); ++j)
            for (int i = 0; i <= j; ++i) {
                const auto it = d.terms.find({expected[i], expected[j]});
                // A symmetric matrix gives each pair once: the upper triangle by columns.
                if (i != j)
                    EXPECT_EQ(d.terms.count({expected[j], expected[i]}), 0u)
                        << name << " " << i << " " << j;
                if (M(i, j) == 0.0) {
                    EXPECT_EQ(it, d.terms.end()) << name << " zero term written";
                    continue;
                }
                ++nonzero;
                ASSERT_NE(it, d.terms.end()) << name << " " << i << " " << j;
                expect_printed(it->second, M(i, j), name);
            }
        EXPECT_EQ(d.terms.size(), nonzero) << name;
    };
    check("MLIQ", m.A);
    check("KLIQ", m.B);
    check("KGLIQ", m.B_g);
}

TEST(NastranBulk, AnalogCardsCarryTheMassesSpringsAndHeights) {
    fem::MechanicalAnalog a;
    a.fixed_mass = 1234.56789012, a.fixed_height = 0.4321, a.fixed_inertia = 98.7654321;
    a.modes = {{1, 1.7, 0, 812.345678901, 0, 0.61, 1.35e4, 0, 0, 0, 0, 0},
               {2, 5.3, 0, 23.4567890123, 0, 0.88, 1.22e3, 0, 0, 0, 0, 0}};
    const double tank_z = 0.25;
    const verify::NastranIds ids;
    const auto bulk = read_bulk(verify::nastran_analog(a, tank_z, {"a test"}, ids));
    std::map<int, double> grid_z;     // grid point -> z
    std::map<int, double> mass_on;    // grid point -> CONM2 mass
    std::map<int, std::string> rigid; // dependent grid -> components
    std::vector<std::tuple<double, int, int, int, int>> springs;
    std::set<int> eids;
    for (const auto& c : bulk.cards) {
        if (c.name == "GRID") {
            EXPECT_TRUE(c.large);
            EXPECT_TRUE(bulk_is_blank(c, 1)); // CP: basic
            EXPECT_EQ(bulk_real(c, 2), 0.0);
            EXPECT_EQ(bulk_real(c, 3), 0.0);
            grid_z[bulk_integer(c, 0)] = bulk_real(c, 4);
            continue;
        }
        EXPECT_TRUE(eids.insert(bulk_integer(c, 0)).second) << "element id twice";
        if (c.name == "CONM2") {
            const int g = bulk_integer(c, 1);
            mass_on[g] = bulk_real(c, 3);
            if (g == ids.tank_grid) {
                expect_printed(bulk_real(c, 6), a.fixed_height - tank_z, "fixed mass offset");
                expect_printed(bulk_real(c, 8), a.fixed_inertia, "I_0 about x");
                expect_printed(bulk_real(c, 10), a.fixed_inertia, "I_0 about y");
                EXPECT_EQ(bulk_real(c, 13), 0.0); // no inertia about the axis
            }
        } else if (c.name == "RBE2") {
            EXPECT_EQ(bulk_integer(c, 1), ids.tank_grid);
            rigid[bulk_integer(c, 3)] = c.fields[2];
        } else if (c.name == "CELAS2") {
            springs.emplace_back(bulk_real(c, 1), bulk_integer(c, 2), bulk_integer(c, 3),
                                 bulk_integer(c, 4), bulk_integer(c, 5));
        } else {
            ADD_FAILURE() << "unexpected card " << c.name;
        }
    }
    expect_printed(mass_on.at(ids.tank_grid), a.fixed_mass, "fixed mass");
    ASSERT_EQ(springs.size(), 2 * a.modes.size());
    for (std::size_t k = 0; k < springs.size(); ++k) {
        const auto& [spring, g1, c1, g2, c2] = springs[k];
        const auto& mode = a.modes[k / 2];
        expect_printed(spring, mode.spring, "k_n");
        EXPECT_EQ(c1, c2);
        EXPECT_EQ(c1, k % 2 == 0 ? 1 : 2); // x, then y
        expect_printed(mass_on.at(g1), mode.mass, "m_n");
        expect_printed(grid_z.at(g1), mode.height, "z_n");
        expect_printed(grid_z.at(g2), mode.height, "attachment at z_n");
        EXPECT_EQ(rigid.at(g1), "3456"); // the mass is free laterally
        EXPECT_EQ(rigid.at(g2), "123456");
        EXPECT_EQ(mass_on.count(g2), 0u);
    }
}
