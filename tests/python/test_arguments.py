"""Every function of the slosh package, called with bad arguments of every kind (a wrong type,
NaN, a bare number where a unit belongs, a missing file, a fill beyond the tank, a value out of
range), raises the package's own exception with a one-line message: never the binding's
TypeError, never a crash (a crash would end this process, and the test with it). And without
NumPy, `import slosh` fails at once, saying so.

Run by ctest (PythonModule) with PYTHONPATH the build's package folder."""

import inspect
import math
import os
import re
import subprocess
import sys
import venv
from pathlib import Path

import numpy as np
import pytest

import slosh

SOURCE = Path(os.environ.get("SLOSH_SOURCE_DIR", Path(__file__).resolve().parents[2]))
CYLINDER = str(SOURCE / "cases" / "cylinder-flat.toml")  # R = 1 m, flat bottom, 4 m tall
MISSING = str(SOURCE / "cases" / "no-such-case.toml")
BAFFLED = str(SOURCE / "cases" / "cylinder-baffled.toml")  # the cylinder with damping
SHAPES = str(SOURCE / "cases" / "shapes" / "rigid-body.toml")
VEHICLE = str(SOURCE / "cases" / "vehicles" / "example.toml")
NAN = float("nan")

# Valid arguments, cheap ones: a bad value in one argument is the only mistake of a call.
VALID = {"case": CYLINDER, "fills": ["1 m"], "fill": "1 m", "orders": [1], "modes": 1,
         "preset": "coarse", "element_order": 0, "acceleration": "", "fill_range": "",
         "table_rows": False, "tolerance": 0.0, "jobs": 1, "units": "", "accelerations": None,
         "path": CYLINDER, "case_path": CYLINDER, "force": False, "shapes": SHAPES,
         "model": VEHICLE, "liquid": "fem", "frame": "vehicle", "wave_amplitude": ""}
# Where a function needs another valid value: damping() refuses a case without damping.
VALID_FOR = {"damping": {"case": BAFFLED}}

# Bad values of every kind per argument: wrong types, NaN, numbers without their unit, missing
# files, fills beyond the tank (4 m tall, 12.57 m^3), out-of-range and unknown values.
NOT_A_NUMBER = [None, "5", b"5", [1], {"a": 1}, object(), True, NAN, 2.5, np.float64(2.5)]
BAD = {
    "case": [42, None, 1.5, NAN, b"cases/cylinder-flat.toml", [CYLINDER], MISSING,
             str(SOURCE / "cases")],
    "path": [42, None, NAN, b"x.toml", MISSING, str(SOURCE / "cases")],
    "case_path": [42, None, NAN, MISSING],
    "fills": [1.5, NAN, [1.5], [NAN], ["nan m"], ["inf m"], ["9 m"], ["-1 m"], ["150 %"],
              ["20 m^3"], [None], [b"1 m"], ["1,5 m"], ["1 parsec"], [], {"a": 1}, object()],
    "fill": [1.5, NAN, "nan m", "9 m", "-1 m", "150 %", "1e400 m", "", None, b"1 m", ["1 m"],
             object()],
    "orders": [1.5, NAN, "0,1", [None], [-1], [10**12], [1.5], [], object()],
    "modes": NOT_A_NUMBER + [0, -1, 10**12],
    "element_order": NOT_A_NUMBER + [-1, 99],
    "jobs": NOT_A_NUMBER + [-1, 10**6],
    "preset": [5, None, NAN, b"coarse", "huge", ["coarse"]],
    "units": [5, None, NAN, "cgs"],
    "acceleration": [9.8, NAN, "nan m/s^2", "9.8", "1 parsec", None, ["1 g0"], object()],
    "accelerations": [9.8, NAN, ["nan m/s^2"], [9.8], [None], "1 g0,2 g0", ["1 parsec"],
                      object()],
    "fill_range": [5, NAN, None, "1 m:2 m", "1 m:9 m:1 m", "nan m:1 m:0.1 m", "2 m:1 m:0.1 m",
                   "1 m:2 m:0 m", ["1 m:2 m:1 m"]],
    "table_rows": ["yes", 1, None, NAN, True],  # True: the cylinder has no table to take rows of
    "tolerance": ["1e-3", None, NAN, math.inf, -1.0, 0.5, True, [1e-3]],
    "output_dir": [42, None, NAN, os.path.join(CYLINDER, "report")],  # under a file
    "force": ["yes", 1, None, NAN],
    # A case file is no shapes file, nor a vehicle file.
    "shapes": [42, None, NAN, b"x.toml", MISSING, CYLINDER, str(SOURCE / "cases")],
    "model": [42, None, NAN, b"x.toml", MISSING, CYLINDER, str(SOURCE / "cases")],
    "liquid": [5, None, NAN, "water", ["fem"]],
    "frame": [5, None, NAN, "rocket", ["vehicle"]],
    "wave_amplitude": [0.05, NAN, "nan m", "0 m", "-1 m", "0.05", "1 kg", None, ["0.05 m"]],
}


def case_method(case, fill):
    return slosh.load_case(case).fill_height_m(fill)


FUNCTIONS = [slosh.load_case, case_method, slosh.modes, slosh.sweep, slosh.analog,
             slosh.damping, slosh.lagrange, slosh.vehicle, slosh.write_report]


def parameters(function):
    return [p for p in inspect.signature(function).parameters.values()
            if p.kind is not p.VAR_KEYWORD]


