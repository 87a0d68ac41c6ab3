#pragma once
// What the parts of the compiled module slosh._slosh share (python/slosh_module.cpp defines the
// module; each analysis beyond it has its own file): NumPy arrays from vectors, the CLI's
// discretisation settings, and the analyses' functions the module registers.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>
#include <vector>

#include "fem/slosh_problem.hpp"
#include "verify/cases/tank_case.hpp"

namespace slosh::python {

pybind11::array_t<double> to_array(const std::vector<double>& v);
pybind11::array_t<int> to_array(const std::vector<int>& v);

/// An n x n NumPy array with every entry NaN until set.
pybind11::array_t<double> square(std::size_t n);

/// The discretisation as the CLI's --preset and --element-order give it (0: the preset's);
/// InputError naming `preset` or `element_order`.
fem::ProblemSettings problem_settings(const std::string& preset, int element_order);

/// slosh.lagrange(): python/lagrange_binding.cpp.
pybind11::dict lagrange(const verify::TankCase& tank, const std::string& fill,
                        const std::string& shapes_path, int n_modes, const std::string& preset,
                        const std::string& units);

/// slosh.vehicle(): python/vehicle_binding.cpp.
pybind11::dict vehicle(const std::string& model, const std::string& liquid,
                       const std::string& frame, int n_modes, const std::string& preset,
                       const std::string& units);

} // namespace slosh::python
