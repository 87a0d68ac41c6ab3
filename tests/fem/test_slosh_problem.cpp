// Threads inside one solve (the stiffness assembly, the orders m in parallel) change nothing.
#include <gtest/gtest.h>

#include "../support.hpp"
#include "fem/slosh_problem.hpp"

using namespace slosh;

TEST(SloshProblem, TwoThreadsGiveBitIdenticalModes) {
    fem::ProblemSettings s = fem::preset("coarse");
    s.orders = {0, 1, 2};
    s.modes = 4;
    fem::SloshProblem one(test::sphere_loop(1.0), 0.2, s);
    one.solve();
    s.threads = 2;
    fem::SloshProblem two(test::sphere_loop(1.0), 0.2, s);
    two.solve();
    ASSERT_EQ(one.modes().size(), two.modes().size());
    for (std::size_t k = 0; k < one.modes().size(); ++k) {
        EXPECT_EQ(one.modes()[k].m, two.modes()[k].m);
        EXPECT_EQ(one.modes()[k].kappa, two.modes()[k].kappa);
        EXPECT_EQ(one.modes()[k].psi, two.modes()[k].psi);
    }
}
