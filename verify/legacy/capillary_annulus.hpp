#pragma once
// Capillary-gravity modes of a flat-bottom annular cylinder (a tank with a central column:
// inner radius b, outer a, depth h) under its flat meniscus (contact angle 90 degrees at both
// walls), independent of the finite elements: the free contact lines in closed form over the
// roots of the Bessel cross product, the lines pinned at both walls from the series in those
// free modes with two multipliers (docs/theory.md, "Annular free surfaces").
namespace slosh::verify {

struct CapillaryAnnulus {
    double inner_radius = 0.5, outer_radius = 1, depth = 1; // m, 0 < b < a
    double density = 1000;                                  // kg/m^3
    double axial_acceleration = 0;                          // m/s^2, >= 0
    double surface_tension = 0;                             // N/m, >= 0
};

/// The n-th positive root k (1/m, n >= 1) of J_m'(k b) Y_m'(k a) - J_m'(k a) Y_m'(k b) = 0: the
/// wavenumbers of u(r) = J_m(k r) Y_m'(k b) - Y_m(k r) J_m'(k b), whose slope vanishes at both
/// walls (for m = 0 the constant, k = 0, is not counted). Found by a scan at 1/64 of the
/// asymptotic spacing pi / (a - b) and bisection to the last bit; computed once per (m, n, b, a).
double annulus_wavenumber(int m, int n, double inner_radius, double outer_radius);

/// The radial shape u(r) above at wavenumber k.
double annulus_mode(int m, double k, double inner_radius, double r);

/// Free contact lines: omega^2 = (a_x k + sigma k^3 / rho) tanh(k h), k = annulus_wavenumber
/// (rad^2/s^2).
double annulus_free_omega2(const CapillaryAnnulus& c, int m, int n);

/// Both lines pinned (eta = 0 at r = b and r = a), sigma > 0: expanding eta in the free modes u_j
/// (on which the surface energy and the kinetic form are diagonal: (sigma k_j^2 + rho a_x) N_j and
/// N_j coth(k_j h) / k_j, N_j = int_b^a u_j^2 r dr) with a multiplier for each constraint,
/// lambda = rho omega^2 makes the 2x2 matrix
///     G_pq(lambda) = sum_j u_j(p) u_j(q) / (N_j D_j),
///     D_j = sigma k_j^2 + rho a_x - lambda coth(k_j h) / k_j,
/// p, q in {b, a}, singular. G increases with lambda between the free values, and the number of
/// pinned values below lambda is the number of free ones less the number of negative eigenvalues
/// of G(lambda) (the Weinstein-Aronszajn count): the n-th pinned value is bisected on that count
/// between the n-th and (n+2)-th free ones. `terms` free modes are summed (the first by the
/// scan, the rest by the secant method from the spacing), the diagonal's rest by its integral.
/// Throws std::invalid_argument for sigma <= 0.
double annulus_pinned_omega2(const CapillaryAnnulus& c, int m, int n, int terms = 20000);

} // namespace slosh::verify
