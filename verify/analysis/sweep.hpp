#pragma once
// Fill sweeps: at each fill level, remesh, solve every requested m, build the m = 1 mechanical
// analog, and estimate the discretisation error of every quantity from element orders p - 1, p
// and p + 1 on the same mesh (refining the mesh, when a tolerance is asked for, until it is met).
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "fem/analog.hpp"
#include "fem/slosh_problem.hpp"
#include "verify/analysis/capillary_analysis.hpp"
#include "verify/analysis/error_estimate.hpp"
#include "verify/analysis/mode_damping.hpp"
#include "verify/cases/tank_case.hpp"
#include "verify/legacy/bessel_series.hpp"

namespace slosh::verify {

/// The most worker threads a sweep starts (-j): far above any core count slosh runs on, low
/// enough that the thread stacks fit in a few GiB of address space.
inline constexpr int max_jobs = 256;

/// Threads when -j is not given: one per core, at most max_jobs.
int default_jobs();

/// The system refused a resource (a worker thread); the message says which and what to do.
class ResourceError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

struct SweepSettings {
    fem::ProblemSettings problem; // orders (m = 1 is always solved), modes, mesh, element
    /// A tolerance run's meshes are each finer by this factor in every size than the last.
    double coarsening = 1.5;
    /// Relative accuracy asked for (0: none, the preset is used as it is). Every lambda and the
    /// first m = 1 slosh mass and depth (with a surface tension also every capillary-gravity
    /// omega and the first capillary m = 1 slosh mass and depth) are refined until their
    /// estimates are below it.
    double tolerance = 0;
    /// Cost limit of a tolerance run: no mesh with more unknowns than this is solved.
    int max_unknowns = 2000000;
    int jobs = 1; // 1..max_jobs
    /// A progress line on standard error (verify/output/progress_line.hpp): give it only when
    /// standard error is a terminal and -q is not given.
    bool progress = false;
    /// Also run the Bessel-series Ritz method on each fine mesh.
    bool bessel_series = false;
};

/// A value and its estimated discretisation error (same unit).
struct Estimate {
    double value = 0, error = 0;
    double observed_order = 0; // three meshes: order in h (NaN where not defined)
    EstimateRule rule = EstimateRule::round_off;
    double observed_ratio = 0; // element-order hierarchy: error contraction p -> p + 1 (or NaN)
    double floor = 0;          // the round-off floor under the estimate (same unit)
};

struct FillResult {
    double fill_height = 0, volume = 0, surface_radius = 0, liquid_mass = 0;
    double axial_acceleration = 0; // m/s^2, the one the analog's springs use
    std::vector<fem::Mode> modes;  // every m, fine mesh
    std::vector<Estimate> kappa;   // per mode, same order
    fem::MechanicalAnalog analog;  // fine mesh
    // Error estimates of the analog (same layout as analog.modes).
    std::vector<Estimate> slosh_mass, slosh_depth;
    Estimate fixed_mass, fixed_height, impulsive_mass, fixed_inertia;
    int unknowns = 0;          // of the reported solution
    int estimate_unknowns = 0; // of all solutions its error estimate solved
    double mesh_scale = 1;     // of the reported (finest) mesh, relative to the settings' sizes
    int element_order = 0;
    /// With a tolerance: the requested values whose estimate did not reach it (name and
    /// relative estimate reached), empty when all did.
    std::vector<std::string> short_of;
    std::vector<BesselSeriesMode> bessel; // when requested
    /// Per mode (same order as modes), fine mesh, when the case has a viscosity or baffles
    /// (baffles in the amplitude-free form); `damping_ratio` with its error estimate.
    std::vector<ModeDamping> damping;
    std::vector<Estimate> damping_ratio;
    /// With a surface tension: the capillary-gravity modes of the fine mesh (every order, as
    /// capillary_analysis lists them), and per row the estimates of omega (rad/s) and, for m = 1,
    /// of the slosh mass (kg) and its depth below the surface (m; both 0 for other orders).
    std::vector<CapillaryModeRow> capillary;
    std::vector<Estimate> capillary_omega, capillary_mass, capillary_depth;
    /// With a surface tension and m = 1 rows: the capillary analog's fixed mass (kg) and its
    /// height (m, the tank's z; CapillaryAnalysis::fixed_mass), with their estimates.
    Estimate capillary_fixed_mass, capillary_fixed_height;
};

/// The element order of a `--tol` run that names none: P4, the order whose error estimates the
/// coverage study of docs/verification.md ("Error estimates") measured against true errors on
/// every verification tank. P5 solves are cheaper per digit on smooth tanks but their estimates
/// (from P4 and P6) have no such study yet.
inline constexpr int tolerance_element_order = 4;

/// Asks `s` for relative accuracy `relative` (the command-line option `--tol`): P4 elements
/// (tolerance_element_order) unless `element_order` (non-zero) says otherwise. Throws InputError
/// outside (0, 0.01].
void request_tolerance(SweepSettings& s, double relative, int element_order);

/// One line per fill whose requested values did not all reach the tolerance (empty when all
/// did): the fill in the case's unit, the cost limit, and each value with what it reached.
std::string tolerance_shortfall(const TankCase& tank, const SweepSettings& s,
                                const std::vector<FillResult>& results);

/// `slosh modes --tol` at one fill: the discretisation the sweep's estimator finds for
/// `relative` (request_tolerance's rules; the analog's values included), or the one it stopped
/// at, its cost limit reached.
struct ToleranceDiscretisation {
    fem::ProblemSettings problem; // to solve and print the fill with
    /// The largest relative error estimate of a frequency factor lambda (half kappa's).
    double largest_lambda_estimate = 0;
    /// tolerance_shortfall's line for the fill; empty when the tolerance was reached.
    std::string shortfall;
    bool reached() const { return shortfall.empty(); }
};
ToleranceDiscretisation discretisation_for_tolerance(const TankCase& tank, double fill,
                                                     const fem::ProblemSettings& settings,
                                                     double relative, int element_order);

/// Runs the sweep; results in the order of `fills`. Throws on the first failing fill, naming it,
/// and ResourceError (after the started workers finished) when a worker thread cannot be created.
std::vector<FillResult> run_sweep(const TankCase& tank, const std::vector<double>& fills,
                                  const SweepSettings& s);

/// `slosh sweep --accel`: the sweep at each axial acceleration (m/s^2) in turn, the rows in that
/// order; a mesh or numerical failure names the case.
std::vector<FillResult> run_sweep_at(const TankCase& tank, const std::vector<double>& fills,
                                     const SweepSettings& s,
                                     const std::vector<double>& accelerations);

} // namespace slosh::verify

namespace slosh::verify {

/// The frequency factor lambda = sqrt(kappa a) of mode (m, n) of a fill and its error estimate
/// (from the same mode's kappa error: d lambda = (a / 4 kappa)^(1/2) d kappa); NaN when the
/// sweep did not solve that mode.
Estimate lambda_of(const FillResult& r, int m, int n);

} // namespace slosh::verify
