#include "fem/deflection_shape.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <stdexcept>

namespace slosh::fem {

namespace {

// Cubic Hermite basis on [0, 1] (values and derivatives with respect to s).
struct Hermite {
    double h00, h10, h01, h11, d00, d10, d01, d11;
    explicit Hermite(double s) {
        const double s2 = s * s, s3 = s2 * s;
        h00 = 1 - 3 * s2 + 2 * s3, h10 = s - 2 * s2 + s3, h01 = 3 * s2 - 2 * s3, h11 = s3 - s2;
        d00 = -6 * s + 6 * s2, d10 = 1 - 4 * s + 3 * s2, d01 = 6 * s - 6 * s2, d11 = 3 * s2 - 2 * s;
    }
};

} // namespace

DeflectionShape rigid_translation(const std::string& name) {
    return {
        name, ShapeKind::translation, false, [](double) { return 1.0; }, [](double) { return 0.0; },
        0.0};
}

DeflectionShape rigid_rotation(double z_ref, const std::string& name) {
    return {name,
            ShapeKind::rotation,
            true,
            [z_ref](double z) { return z - z_ref; },
            [](double) { return 1.0; },
            1.0};
}

DeflectionShape beam_end(bool upper, double z_lower, double L, const std::string& name) {
    if (!(L > 0))
        throw std::invalid_argument("beam length must be positive");
    const double sign = upper ? 1.0 : -1.0;
    auto W = [=](double z) {
        const double s = (z - z_lower) / L;
        return upper ? s : 1 - s;
    };
    return {name,
            upper ? ShapeKind::beam_upper : ShapeKind::beam_lower,
            false,
            W,
            [=](double) { return sign / L; },
            sign / L};
}

std::vector<DeflectionShape> hermite_element(double z1, double z2, const std::string& prefix) {
    const double L = z2 - z1;
    if (!(L > 0))
        throw std::invalid_argument("beam element: z2 must be above z1");
    auto make = [&](int k, bool angular, const std::string& name) {
        auto W = [=](double z) {
            const Hermite H((z - z1) / L);
            const double v[4] = {H.h00, L * H.h10, H.h01, L * H.h11};
            return v[k];
        };
        auto T = [=](double z) {
            const Hermite H((z - z1) / L);
            const double d[4] = {H.d00 / L, H.d10, H.d01 / L, H.d11};
            return d[k];
        };
        // The chord of the element rotates by (w2 - w1)/L.
        const double chord[4] = {-1 / L, 0, 1 / L, 0};
        return DeflectionShape{name, ShapeKind::hermite, angular, W, T, chord[k]};
    };
    return {make(0, false, prefix + "w1"), make(1, true, prefix + "theta1"),
            make(2, false, prefix + "w2"), make(3, true, prefix + "theta2")};
}

DeflectionShape tabulated_shape(const std::string& name, std::vector<double> z,
                                std::vector<double> Y, std::vector<double> dY) {
    const std::size_t n = z.size();
    if (n < 2 || Y.size() != n || (!dY.empty() && dY.size() != n))
        throw std::invalid_argument("tabulated shape '" + name +
                                    "': needs at least two rows of z and Y (and dY)");
    for (std::size_t i = 1; i < n; ++i)
        if (!(z[i] > z[i - 1]))
            throw std::invalid_argument("tabulated shape '" + name + "': z must increase");
    if (dY.empty()) {
        // Three-point slopes (second order on uneven rows), one-sided at the ends.
        dY.resize(n);
        for (std::size_t i = 0; i < n; ++i) {
            const std::size_t a = i == 0 ? 0 : i - 1, b = i + 1 == n ? n - 1 : i + 1;
            if (n == 2 || i == 0 || i + 1 == n) {
                dY[i] = (Y[b] - Y[a]) / (z[b] - z[a]);
                continue;
            }
            const double h0 = z[i] - z[a], h1 = z[b] - z[i];
            dY[i] = (-h1 / (h0 * (h0 + h1))) * Y[a] + ((h1 - h0) / (h0 * h1)) * Y[i] +
                    (h0 / (h1 * (h0 + h1))) * Y[b];
        }
    }
    auto data = std::make_shared<const std::array<std::vector<double>, 3>>(
        std::array<std::vector<double>, 3>{std::move(z), std::move(Y), std::move(dY)});
    auto locate = [data](double x, double& s, double& L) {
        const auto& zz = (*data)[0];
        std::size_t i =
            static_cast<std::size_t>(std::upper_bound(zz.begin(), zz.end(), x) - zz.begin());
        i = std::clamp<std::size_t>(i, 1, zz.size() - 1) - 1;
        L = zz[i + 1] - zz[i];
        s = (x - zz[i]) / L;
        return i;
    };
    auto W = [data, locate](double x) {
        double s, L;
        const std::size_t i = locate(x, s, L);
        const Hermite H(s);
        const auto& y = (*data)[1];
        const auto& d = (*data)[2];
        return H.h00 * y[i] + L * H.h10 * d[i] + H.h01 * y[i + 1] + L * H.h11 * d[i + 1];
    };
    auto T = [data, locate](double x) {
        double s, L;
        const std::size_t i = locate(x, s, L);
        const Hermite H(s);
        const auto& y = (*data)[1];
        const auto& d = (*data)[2];
        return (H.d00 * y[i] + H.d01 * y[i + 1]) / L + H.d10 * d[i] + H.d11 * d[i + 1];
    };
    // Eq. 3.2 of the report carries Y_j laterally only: its layers do not rotate with Y_j'.
    return {name, ShapeKind::tabulated, false, W, T, 0.0};
}

} // namespace slosh::fem
