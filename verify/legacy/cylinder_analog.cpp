#include "verify/legacy/cylinder_analog.hpp"

#include <cmath>
#include <numbers>

#include "verify/legacy/bessel.hpp"

namespace slosh::verify {

namespace {
constexpr double pi = std::numbers::pi;

// e_1n: exact roots up to n = 100, McMahon's expansion beyond (Abramowitz and Stegun 9.5.13,
// error below 1e-12 there).
double root(int n) {
    constexpr int exact_roots = 100;
    if (n <= exact_roots)
        return bessel_derivative_root(1, n); // kept by bessel_derivative_root
    const double b = (n - 0.25) * pi, mu = 4.0, b8 = 8 * b;
    return b - (mu + 3) / b8 - 4 * (7 * mu * mu + 82 * mu - 9) / (3 * b8 * b8 * b8);
}

constexpr int series_terms = 20000;
} // namespace

double cylinder_slosh_mass_fraction(int n, double R, double h) {
    const double e = root(n);
    return 2 * std::tanh(e * h / R) / (e * (e * e - 1) * h / R);
}

double cylinder_slosh_depth(int n, double R, double h) {
    const double e = root(n);
    return 2 * R / e * std::tanh(e * h / (2 * R));
}

CylinderImpulsive cylinder_impulsive(double R, double h) {
    // Lateral: the slosh masses summed over all modes.
    double sum_m = 0, sum_mz = 0;
    for (int n = 1; n <= series_terms; ++n) {
        const double f = cylinder_slosh_mass_fraction(n, R, h);
        sum_m += f;
        sum_mz += f * (h - cylinder_slosh_depth(n, R, h));
    }
    CylinderImpulsive c{};
    c.mass_fraction = 1 - sum_m;
    const double zg = h / 2;
    c.height = (zg - sum_mz) / c.mass_fraction;

    // Pitch about z_r = z_G: Omega = r (z - z_r) + sum_n J1(k_n r) F_n(z), where r = sum c_n J1(k_n
    // r) (Dini series, J1'(k_n R) = 0), F_n'' = k_n^2 F_n, F_n'(0) = -2 c_n (bottom: dOmega/dn =
    // r), F_n(h) = -(h - z_r) c_n (Omega = 0 on F). F_n = A e^{-kz} + C e^{-k(h-z)} keeps it
    // finite. I_imp = rho pi [ int_wall Omega (z - z_r) R dz + int_bottom Omega r^2 dr ].
    const double zr = zg;
    double wall = R * R * (std::pow(h - zr, 3) + std::pow(zr, 3)) / 3; // R^2 int (z - z_r)^2 dz
    double bottom = -zr * std::pow(R, 4) / 4;                          // int (-r z_r) r^2 dr
    for (int n = 1; n <= series_terms; ++n) {
        const double k = root(n) / R, kR = root(n);
        // J_2 by the recurrence J_2 = 2 J_1 / x - J_0 (Abramowitz and Stegun 9.1.27), stable
        // upwards for x above the order (kR > 1.8 here).
        const double J0 = bessel_j0(kR), J1 = bessel_j1(kR), J2 = 2 * J1 / kR - J0;
        const double norm = 0.5 * R * R * (1 - 1 / (kR * kR)) * J1 * J1; // int r J1^2 dr
        const double r2J1 = R * R * J2 / k;                              // int r^2 J1 dr
        const double cn = r2J1 / norm;
        const double E = std::exp(-k * h);
        const double C = (-(h - zr) * cn - 2 * cn * E / k) / (1 + E * E);
        const double A = 2 * cn / k + C * E;
        const double I1 = -(h - zr) * E / k - zr / k + (1 - E) / (k * k); // int (z - z_r) e^{-kz}
        const double I2 =
            (h - zr) / k + zr * E / k - (1 - E) / (k * k); // int (z - z_r) e^{-k(h-z)}
        wall += R * J1 * (A * I1 + C * I2);
        bottom += (A + C * E) * r2J1;
    }
    const double M_over_rho = pi * R * R * h;
    c.pitch_inertia = pi * (wall + bottom) / std::pow(R, 5);
    const double arm = c.height - zg;
    c.fixed_inertia = c.pitch_inertia - c.mass_fraction * M_over_rho * arm * arm / std::pow(R, 5);
    return c;
}

double cylinder_rigid_lid_pitch_inertia(double R, double h) {
    // About z_G = h/2: Omega = r (z - h/2) + sum_n J1(k_n r) F_n(z) with the Dini series
    // r = sum c_n J1(k_n r). The bottom asks dOmega/dz = -r, the rigid lid (no flux through F,
    // the coupling note's chi) dOmega/dz = 0: F_n'(0) = -2 c_n, F_n'(h) = -c_n, so with
    // sigma = z - h/2, F_n = c_n cosh(k sigma) / (2k sinh(kh/2)) - 3 c_n sinh(k sigma) / (2k cosh(kh/2)).
    // I / (rho pi) = int g Omega r ds over the side (g = z - h/2) and the bottom (g = r).
    double total = R * R * h * h * h / 12 - h * std::pow(R, 4) / 8;
    for (int n = 1; n <= series_terms; ++n) {
        const double kR = root(n), k = kR / R;
        const double J1 = std::cyl_bessel_j(1.0, kR), J2 = std::cyl_bessel_j(2.0, kR);
        const double norm = 0.5 * R * R * (1 - 1 / (kR * kR)) * J1 * J1; // int r J1^2 dr
        const double r2J1 = R * R * J2 / k;                               // int r^2 J1 dr
        const double cn = r2J1 / norm;
        const double t = std::tanh(k * h / 2);
        const double side = -(3 * cn / (k * k)) * (h / 2 - t / k); // int sigma F_n dz
        const double bottom = cn / (2 * k) * (1 / t + 3 * t);      // F_n(0)
        total += R * J1 * side + bottom * r2J1;
    }
    return pi * total / std::pow(R, 5);
}

} // namespace slosh::verify
