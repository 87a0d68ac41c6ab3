#include "fem/assembly.hpp"

#include <algorithm>
#include <cmath>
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

// The number of collapsed-Gauss points per direction of each part of the stiffness. The axial
// part Psi v / r is rational: near the axis, where 1/r varies on the element's own scale, it needs
// many more points. The gradient part r grad Psi . grad v is a polynomial of degree 2p - 1 on a
// straight element: n = p + 2 is exact (degree 2n - 2 >= 2p + 1, the r-weighted products). On a
// curved (isoparametric) element it is rational too: it takes the axial part's rule (at least
// p + 4; near the axis its r also varies on the element's scale).
int axial_points(int p, double rmin, double diam) {
    return rmin < near_axis_diameters * diam ? std::max(axis_points, p + 6) : p + 4;
}
int gradient_points(int p, bool curved, double rmin, double diam) {
    return curved ? axial_points(p, rmin, diam) : p + 2;
}

// A quadrature rule with the shape functions of every order evaluated at its points: the same
// for every element, so computed once.
struct TabulatedRule {
    TriangleRule rule;
    std::vector<ShapeValues> shape[max_order + 1]; // by element order (index 0 unused)
    // N_a N_b (a <= b, row by row) at every point, point by point: the axial part's integrand.
    std::vector<double> products[max_order + 1];
};

// Upper-triangle products u_a v_b + (symmetric ? u_b v_a : 0) of one point, appended.
void append_products(const double* u, const double* v, int nn, bool symmetric,
                     std::vector<double>& out) {
    for (int a = 0; a < nn; ++a)
        for (int b = a; b < nn; ++b)
            out.push_back(symmetric ? u[a] * v[b] + u[b] * v[a] : u[a] * v[b]);
}

const TabulatedRule& cached_rule(int n, int apex) {
    constexpr int max_points = 16;
    static const std::vector<TabulatedRule> cache = [] {
        std::vector<TabulatedRule> c;
        for (int k = 1; k <= max_points; ++k)
            for (int a = 0; a < 3; ++a) {
                TabulatedRule t{collapsed_gauss(k, a), {}};
                for (int p = 1; p <= max_order; ++p)
                    for (const auto& b : t.rule.bary) {
                        t.shape[p].push_back(lagrange(p).shape(b));
                        // Only for the rules the axial part uses (memory: every rule's would be
                        // 16 MB).
                        const ShapeValues& v = t.shape[p].back();
                        if (k == axial_points(p, 1.0, 0.0) || k == axial_points(p, 0.0, 1.0))
                            append_products(v.N.data(), v.N.data(), v.n, false, t.products[p]);
                    }
                c.push_back(std::move(t));
            }
        return c;
    }();
    if (n < 1 || n > max_points)
        throw std::invalid_argument("quadrature: unsupported number of points");
    return cache[static_cast<std::size_t>((n - 1) * 3 + apex)];
}

// The gradient part of a straight element in closed form. Its Jacobian J is constant and r is
// linear, r = sum_k l_k r_k over the vertices, so with the cofactors c_xx = J_22^2 + J_12^2,
// c_xy = J_22 J_21 + J_12 J_11, c_yy = J_21^2 + J_11^2 (grad N = J^-T (N_xi, N_eta)):
//   G_ab = (1 / det J) sum_k r_k ( c_xx X^k_ab - c_xy Y^k_ab + c_yy Z^k_ab ),
// X^k = int l_k N_a,xi N_b,xi, Y^k = int l_k (N_a,xi N_b,eta + N_a,eta N_b,xi),
// Z^k = int l_k N_a,eta N_b,eta over the reference triangle: polynomials, integrated exactly by the
// gradient rule once per element order. Nine scaled sums an element instead of a point loop.
struct GradientTensors {
    std::vector<double> x[3], y[3], z[3]; // by vertex k, upper triangles
};