def test_every_function_and_argument_has_bad_values():
    """A function or argument added to the package without bad values here fails this test."""
    public = {name for name in slosh.__all__ if inspect.isfunction(getattr(slosh, name))}
    assert public == {f.__name__ for f in FUNCTIONS} - {"case_method"}
    assert [p.name for p in parameters(slosh.Case.fill_height_m)] == ["self", "fill"]
    for function in FUNCTIONS:
        for p in parameters(function):
            assert p.name in BAD, f"{function.__name__}({p.name}=...) has no bad values"


CALLS = [(f, p.name, value) for f in FUNCTIONS for p in parameters(f) for value in BAD[p.name]]


def call_id(call):
    function, name, value = call
    return f"{function.__name__}-{name}={value!r:.40}"


@pytest.mark.parametrize("call", CALLS, ids=[call_id(c) for c in CALLS])
def test_a_bad_argument_raises_the_package_exception(call, tmp_path):
    function, name, value = call
    valid = {**VALID, **VALID_FOR.get(function.__name__, {})}
    arguments = {p.name: valid.get(p.name) for p in parameters(function)}
    if "output_dir" in arguments:
        arguments["output_dir"] = str(tmp_path / "report")
    arguments[name] = value
    with pytest.raises(Exception) as raised:
        function(**arguments)
    e = raised.value
    assert not isinstance(e, TypeError), f"{type(e).__name__}: {e}"
    expected = slosh.OutputError if name == "output_dir" and isinstance(value, str) \
        else slosh.InputError
    assert isinstance(e, expected), f"{type(e).__name__}: {e}"
    message = str(e)
    assert message and "\n" not in message


def test_the_messages_name_the_argument_and_say_what_is_wrong():
    case = slosh.load_case(CYLINDER)
    expected = [
        (lambda: slosh.modes(case, fills=[1.5]), "fills: '1.5' has no unit"),
        (lambda: slosh.modes(case, fills="nan m"), "fills: 'nan m' is not a finite number"),
        (lambda: slosh.analog(case, "9 m"), "fill height 9 m is at or above the tank top z=4 m"),
        (lambda: slosh.analog(case, "150 %"), "fill: '150 %' fills the tank or more"),
        (lambda: slosh.modes(case, modes=2.5), "modes: 2.5 is not an integer (type float)"),
        (lambda: slosh.sweep(case, "1 m", tolerance=NAN), "tolerance: nan is not a finite number"),
        (lambda: slosh.sweep(case, "1 m", jobs=-1), "jobs: give 1..256 threads (0: every core)"),
        (lambda: slosh.analog(case, "1 m", acceleration=9.8), "acceleration: '9.8' has no unit"),
        (lambda: slosh.modes(42), "case: 42 is not a slosh.Case, a slosh.Tank nor a case file name (type int)"),
        (lambda: slosh.load_case(MISSING), "no-such-case.toml: cannot open file (no such file)"),
        (lambda: slosh.sweep(case, table_rows="yes"), "table_rows: 'yes' is not True or False"),
    ]
    raised_messages = []
    for call, message in expected:
        with pytest.raises(slosh.InputError) as raised:
            call()
        assert message in str(raised.value)
        raised_messages.append(str(raised.value))
    # docs/python.md, "Errors", quotes messages ("..." for the rest of one): each is one of these.
    docs = (SOURCE / "docs" / "python.md").read_text()
    section = " ".join(docs[docs.index("## Errors"):].split("\n## ")[0].split())
    quoted = re.findall(r'"([a-z_]+: [^"]+)"', section)
    assert len(quoted) >= 3, quoted
    for q in quoted:
        head = q.split("...")[0]
        assert any(m.startswith(head) or head in m for m in raised_messages), q


def test_range_is_the_old_name_of_fill_range():
    case = slosh.load_case(CYLINDER)
    new = slosh.sweep(case, fill_range="1 m:2 m:1 m", modes=1, preset="coarse", jobs=1)
    with pytest.warns(DeprecationWarning, match="fill_range"):
        old = slosh.sweep(case, range="1 m:2 m:1 m", modes=1, preset="coarse", jobs=1)
    assert list(new) == list(old)
    assert all(np.array_equal(new[k], old[k]) for k in new)
    assert np.array_equal(new["surface_height_m"], [1.0, 2.0])
    with pytest.raises(slosh.InputError, match="not both"):
        slosh.sweep(case, fill_range="1 m:2 m:1 m", range="1 m:2 m:1 m")
    # A misspelt keyword is Python's own TypeError naming it, as for any Python function.
    with pytest.raises(TypeError, match="'fill_rnge'"):
        slosh.sweep(case, fill_rnge="1 m:2 m:1 m")


def test_import_without_numpy_fails_at_once_saying_so(tmp_path):
    """An interpreter without NumPy (a virtual environment without the system's packages) gets
    an ImportError naming NumPy at `import slosh`, not at the first call."""
    bare = tmp_path / "bare"
    venv.create(bare, system_site_packages=False, with_pip=False)
    python = str(bare / "bin" / "python")
    env = dict(os.environ, PYTHONPATH=str(Path(slosh.__file__).parents[1]))
    probe = subprocess.run([python, "-c", "import numpy"], capture_output=True, text=True,
                           env=env, cwd=tmp_path)
    assert probe.returncode != 0, "the bare environment has NumPy: the test proves nothing"
    run = subprocess.run([python, "-c", "import slosh"], capture_output=True, text=True,
                         env=env, cwd=tmp_path, timeout=60)
    assert run.returncode != 0
    last = run.stderr.strip().splitlines()[-1]
    assert last.startswith("ImportError: slosh needs NumPy"), run.stderr
    assert "python3-numpy" in last and "pip install numpy" in last
