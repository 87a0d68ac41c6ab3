"""slosh: propellant slosh in axisymmetric tanks (FEM modes, mechanical analog, sweeps, reports),
the same library as the `slosh` command line. Results are dicts of NumPy arrays whose keys carry
their unit (frequency_hz, slosh_mass_kg, ...). docs/python.md shows it in use.

Every mistake in an argument raises slosh.InputError (a ValueError) with the command line's
message; the other failures raise ContourError, MeshError, NumericalError, OutputError or
ResourceError, as the command line's exit codes tell them apart."""

import sys as _sys
import warnings as _warnings

try:
    import numpy as _numpy  # noqa: F401  (the results are NumPy arrays)
except ImportError as _missing:
    raise ImportError(
        f"slosh needs NumPy, which this Python ({_sys.executable}) cannot import ({_missing}): "
        "install it (Debian: apt-get install python3-numpy; else: pip install numpy)"
    ) from None

from . import _arguments as _check
from . import _results
from . import _slosh
from ._slosh import (Case, ContourError, InputError, MeshError, NumericalError, OutputError,
                     ResourceError)
from .tank import Tank

__version__ = _slosh.__version__
__all__ = ["Case", "ContourError", "InputError", "MeshError", "NumericalError", "OutputError",
           "ResourceError", "Tank", "analog", "damping", "lagrange", "load_case", "modes", "sweep",
           "vehicle", "write_report"]


def load_case(path):
    """Reads a TOML case file; returns a slosh.Case."""
    return _slosh.load_case(_check.path(path, "path"))


def _fill_height_m(self, fill):
    """The height (m) of a fill given as a height, volume, mass or percent ("40 %")."""
    return _slosh.fill_height_m(self, _check.quantity(fill, "fill"))


Case.fill_height_m = _fill_height_m


def _fills(fills):
    return None if fills is None else _check.quantities(fills, "fills")


def _modes(case, fills, orders, n_modes, preset, element_order, acceleration, wave_amplitude):
    return _results.Fills(_slosh.modes(
        _check.case(case), _fills(fills), _check.integers(orders, "orders"),
        _check.integer(n_modes, "modes"), _check.text(preset, "preset"),
        _check.integer(element_order, "element_order"),
        _check.quantity(acceleration, "acceleration"),
        _check.quantity(wave_amplitude, "wave_amplitude")))


def modes(case, fills=None, orders=(1,), modes=5, preset="medium", element_order=0,
          acceleration="", wave_amplitude=""):
    """Modes at each fill (texts with units; None: the case's own fills), as `slosh modes
    --format json`. `acceleration` ("1 g0", "9.8 m/s^2") overrides the case's. For a case with a
    kinematic viscosity or ring baffles, each mode's damping ratios too (`wave_amplitude`, a
    length such as "0.05 m", as `--wave-amplitude`; "": the amplitude-free form)."""
    return _modes(case, fills, orders, modes, preset, element_order, acceleration, wave_amplitude)


def damping(case, fills=None, orders=(1,), modes=5, preset="medium", element_order=0,
            acceleration="", wave_amplitude=""):
    """The damping ratio of every mode at each fill, as `slosh modes` gives it for a case with a
    kinematic viscosity (the wall's Stokes layer) or ring baffles (their drag at
    `wave_amplitude`, "": the amplitude-free form): the result of `modes()`, refused for a case
    with neither. The sweep's damping columns carry their error estimates."""
    result = _modes(case, fills, orders, modes, preset, element_order, acceleration,
                    wave_amplitude)
    if result["damping_method"] == "none":
        raise InputError(f"case: {result['case']} has no damping: give its liquid a "
                         "kinematic_viscosity or the tank ring baffles")
    return result


