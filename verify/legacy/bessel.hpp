#pragma once
// Bessel-function roots for the exact flat-bottom cylinder (physics.md section 2).
namespace slosh::verify {

/// n-th positive root (n >= 1) of J_m'(x) = 0; for m = 0 the roots of J_1 (x = 0 excluded).
double bessel_derivative_root(int m, int n);

/// Exact kappa_mn of a flat-bottom cylinder of radius R filled to depth h (1/length).
double cylinder_kappa(int m, int n, double radius, double depth);

} // namespace slosh::verify
