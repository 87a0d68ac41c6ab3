#pragma once
// Fill sweeps: at each fill level, remesh, solve every requested m, build the m = 1 mechanical
// analog, and estimate the discretisation error of every quantity from a second, coarser mesh.
#include <functional>
#include <string>
#include <vector>

#include "fem/analog.hpp"
#include "fem/slosh_problem.hpp"
#include "verify/legacy/bessel_series.hpp"
#include "verify/cases/tank_case.hpp"

namespace slosh::verify {

struct SweepSettings {
    fem::ProblemSettings problem;       // orders (m = 1 is always solved), modes, mesh, element
    /// The error estimate's second mesh is coarser by this factor in every size.
    double coarsening = 1.5;
    int jobs = 1;
    bool progress = false;
    /// Also run the Bessel-series Ritz method on each fine mesh.
    bool bessel_series = false;
};

/// A value and its estimated discretisation error (same unit).
struct Estimate {
    double value = 0, error = 0;
};

struct FillResult {
    double fill_height = 0, volume = 0, surface_radius = 0, liquid_mass = 0;
    std::vector<fem::Mode> modes;       // every m, fine mesh
    std::vector<Estimate> kappa;        // per mode, same order
    fem::MechanicalAnalog analog;       // fine mesh
    // Error estimates of the analog (same layout as analog.modes).
    std::vector<Estimate> slosh_mass, slosh_depth;
    Estimate fixed_mass, fixed_height, impulsive_mass, fixed_inertia;
    int unknowns = 0;
    std::vector<BesselSeriesMode> bessel; // when requested
};

/// Richardson estimate of the error of `fine`, from `coarse` on a mesh `ratio` times coarser,
/// for a quantity converging at `order`, with the two-grid safety factor 3 of Roache's grid
/// convergence index: 3 |fine - coarse| / (ratio^order - 1).
double richardson_error(double fine, double coarse, double ratio, double order);

/// A named output column of a sweep (the unit is in the name).
struct SweepColumn {
    std::string name;
    std::function<double(const FillResult&)> value;
};

/// The columns of `slosh sweep` for this case (imperial units for cases in in or ft).
std::vector<SweepColumn> sweep_columns(const TankCase& tank, const SweepSettings& s, const std::vector<int>& orders);

/// The sweep as CSV or JSON text.
std::string format_sweep(const TankCase& tank, const SweepSettings& s, const std::vector<int>& orders,
                         const std::vector<FillResult>& results, const std::string& format,
                         const std::vector<SweepColumn>& columns);

/// Runs the sweep; results in the order of `fills`. Throws on the first failing fill, naming it.
std::vector<FillResult> run_sweep(const TankCase& tank, const std::vector<double>& fills, const SweepSettings& s);

} // namespace slosh::verify

namespace slosh::verify {

/// The frequency factor lambda = sqrt(kappa a) of mode (m, n) of a fill and its error estimate
/// (from the same mode's kappa error: d lambda = (a / 4 kappa)^(1/2) d kappa); NaN when the
/// sweep did not solve that mode.
Estimate lambda_of(const FillResult& r, int m, int n);

} // namespace slosh::verify