const GradientTensors& gradient_tensors(int p) {
    static const std::vector<GradientTensors> cache = [] {
        std::vector<GradientTensors> c(max_order + 1);
        for (int q = 1; q <= max_order; ++q) {
            const TabulatedRule& tab = cached_rule(gradient_points(q, false, 0.0, 0.0), 0);
            const int nn = node_count(q), upper = nn * (nn + 1) / 2;
            GradientTensors& t = c[static_cast<std::size_t>(q)];
            for (int k = 0; k < 3; ++k)
                t.x[k].assign(upper, 0.0), t.y[k].assign(upper, 0.0), t.z[k].assign(upper, 0.0);
            std::vector<double> xx, xy, yy;
            for (std::size_t i = 0; i < tab.rule.w.size(); ++i) {
                const ShapeValues& s = tab.shape[q][i];
                xx.clear(), xy.clear(), yy.clear();
                append_products(s.dxi.data(), s.dxi.data(), nn, false, xx);
                append_products(s.dxi.data(), s.deta.data(), nn, true, xy);
                append_products(s.deta.data(), s.deta.data(), nn, false, yy);
                for (int k = 0; k < 3; ++k) {
                    const double w = tab.rule.w[i] * tab.shape[1][i].N[static_cast<std::size_t>(k)];
                    for (int u = 0; u < upper; ++u) {
                        t.x[k][u] += w * xx[u];
                        t.y[k][u] += w * xy[u];
                        t.z[k][u] += w * yy[u];
                    }
                }
            }
        }
        return c;
    }();
    return cache[static_cast<std::size_t>(p)];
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
    const int n = m == 0 ? gradient_points(p, curved, rmin, diam) : axial_points(p, rmin, diam);
    const TabulatedRule& tab = cached_rule(n, apex);
    const TriangleRule& rule = tab.rule;
    const int nn = node_count(p);
    out.resize(rule.w.size());
    for (std::size_t q = 0; q < rule.w.size(); ++q) {
        const ShapeValues& s = tab.shape[p][q];
        const ShapeValues& g = tab.shape[curved ? p : 1][q];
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

// The vertex data of element e the rules and the closed form need.
struct VertexGeometry {
    double r[3], z[3];
    int apex;          // vertex nearest the axis
    double rmin, diam; // its radius, the longest edge
};
VertexGeometry vertex_geometry(const FunctionSpace& V, std::size_t e) {
    const auto en = V.element(e);
    const auto& X = V.nodes();
    VertexGeometry g{};
    for (int k = 0; k < 3; ++k)
        g.r[k] = X[en[k]][0], g.z[k] = X[en[k]][1];
    g.apex = 0;
    for (int k = 1; k < 3; ++k)
        if (g.r[k] < g.r[g.apex])
            g.apex = k;
    g.rmin = g.r[g.apex];
    for (int k = 0; k < 3; ++k)
        g.diam = std::max(g.diam, std::hypot(g.r[k] - g.r[(k + 1) % 3], g.z[k] - g.z[(k + 1) % 3]));
    return g;
}

// Upper triangles (a <= b, row by row) of element e's two stiffness parts into G (gradient) and,
// when A is given, A (axial). Straight elements: the gradient part in closed form, the axial part
// by its rule with the tabulated products; curved elements: both by their rules at the
// isoparametric points.
void element_parts(const FunctionSpace& V, std::size_t e, std::vector<ElementPoint>& points,
                   double* G, double* A) {
    const int p = V.order();
    const int nn = V.nodes_per_element();
    const int upper = nn * (nn + 1) / 2;
    std::fill(G, G + upper, 0.0);
    if (A)
        std::fill(A, A + upper, 0.0);
    if (V.curved(e)) {
        element_points(V, e, 0, points); // one rule for both parts on a curved element
        for (const auto& ep : points) {
            const double wr = ep.weight * ep.r, w = ep.weight / ep.r;
            double *g = G, *k = A;
            for (int a = 0; a < nn; ++a)
                for (int b = a; b < nn; ++b) {
                    *g++ += wr * (ep.dNr[a] * ep.dNr[b] + ep.dNz[a] * ep.dNz[b]);
                    if (k)
                        *k++ += w * ep.N[a] * ep.N[b];
                }
        }
        return;
    }
    const VertexGeometry g = vertex_geometry(V, e);
    // Affine map from (xi, eta) = (l1, l2): x = x0 + (x1 - x0) xi + (x2 - x0) eta.
    const double j11 = g.r[1] - g.r[0], j12 = g.r[2] - g.r[0], j21 = g.z[1] - g.z[0],
                 j22 = g.z[2] - g.z[0];
    const double det = j11 * j22 - j12 * j21;
    if (!(det > 0.0))
        throw std::runtime_error("element " + std::to_string(e) + " is inverted");
    const GradientTensors& t = gradient_tensors(p);
    const double cxx = j22 * j22 + j12 * j12, cxy = j22 * j21 + j12 * j11,
                 cyy = j21 * j21 + j11 * j11;
    for (int k = 0; k < 3; ++k) {
        const double s = g.r[k] / det;
        const double ax = s * cxx, ay = -s * cxy, az = s * cyy;
        const double *x = t.x[k].data(), *y = t.y[k].data(), *z = t.z[k].data();
        for (int u = 0; u < upper; ++u)
            G[u] += ax * x[u] + ay * y[u] + az * z[u];
    }
    if (!A)
        return;
    const TabulatedRule& tab = cached_rule(axial_points(p, g.rmin, g.diam), g.apex);
    const double* products = tab.products[p].data();
    for (std::size_t q = 0; q < tab.rule.w.size(); ++q, products += upper) {
        const auto& l = tab.shape[1][q].N;
        const double r = l[0] * g.r[0] + l[1] * g.r[1] + l[2] * g.r[2];
        const double w = tab.rule.w[q] * det / r;
        for (int u = 0; u < upper; ++u)
            A[u] += w * products[u];
    }
}

// Adds element e's matrices (upper triangles Ge, Ae) into G and A, whose pattern is the space's
// coupling (A may be null).
void scatter(const FunctionSpace& V, std::size_t e, const double* Ge, const double* Ae,
             SparseMatrix& G, SparseMatrix* A) {
    const int nn = V.nodes_per_element();
    const auto en = V.element(e);
    const int* outer = G.outerIndexPtr();
    const int* inner = G.innerIndexPtr();
    double* g = G.valuePtr();
    double* a_values = A ? A->valuePtr() : nullptr;
    int upper_row[max_nodes]; // offset of row a of the upper triangle
    for (int a = 0, o = 0; a < nn; o += nn - a, ++a)
        upper_row[a] = o - a;
    for (int b = 0; b < nn; ++b) {
        const int* col = inner + outer[en[b]];
        const int* end = inner + outer[en[b] + 1];
        for (int a = 0; a < nn; ++a) {
            const std::ptrdiff_t at = std::lower_bound(col, end, en[a]) - inner;
            const int k = a <= b ? upper_row[a] + b : upper_row[b] + a;
            g[at] += Ge[k];
            if (a_values)
                a_values[at] += Ae[k];
        }
    }
}

// A zero matrix with the space's coupling pattern.
SparseMatrix coupling_pattern(const FunctionSpace& V) {
    const DofCoupling& c = V.coupling();
    SparseMatrix K(V.size(), V.size());
    K.resizeNonZeros(static_cast<Eigen::Index>(c.rows.size()));
    std::copy(c.start.begin(), c.start.end(), K.outerIndexPtr());
    std::copy(c.rows.begin(), c.rows.end(), K.innerIndexPtr());
    std::fill(K.valuePtr(), K.valuePtr() + c.rows.size(), 0.0);
    return K;
}

// Below this many elements a second thread costs more to start than it saves (measured with
// `slosh bench`: about 0.1 ms to start and join against 10-20 us per P2-P4 element).
constexpr std::size_t min_elements_per_thread = 200;

} // namespace

StiffnessParts stiffness_parts(const FunctionSpace& V, bool axial, int threads) {
    StiffnessParts out;
    out.gradient = coupling_pattern(V);
    if (axial)
        out.axial = coupling_pattern(V);
    SparseMatrix* A = axial ? &out.axial : nullptr;
    const int nn = V.nodes_per_element();
    const std::size_t upper = static_cast<std::size_t>(nn * (nn + 1) / 2),
                      count = V.element_count();
    const std::size_t parts = std::clamp<std::size_t>(
        count / min_elements_per_thread, 1, static_cast<std::size_t>(std::max(threads, 1)));
    if (parts == 1) {
        std::vector<ElementPoint> points;
        double Ge[max_nodes * (max_nodes + 1) / 2], Ae[max_nodes * (max_nodes + 1) / 2];
        for (std::size_t e = 0; e < count; ++e) {
            element_parts(V, e, points, Ge, axial ? Ae : nullptr);
            scatter(V, e, Ge, Ae, out.gradient, A);
        }
        return out;
    }
    // Element matrices in parallel over contiguous ranges, then summed in element order: the
    // same additions in the same order as the one-thread loop.
    std::vector<double> local_g(count * upper), local_a(axial ? count * upper : 0);
    parallel_for(parts, static_cast<int>(parts), [&](std::size_t part) {
        std::vector<ElementPoint> points;
        for (std::size_t e = part * count / parts; e < (part + 1) * count / parts; ++e)
            element_parts(V, e, points, local_g.data() + e * upper,
                          axial ? local_a.data() + e * upper : nullptr);
    });
    for (std::size_t e = 0; e < count; ++e)
        scatter(V, e, local_g.data() + e * upper, axial ? local_a.data() + e * upper : nullptr,
                out.gradient, A);
    return out;
}

SparseMatrix stiffness(const StiffnessParts& parts, int m) {
    if (m < 0)
        throw std::invalid_argument("azimuthal order m must be >= 0");
    if (m == 0)
        return parts.gradient;
    if (parts.axial.nonZeros() != parts.gradient.nonZeros())
        throw std::invalid_argument("stiffness: the axial part was not assembled (m != 0)");
    // Same pattern: the values add entry by entry.
    SparseMatrix K = parts.gradient;
    const double m2 = static_cast<double>(m) * m;
    const double* a = parts.axial.valuePtr();
    double* k = K.valuePtr();
    for (Eigen::Index i = 0; i < K.nonZeros(); ++i)
        k[i] += m2 * a[i];
    return K;
}

SparseMatrix stiffness(const FunctionSpace& V, int m, int threads) {
    if (m < 0)
        throw std::invalid_argument("azimuthal order m must be >= 0");
    return stiffness(stiffness_parts(V, m != 0, threads), m);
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
