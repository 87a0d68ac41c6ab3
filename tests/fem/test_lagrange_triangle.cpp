#include <gtest/gtest.h>

#include <cmath>

#include "fem/lagrange_triangle.hpp"

using namespace slosh::fem;

TEST(LagrangeTriangle, NodalBasisAtLatticePoints) {
    for (int p = 1; p <= max_order; ++p) {
        const auto& fe = lagrange(p);
        ASSERT_EQ(fe.size(), node_count(p));
        for (int a = 0; a < fe.size(); ++a) {
            const auto& id = fe.lattice()[a];
            const auto s = fe.shape({id[0] / double(p), id[1] / double(p), id[2] / double(p)});
            for (int b = 0; b < fe.size(); ++b) EXPECT_NEAR(s.N[b], a == b ? 1.0 : 0.0, 1e-14);
        }
    }
}

TEST(LagrangeTriangle, PartitionOfUnityAndZeroGradientSum) {
    for (int p = 1; p <= max_order; ++p) {
        const auto s = lagrange(p).shape({0.21, 0.37, 0.42});
        double n = 0, dx = 0, dy = 0;
        for (int a = 0; a < s.n; ++a) n += s.N[a], dx += s.dxi[a], dy += s.deta[a];
        EXPECT_NEAR(n, 1.0, 1e-14);
        EXPECT_NEAR(dx, 0.0, 1e-13);
        EXPECT_NEAR(dy, 0.0, 1e-13);
    }
}

TEST(LagrangeTriangle, ReproducesPolynomialsOfItsDegreeWithGradients) {
    for (int p = 1; p <= max_order; ++p) {
        const auto& fe = lagrange(p);
        auto f = [p](double x, double y) { return std::pow(x, p) + 2 * std::pow(y, p) - x * y * (p > 1) + 0.5; };
        auto fx = [p](double x, double y) { return p * std::pow(x, p - 1) - y * (p > 1); };
        const std::array<double, 3> b{0.3, 0.45, 0.25};
        const auto s = fe.shape(b);
        double v = 0, gx = 0;
        for (int a = 0; a < s.n; ++a) {
            const auto& id = fe.lattice()[a];
            const double fa = f(id[1] / double(p), id[2] / double(p));
            v += fa * s.N[a];
            gx += fa * s.dxi[a];
        }
        EXPECT_NEAR(v, f(b[1], b[2]), 1e-13) << p;
        EXPECT_NEAR(gx, fx(b[1], b[2]), 1e-12) << p;
    }
}

TEST(LagrangeTriangle, EdgeTraceIsNodal) {
    for (int p = 1; p <= max_order; ++p) {
        double N[max_order + 1], dN[max_order + 1];
        std::vector<double> x = {0.0, 1.0};
        for (int q = 1; q < p; ++q) x.push_back(q / double(p));
        for (int a = 0; a <= p; ++a) {
            lagrange_edge(p, x[a], N, dN);
            for (int b = 0; b <= p; ++b) EXPECT_NEAR(N[b], a == b ? 1.0 : 0.0, 1e-14);
        }
    }
}
