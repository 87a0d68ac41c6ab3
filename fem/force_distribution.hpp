#pragma once
// Lateral force distribution over propellant layers (the Lockheed report's eqs. 3.9-3.14): the
// lateral wall force of an m = 1 mode on the liquid below a height z. Its volume form,
// pi int_{z' < z} (Psi_r + Psi/r) r dr dz (the report's I_kj), equals by the divergence theorem
// the wall integral pi int_{W, z' < z} r Psi n_r ds = pi int r Psi dz (the horizontal cuts and
// the free surface have n_r = 0), which is what is evaluated here.
#include <Eigen/Core>
#include <functional>
#include <vector>

#include "fem/function_space.hpp"

namespace slosh::fem {

/// An integrand along a wall edge at parameter t (it carries r, the normal and the field).
using WallIntegrand = std::function<double(const SurfaceEdge& edge, double t, const EdgePoint& p)>;

/// Cumulative wall integrals int_{W, z' <= heights[k]} f dt on the isoparametric wall edges.
std::vector<double> wall_integral_below(const FunctionSpace& V, const WallIntegrand& f,
                                        const std::vector<double>& heights);

/// Cumulative wall force coefficients pi int_{W, z' <= heights[k]} r Psi dz, divided by the
/// mode's free-surface moment X = pi int_F r^2 Psi dr (unit 1/m). `psi` evaluates the mode.
std::vector<double> lateral_force_below(const FunctionSpace& V, const std::function<double(double, double)>& psi,
                                        const std::vector<double>& heights);

/// The same for a nodal vector on V.
std::vector<double> lateral_force_below(const FunctionSpace& V, const Eigen::VectorXd& psi,
                                        const std::vector<double>& heights);

} // namespace slosh::fem
