#pragma once
// Bessel functions of order 0 and 1 and the Bessel-function roots for the exact flat-bottom
// cylinder (physics.md section 2).
namespace slosh::verify {

/// J_0(x) and J_1(x) (Boost.Math's rational approximations for double, a few ulp; libstdc++'s
/// generic std::cyl_bessel_j is several times slower and is used by the tests as the reference).
double bessel_j0(double x);
double bessel_j1(double x);

/// J_1 and its derivative J_1'(x) = J_0(x) - J_1(x)/x (J_1'(0) = 1/2) from one evaluation of
/// J_0 and J_1 (Abramowitz and Stegun 9.1.27): no J_2 needed.
struct BesselJ1 {
    double value, derivative;
};
BesselJ1 bessel_j1_with_derivative(double x);

/// n-th positive root (n >= 1) of J_m'(x) = 0; for m = 0 the roots of J_1 (x = 0 excluded).
/// Computed once per (m, n) and kept (thread-safe).
double bessel_derivative_root(int m, int n);

/// Exact kappa_mn of a flat-bottom cylinder of radius R filled to depth h (1/length).
double cylinder_kappa(int m, int n, double radius, double depth);

} // namespace slosh::verify
