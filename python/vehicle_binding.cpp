// slosh.vehicle(): the coupled modes of `slosh vehicle` with their error estimates as NumPy
// arrays (verify/vehicle: vehicle_modes and beam_discretisation_errors, the command's own calls).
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
#include "verify/cases/unit_system.hpp"
#include "verify/commands/commands.hpp"
#include "verify/commands/vehicle_setup.hpp"
#include "verify/vehicle/vehicle_discretisation.hpp"
#include "verify/vehicle/vehicle_model.hpp"

namespace py = pybind11;

namespace slosh::python {

using verify::InputError;

/// `slosh vehicle --format json` as a dict: per representation of the liquid (`liquid`: fem,
/// lagrangian, analog, frozen or all) the vehicle's lowest `modes` elastic modes, their
/// frequencies with the beam-discretisation error estimates (NaN where the CLI prints none), mass
/// and energy shares and shapes, from verify/vehicle (vehicle_modes, beam_discretisation_errors:
/// the command's own calls).
py::dict vehicle(const std::string& model, const std::string& liquid, const std::string& frame,
                 int n_modes, const std::string& preset, const std::string& units) {
    verify::VehicleOptions o;
    o.model = model;
    o.liquid = liquid;
    o.frame = frame;
    o.modes = n_modes;
    o.preset = preset;
    o.units = units;
    o.format = "json";
    std::optional<verify::VehicleSetup> checked;
    try {
        checked.emplace(verify::vehicle_setup(o));
    } catch (const InputError& e) {
        // The command's messages name its options; here the arguments of the same names.
        std::string m = e.what();
        for (const char* option : {"--modes", "--liquid", "--frame", "--preset", "--units"})
            for (auto at = m.find(option); at != std::string::npos; at = m.find(option, at))
                m.erase(at, 2);
        throw InputError(m);
    }
    const verify::VehicleSetup& setup = *checked;
    const verify::VehicleModel& v = setup.model;
    const verify::UnitSystem& system = setup.system;
    const bool us = system.name == "us";
    const std::string Ls = us ? "_in" : "_m", Ms = us ? "_slug" : "_kg";
    const verify::DisplayUnit &L = system.length, &Mu = system.mass, &Au = system.acceleration;
    const std::size_t listed = static_cast<std::size_t>(n_modes);
    std::optional<verify::VehicleModes> solution;
    std::vector<verify::FrequencyErrors> errors;
    {
        py::gil_scoped_release release;
        solution.emplace(verify::vehicle_modes(v, setup.settings, setup.kinds, setup.frame));
        for (const auto& r : solution->runs)
            errors.push_back(verify::beam_discretisation_errors(v, solution->tanks, r, listed));
    }
    verify::VehicleModes& solved = *solution;
    py::dict out;
    out["vehicle"] = v.name;
    out["file"] = v.path;
    out["conventions"] = verify::vehicle_conventions(L.symbol, Mu.symbol, setup.frame);
    out["frequency_error_method"] = verify::beam_error_method();
    out[py::str(us ? "axial_acceleration_ft_per_s2" : "axial_acceleration_m_per_s2")] =
        Au.from_si(v.axial_acceleration);
    out[py::str("reference_z" + Ls)] = L.from_si(v.reference_z);
    out[py::str("structure_mass" + Ms)] = Mu.from_si(solved.structure_mass);
    py::list tanks;
    for (std::size_t i = 0; i < solved.tanks.size(); ++i) {
        const auto& k = solved.tanks[i];
        py::dict t;
        t["name"] = k.name;
        t["case"] = v.tanks[i].case_path;
        t["fill"] = v.tanks[i].fill_text;
        t[py::str("fill_height" + Ls)] = L.from_si(k.fill_height);
        t[py::str("liquid_mass" + Ms)] = Mu.from_si(k.liquid_mass);
        t["beam"] = v.beams[static_cast<std::size_t>(k.beam)].name;
        std::vector<double> hz;
        for (double kappa : k.kappa)
            hz.push_back(std::sqrt(v.axial_acceleration * kappa) / (2 * M_PI));
        t["tank_fixed_slosh_hz"] = to_array(hz);
        tanks.append(t);
    }
    out["tanks"] = tanks;
    py::dict runs;
    for (std::size_t ri = 0; ri < solved.runs.size(); ++ri) {
        const verify::VehicleRun& r = solved.runs[ri];
        const std::size_t shown = std::min(r.modes.size(), listed);
        std::vector<double> f, err, omega, mass, structure;
        py::array_t<double> shares(
            {static_cast<py::ssize_t>(shown), static_cast<py::ssize_t>(solved.tanks.size())});
        py::array_t<double> shapes(
            {static_cast<py::ssize_t>(shown), static_cast<py::ssize_t>(r.labels.size())});
        auto sh = shares.mutable_unchecked<2>();
        auto sp = shapes.mutable_unchecked<2>();
        for (std::size_t m = 0; m < shown; ++m) {
            const fem::CoupledMode& md = r.modes[m];
            f.push_back(md.frequency);
            err.push_back(m < errors[ri].hz.size() ? errors[ri].hz[m] : std::nan(""));
            omega.push_back(std::sqrt(md.omega2));
            mass.push_back(Mu.from_si(md.generalized_mass));
            structure.push_back(md.structure_share);
            for (std::size_t k = 0; k < md.tank_shares.size(); ++k)
                sh(m, k) = md.tank_shares[k];
            // Deflections per output length unit, rotations for a deflection of one: as the CLI.
            for (std::size_t i = 0; i < r.labels.size(); ++i)
                sp(m, i) = r.units[i] == "rad" ? md.shape(static_cast<Eigen::Index>(i)) * L.si
                                               : md.shape(static_cast<Eigen::Index>(i));
        }
        py::list names, coordinate_units;
        for (std::size_t i = 0; i < r.labels.size(); ++i) {
            names.append(r.labels[i]);
            coordinate_units.append(r.units[i] == "rad" ? std::string("rad") : L.symbol);
        }
        py::dict jr;
        jr["coordinates"] = names;
        jr["coordinate_units"] = coordinate_units;
        jr["frequency_hz"] = to_array(f);
        jr["frequency_error_hz"] = to_array(err);
        jr["frequency_error_note"] = errors[ri].why_not;
        jr["omega_rad_per_s"] = to_array(omega);
        jr[py::str("generalized_mass" + Ms)] = to_array(mass);
        jr["structure_share"] = to_array(structure);
        jr["tank_slosh_shares"] = shares;
        jr["shape"] = shapes;
        runs[py::str(verify::liquid_name(r.kind))] = jr;
    }
    out["runs"] = runs;
    return out;
}

} // namespace slosh::python
