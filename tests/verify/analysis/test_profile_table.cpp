// profile_table: the columns of `slosh profile` name their units, every row fills every column,
// the values are the fill results' converted into the table's system, and the CSV and JSON texts
// carry the same names and numbers.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "verify/analysis/profile_table.hpp"

using namespace slosh;
using namespace slosh::verify;

namespace {

// A solved time: m = 1 modes n = 1, 2 with kappas (1/m) and errors, one slosh mass and depth.
ProfileResult solved(double time, double height) {
    ProfileResult p;
    p.point.time = time;
    p.point.line = 2;
    FillResult& r = p.fill;
    r.axial_acceleration = 9.80665, r.fill_height = height, r.volume = 3.0, r.liquid_mass = 3000.0;
    for (int n : {1, 2}) {
        fem::Mode mode;
        mode.m = 1, mode.n = n, mode.kappa = 1.8 * n;
        r.modes.push_back(mode);
        Estimate e;
        e.value = mode.kappa, e.error = 1e-6 * n;
        r.kappa.push_back(e);
    }
    fem::SloshMass m{};
    m.mass = 700.0, m.depth = 0.25;
    r.analog.modes.push_back(m);
    Estimate mass, depth;
    mass.value = 700.0, mass.error = 0.01, depth.value = 0.25, depth.error = 1e-4;
    r.slosh_mass.push_back(mass);
    r.slosh_depth.push_back(depth);
    return p;
}

} // namespace

TEST(ProfileTable, ColumnsNameTheirUnitsAndEveryRowFillsThem) {
    TankCase tank;
    tank.name = "test";
    ProfileRun run;
    run.solved = {solved(0.0, 1.0), solved(10.0, 0.5)};
    for (const UnitSystem& u : {si_units(), us_units()}) {
        const ProfileTable t = profile_table(tank, run, u, 2);
        EXPECT_EQ(std::set<std::string>(t.names.begin(), t.names.end()).size(), t.names.size());
        ASSERT_EQ(t.rows.size(), 2u);
        for (const auto& row : t.rows)
            EXPECT_EQ(row.size(), t.names.size());
        const std::string mass = u.name == "us" ? "slug" : "kg",
                          length = u.name == "us" ? "in" : "m";
        EXPECT_EQ(t.names[2], "liquid_mass_" + mass);
        EXPECT_EQ(t.names[4], "fill_height_" + length);
        EXPECT_EQ(t.names[profile_frequency_column(2)], "frequency_2_hz");
        EXPECT_EQ(t.names[profile_frequency_column(2) + 1], "frequency_2_error_hz");
        // Values converted into the system: the fill height of 0.5 m and the liquid mass.
        EXPECT_DOUBLE_EQ(t.rows[1][4], 0.5 / u.length.si);
        EXPECT_DOUBLE_EQ(t.rows[1][2], 3000.0 / u.mass.si);
        EXPECT_DOUBLE_EQ(t.rows[0][profile_frequency_column(2)],
                         slosh_frequency(run.solved[0].fill, 2).first);
    }
    EXPECT_EQ(profile_table(tank, run, us_units(), 1).names[1], "axial_acceleration_ft_per_s2");
    tank.has_station = true, tank.station_origin = 100.0, tank.station_sign = -1;
    const ProfileTable with_station = profile_table(tank, run, si_units(), 1);
    EXPECT_EQ(with_station.names.back(), "surface_station_m");
    EXPECT_DOUBLE_EQ(with_station.rows[0].back(), 99.0);
}

TEST(ProfileTable, CsvAndJsonCarryTheSameNamesAndNumbers) {
    TankCase tank;
    tank.name = "test";
    ProfileRun run;
    run.solved = {solved(0.0, 1.0)};
    ProfilePoint empty;
    empty.time = 20.0, empty.line = 4;
    run.skipped.push_back({empty, "tank empty"});
    const ProfileTable t = profile_table(tank, run, si_units(), 2);
    std::istringstream csv(format_profile(tank, "p.csv", run, t, "csv"));
    std::string header, row;
    std::getline(csv, header);
    std::getline(csv, row);
    const auto j = nlohmann::json::parse(format_profile(tank, "p.csv", run, t, "json"));
    std::istringstream names(header), cells(row);
    std::string name, cell;
    std::size_t k = 0;
    while (std::getline(names, name, ',') && std::getline(cells, cell, ',')) {
        EXPECT_EQ(name, t.names.at(k));
        // The CSV prints 10 significant digits (rounding at most 5e-10 relative), JSON all.
        const double full = j.at("rows").at(0).at(name).get<double>();
        EXPECT_NEAR(std::stod(cell), full, 5e-10 * std::abs(full)) << name;
        ++k;
    }
    EXPECT_EQ(k, t.names.size());
    EXPECT_EQ(j.at("skipped").at(0).at("reason"), "tank empty");
    EXPECT_EQ(column_token("kg m^2"), "kg_m2");
}

TEST(ProfileTable, AValueThatIsNotFiniteIsANumericalError) {
    TankCase tank;
    ProfileRun run;
    run.solved = {solved(0.0, 1.0)};
    run.solved[0].fill.slosh_mass[0].error = std::nan("");
    const ProfileTable t = profile_table(tank, run, si_units(), 1);
    EXPECT_THROW(format_profile(tank, "p.csv", run, t, "csv"), fem::NumericalError);
    EXPECT_THROW(format_profile(tank, "p.csv", run, t, "json"), fem::NumericalError);
}
