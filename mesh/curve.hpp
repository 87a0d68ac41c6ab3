#pragma once
// Parametric meridian curves (r(t), z(t)), t in [0, 1], from which tank walls are built.
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "mesh/monotone_cubic.hpp"

namespace slosh::mesh {

inline constexpr double pi = std::numbers::pi;
inline constexpr double two_pi = 2.0 * std::numbers::pi;

struct Point {
    double r = 0.0;
    double z = 0.0;
};

inline Point operator+(Point a, Point b) { return {a.r + b.r, a.z + b.z}; }
inline Point operator-(Point a, Point b) { return {a.r - b.r, a.z - b.z}; }
inline Point operator*(double s, Point a) { return {s * a.r, s * a.z}; }
double norm(Point a);
double distance(Point a, Point b);

/// A smooth piece of meridian, parametrised on [0, 1].
class Curve {
public:
    virtual ~Curve() = default;
    virtual Point point(double t) const = 0;
    /// d point / dt.
    virtual Point derivative(double t) const = 0;
    /// Parameters in [0, 1] where z(t) = h, ascending (tangencies included).
    virtual std::vector<double> level_crossings(double h) const = 0;
    /// Short name for messages ("line", "arc", "ellipse", "table").
    virtual std::string kind() const = 0;
    /// Number of pieces a polyline needs to follow the curve for validation.
    virtual int sampling_hint() const { return 64; }
    /// Parameters in (0, 1), ascending, where the curve is less smooth than elsewhere (the rows of
    /// a table, where the interpolant is only C1): the mesher puts a vertex on each.
    virtual std::vector<double> breakpoints() const { return {}; }

    Point start() const { return point(0.0); }
    Point end() const { return point(1.0); }
    double length() const;
};

using CurvePtr = std::shared_ptr<const Curve>;

class LineSegment final : public Curve {
public:
    LineSegment(Point a, Point b) : m_a(a), m_b(b) {}
    Point point(double t) const override { return m_a + t * (m_b - m_a); }
    Point derivative(double) const override { return m_b - m_a; }
    std::vector<double> level_crossings(double h) const override;
    std::string kind() const override { return "line"; }
    int sampling_hint() const override { return 1; }

private:
    Point m_a, m_b;
};

/// Elliptical arc (r, z) = c + (a cos th, b sin th), th from th0 to th1; a circle when a = b.
class EllipticalArc final : public Curve {
public:
    EllipticalArc(Point centre, double semi_r, double semi_z, double theta0, double theta1);
    Point point(double t) const override;
    Point derivative(double t) const override;
    std::vector<double> level_crossings(double h) const override;
    std::string kind() const override { return m_a == m_b ? "arc" : "ellipse"; }

    /// The arc of the ellipse from `from` to `to`, counter-clockwise in the (r, z) plane
    /// when `ccw`; throws std::invalid_argument when either point is off the ellipse.
    static std::shared_ptr<EllipticalArc> through(Point centre, double semi_r, double semi_z,
                                                  Point from, Point to, bool ccw);

private:
    Point m_c;
    double m_a, m_b, m_th0, m_th1;
};

/// r(z) from tabulated points (z strictly monotone), shape-preserving cubic in between.
class TabulatedCurve final : public Curve {
public:
    /// z strictly increasing or strictly decreasing; throws std::invalid_argument otherwise.
    TabulatedCurve(std::vector<double> z, std::vector<double> r);
    Point point(double t) const override;
    Point derivative(double t) const override;
    std::vector<double> level_crossings(double h) const override;
    std::string kind() const override { return "table"; }
    int sampling_hint() const override { return 8 * static_cast<int>(m_rows); }
    std::vector<double> breakpoints() const override { return m_row_t; }

  private:
    double z_of(double t) const { return m_z0 + t * (m_z1 - m_z0); }
    MonotoneCubic m_r_of_z;
    double m_z0, m_z1;
    std::size_t m_rows;
    std::vector<double> m_row_t; // the interior rows' parameters
};

/// The same curve traversed backwards.
class ReversedCurve final : public Curve {
public:
    explicit ReversedCurve(CurvePtr c) : m_c(std::move(c)) {}
    Point point(double t) const override { return m_c->point(1.0 - t); }
    Point derivative(double t) const override { return -1.0 * m_c->derivative(1.0 - t); }
    std::vector<double> level_crossings(double h) const override;
    std::string kind() const override { return m_c->kind(); }
    int sampling_hint() const override { return m_c->sampling_hint(); }
    std::vector<double> breakpoints() const override;

  private:
    CurvePtr m_c;
};

/// The part t in [t0, t1] of a curve, reparametrised on [0, 1].
class SubCurve final : public Curve {
public:
    SubCurve(CurvePtr c, double t0, double t1) : m_c(std::move(c)), m_t0(t0), m_t1(t1) {}
    Point point(double s) const override { return m_c->point(m_t0 + s * (m_t1 - m_t0)); }
    Point derivative(double s) const override {
        return (m_t1 - m_t0) * m_c->derivative(m_t0 + s * (m_t1 - m_t0));
    }
    std::vector<double> level_crossings(double h) const override;
    std::string kind() const override { return m_c->kind(); }
    int sampling_hint() const override { return m_c->sampling_hint(); }
    std::vector<double> breakpoints() const override;

  private:
    CurvePtr m_c;
    double m_t0, m_t1;
};

} // namespace slosh::mesh
