#pragma once
// Capillary-gravity modes of a flat-bottom cylinder with a flat meniscus (contact angle 90
// degrees), independent of the finite elements: the free contact line in closed form, the pinned
// one from the Bessel series with the contact-line constraint (docs/theory.md, "Low gravity").
namespace slosh::verify {

struct CapillaryCylinder {
    double radius = 1, depth = 1;  // m
    double density = 1000;         // kg/m^3
    double axial_acceleration = 0; // m/s^2, >= 0
    double surface_tension = 0;    // N/m, >= 0
};

/// Free contact line: omega^2 = (a_x k + sigma k^3 / rho) tanh(k h), k = j'_{m,n} / R (rad^2/s^2).
double free_edge_omega2(const CapillaryCylinder& c, int m, int n);

/// Pinned contact line (eta = 0 at r = R), sigma > 0: the n-th root lambda = rho omega^2 of
///     F(lambda) = sum_j c_j / (sigma k_j^2 + rho a_x - lambda coth(k_j h) / k_j) = 0,
///     c_j = J_m(k_j R)^2 / int_0^R J_m(k_j r)^2 r dr = 2 / (R^2 (1 - m^2 / (k_j R)^2)),
/// over the free-edge Bessel modes k_j = j'_{m,j} / R, the stationarity of the surface energy
/// against the kinetic energy with a multiplier for the constraint sum_j a_j J_m(k_j R) = 0.
/// F increases from -inf to +inf between consecutive free-edge values, so the n-th root lies
/// between the n-th and (n+1)-th free ones; it is bracketed there and bisected. The series
/// converges like 1/j^2: summed to `terms` exactly (roots refined by Newton), the rest by its
/// integral. Throws std::invalid_argument for sigma <= 0.
double pinned_edge_omega2(const CapillaryCylinder& c, int m, int n, int terms = 100000);

} // namespace slosh::verify
