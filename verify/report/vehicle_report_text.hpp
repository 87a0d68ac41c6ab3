#pragma once
// The sections of the vehicle report (verify/report/vehicle_report.hpp) as HTML: the summary
// first, the assumptions of the run, the vehicle, its tanks, the system modes, the differences
// between the liquid representations and the mode-shape figures. Internal to the vehicle report.
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "verify/report/section_numbers.hpp"
#include "verify/report/vehicle_report.hpp"
#include "verify/vehicle/vehicle_differences.hpp"

namespace slosh::verify::vehicle_report_text {

/// The modes of a run that the report lists.
std::size_t shown(const VehicleReportData& d, const VehicleRun& r);
/// What a representation is, in words (a representation without words here is named only).
std::string liquid_text(LiquidKind k);
/// figures/<name>.gp of a run's mode (0-based).
std::string figure_name(const VehicleRun& r, std::size_t mode);

/// What the run found, before anything else: the coupled frequencies of every representation
/// with their error estimates, the liquid representations, the largest effect of slosh on the
/// bending modes and the largest difference between the representations with slosh.
std::string summary_html(const VehicleReportData& d, const SectionNumbers& sec,
                         const std::vector<RepresentationDifference>& differences);
/// The assumptions of this run: beam theory, liquid representations, acceleration and frame,
/// damping, what the error bars cover.
std::string assumptions_html(const VehicleReportData& d);
std::string vehicle_html(const VehicleReportData& d);
std::string tanks_html(const VehicleReportData& d);
std::string modes_html(const VehicleReportData& d);
std::string differences_html(const std::vector<RepresentationDifference>& differences);
/// The mode-shape figures (inline) or, without gnuplot, their scripts named.
std::string shapes_html(const VehicleReportData& d, const std::filesystem::path& stage, bool drawn);

} // namespace slosh::verify::vehicle_report_text
