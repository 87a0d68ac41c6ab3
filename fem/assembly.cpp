#include "fem/assembly.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <mutex>
#include <numeric>
#include <stdexcept>

#include "fem/lagrange_triangle.hpp"
#include "fem/parallel.hpp"
#include "fem/quadrature.hpp"

namespace slosh::fem {

namespace {

// Points of the collapsed rule: polynomial integrands need n = order + 2 (degree 2n - 2 >= the
// degree 2 order + 1 of r-weighted products); the rational m^2 Psi v / r term needs more near
// the axis, where 1/r varies on the element's own scale. Within one diameter of the axis it gets
// 10 points a direction: the first five kappa of m = 1, 2 are then those of a 16-point rule on
// every element to 2e-14 (InverseRadiusRule test; so were they with 10 points within four
// diameters, which cost a third more points on a coarse LWT mesh, and with 10 points on the
// elements touching the axis only; p + 2 beyond one diameter is off by 7e-11).
constexpr int axis_points = 10;
constexpr double near_axis_diameters = 1.0;

// A quadrature rule with the shape functions of an element order evaluated at its points: the
// same for every element, so computed once, and only for the rules and orders a run uses (all
// 48 rules for all six orders cost a tenth of a small solve's process time).
class TabulatedRule {
  public:
    explicit TabulatedRule(TriangleRule r) : m_rule(std::move(r)) {}
    const TriangleRule& rule() const { return m_rule; }
    /// The shape functions of order p at every point (thread-safe first call; an allocation
    /// failure leaves the table unset, to be made by the next call).
    const std::vector<ShapeValues>& shapes(int p) const {
        const auto k = static_cast<std::size_t>(p);
        std::call_once(m_once[k], [&] {
            std::vector<ShapeValues> values;
            values.reserve(m_rule.bary.size());
            for (const auto& b : m_rule.bary)
                values.push_back(lagrange(p).shape(b));
            m_shape[k] = std::move(values);
        });
        return m_shape[k];
    }

