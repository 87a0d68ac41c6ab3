// CHOLMOD allocates through the function pointers of SuiteSparse_config: replacing its malloc by
// one that fails after N allocations reaches every out-of-memory exit of the factorization and
// of the solves deterministically, without a memory limit or a large problem. Each outcome must
// be "out of memory", named as such, or the right answer: never a crash or a wrong value.
#include <gtest/gtest.h>

#include <SuiteSparse_config.h>

#include <atomic>
#include <cstdlib>
#include <set>
#include <string>

#include "fem/eigen_solver.hpp"
#include "fem/out_of_memory.hpp"
#include "fem/wall_problem.hpp"
#include "fem_support.hpp"

using namespace slosh;
using namespace slosh::fem;

namespace {

std::atomic<long> granted{0}; // allocations made since the budget was set
std::atomic<long> budget{-1}; // allocations CHOLMOD may still make; -1: no limit

bool grant() {
    ++granted;
    return budget < 0 || budget-- > 0;
}
void* limited_malloc(std::size_t n) {
    return grant() ? std::malloc(n) : nullptr;
}
void* limited_calloc(std::size_t n, std::size_t size) {
    return grant() ? std::calloc(n, size) : nullptr;
}
void* limited_realloc(void* p, std::size_t n) {
    return grant() ? std::realloc(p, n) : nullptr;
}

// CHOLMOD's allocations counted, and refused after `limit` of them (-1: none refused), while
// the object lives; frees stay std::free, so blocks from before or after are freed alike.
class AllocationLimit {
  public:
    explicit AllocationLimit(long limit) : m_saved(SuiteSparse_config) {
        granted = 0;
        budget = limit;
        SuiteSparse_config.malloc_func = limited_malloc;
        SuiteSparse_config.calloc_func = limited_calloc;
        SuiteSparse_config.realloc_func = limited_realloc;
    }
    ~AllocationLimit() {
        SuiteSparse_config = m_saved;
        budget = -1;
    }
    AllocationLimit(const AllocationLimit&) = delete;
    AllocationLimit& operator=(const AllocationLimit&) = delete;

  private:
    SuiteSparse_config_struct m_saved;
};

// The limits to try for a run of `total` allocations: every one of the first `dense` (the
// analysis and the factorization) and a spread of later ones (the solves of the iteration).
std::set<long> limits_below(long total) {
    constexpr long dense = 80, spread = 12;
    std::set<long> out;
    for (long n = 0; n < std::min(total, dense); ++n)
        out.insert(n);
    for (long k = 0; k <= spread; ++k)
        out.insert(std::max(0L, (total - 1) * k / spread));
    return out;
}

} // namespace

// Both factor paths: the surface-last factor allocates through CHOLMOD only while it is made
// (its solves are slosh's own), the whole-matrix factor also in every solve.
TEST(CholmodMemory, EigenSolverReportsOutOfMemoryAtEveryAllocation) {
    const auto mesh = test::mesh_of(test::cylinder_loop(1.0, 2.0), 1.0, 0.25);
    const FunctionSpace V(mesh, 2);
    const SparseMatrix K = stiffness(V, 1), S = surface_mass(V);
    for (Ordering ordering : {Ordering::surface_last, Ordering::amd}) {
        EigenOptions o;
        o.modes = 3;
        o.ordering = ordering;
        long total = 0;
        EigenResult base;
        {
            const AllocationLimit counting(-1);
            base = lowest_modes(K, S, V.axis_dofs(), V.surface_dofs(), 1.0, o);
            total = granted;
        }
        ASSERT_EQ(base.status, EigenStatus::converged) << base.message;
        ASSERT_GT(total, 0) << "CHOLMOD did not allocate through SuiteSparse_config";
        int in_factorization = 0, in_solve = 0;
        for (long limit : limits_below(total)) {
            EigenResult r;
            {
                const AllocationLimit refuse(limit);
                r = lowest_modes(K, S, V.axis_dofs(), V.surface_dofs(), 1.0, o);
            }
            if (r.status == EigenStatus::converged) {
                // A refused allocation CHOLMOD could do without: the same answer, to the Lanczos
                // tolerance (1e-12) its residuals are held to.
                for (int k = 0; k < o.modes; ++k)
                    EXPECT_NEAR(r.kappa[k] / base.kappa[k], 1.0, o.tolerance) << "limit " << limit;
                continue;
            }
            ASSERT_EQ(r.status, EigenStatus::out_of_memory)
                << to_string(ordering) << " limit " << limit << ": " << r.message;
            EXPECT_NE(r.message.find("out of memory"), std::string::npos) << r.message;
            in_factorization += r.message.find("factorization") != std::string::npos;
            in_solve += r.message.find("in a solve") != std::string::npos;
        }
        // Every exit the path has was reached (the test would otherwise pass without testing it).
        EXPECT_GT(in_factorization, 0) << to_string(ordering);
        if (ordering == Ordering::amd)
            EXPECT_GT(in_solve, 0);
        else
            EXPECT_EQ(in_solve, 0) << "the surface-last solves do not go through CHOLMOD";
    }
}

TEST(CholmodMemory, ConstrainedSolverThrowsOutOfMemory) {
    const auto mesh = test::mesh_of(test::cylinder_loop(1.0, 2.0), 1.0, 0.25);
    const FunctionSpace V(mesh, 2);
    const SparseMatrix K = stiffness(V, 1);
    const Eigen::VectorXd b = Eigen::VectorXd::Ones(V.size());
    Eigen::VectorXd expected;
    long total = 0;
    {
        const AllocationLimit counting(-1);
        const ConstrainedSolver solver(K, V.axis_dofs(), "test problem");
        expected = solver.solve(b);
        total = granted;
    }
    ASSERT_GT(total, 0);
    int refused = 0;
    for (long limit = 0; limit < total; ++limit) {
        const AllocationLimit refuse(limit);
        try {
            const ConstrainedSolver solver(K, V.axis_dofs(), "test problem");
            // The same factor and solve: the same rounding, well within 1e-12.
            constexpr double same_factor = 1e-12;
            EXPECT_TRUE(solver.solve(b).isApprox(expected, same_factor)) << "limit " << limit;
        } catch (const OutOfMemoryError& e) {
            ++refused;
            EXPECT_NE(std::string(e.what()).find("test problem: out of memory"), std::string::npos)
                << e.what();
        }
    }
    EXPECT_GT(refused, 0);
}
