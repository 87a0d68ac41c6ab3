#include "fem/assembly.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <mutex>
#include <stdexcept>

#include "fem/lagrange_triangle.hpp"
#include "fem/parallel.hpp"
#include "fem/quadrature.hpp"

namespace slosh::fem {

namespace {

// Points of the collapsed rule: polynomial integrands need n = order + 2 (degree 2n - 2 >= the
// degree 2 order + 1 of r-weighted products); the rational m^2 Psi v / r term needs more near
// the axis, where 1/r varies on the element's own scale.
constexpr int axis_points = 10;
constexpr double near_axis_diameters = 4.0;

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

const TabulatedRule& cached_rule(int n, int apex) {
    constexpr int max_points = 16;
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

std::vector<ElementPoint> element_points(const FunctionSpace& V, std::size_t e, int m) {
    std::vector<ElementPoint> out;
    element_points(V, e, m, out);
    return out;
}

void element_points(const FunctionSpace& V, std::size_t e, int m, std::vector<ElementPoint>& out) {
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
    const TabulatedRule& tab = cached_rule(n, apex);
    const TriangleRule& rule = tab.rule();
    const std::vector<ShapeValues>& shape = tab.shapes(p);
    const std::vector<ShapeValues>& geometry = tab.shapes(curved ? p : 1);
    const int nn = node_count(p);
    out.resize(rule.w.size());
    for (std::size_t q = 0; q < rule.w.size(); ++q) {
        const ShapeValues& s = shape[q];
        const ShapeValues& g = geometry[q];
        double r = 0, z = 0, j11 = 0, j12 = 0, j21 = 0, j22 = 0;
        for (int a = 0; a < g.n; ++a) {
            const auto& x = X[en[a]];
            r += g.N[a] * x[0];
            z += g.N[a] * x[1];
            j11 += g.dxi[a] * x[0];
            j12 += g.deta[a] * x[0];
            j21 += g.dxi[a] * x[1];
            j22 += g.deta[a] * x[1];
        }
        const double det = j11 * j22 - j12 * j21;
        if (!(det > 0.0))
            throw std::runtime_error("element " + std::to_string(e) + " is inverted");
        ElementPoint& ep = out[q];
        ep.r = r;
        ep.z = z;
        ep.weight = rule.w[q] * det;
        ep.n = nn;
        for (int a = 0; a < nn; ++a) {
            ep.N[a] = s.N[a];
            // grad N = J^{-T} (dN/dxi, dN/deta)
            ep.dNr[a] = (j22 * s.dxi[a] - j21 * s.deta[a]) / det;
            ep.dNz[a] = (-j12 * s.dxi[a] + j11 * s.deta[a]) / det;
        }
    }
}

namespace {

// Upper triangles (a <= b, row by row) of the element stiffness of element e for each order of
// `ms` into Ke[i]. The orders share one quadrature rule (element_points chooses it by m != 0 only),
// so the points and the gradient term are computed once for all of them; each matrix entry is
// the sum, in the same order, of the same terms as an assembly of that order alone.
void element_stiffness(const FunctionSpace& V, std::size_t e, const std::vector<int>& ms,
                       std::vector<ElementPoint>& points, double* const* Ke) {
    const int nn = V.nodes_per_element();
    const int upper = nn * (nn + 1) / 2;
    const std::size_t k_count = ms.size();
    for (std::size_t i = 0; i < k_count; ++i)
        std::fill(Ke[i], Ke[i] + upper, 0.0);
    element_points(V, e, ms.front(), points);
    double wm[max_stiffness_orders];
    for (const auto& ep : points) {
        const double wr = ep.weight * ep.r;
        for (std::size_t i = 0; i < k_count; ++i) {
            const double m2 = static_cast<double>(ms[i]) * ms[i];
            wm[i] = m2 == 0.0 ? 0.0 : ep.weight * m2 / ep.r;
        }
        int k = 0;
        for (int a = 0; a < nn; ++a)
            for (int b = a; b < nn; ++b, ++k) {
                const double gradient = wr * (ep.dNr[a] * ep.dNr[b] + ep.dNz[a] * ep.dNz[b]);
                for (std::size_t i = 0; i < k_count; ++i)
                    Ke[i][k] += gradient + wm[i] * ep.N[a] * ep.N[b];
            }
    }
}

// Adds element e's matrix (upper triangle Ke) into K, whose pattern is the space's coupling.
void scatter(const FunctionSpace& V, std::size_t e, const double* Ke, SparseMatrix& K) {
    const int nn = V.nodes_per_element();
    const auto en = V.element(e);
    const int* outer = K.outerIndexPtr();
    const int* inner = K.innerIndexPtr();
    double* values = K.valuePtr();
    int upper_row[max_nodes]; // offset of row a of the upper triangle
    for (int a = 0, o = 0; a < nn; o += nn - a, ++a)
        upper_row[a] = o - a;
    for (int b = 0; b < nn; ++b) {
        const int* col = inner + outer[en[b]];
        const int* end = inner + outer[en[b] + 1];
        for (int a = 0; a < nn; ++a) {
            const int* at = std::lower_bound(col, end, en[a]);
            values[at - inner] += a <= b ? Ke[upper_row[a] + b] : Ke[upper_row[b] + a];
        }
    }
}

// Below this many elements a second thread costs more to start than it saves (measured with
// `slosh bench`: about 0.1 ms to start and join against 10-20 us per P2-P4 element).
constexpr std::size_t min_elements_per_thread = 200;

SparseMatrix empty_stiffness(const FunctionSpace& V) {
    const DofCoupling& c = V.coupling();
    SparseMatrix K(V.size(), V.size());
    K.resizeNonZeros(static_cast<Eigen::Index>(c.rows.size()));
    std::copy(c.start.begin(), c.start.end(), K.outerIndexPtr());
    std::copy(c.rows.begin(), c.rows.end(), K.innerIndexPtr());
    std::fill(K.valuePtr(), K.valuePtr() + c.rows.size(), 0.0);
    return K;
}

// The stiffness of each order of `ms` (orders of one quadrature rule: all zero or all non-zero).
std::vector<SparseMatrix> stiffness_of_one_rule(const FunctionSpace& V, const std::vector<int>& ms,
                                                int threads) {
    std::vector<SparseMatrix> K(ms.size(), empty_stiffness(V));
    const int nn = V.nodes_per_element();
    const std::size_t upper = static_cast<std::size_t>(nn * (nn + 1) / 2),
                      count = V.element_count();
    const std::size_t parts = std::clamp<std::size_t>(
        count / min_elements_per_thread, 1, static_cast<std::size_t>(std::max(threads, 1)));
    if (parts == 1) {
        std::vector<ElementPoint> points;
        std::vector<double> local(ms.size() * upper);
        std::vector<double*> Ke(ms.size());
        for (std::size_t i = 0; i < ms.size(); ++i)
            Ke[i] = local.data() + i * upper;
        for (std::size_t e = 0; e < count; ++e) {
            element_stiffness(V, e, ms, points, Ke.data());
            for (std::size_t i = 0; i < ms.size(); ++i)
                scatter(V, e, Ke[i], K[i]);
        }
        return K;
    }
    // Element matrices in parallel over contiguous ranges, then summed in element order: the
    // same additions in the same order as the one-thread loop.
    std::vector<double> local(ms.size() * count * upper);
    parallel_for(parts, static_cast<int>(parts), [&](std::size_t part) {
        std::vector<ElementPoint> points;
        std::vector<double*> Ke(ms.size());
        for (std::size_t e = part * count / parts; e < (part + 1) * count / parts; ++e) {
            for (std::size_t i = 0; i < ms.size(); ++i)
                Ke[i] = local.data() + (i * count + e) * upper;
            element_stiffness(V, e, ms, points, Ke.data());
        }
    });
    for (std::size_t i = 0; i < ms.size(); ++i)
        for (std::size_t e = 0; e < count; ++e)
            scatter(V, e, local.data() + (i * count + e) * upper, K[i]);
    return K;
}

} // namespace

std::vector<SparseMatrix> stiffness(const FunctionSpace& V, const std::vector<int>& orders,
                                    int threads) {
    // Each distinct order once, grouped by quadrature rule: m = 0, and m != 0.
    std::vector<int> axial, rotational;
    for (int m : orders) {
        if (m < 0)
            throw std::invalid_argument("azimuthal order m must be >= 0");
        std::vector<int>& group = m == 0 ? axial : rotational;
        if (std::find(group.begin(), group.end(), m) == group.end())
            group.push_back(m);
    }
    std::vector<SparseMatrix> out(orders.size());
    for (const std::vector<int>* group : {&axial, &rotational})
        for (std::size_t first = 0; first < group->size(); first += max_stiffness_orders) {
            const auto begin = group->begin() + static_cast<std::ptrdiff_t>(first);
            const std::vector<int> ms(
                begin, begin + static_cast<std::ptrdiff_t>(
                                   std::min(group->size() - first, max_stiffness_orders)));
            const std::vector<SparseMatrix> K = stiffness_of_one_rule(V, ms, threads);
            for (std::size_t j = 0; j < orders.size(); ++j) // back to the caller's positions
                if (const auto at = std::find(ms.begin(), ms.end(), orders[j]); at != ms.end())
                    out[j] = K[static_cast<std::size_t>(at - ms.begin())];
        }
    return out;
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