  private:
    TriangleRule m_rule;
    mutable std::once_flag m_once[max_order + 1];
    mutable std::vector<ShapeValues> m_shape[max_order + 1]; // by element order (0 unused)
};

constexpr int max_rule_points = 16;

const TabulatedRule& cached_rule(int n, int apex) {
    constexpr int max_points = max_rule_points;
    static const std::vector<std::unique_ptr<TabulatedRule>> cache = [] {
        std::vector<std::unique_ptr<TabulatedRule>> c;
        for (int k = 1; k <= max_points; ++k)
            for (int a = 0; a < 3; ++a)
                c.push_back(std::make_unique<TabulatedRule>(collapsed_gauss(k, a)));
        return c;
    }();
    if (n < 1 || n > max_points)
        throw std::invalid_argument("quadrature: unsupported number of points");
    return *cache[static_cast<std::size_t>((n - 1) * 3 + apex)];
}

} // namespace

namespace {

// The rule element e is integrated with for order m (chosen by m != 0 only) and the shape
// functions of its geometry: those of its order where it is curved, the linear ones otherwise.
struct ElementRule {
    const TabulatedRule* tab;
    const std::vector<ShapeValues>* geometry;
};

ElementRule rule_of(const FunctionSpace& V, std::size_t e, int m, int forced_points = 0) {
    const auto en = V.element(e);
    const auto& X = V.nodes();
    const int p = V.order();
    const bool curved = V.curved(e);
    int apex = 0;
    double rmin = X[en[0]][0];
    for (int k = 1; k < 3; ++k)
        if (X[en[k]][0] < rmin)
            rmin = X[en[k]][0], apex = k;
    double diam = 0;
    for (int k = 0; k < 3; ++k)
        diam = std::max(diam, std::hypot(X[en[k]][0] - X[en[(k + 1) % 3]][0],
                                         X[en[k]][1] - X[en[(k + 1) % 3]][1]));
    int n = p + 2 + (curved ? 2 : 0);
    if (m != 0)
        n = rmin < near_axis_diameters * diam ? std::max(axis_points, p + 6) : p + 4;
    if (forced_points > 0)
        n = forced_points;
    const TabulatedRule& tab = cached_rule(n, apex);
    return {&tab, &tab.shapes(curved ? p : 1)};
}

// The position and the Jacobian of the element's map at one point of its rule.
struct PointGeometry {
    double r = 0, z = 0, j11 = 0, j12 = 0, j21 = 0, j22 = 0, det = 0;
};

PointGeometry geometry_at(const FunctionSpace& V, std::size_t e, const ShapeValues& g) {
    const auto en = V.element(e);
    const auto& X = V.nodes();
    PointGeometry pg;
    for (int a = 0; a < g.n; ++a) {
        const auto& x = X[en[a]];
        pg.r += g.N[a] * x[0];
        pg.z += g.N[a] * x[1];
        pg.j11 += g.dxi[a] * x[0];
        pg.j12 += g.deta[a] * x[0];
        pg.j21 += g.dxi[a] * x[1];
        pg.j22 += g.deta[a] * x[1];
    }
    pg.det = pg.j11 * pg.j22 - pg.j12 * pg.j21;
    if (!(pg.det > 0.0))
        throw std::runtime_error("element " + std::to_string(e) + " is inverted");
    return pg;
}

} // namespace

std::vector<ElementPoint> element_points(const FunctionSpace& V, std::size_t e, int m,
                                         PointData data) {
    std::vector<ElementPoint> out;
    element_points(V, e, m, out, data);
    return out;
}

namespace {

void points_of_rule(const FunctionSpace& V, std::size_t e, const ElementRule& er,
                    std::vector<ElementPoint>& out, PointData data) {
    const TriangleRule& rule = er.tab->rule();
    const int p = V.order();
    const std::vector<ShapeValues>& shape = er.tab->shapes(p);
    const int nn = node_count(p);
    out.resize(rule.w.size());
    for (std::size_t q = 0; q < rule.w.size(); ++q) {
        const PointGeometry pg = geometry_at(V, e, (*er.geometry)[q]);
        ElementPoint& ep = out[q];
        ep.r = pg.r;
        ep.z = pg.z;
        ep.weight = rule.w[q] * pg.det;
        ep.n = nn;
        if (data == PointData::geometry)
            continue;
        const ShapeValues& s = shape[q];
        for (int a = 0; a < nn; ++a)
            ep.N[a] = s.N[a];
        if (data == PointData::values)
            continue;
        for (int a = 0; a < nn; ++a) {
            // grad N = J^{-T} (dN/dxi, dN/deta)
            ep.dNr[a] = (pg.j22 * s.dxi[a] - pg.j21 * s.deta[a]) / pg.det;
            ep.dNz[a] = (-pg.j12 * s.dxi[a] + pg.j11 * s.deta[a]) / pg.det;
        }
    }
}

} // namespace

void element_points(const FunctionSpace& V, std::size_t e, int m, std::vector<ElementPoint>& out,
                    PointData data) {
    points_of_rule(V, e, rule_of(V, e, m), out, data);
}

namespace {

// The two element integrals every order's stiffness is made of (upper triangles, a <= b, row by
// row, into Ke):
//   gradient:       G_ab = int r grad N_a . grad N_b dr dz
//   inverse radius: R_ab = int N_a N_b / r dr dz,        K_m = G + m^2 R.
// G is a polynomial of degree 2 order - 1 on straight elements (r times two gradients), which
// order + 1 points a direction integrate exactly (degree 2n - 2); curved ones get the rule of m = 0
// (mass-like integrands, two points more where curved). Only the rational R needs the rule that
// resolves 1/r near the axis, and it needs no gradients.
void element_gradient(const FunctionSpace& V, std::size_t e, std::vector<ElementPoint>& points,
                      double* Ke) {
    const int nn = V.nodes_per_element();
    std::fill(Ke, Ke + nn * (nn + 1) / 2, 0.0);
    const int exact_points = V.order() + 1;
    points_of_rule(V, e, rule_of(V, e, 0, V.curved(e) ? 0 : exact_points), points,
                   PointData::gradients);
    for (const auto& ep : points) {
        const double wr = ep.weight * ep.r;
        int k = 0;
        for (int a = 0; a < nn; ++a)
            for (int b = a; b < nn; ++b, ++k)
                Ke[k] += wr * (ep.dNr[a] * ep.dNr[b] + ep.dNz[a] * ep.dNz[b]);
    }
}

void element_inverse_radius(const FunctionSpace& V, std::size_t e, int forced_points, double* Ke) {
    // The values read from the rule's table, not copied into an ElementPoint per point: a term
    // of one product per pair, where the copy would be a good part of the work.
    const int nn = V.nodes_per_element();
    std::fill(Ke, Ke + nn * (nn + 1) / 2, 0.0);
    const ElementRule er = rule_of(V, e, 1, forced_points);
    const TriangleRule& rule = er.tab->rule();
    const std::vector<ShapeValues>& shape = er.tab->shapes(V.order());
    for (std::size_t q = 0; q < rule.w.size(); ++q) {
        const PointGeometry pg = geometry_at(V, e, (*er.geometry)[q]);
        const double w = (rule.w[q] * pg.det) / pg.r;
        const double* N = shape[q].N.data();
        int k = 0;
        for (int a = 0; a < nn; ++a) {
            const double wa = w * N[a];
            for (int b = a; b < nn; ++b, ++k)
                Ke[k] += wa * N[b];
        }
    }
}

// Adds element e's matrices (upper triangles Ke[t]) into K[t], t < terms, whose patterns are the
// space's coupling: each entry's position is searched once for all of them.
void scatter(const FunctionSpace& V, std::size_t e, const double* const* Ke, std::size_t terms,
             std::vector<SparseMatrix>& K) {
    const int nn = V.nodes_per_element();
    const auto en = V.element(e);
    const int* outer = K.front().outerIndexPtr();
    const int* inner = K.front().innerIndexPtr();
    int upper_row[max_nodes]; // offset of row a of the upper triangle
    for (int a = 0, o = 0; a < nn; o += nn - a, ++a)
        upper_row[a] = o - a;
    // The element's nodes in ascending global index: each column's rows are sorted, so one
    // forward walk down the column finds them all (a binary search per entry took twice as long).
    int by_index[max_nodes];
    std::iota(by_index, by_index + nn, 0);
    std::sort(by_index, by_index + nn, [&](int x, int y) { return en[x] < en[y]; });
    for (int b = 0; b < nn; ++b) {
        const int* row = inner + outer[en[b]];
        for (int i = 0; i < nn; ++i) {
            const int a = by_index[i];
            while (*row < en[a]) // every node of the element is in the column (the coupling)
                ++row;
            const auto at = row - inner;
            const int k = a <= b ? upper_row[a] + b : upper_row[b] + a;
            for (std::size_t t = 0; t < terms; ++t)
                K[t].valuePtr()[at] += Ke[t][k];
        }
    }
}

// A thread pays when it gets at least this many P2 elements' work: about 0.1 ms to start and
// join against 10-20 us per P2 element (measured with `slosh bench`). An element's cost grows
// like the square of its node count (its matrix entries times its rule's points, both about
// linear in it): a P5 element is about twelve P2 ones, so 332 of them (ten cylinder modes at
// 1e-7) had one thread for 15 ms of assembly.
constexpr std::size_t min_elements_per_thread = 200;

std::size_t elements_per_thread(int nodes) {
    constexpr std::size_t p2_nodes = 6;
    const auto n = static_cast<std::size_t>(nodes);
    return std::max<std::size_t>(1, min_elements_per_thread * p2_nodes * p2_nodes / (n * n));
}

SparseMatrix empty_stiffness(const FunctionSpace& V) {
    const DofCoupling& c = V.coupling();
    SparseMatrix K(V.size(), V.size());
    K.resizeNonZeros(static_cast<Eigen::Index>(c.rows.size()));
    std::copy(c.start.begin(), c.start.end(), K.outerIndexPtr());
    std::copy(c.rows.begin(), c.rows.end(), K.innerIndexPtr());
    std::fill(K.valuePtr(), K.valuePtr() + c.rows.size(), 0.0);
    return K;
}

// The element integrals of `terms` (G, R or both; R at `r_points` a direction where that is
// positive) over the space: upper triangles scattered into the space's coupling pattern.
enum class Term { gradient, inverse_radius };

std::vector<SparseMatrix> assemble(const FunctionSpace& V, int threads,
                                   const std::vector<Term>& what, int r_points = 0) {
    const std::size_t terms = what.size();
    constexpr std::size_t max_terms = 2; // the element matrices below are held in pairs
    if (terms == 0 || terms > max_terms)
        throw std::logic_error("assemble: one or two terms");
    std::vector<SparseMatrix> K(terms, empty_stiffness(V));
    const int nn = V.nodes_per_element();
    const std::size_t upper = static_cast<std::size_t>(nn * (nn + 1) / 2),
                      count = V.element_count();
    auto element = [&](std::size_t e, std::vector<ElementPoint>& points, double* const* Ke) {
        for (std::size_t t = 0; t < terms; ++t)
            if (what[t] == Term::gradient)
                element_gradient(V, e, points, Ke[t]);
            else
                element_inverse_radius(V, e, r_points, Ke[t]);
    };
    const std::size_t parts = std::clamp<std::size_t>(
        count / elements_per_thread(nn), 1, static_cast<std::size_t>(std::max(threads, 1)));
    if (parts == 1) {
        std::vector<ElementPoint> points;
        std::vector<double> local(terms * upper);
        double* const Ke[] = {local.data(), local.data() + (terms - 1) * upper};
        for (std::size_t e = 0; e < count; ++e) {
            element(e, points, Ke);
            scatter(V, e, Ke, terms, K);
        }
        return K;
    }
    // Element matrices in parallel over contiguous ranges, then summed in element order: the
    // same additions in the same order as the one-thread loop.
    std::vector<double> local(terms * count * upper);
    auto at = [&](std::size_t t, std::size_t e) { return local.data() + (t * count + e) * upper; };
    parallel_for(parts, static_cast<int>(parts), [&](std::size_t part) {
        std::vector<ElementPoint> points;
        for (std::size_t e = part * count / parts; e < (part + 1) * count / parts; ++e) {
            double* const Ke[] = {at(0, e), at(terms - 1, e)};
            element(e, points, Ke);
        }
    });
    for (std::size_t e = 0; e < count; ++e) {
        const double* const Ke[] = {at(0, e), at(terms - 1, e)};
        scatter(V, e, Ke, terms, K);
    }
    return K;
}

} // namespace

std::vector<SparseMatrix> stiffness(const FunctionSpace& V, const std::vector<int>& orders,
                                    int threads) {
    bool rotational = false;
    for (int m : orders) {
        if (m < 0)
            throw std::invalid_argument("azimuthal order m must be >= 0");
        rotational |= m != 0;
    }
    const std::vector<SparseMatrix> GR =
        rotational ? assemble(V, threads, {Term::gradient, Term::inverse_radius})
                   : assemble(V, threads, {Term::gradient});
    const SparseMatrix& G = GR.front();
    // G and R share the coupling pattern: K_m = G + m^2 R entry by entry.
    std::vector<SparseMatrix> out(orders.size(), G);
    for (std::size_t i = 0; i < orders.size(); ++i) {
        if (orders[i] == 0)
            continue;
        const double m2 = static_cast<double>(orders[i]) * orders[i];
        double* k = out[i].valuePtr();
        const double* r = GR.back().valuePtr();
        for (Eigen::Index j = 0; j < G.nonZeros(); ++j)
            k[j] += m2 * r[j];
    }
    return out;
}

SparseMatrix inverse_radius_mass(const FunctionSpace& V, int points) {
    if (points < 0 || points > max_rule_points)
        throw std::invalid_argument("inverse_radius_mass: points a direction must be 0 (the "
                                    "stiffness's rule) or 1.." +
                                    std::to_string(max_rule_points));
    return std::move(assemble(V, 1, {Term::inverse_radius}, points).front());
}

SparseMatrix stiffness(const FunctionSpace& V, int m, int threads) {
    return std::move(stiffness(V, std::vector<int>{m}, threads).front());
}

SparseMatrix boundary_mass(const FunctionSpace& V, mesh::BoundaryTag tag) {
    // Along an edge, parameter s in [0, 1]; the edge geometry is the element's trace (curved
    // wall edges along their isoparametric image). Straight edges: degree 2p + 1 integrands.
    const int p = V.order();
    const LineRule g = gauss_legendre(p + 4);
    const int nn = p + 1;
    std::vector<Eigen::Triplet<double>> trip;
    for (const auto& edge : V.boundary()) {
        if (edge.tag != tag)
            continue;
        double Me[max_order + 1][max_order + 1] = {};
        for (std::size_t q = 0; q < g.x.size(); ++q) {
            const EdgePoint pt = V.edge_point(edge, g.x[q]);
            const double w = g.w[q] * std::hypot(pt.dr, pt.dz) * pt.r;
            for (int a = 0; a < nn; ++a)
                for (int b = 0; b < nn; ++b)
                    Me[a][b] += w * pt.N[a] * pt.N[b];
        }
        for (int a = 0; a < nn; ++a)
            for (int b = 0; b < nn; ++b)
                trip.emplace_back(edge.dofs[a], edge.dofs[b], Me[a][b]);
    }
    SparseMatrix M(V.size(), V.size());
    M.setFromTriplets(trip.begin(), trip.end());
    return M;
}

SparseMatrix restrict_to(const SparseMatrix& A, const std::vector<int>& index, int n) {
    // Kept indices in their old order map columns to columns and keep each column's rows sorted.
    bool ordered = static_cast<Eigen::Index>(index.size()) == A.rows() && A.rows() == A.cols();
    int last = -1;
    for (std::size_t i = 0; i < index.size() && ordered; ++i)
        if (index[i] >= 0)
            ordered = index[i] == last + 1, last = index[i];
    if (ordered && last + 1 == n && A.isCompressed()) {
        SparseMatrix R(n, n);
        Eigen::Index kept = 0;
        for (int k = 0; k < A.outerSize(); ++k)
            if (index[k] >= 0)
                for (SparseMatrix::InnerIterator it(A, k); it; ++it)
                    kept += index[it.row()] >= 0;
        R.resizeNonZeros(kept);
        int* outer = R.outerIndexPtr();
        int* inner = R.innerIndexPtr();
        double* values = R.valuePtr();
        int nz = 0;
        outer[0] = 0;
        for (int k = 0; k < A.outerSize(); ++k) {
            if (index[k] < 0)
                continue;
            for (SparseMatrix::InnerIterator it(A, k); it; ++it)
                if (index[it.row()] >= 0)
                    inner[nz] = index[it.row()], values[nz++] = it.value();
            outer[index[k] + 1] = nz;
        }
        return R;
    }
    std::vector<Eigen::Triplet<double>> t;
    for (int k = 0; k < A.outerSize(); ++k)
        for (SparseMatrix::InnerIterator it(A, k); it; ++it) {
            const int i = index[it.row()], j = index[it.col()];
            if (i >= 0 && j >= 0)
                t.emplace_back(i, j, it.value());
        }
    SparseMatrix R(n, n);
    R.setFromTriplets(t.begin(), t.end());
    return R;
}

SparseMatrix surface_mass(const FunctionSpace& V) {
    return boundary_mass(V, mesh::BoundaryTag::free_surface);
}

} // namespace slosh::fem