def sweep(case, fills=None, fill_range="", table_rows=False, modes=5, orders=(1,), preset="",
          element_order=0, tolerance=0.0, jobs=0, units="", accelerations=None, **aliases):
    """The analog over fills, one NumPy array per `slosh sweep` column (in the case's unit system,
    or `units`: "si" or "us"). Fills: `fills` (texts with units), `fill_range` ("1 m:3 m:0.5 m")
    or `table_rows`; none of them: the case's own. `accelerations` (texts with units): the sweep
    at each in turn, as `slosh sweep --accel`, the acceleration in the first column. `preset`
    "": as the command line, the report's preset for table rows, else "medium".

    `range=` is the old name of `fill_range=` (it shadowed Python's range), kept as an alias."""
    if "range" in aliases:
        if fill_range:
            raise InputError("give fill_range or its old name range, not both")
        _warnings.warn("slosh.sweep(range=...) is now fill_range=...", DeprecationWarning,
                       stacklevel=2)
        fill_range = aliases.pop("range")
    if aliases:
        raise TypeError(f"sweep() got an unexpected keyword argument '{next(iter(aliases))}'")
    table_rows = _check.flag(table_rows, "table_rows")
    if _check.text(preset, "preset") == "":
        preset = _slosh.report_preset if table_rows else "medium"
    return _results.Columns(_slosh.sweep(
        _check.case(case), _fills(fills), _check.quantity(fill_range, "fill_range"), table_rows,
        _check.integer(modes, "modes"), _check.integers(orders, "orders"),
        _check.text(preset, "preset"), _check.integer(element_order, "element_order"),
        _check.real(tolerance, "tolerance"), _check.integer(jobs, "jobs"),
        _check.text(units, "units"),
        [] if accelerations is None else _check.quantities(accelerations, "accelerations")))


def analog(case, fill, modes=5, preset="medium", element_order=0, jobs=0, acceleration=""):
    """The m = 1 mechanical analog at one fill (SI) with its error estimates: the columns of
    `slosh sweep --units si` (frequency_N_hz, slosh_mass_N_kg, slosh_depth_N_m, ...) as numbers,
    and `modes`, the same per mode as arrays. `acceleration` ("1 g0", "9.8 m/s^2") overrides the
    case's."""
    return _results.Analog(_slosh.analog(
        _check.case(case), _check.quantity(fill, "fill"), _check.integer(modes, "modes"),
        _check.text(preset, "preset"), _check.integer(element_order, "element_order"),
        _check.integer(jobs, "jobs"), _check.quantity(acceleration, "acceleration")))


def lagrange(case, fill, shapes, modes=3, preset="medium", units=""):
    """The propellant's mass and stiffness matrices A, B, B_g at one fill in the coordinates of the
    shapes file `shapes`, as `slosh lagrange --format json`: NumPy arrays over `coordinates`
    (units in `coordinate_units`), each entry's unit in `units_A`, ..., with the FEM error
    estimates (`A_error`), the report's method (`A_report_method`) and `named_terms`. `units`:
    "si" or "us" (default the case's own)."""
    return _results.Matrices(_slosh.lagrange(
        _check.case(case), _check.quantity(fill, "fill"), _check.path(shapes, "shapes"),
        _check.integer(modes, "modes"), _check.text(preset, "preset"),
        _check.text(units, "units")))


def vehicle(model, liquid="fem", frame="vehicle", modes=10, preset="medium", units=""):
    """The coupled modes of the vehicle file `model` with its tanks' liquid as `liquid` (fem,
    lagrangian, analog, frozen or all), the axial acceleration along the vehicle or fixed in
    space (`frame`), as `slosh vehicle --format json`: per representation (`runs`, by name) the
    lowest `modes` frequencies with their beam-discretisation error estimates (NaN where there
    is none: null in the CLI's JSON), shares and shapes."""
    return _results.Vehicle(_slosh.vehicle(
        _check.path(model, "model"), _check.text(liquid, "liquid"), _check.text(frame, "frame"),
        _check.integer(modes, "modes"), _check.text(preset, "preset"),
        _check.text(units, "units")))


def write_report(case_path, output_dir, preset=_slosh.report_preset, modes=5, jobs=0,
                 force=False):
    """Writes the verification report into `output_dir` (as `slosh report`); returns its
    one-line message."""
    return _slosh.write_report(_check.path(case_path, "case_path"),
                               _check.path(output_dir, "output_dir"), _check.text(preset, "preset"),
                               _check.integer(modes, "modes"), _check.integer(jobs, "jobs"),
                               _check.flag(force, "force"))
