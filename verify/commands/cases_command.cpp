// slosh cases: the tank cases with a line each, or one case in detail with its table report.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <ostream>

#include "verify/commands/commands.hpp"
#include "verify/cases/tank_case.hpp"

namespace slosh::verify {

int run_cases(const CasesOptions& o, std::ostream& out) {
    namespace fs = std::filesystem;
    if (!o.show.empty()) {
        const TankCase c = load_case(o.show);
        const auto loop = c.contour.close();
        char buf[256];
        out << c.name << ": " << c.description << "\n";
        std::snprintf(buf, sizeof buf, "length unit %s; liquid %s, density %.6g kg/m^3; axial acceleration %.6g m/s^2\n",
                      c.length_unit_name.c_str(), c.liquid.c_str(), c.density, c.axial_acceleration);
        out << buf;
        std::snprintf(buf, sizeof buf, "contour: %zu segments, z from %.6g to %.6g m, largest radius %.6g m\n",
                      c.contour.segments().size(), loop.z_min, loop.z_max, loop.r_max);
        out << buf;
        for (std::size_t k = 0; k < c.table_walls.size(); ++k) {
            const auto& t = c.table_walls[k];
            out << "table " << c.table_files[k] << ": " << t.z.size() << " rows used, " << t.excluded.size()
                << " left out, " << t.volume_mismatch.size() << " volume increments inconsistent\n";
            for (const auto& e : t.excluded)
                out << "  left out: row " << e.row << " (line " << e.line << "): " << e.reason << "\n";
            for (const auto& e : t.corrected)
                out << "  corrected: row " << e.row << " (line " << e.line << "): " << e.reason << "\n";
            for (const auto& g : t.gaps) out << "  gap:      " << g << "\n";
            for (const auto& e : t.volume_mismatch)
                out << "  volume:   row " << e.row << " (line " << e.line << "): " << e.reason << "\n";
        }
        return 0;
    }
    std::vector<fs::path> files;
    if (!fs::is_directory(o.dir)) throw InputError(o.dir + ": not a folder of cases");
    for (const auto& e : fs::directory_iterator(o.dir))
        if (e.path().extension() == ".toml") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    for (const auto& f : files) {
        const TankCase c = load_case(f.string());
        char buf[512];
        std::snprintf(buf, sizeof buf, "%-30s %s\n", c.name.c_str(), c.description.c_str());
        out << buf;
    }
    return 0;
}

} // namespace slosh::verify
