// slosh.lagrange(): the propellant matrices of `slosh lagrange` as NumPy arrays
// (verify/analysis/lagrange_analysis, the command's own analysis).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "python/binding_parts.hpp"
#include "verify/analysis/fill_selection.hpp"
#include "verify/analysis/lagrange_analysis.hpp"
#include "verify/cases/shapes_file.hpp"
#include "verify/cases/unit_system.hpp"
#include "verify/commands/order_check.hpp"

namespace py = pybind11;

namespace slosh::python {

using verify::InputError;

/// `slosh lagrange --format json` as a dict: the propellant's matrices A, B and B_g in the
/// vehicle's coordinates at one fill as NumPy arrays (row and column i are coordinates[i]; entry
/// (i, j) in the unit units_A[i][j] of the output system), with their FEM error estimates, the
/// report's method and the FEM in the report's tank-relative coordinates, from verify/analysis/
/// lagrange_analysis (the command's own numbers).
py::dict lagrange(const verify::TankCase& tank, const std::string& fill,
                  const std::string& shapes_path, int n_modes, const std::string& preset,
                  const std::string& units) {
    verify::check_ritz_modes(n_modes, "modes");
    const verify::ShapeSet shapes = verify::load_shapes(shapes_path);
    const double h = verify::select_fill(tank, fill, "fill");
    const verify::UnitSystem system = verify::unit_system(units, tank, "units");
    fem::ProblemSettings fine = problem_settings(preset, 0);
    fine.orders = {1};
    fine.modes = n_modes;
    std::optional<verify::LagrangeAnalysis> solved;
    {
        py::gil_scoped_release release;
        solved.emplace(verify::lagrange_analysis(tank, h, shapes, fine, system));
    }
    const verify::LagrangeAnalysis& an = *solved;
    const bool us = system.name == "us";
    const std::string Ls = us ? "_in" : "_m", Ms = us ? "_slug" : "_kg";
    const verify::DisplayUnit &L = system.length, &Mu = system.mass, &Au = system.acceleration;
    const std::size_t n = an.labels.size();
    py::dict out;
    out["case"] = tank.name;
    out[py::str("fill" + Ls)] = L.from_si(h);
    out["shapes"] = shapes_path;
    out["element_order"] = fine.element_order;
    out["error_estimate"] = verify::hierarchy_estimate_sentence();
    out[py::str("liquid_mass" + Ms)] = Mu.from_si(an.matrices.liquid_mass);
    out[py::str("surface_radius" + Ls)] = L.from_si(an.surface_radius);
    out[py::str("weight_reference_z" + Ls)] = L.from_si(an.weight_reference_z);
    out[py::str(us ? "axial_acceleration_ft_per_s2" : "axial_acceleration_m_per_s2")] =
        Au.from_si(tank.axial_acceleration);
    py::list names, coordinate_units;
    for (std::size_t i = 0; i < n; ++i) {
        names.append(an.labels[i]);
        coordinate_units.append(an.units[i] == "rad" ? an.units[i] : L.symbol);
    }
    out["coordinates"] = names;
    out["coordinate_units"] = coordinate_units;
    std::vector<double> kappa, kappa_report;
    for (int k = 0; k < an.matrices.x_count(); ++k) {
        kappa.push_back(an.matrices.kappa[static_cast<std::size_t>(k)] * L.si);
        kappa_report.push_back(an.report.kappa[static_cast<std::size_t>(k)] * L.si);
    }
    out[py::str("kappa_per" + Ls)] = to_array(kappa);
    out[py::str("kappa_report_method_per" + Ls)] = to_array(kappa_report);
    // Per matrix: the FEM, its error, the report's method (NaN where it has no such term, as the
    // CLI leaves the field empty) and the FEM tank-relative, symmetric, and each entry's unit. A
    // and B span every coordinate; B (without the weight terms) is zero outside the slosh
    // coordinates' block, where the CLI lists no entry; B_g spans the shapes' coordinates q_a.
    const std::size_t nq = static_cast<std::size_t>(an.matrices.q_count());
    for (const std::string matrix : {"A", "B", "B_g"}) {
        const std::size_t size = matrix == "B_g" ? nq : n;
        const bool stiffness = matrix != "A";
        py::array_t<double> fem = square(size), error = square(size), report = square(size),
                            relative = square(size);
        auto set = [](py::array_t<double>& a, int i, int j, double v) {
            auto m = a.mutable_unchecked<2>();
            m(i, j) = v;
            m(j, i) = v;
        };
        std::vector<std::vector<std::string>> unit(size, std::vector<std::string>(size));
        for (std::size_t i = 0; i < size; ++i)
            for (std::size_t j = 0; j < size; ++j) {
                const int angles = (an.units[i] == "rad") + (an.units[j] == "rad");
                unit[i][j] = verify::propellant_entry_unit(stiffness, angles, system).symbol;
                if (matrix == "B")
                    for (auto* a : {&fem, &error, &report, &relative})
                        set(*a, static_cast<int>(i), static_cast<int>(j), 0.0);
            }
        for (const verify::LagrangeEntry& e : an.entries) {
            if (e.matrix != matrix)
                continue;
            set(fem, e.i, e.j, e.fem);
            set(error, e.i, e.j, e.error.error);
            set(report, e.i, e.j, e.report);
            set(relative, e.i, e.j, std::isnan(e.report) ? std::nan("") : e.fem_tank_relative);
            if (unit[static_cast<std::size_t>(e.i)][static_cast<std::size_t>(e.j)] != e.unit)
                throw std::logic_error("lagrange: the unit of " + matrix + " is not its entry's");
        }
        out[py::str(matrix)] = fem;
        out[py::str(matrix + "_error")] = error;
        out[py::str(matrix + "_report_method")] = report;
        out[py::str(matrix + "_fem_tank_relative")] = relative;
        out[py::str("units_" + matrix)] = unit;
    }
    py::dict named;
    for (const auto& t : an.report.named)
        named[py::str(t.name)] = t.value;
    out["named_terms"] = named;
    return out;
}

} // namespace slosh::python
