// slosh vehicle --profile: the vehicle's coupled modes at every time of a flight profile, as a
// table, CSV or JSON, and their frequency-time chart (gnuplot script, SVG beside it).
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <ostream>

#include "verify/analysis/sweep.hpp"
#include "verify/commands/commands.hpp"
#include "verify/commands/vehicle_setup.hpp"
#include "verify/output/atomic_file.hpp"
#include "verify/output/gnuplot_drawing.hpp"
#include "verify/output/number_text.hpp"
#include "verify/vehicle/vehicle_flight.hpp"
#include "verify/vehicle/vehicle_flight_tables.hpp"

namespace slosh::verify {

int run_vehicle_flight(const VehicleOptions& o, std::ostream& out) {
    if (!o.shapes.empty())
        throw InputError("vehicle: --shapes is for one vehicle state, not with --profile");
    const VehicleSetup setup = vehicle_setup(o);
    const std::vector<LiquidKind>& kinds = setup.kinds;
    const VehicleModel& v = setup.model;
    const UnitSystem& system = setup.system;
    const std::filesystem::path svg = std::filesystem::path(o.chart).replace_extension(".svg");
    const auto points = read_vehicle_profile(o.profile, v);
    if (!points.empty())
        std::cerr << flat_surface_warnings(
            v, std::min_element(points.begin(), points.end(), [](const auto& a, const auto& b) {
                   return a.axial_acceleration < b.axial_acceleration;
               })->axial_acceleration);
    const std::vector<FlightTime> times =
        solve_flight(v, o.profile, points, setup.settings, kinds, o.modes,
                     o.jobs > 0 ? o.jobs : default_jobs(), setup.frame);
    std::size_t solved = 0;
    for (const auto& f : times)
        solved += f.skipped.empty();
    if (solved == 0)
        throw InputError(o.profile +
                         ": no time of the profile leaves a free surface in every tank");
    for (const auto& f : times)
        if (!f.skipped.empty())
            std::cerr << "slosh vehicle: " << o.profile << ":" << f.point.line << ": time "
                      << fixed(f.point.time, "%.10g") << " s skipped: " << f.skipped << "\n";

    const std::string text =
        vehicle_flight_output(v, o.profile, times, kinds, system, setup.frame, o.preset, o.format);
    // The text output, the chart's script and its SVG appear together or not at all: the SVG is
    // drawn aside from the script first.
    OutputFiles files;
    if (!o.chart.empty()) {
        const std::string gp = std::filesystem::path(o.chart).filename().string(),
                          script =
                              flight_chart_script(v, o.profile, times, svg.filename().string());
        files.add(o.chart, script);
        if (gnuplot_installed())
            files.add(svg.string(), draw_aside(svg, {{gp, script}}, gp, "--chart"));
        else
            std::cerr << "slosh vehicle: " << gnuplot_missing << "): " << o.chart
                      << " written, not drawn\n";
    }
    if (!o.output.empty())
        files.add(o.output, text);
    files.commit();
    if (o.output.empty())
        out << text;
    return 0;
}

} // namespace slosh::verify
