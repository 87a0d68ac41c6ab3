#pragma once
// The static meniscus's shape as CSV (issue 35: its shape in the outputs): one row a point from
// the axis to the contact point, each column with its unit. The command that writes it hands
// the text to OutputFiles.
#include <string>

#include "mesh/meniscus.hpp"

namespace slosh::verify {

/// Columns s_m, r_m, z_m, psi_rad, k1_per_m, k2_per_m (mesh::MeniscusPoint), every number in
/// full precision (%.17g). Throws OutputError with the solver's message when the meniscus did
/// not converge: there is no shape to write.
std::string meniscus_csv(const mesh::Meniscus& meniscus);

} // namespace slosh::verify
