#include "verify/analysis/capillary_analysis.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <numbers>
#include <optional>

#include "mesh/meniscus_region.hpp"
#include "mesh/mesher.hpp"
#include "verify/analysis/meniscus_geometry.hpp"
#include "verify/cases/surface_tension.hpp"
#include "verify/cases/units.hpp"

namespace slosh::verify {

namespace {

double angle_between(mesh::Point a, mesh::Point b) {
    return std::atan2(std::abs(a.r * b.z - a.z * b.r), a.r * b.r + a.z * b.z);
}

// Signed curvature of a curve (counter-clockwise orientation) at its end t = 1 or start t = 0,
// from one-sided second-order differences of its derivative, step 1e-5 of the parameter: a
// truncation error of order 1e-10 relative and a rounding error of order 1e-16 / 1e-5 (measured
// on a sphere's arc: within 1e-8 of 1 / R, test CapillaryAnalysis.ContactPointsOfTheFlatSurface).
double curvature_at(const mesh::Curve& c, double t) {
    constexpr double dt = 1e-5;
    const double s = t > 0.5 ? -1.0 : 1.0; // step into the curve
    const mesh::Point d0 = c.derivative(t), d1 = c.derivative(t + s * dt),
                      d2 = c.derivative(t + 2 * s * dt);
    const mesh::Point dd = (s / (2 * dt)) * (-3.0 * d0 + 4.0 * d1 - 1.0 * d2);
    const double speed = std::hypot(d0.r, d0.z);
    return (d0.r * dd.z - d0.z * dd.r) / (speed * speed * speed);
}

std::string degrees(double rad) {
    char b[32];
    std::snprintf(b, sizeof b, "%.6g deg", rad * 180.0 / std::numbers::pi);
    return b;
}

std::string metres(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.6g m", v);
    return b;
}

// The flat meniscus z = h as a static shape (psi = k1 = k2 = 0), the points equally spaced
// over each free-surface interval (from the axis or, on an annulus, from the inner line, to the
// outer one; s is the radius), for the outputs that print or write the shape. Its contact is the
// outermost line's.
mesh::Meniscus flat_shape(const ContactPoint& c,
                          const std::vector<std::pair<double, double>>& intervals, double h,
                          double volume) {
    const int points = mesh::MeniscusInput{}.points;
    mesh::Meniscus m;
    m.status = mesh::MeniscusStatus::converged;
    m.apex_height = m.flat_height = h;
    m.volume = volume;
    m.contact.p = {c.r, c.z};
    m.contact.s = c.r;
    m.contact.contact_angle = c.angle;
    m.contact.wall_angle = c.angle; // the wall turns from the surface (psi = 0) by the angle
    m.contact.wall_curvature = c.wall_curvature;
    for (const auto& [r0, r1] : intervals)
        for (int k = 0; k < points; ++k) {
            const double s = r0 + (r1 - r0) * k / (points - 1);
            m.points.push_back({s, s, h, 0, 0, 0});
        }
    return m;
}

std::vector<int> distinct_orders(const std::vector<int>& orders) {
    std::vector<int> out;
    for (int m : orders)
        if (std::find(out.begin(), out.end(), m) == out.end())
            out.push_back(m);
    return out;
}

} // namespace

std::vector<ContactPoint> contact_points(const mesh::LiquidRegion& region) {
    std::vector<ContactPoint> out;
    for (const auto& loop : region.loops) {
        const std::size_t n = loop.size();
        for (std::size_t i = 0; i < n; ++i) {
            if (loop[i].tag != mesh::BoundaryTag::free_surface)
                continue;
            const mesh::Curve& surface = *loop[i].curve;
            const auto& before = loop[(i + n - 1) % n];
            const auto& after = loop[(i + 1) % n];
            if (before.tag == mesh::BoundaryTag::wall) { // the wall rises to the surface's start
                const mesh::Point p = surface.start();
                out.push_back(
                    {p.r, p.z,
                     angle_between(surface.derivative(0.0), -1.0 * before.curve->derivative(1.0)),
                     curvature_at(*before.curve, 1.0)});
            }
            if (after.tag == mesh::BoundaryTag::wall) { // the wall leaves the surface's end
                const mesh::Point p = surface.end();
                out.push_back(
                    {p.r, p.z,
                     angle_between(-1.0 * surface.derivative(1.0), after.curve->derivative(0.0)),
                     curvature_at(*after.curve, 0.0)});
            }
        }
    }
    return out;
}

bool flat_is_equilibrium(const std::vector<ContactPoint>& contact, double contact_angle) {
    return std::all_of(contact.begin(), contact.end(), [&](const ContactPoint& p) {
        return std::abs(p.angle - contact_angle) <= flat_meniscus_angle_tolerance;
    });
}

mesh::Meniscus static_meniscus(const TankCase& tank, const fem::SloshProblem& problem,
                               double axial_acceleration) {
    const double a = problem.region().surface_radius();
    mesh::MeniscusInput in;
    in.volume = problem.region_integrals().volume;
    in.reference_length = a;
    in.bond_number = bond_number(tank.density, axial_acceleration, a, tank.surface_tension);
    in.contact_angle = tank.contact_angle;
    mesh::Meniscus m;
    try {
        m = mesh::solve_meniscus(problem.tank(), in);
    } catch (const mesh::ContourError& e) {
        throw InputError(tank.path + ": the static meniscus at fill " + metres(problem.fill()) +
                         ": " + e.what());
    }
    if (!m.converged())
        throw InputError(tank.path + ": liquid.contact_angle " + degrees(tank.contact_angle) +
                         " at fill " + metres(problem.fill()) + ": " + m.message);
    return m;
}

CapillaryAnalysis capillary_analysis(const TankCase& tank, fem::SloshProblem& problem,
                                     double axial_acceleration) {
    if (!(tank.surface_tension > 0))
        throw std::logic_error("capillary_analysis: the case has no surface tension");
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<ContactPoint> contact = contact_points(problem.region());
    if (contact.empty())
        throw std::logic_error("capillary_analysis: the free surface meets no wall");
    // The outermost line first: the one the single-line outputs name.
    std::stable_sort(contact.begin(), contact.end(),
                     [](const ContactPoint& p, const ContactPoint& q) { return p.r > q.r; });
    const ContactPoint& c = contact.front();
    fem::CapillaryLiquid liquid{tank.density, axial_acceleration, tank.surface_tension,
                                tank.contact_line == "pinned" ? fem::ContactLine::pinned
                                                              : fem::ContactLine::free};
    CapillaryAnalysis out;
    out.bond_number = bond_number(tank.density, axial_acceleration,
                                  problem.region().surface_radius(), tank.surface_tension);
    out.contact_line = tank.contact_line;

    // The space the modes live on: the problem's own under the flat meniscus, else a mesh of the
    // liquid under the curved one with the problem's settings (kept here through the solves).
    const bool flat = flat_is_equilibrium(contact, tank.contact_angle);
    if (!flat && contact.size() > 1) {
        std::string angles;
        for (const auto& p : contact)
            angles += (angles.empty() ? "" : ", ") + degrees(p.angle) + " at r = " + metres(p.r);
        const std::string where = "the free surface meets the wall at " +
                                  std::to_string(contact.size()) +
                                  " points (an annular surface) and the flat surface's angles "
                                  "there are " +
                                  angles;
        throw InputError(tank.path + ": liquid.contact_angle " + degrees(tank.contact_angle) +
                         " at fill " + metres(problem.fill()) + ": " + where +
                         ": the curved annular meniscus (a Young-Laplace boundary-value problem "
                         "between two walls) is not built");
    }
    fem::SurfaceGeometry geometry; // flat: psi = k1 = k2 = 0
    mesh::TriMesh curved_mesh;
    std::unique_ptr<fem::FunctionSpace> curved_space;
    const fem::FunctionSpace* V = &problem.space();
    if (flat) {
        geometry.contact_angle = tank.contact_angle;
        geometry.wall_curvature = c.wall_curvature;
        if (contact.size() > 1) // an annulus: each line its own wall curvature
            for (const auto& p : contact)
                geometry.contacts.push_back({p.r, p.z, tank.contact_angle, p.wall_curvature});
        out.contacts = contact;
        out.shape = flat_shape(c, problem.region().free_surface, problem.fill(),
                               problem.region_integrals().volume);
        out.triangles = problem.triangulation().triangles.size();
        out.liquid = problem.region_integrals();
    } else {
        out.meniscus = "curved";
        out.shape = static_meniscus(tank, problem, axial_acceleration);
        const mesh::LiquidRegion region = mesh::meniscus_region(problem.tank(), out.shape);
        out.liquid = region.integrals();
        try {
            curved_mesh = mesh::triangulate(region, problem.settings().mesh);
        } catch (const mesh::MeshError& e) {
            throw mesh::MeshError(std::string("the liquid under the static meniscus: ") + e.what());
        }
        curved_space =
            std::make_unique<fem::FunctionSpace>(curved_mesh, problem.settings().element_order);
        V = curved_space.get();
        geometry = surface_geometry(out.shape);
        out.contacts = {{out.shape.contact.p.r, out.shape.contact.p.z, geometry.contact_angle,
                         geometry.wall_curvature}};
        out.triangles = curved_mesh.triangles.size();
        if (out.shape.at_corner) {
            // The wall's edge holds the line for every angle between its two sides' (Gibbs's
            // condition), so a small motion leaves it there: pinned, whatever the case says.
            liquid.contact_line = fem::ContactLine::pinned;
            out.contact_line = "pinned";
            out.held_at_corner = true;
        }
    }
    out.unknowns = V->size();
    out.contact_angle = geometry.contact_angle;
    out.wall_curvature = geometry.wall_curvature;
    // At zero gravity with a free line on a spherical wall the static liquid may turn about the
    // sphere's centre: an exact zero-frequency m = 1 mode, solved apart (docs/theory.md). An
    // annular surface would need every wall spherical about one centre, concentric spheres,
    // whose section meets the axis twice: no tank contour describes it.
    const std::optional<double> centre = axial_acceleration == 0 &&
                                                 liquid.contact_line == fem::ContactLine::free &&
                                                 contact.size() == 1
                                             ? rotation_centre(out.shape.contact)
                                             : std::nullopt;

    for (int m : distinct_orders(problem.settings().orders)) {
        fem::SparseMatrix K_curved;
        if (!flat)
            K_curved = fem::stiffness(*V, m, problem.settings().threads);
        const fem::SparseMatrix& K = flat ? problem.stiffness_of(m) : K_curved;
        std::vector<Eigen::VectorXd> neutral;
        const double zc = centre.value_or(0.0);
        if (m == 1 && centre)
            neutral.push_back(rotation_displacement(*V, geometry, zc));
        const auto r =
            fem::capillary_modes(*V, K, m, liquid, geometry, problem.settings().modes, neutral);
        if (r.status != fem::EigenStatus::converged)
            throw fem::NumericalError("capillary-gravity modes, m=" + std::to_string(m) + ": " +
                                      fem::to_string(r.status) + ": " + r.message);
        for (double w2 : r.neutral_omega2)
            out.neutral.push_back({m,
                                   "the rigid rotation of the liquid about the wall's centre (r = "
                                   "0, z = " +
                                       metres(zc) + ")",
                                   w2});
        std::vector<double> kappa;
        for (const auto& md : problem.modes())
            if (md.m == m)
                kappa.push_back(md.kappa);
        for (const auto& md : r.modes) {
            CapillaryModeRow row;
            row.m = m;
            row.n = md.n;
            row.omega = std::sqrt(md.omega2);
            const auto k = static_cast<std::size_t>(md.n - 1);
            row.omega_flat = k < kappa.size() ? std::sqrt(axial_acceleration * kappa[k]) : 0.0;
            row.residual = md.residual;
            if (m == 1) {
                row.slosh_mass = fem::capillary_slosh_mass(*V, md, tank.density);
                row.spring = row.slosh_mass * md.omega2;
                row.slosh_height = fem::capillary_slosh_mass_height(*V, md);
                row.slosh_depth = out.shape.flat_height - row.slosh_height;
                row.has_pendulum = axial_acceleration > 0;
                if (row.has_pendulum) {
                    row.pendulum_length = axial_acceleration / md.omega2;
                    row.hinge_depth = row.slosh_depth - row.pendulum_length;
                }
            }
            for (double v : {row.omega, row.omega_flat, row.slosh_mass, row.spring,
                             row.pendulum_length, row.slosh_height, row.hinge_depth})
                if (!std::isfinite(v))
                    throw fem::NumericalError("capillary-gravity mode m=" + std::to_string(m) +
                                              " n=" + std::to_string(md.n) + " is not finite");
            out.modes.push_back(row);
        }
    }
    // The rest of the liquid's mass and its height, so that the analog keeps the liquid's mass
    // and centre of mass (physics.md section 3's definitions with the capillary masses).
    double sum_m = 0, sum_mz = 0;
    for (const auto& r : out.modes)
        if (r.m == 1)
            sum_m += r.slosh_mass, sum_mz += r.slosh_mass * r.slosh_height;
    if (sum_m > 0) {
        const double M = tank.density * out.liquid.volume;
        out.fixed_mass = M - sum_m;
        out.fixed_height = (M * out.liquid.centroid_z - sum_mz) / out.fixed_mass;
        out.has_fixed_mass = std::isfinite(out.fixed_height) && out.fixed_mass > 0;
    }
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return out;
}

} // namespace slosh::verify
