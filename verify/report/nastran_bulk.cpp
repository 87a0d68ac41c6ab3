#include "verify/report/nastran_bulk.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "verify/output/quoting.hpp"

namespace slosh::verify {

namespace {

// Fixed-field widths (Bulk Data Guidelines): 8 characters, or 16 in the large-field format.
constexpr std::size_t small_field = 8;
constexpr std::size_t large_field = 16;
constexpr int small_fields_per_line = 8; // fields 2..9
constexpr int large_fields_per_line = 4; // half of fields 2..9
// Comment lines are kept within the 80 columns of a card image.
constexpr std::size_t comment_width = 78;
// A coordinate's name in the degree-of-freedom map: the longest that keeps the line within a
// card image's 80 columns beside the widest degree of freedom ("GRID 9999999 component 5").
constexpr std::size_t max_label_width = 32;
// DMIG header: "0" in field 3, form 6 (symmetric), input type 2 (double precision).
constexpr int symmetric_form = 6;
constexpr int double_precision = 2;
// CONM2 component numbers and RBE2 dependent components.
constexpr int x_component = 1, y_component = 2, pitch_component = 5;
const char* const rigid_all = "123456";
const char* const rigid_but_lateral = "3456";

std::string pad(const std::string& s, std::size_t width) {
    if (s.size() > width)
        throw std::logic_error("NASTRAN field '" + s + "' is wider than " + std::to_string(width) +
                               " characters");
    return s + std::string(width - s.size(), ' ');
}

std::string rtrim(std::string s) {
    while (!s.empty() && s.back() == ' ')
        s.pop_back();
    return s;
}

std::string integer(int v) {
    return std::to_string(v);
}

/// One entry in the large-field format: the name with '*', four fields per line, each
/// continuation line beginning with '*' (blank continuation marks: the line continues the one
/// before it).
std::string large_card(const std::string& name, std::vector<std::string> fields) {
    while (fields.empty() || fields.size() % large_fields_per_line != 0)
        fields.emplace_back();
    std::string out;
    for (std::size_t k = 0; k < fields.size(); k += large_fields_per_line) {
        std::string line = pad(k == 0 ? name + "*" : "*", small_field);
        for (int f = 0; f < large_fields_per_line; ++f)
            line += pad(fields[k + f], large_field);
        out += rtrim(line) + "\n";
    }
    return out;
}

/// One entry of at most eight fields in the small-field format (one line).
std::string small_card(const std::string& name, const std::vector<std::string>& fields) {
    if (fields.size() > small_fields_per_line)
        throw std::logic_error("small-field NASTRAN entry " + name + " with continuation");
    std::string line = pad(name, small_field);
    for (const auto& f : fields)
        line += pad(f, small_field);
    return rtrim(line) + "\n";
}

std::string comments(const std::vector<std::string>& lines) {
    std::string out;
    for (const auto& text : lines) {
        // Wrap at word boundaries.
        std::istringstream words(text);
        std::string line, w;
        while (words >> w) {
            w = nastran_text(w, w.size()); // printable ASCII: a card reader's character set
            // A word wider than a line (a long path) is split: a card image has 80 columns.
            while (w.size() > comment_width) {
                if (!line.empty())
                    out += "$ " + line + "\n", line.clear();
                out += "$ " + w.substr(0, comment_width) + "\n";
                w.erase(0, comment_width);
            }
            if (!line.empty() && line.size() + 1 + w.size() > comment_width) {
                out += "$ " + line + "\n";
                line.clear();
            }
            line += (line.empty() ? "" : " ") + w;
        }
        out += line.empty() ? "$\n" : "$ " + line + "\n";
    }
    return out;
}

std::string dof_text(const NastranDof& d) {
    return d.component == 0 ? "SPOINT " + integer(d.point)
                            : "GRID " + integer(d.point) + " component " + integer(d.component);
}

std::string dmig(const std::string& name, const Eigen::MatrixXd& M,
                 const std::vector<NastranDof>& dofs) {
    std::string out =
        large_card("DMIG", {name, "0", integer(symmetric_form), integer(double_precision)});
    for (int j = 0; j < M.cols(); ++j) {
        std::vector<std::string> f = {name, integer(dofs[j].point), integer(dofs[j].component), ""};
        for (int i = 0; i <= j; ++i) {
            if (M(i, j) == 0.0)
                continue; // a column entry lists its nonzero terms only
            f.insert(f.end(), {integer(dofs[i].point), integer(dofs[i].component),
                               nastran_real16(M(i, j)), ""});
        }
        if (f.size() > large_fields_per_line)
            out += large_card("DMIG", f);
    }
    return out;
}

} // namespace

std::string nastran_real16(double v) {
    if (!std::isfinite(v))
        throw std::runtime_error("NASTRAN output: a matrix entry is not finite");
    char b[64];
    for (int digits = 9; digits >= 0; --digits) {
        std::snprintf(b, sizeof b, "%.*E", digits, v + 0.0); // + 0.0: no "-0"
        if (std::string(b).size() <= large_field)
            return b;
    }
    throw std::logic_error("NASTRAN real does not fit 16 characters");
}

std::vector<NastranDof> nastran_dofs(const std::vector<fem::DeflectionShape>& shapes,
                                     int slosh_coordinates, const NastranIds& ids) {
    std::vector<NastranDof> out;
    bool translation = false, rotation = false;
    int spoint = ids.first_spoint;
    for (const auto& s : shapes) {
        if (s.kind == fem::ShapeKind::translation && !translation) {
            translation = true;
            out.push_back({ids.tank_grid, x_component});
        } else if (s.kind == fem::ShapeKind::rotation && !rotation) {
            rotation = true;
            out.push_back({ids.tank_grid, pitch_component});
        } else {
            out.push_back({spoint++, 0});
        }
    }
    for (int n = 0; n < slosh_coordinates; ++n)
        out.push_back({spoint++, 0});
    return out;
}

double tank_grid_height(const std::vector<fem::DeflectionShape>& shapes, double fallback_z) {
    for (const auto& s : shapes)
        if (s.kind == fem::ShapeKind::rotation)
            return -s.W(0.0); // W = z - z_ref
    return fallback_z;
}

std::string nastran_matrices(const NastranMatrices& m, const NastranIds& ids) {
    const int n = static_cast<int>(m.labels.size());
    std::vector<std::string> head = m.header;
    head.push_back("");
    head.push_back("Degrees of freedom (GRID " + integer(ids.tank_grid) +
                   " is the vehicle model's grid point on the tank axis, not defined here; the "
                   "SPOINTs are defined below):");
    std::string map;
    for (int i = 0; i < n; ++i) {
        char b[160];
        std::snprintf(b, sizeof b, "$ coordinate %2d %-16s %-4s %s\n", i + 1,
                      nastran_text(m.labels[i], max_label_width).c_str(), m.units[i].c_str(),
                      dof_text(m.dofs[i]).c_str());
        map += b;
    }
    std::string out = comments(head) + map +
                      comments({"",
                                "MLIQ = A (kg, kg m, kg m^2), KLIQ = B without the weight "
                                "terms (N/m, N, N m), KGLIQ = B_g, the weight terms on the "
                                "shapes' coordinates: select with M2GG = MLIQ, K2GG = KLIQ "
                                "(and KGLIQ when the vehicle model does not carry the "
                                "axial-acceleration terms). Reals: 16-character fields with "
                                "10 significant digits (DMIG*, double precision, form 6: "
                                "upper triangle by columns, zero terms left out).",
                                "SI units throughout: the vehicle model must use kg, m, s, N "
                                "and rad, or convert these entries."});
    std::vector<std::string> spoints;
    for (const auto& d : m.dofs)
        if (d.component == 0)
            spoints.push_back(integer(d.point));
    for (std::size_t k = 0; k < spoints.size(); k += small_fields_per_line)
        out += small_card(
            "SPOINT", std::vector<std::string>(
                          spoints.begin() + k,
                          spoints.begin() + std::min(spoints.size(), k + small_fields_per_line)));
    out += dmig("MLIQ", m.A, m.dofs);
    out += dmig("KLIQ", m.B, m.dofs);
    const std::vector<NastranDof> q_dofs(m.dofs.begin(), m.dofs.begin() + m.B_g.rows());
    out += dmig("KGLIQ", m.B_g, q_dofs);
    return out;
}

std::string nastran_analog(const fem::MechanicalAnalog& analog, double tank_z,
                           const std::vector<std::string>& header, const NastranIds& ids) {
    std::vector<std::string> head = header;
    char b[1024];
    head.push_back("");
    std::snprintf(b, sizeof b,
                  "Spring-mass analog on GRID %d, the vehicle model's grid point on the tank axis "
                  "at tank z = %.10g m (not defined here). Grid positions below are in the "
                  "tank's frame (basic z along the axis, z = 0 the case's origin): set CP of "
                  "these GRIDs to the vehicle's frame of the tank where it differs.",
                  ids.tank_grid, tank_z + 0.0);
    head.push_back(b);
    std::snprintf(b, sizeof b,
                  "Fixed mass %.10g kg at z = %.10g m (CONM2 on GRID %d, offset in z), pitch "
                  "inertia I_0 = %.10g kg m^2 about x and y at the fixed mass, none about the "
                  "axis.",
                  analog.fixed_mass, analog.fixed_height, ids.tank_grid, analog.fixed_inertia);
    head.push_back(b);
    head.push_back("Per slosh mode n: a mass grid point (free in x and y, RBE2 to the tank "
                   "grid in 3456) with a CONM2 of m_n, an attachment grid point (RBE2 123456) "
                   "at the same height, CELAS2 springs k_n in x and in y between them. SI units "
                   "(kg, m, N/m); 16-character fields, 10 significant digits.");
    for (const auto& s : analog.modes) {
        std::snprintf(b, sizeof b, "mode %d: m_%d = %.10g kg, k_%d = %.10g N/m at z_%d = %.10g m",
                      s.n, s.n, s.mass, s.n, s.spring, s.n, s.height);
        head.push_back(b);
    }
    std::string out = comments(head);
    out += comments({"GRID " + integer(ids.tank_grid) + " (the vehicle's):"});
    std::snprintf(b, sizeof b, "$GRID*  %-16d%-16s%-16s%-16s\n", ids.tank_grid, "",
                  nastran_real16(0.0).c_str(), nastran_real16(0.0).c_str());
    out += b;
    std::snprintf(b, sizeof b, "$*      %-16s\n", nastran_real16(tank_z).c_str());
    out += b;
    int eid = ids.first_element, grid = ids.first_grid;
    const std::string zero = nastran_real16(0.0);
    out += large_card("CONM2", {integer(eid++), integer(ids.tank_grid), "0",
                                nastran_real16(analog.fixed_mass), zero, zero,
                                nastran_real16(analog.fixed_height - tank_z), "",
                                nastran_real16(analog.fixed_inertia), zero,
                                nastran_real16(analog.fixed_inertia), zero, zero, zero});
    for (const auto& s : analog.modes) {
        const int mass_grid = grid++, attach_grid = grid++;
        for (int g : {mass_grid, attach_grid})
            out += large_card("GRID", {integer(g), "", zero, zero, nastran_real16(s.height)});
        out += small_card("RBE2", {integer(eid++), integer(ids.tank_grid), rigid_but_lateral,
                                   integer(mass_grid)});
        out += small_card(
            "RBE2", {integer(eid++), integer(ids.tank_grid), rigid_all, integer(attach_grid)});
        out +=
            large_card("CONM2", {integer(eid++), integer(mass_grid), "0", nastran_real16(s.mass)});
        for (int c : {x_component, y_component})
            out +=
                large_card("CELAS2", {integer(eid++), nastran_real16(s.spring), integer(mass_grid),
                                      integer(c), integer(attach_grid), integer(c)});
    }
    return out;
}

} // namespace slosh::verify
