#pragma once
// The report of `slosh vehicle --report DIR`, to the tank report's standard: a summary first
// (the coupled frequencies with their error estimates, the liquid representations, the largest
// effect of slosh on the bending modes), the run's assumptions, the vehicle, its tanks, the
// system modes of each liquid representation and their differences, numbered without gaps
// (section_numbers), and in an appendix a figure of every listed mode's shape (beam deflection
// along the vehicle, the tanks' spans, each slosh coordinate at its tank's free surface); the
// tank report's stylesheet and print (--pdf). The sections' text: vehicle_report_text. The
// folder appears whole or not at all.
#include <cstddef>
#include <string>
#include <vector>

#include "fem/beam.hpp"
#include "verify/cases/unit_system.hpp"
#include "verify/cases/vehicle_file.hpp"
#include "verify/output/report_folder.hpp"
#include "verify/vehicle/vehicle_discretisation.hpp"
#include "verify/vehicle/vehicle_model.hpp"

namespace slosh::verify {

/// What a vehicle report shows: the solved vehicle in the output units.
struct VehicleReportData {
    const VehicleModel& model;
    const fem::BeamStructure& structure;
    const std::vector<TankSolution>& tanks;
    const std::vector<VehicleRun>& runs;
    const UnitSystem& system;
    std::size_t listed = 0;    // modes listed per representation
    double structure_mass = 0; // kg
    std::string preset;        // the tanks' FEM preset
    /// Per run: the beam-discretisation errors of its listed frequencies.
    const std::vector<FrequencyErrors>& errors;
};

/// The gnuplot script drawing mode `mode` (0-based) of `run` into figures/<name>.svg, its data
/// inline: the deflection sampled along every beam element, the tanks' spans, the slosh
/// coordinates at the tanks' free surfaces.
std::string mode_shape_script(const VehicleReportData& d, const VehicleRun& run, std::size_t mode,
                              const std::string& name);

class VehicleReport {
  public:
    /// Decides how the report reaches `dir` before any work (see ReportFolder); throws
    /// OutputError naming --report, and InputError when `pdf` is asked for without headless
    /// Chromium.
    VehicleReport(const std::string& dir, bool pdf);
    /// Writes vehicle.html and figures/ into the staging folder, draws the figures when gnuplot
    /// is installed, prints vehicle.pdf as the tank report prints (verify/report/pdf_print) when
    /// asked, and moves the folder into place.
    void write(const VehicleReportData& d);

  private:
    ReportFolder m_folder;
    bool m_pdf;
};

} // namespace slosh::verify
