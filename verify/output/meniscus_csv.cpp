#include "verify/output/meniscus_csv.hpp"

#include "mesh/text_stream.hpp"
#include "verify/output/number_text.hpp"
#include "verify/output/output_error.hpp"

namespace slosh::verify {

std::string meniscus_csv(const mesh::Meniscus& m) {
    if (!m.converged())
        throw OutputError("no meniscus shape to write: " + m.message);
    mesh::TextStream t;
    t << "s_m,r_m,z_m,psi_rad,k1_per_m,k2_per_m\n";
    for (const auto& p : m.points)
        t << fixed(p.s, "%.17g") << ',' << fixed(p.r, "%.17g") << ',' << fixed(p.z, "%.17g") << ','
          << fixed(p.psi, "%.17g") << ',' << fixed(p.k1, "%.17g") << ',' << fixed(p.k2, "%.17g")
          << '\n';
    return t.str();
}

} // namespace slosh::verify
