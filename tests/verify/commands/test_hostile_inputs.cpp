// Issue 12 (crashes, hangs and wrong explanations), through the command line as a user runs it:
// each input is refused with exit status 2 (input) or 3 (mesh), one line naming the problem, no
// signal, and the output file that existed before the run is untouched.
#include <gtest/gtest.h>

#include <string>

#include "../cli_support.hpp"

using slosh::test::lines;
using slosh::test::run_slosh;
using slosh::test::slurp;
using slosh::test::TempFile;

namespace {

std::string square_case(const std::string& side) {
    return "name = \"square\"\nlength_unit = \"m\"\n[[segment]]\ntype = \"line\"\nfrom = [0, "
           "0]\nto = [" +
           side + ", 0]\n[[segment]]\ntype = \"line\"\nto = [" + side + ", " + side +
           "]\n[[segment]]\ntype = \"line\"\nto = [0, " + side + "]\n";
}

slosh::test::Run refused(const std::string& args, int status, const std::string& fragment) {
    const TempFile out("sentinel\n", ".out");
    const auto r = run_slosh(args + " -o " + out.path);
    EXPECT_EQ(r.status, status) << args << "\n" << r.err; // -1: killed by a signal
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(fragment), std::string::npos) << "no '" << fragment << "' in " << r.err;
    EXPECT_EQ(slurp(out.path), "sentinel\n");
    return r;
}

} // namespace

// SIGFPE in CGAL at 1e140 and 1e145-1e153, endless refinement at 1e154 and 1e-150.
TEST(HostileInputs, TankSizesOutsideTheAcceptedRangeAreRefusedBeforeMeshing) {
    for (const char* side : {"1e140", "1e145", "1e147", "1e150", "1e153", "1e154"}) {
        const TempFile c(square_case(side));
        refused("modes --case " + c.path + " --fill '" + std::string(side) + " m'", 2,
                "outside the accepted range");
    }
    const TempFile tiny(square_case("1e-150"));
    refused("modes --case " + tiny.path + " --fill '5e-151 m'", 2, "below the accepted range");
    // A 1e308 tank with a fill of 0.5 m was "at or below the tank bottom".
    const TempFile huge(square_case("1e308"));
    const auto r =
        refused("modes --case " + huge.path + " --fill '0.5 m'", 2, "outside the accepted range");
    EXPECT_EQ(r.err.find("bottom"), std::string::npos) << r.err;
}

// A fill a hair above a flat bottom: refused from the estimate, with sizes in %g (the estimate
// overflowed a cast to -9223372036854775808, the size printed as 0.000000 m).
// A 1e-4 m layer got past the guard and ran for minutes to "not converged".
TEST(HostileInputs, ThinLayersAreRefusedWithReadableNumbers) {
    const auto r = refused("modes --case cases/cylinder-flat.toml --fill '1e-6 m'", 3,
                           "unknowns (element size 5e-07 m");
    EXPECT_EQ(r.err.find("0.000000"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("-9223372036854775808"), std::string::npos) << r.err;
    refused("modes --case cases/cylinder-flat.toml --fill '1e-4 m'", 3, "limit 1e+06 unknowns");
}

// --orders 1000 returned a kappa 1.85 times too large with a residual of 2e-16.
TEST(HostileInputs, OrdersTheMeshCannotResolveAreRefusedWithTheLimit) {
    for (const std::string& command :
         {std::string("modes --case cases/cylinder-flat.toml --fill '1 m'"),
          std::string("sweep --case cases/cylinder-flat.toml --fills '1 m'")}) {
        const auto r =
            refused(command + " --orders 1000", 2, "the highest order this mesh resolves");
        EXPECT_NE(r.err.find("a/m of the wall"), std::string::npos) << r.err;
    }
}

// Unequal z and r arrays "needed at least two rows".
TEST(HostileInputs, UnequalTableArraysSayTheyDoNotPairUp) {
    const TempFile c("name = \"x\"\nlength_unit = \"m\"\n[[segment]]\ntype = \"table\"\nz = [0, 1, "
                     "2]\nr = [1, 1]\n");
    refused("modes --case " + c.path + " --fill '0.5 m'", 2, "'z' has 3 values and 'r' has 2");
}
