"""The slosh Python module (python/slosh_module.cpp): closed forms of the flat-bottom cylinder,
the CLI's JSON to the last printed digit, sweeps and the analog as NumPy arrays with units in
their keys, reports, and the docs/python.md example run as written.

Run by ctest (PythonModule) with PYTHONPATH the build's package folder (build/python),
SLOSH_BINARY the slosh executable and SLOSH_SOURCE_DIR the source tree."""

import json
import math
import os
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import slosh

SOURCE = Path(os.environ.get("SLOSH_SOURCE_DIR", Path(__file__).resolve().parents[2]))
BINARY = os.environ.get("SLOSH_BINARY", "slosh")
CYLINDER = str(SOURCE / "cases" / "cylinder-flat.toml")  # R = 1 m, flat bottom

# Zeros e_mn of J_m' (Abramowitz and Stegun, Handbook of Mathematical Functions, Table 9.5),
# 10 significant digits.
BESSEL_DERIVATIVE_ROOTS = {(0, 1): 3.831705970, (1, 1): 1.841183781, (1, 2): 5.331442774,
                           (2, 1): 3.054236928}
# The ten published digits above: relative 1e-9 of the root, which tanh passes on no larger.
PUBLISHED_DIGITS = 1e-9
# The "fine" preset reaches 1e-8 relative on this cylinder for m = 0..3, n = 1..5 (issue 2
# acceptance, tests/fem/test_exact_solutions.cpp); FEM eigenvalues are upper bounds.
FINE_PRESET_ACCURACY = 1e-8


def exact_kappa(m, n, radius, height):
    """kappa_mn = (e_mn / a) tanh(e_mn h / a) of the flat-bottom cylinder, 1/m."""
    e = BESSEL_DERIVATIVE_ROOTS[(m, n)]
    return e / radius * math.tanh(e * height / radius)


def test_load_case_reads_the_case_in_si():
    case = slosh.load_case(CYLINDER)
    assert case.name == "cylinder-flat"
    assert case.length_unit == "m"
    assert case.density_kg_per_m3 == 1000.0
    assert case.axial_acceleration_m_per_s2 == pytest.approx(9.80665, rel=1e-15)
    assert np.array_equal(case.fills_m, [0.25, 1.0, 3.0])
    # A fill by volume: pi R^2 h of the flat cylinder, so pi m^3 is h = 1 m (issue 13's 1e-9).
    assert case.fill_height_m(f"{math.pi:.17g} m^3") == pytest.approx(1.0, rel=1e-9)


def test_modes_reproduce_the_bessel_roots():
    case = slosh.load_case(CYLINDER)
    result = slosh.modes(case, fills=["1 m", "0.25 m"], orders=[0, 1, 2], modes=2, preset="fine")
    assert [f["fill_height_m"] for f in result["fills"]] == [1.0, 0.25]
    checked = 0
    for fill in result["fills"]:
        a, h = fill["surface_radius_m"], fill["fill_height_m"]
        assert a == pytest.approx(1.0, rel=1e-12)  # the wall is a straight line at r = 1 m
        assert fill["liquid_volume_m3"] == pytest.approx(math.pi * h, rel=1e-12)
        md = fill["modes"]
        for m, n, kappa, lam, f in zip(md["m"], md["n"], md["kappa_per_m"], md["lambda"],
                                       md["frequency_hz"]):
            if (m, n) not in BESSEL_DERIVATIVE_ROOTS:
                continue
            exact = exact_kappa(m, n, a, h)
            rel = kappa / exact - 1
            assert abs(rel) < FINE_PRESET_ACCURACY + PUBLISHED_DIGITS, (m, n, h)
            assert rel > -PUBLISHED_DIGITS, "upper bound violated"
            assert lam == pytest.approx(math.sqrt(kappa * a), rel=1e-15)
            assert f == pytest.approx(math.sqrt(kappa * 9.80665) / (2 * math.pi), rel=1e-15)
            checked += 1
    assert checked == 2 * 4


def test_modes_match_the_cli_json_to_the_last_digit(tmp_path):
    args = ["--fill", "1 m", "--fill", "50 %", "--orders", "0,1", "--modes", "3",
            "--preset", "coarse", "--format", "json"]
    cli = json.loads(subprocess.run([BINARY, "modes", "--case", CYLINDER, *args], check=True,
                                    capture_output=True, text=True).stdout)
    case = slosh.load_case(CYLINDER)
    py = slosh.modes(case, fills=["1 m", "50 %"], orders=[0, 1], modes=3, preset="coarse")
    assert py["case"] == cli["case"]
    assert py["element_order"] == cli["element_order"]
    assert py["axial_acceleration_m_per_s2"] == cli["axial_acceleration_m_per_s2"]
    assert len(py["fills"]) == len(cli["fills"]) == 2
    for pf, cf in zip(py["fills"], cli["fills"]):
        # JSON prints each double to round trip, so equal digits are equal doubles.
        for key in ("fill_height_m", "surface_radius_m", "liquid_volume_m3", "triangles",
                    "unknowns"):
            assert pf[key] == cf[key], key
        assert len(cf["modes"]) == len(pf["modes"]["m"]) == 6
        for k, cm in enumerate(cf["modes"]):
            for key in ("m", "n", "kappa_per_m", "lambda", "omega_rad_per_s", "frequency_hz",
                        "residual"):
                assert pf["modes"][key][k] == cm[key], (key, k)


def test_analog_matches_the_cylinder_closed_forms():
    case = slosh.load_case(CYLINDER)
    a = slosh.analog(case, "1 m", modes=3, preset="fine", jobs=1)
    R, h = 1.0, 1.0
    assert a["liquid_mass_kg"] == pytest.approx(1000 * math.pi * R * R * h, rel=1e-9)
    md = a["modes"]
    assert list(md["n"]) == [1, 2, 3]
    for k, n in enumerate((1, 2)):
        e = BESSEL_DERIVATIVE_ROOTS[(1, n)]
        fraction = 2 * math.tanh(e * h / R) / (e * (e * e - 1) * h / R)
        depth = 2 * R / e * math.tanh(e * h / (2 * R))
        # tests/fem/test_analog.cpp: the fine preset holds mass and depth to 1e-6 relative.
        assert md["slosh_mass_kg"][k] == pytest.approx(fraction * a["liquid_mass_kg"], rel=1e-6)
        assert md["slosh_depth_m"][k] == pytest.approx(depth, rel=1e-6)
        # Each estimate is an error bar, not zero and not larger than the value.
        assert 0 < md["slosh_mass_error_kg"][k] < md["slosh_mass_kg"][k]
    assert np.allclose(md["pendulum_length_m"], 9.80665 / md["omega_rad_per_s"] ** 2,
                       rtol=1e-12)


def test_sweep_columns_are_the_cli_csv_columns_as_arrays():
    case = slosh.load_case(CYLINDER)
    s = slosh.sweep(case, fills=["0.5 m", "1 m"], modes=2, preset="coarse", jobs=1)
    cli = subprocess.run([BINARY, "sweep", "--case", CYLINDER, "--fills", "0.5 m,1 m",
                          "--modes", "2", "--preset", "coarse", "-j", "1", "--quiet"],
                         check=True, capture_output=True, text=True).stdout.splitlines()
    header = cli[0].split(",")
    assert list(s.keys()) == header
    for key in s:
        assert isinstance(s[key], np.ndarray) and s[key].shape == (2,), key
    rows = [[float(x) for x in line.split(",")] for line in cli[1:]]
    for j, key in enumerate(header):
        for i in range(2):
            # The CSV prints 10 significant digits.
            assert s[key][i] == pytest.approx(rows[i][j], rel=5e-10, abs=1e-300), key
    assert np.array_equal(s["surface_height_m"], [0.5, 1.0])


def test_bad_input_raises_the_cli_error_classes():
    case = slosh.load_case(CYLINDER)
    with pytest.raises(slosh.InputError, match="unit"):
        slosh.modes(case, fills=["1 parsec"])
    with pytest.raises(slosh.InputError):
        slosh.load_case(str(SOURCE / "cases" / "no-such-case.toml"))
    with pytest.raises(ValueError):  # InputError is a ValueError
        slosh.modes(case, preset="huge")


def test_write_report(tmp_path):
    out = tmp_path / "report"
    message = slosh.write_report(CYLINDER, str(out), preset="coarse", modes=2, jobs=1)
    assert "report.html" in message
    assert (out / "report.html").stat().st_size > 0
    assert (out / "report.md").is_file()


def run_fresh(script, args, timeout):
    """Runs `script` in a new interpreter (neither slosh nor numpy imported yet) with `args` as
    sys.argv[1:]; a hang fails the test after `timeout` seconds instead of stalling the suite."""
    try:
        return subprocess.run([sys.executable, "-c", script, *args], capture_output=True,
                              text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        pytest.fail(f"no answer within {timeout} s from: {script}")


WRITE_REPORT = """
import sys, slosh
try:
    slosh.write_report(sys.argv[1], sys.argv[2], preset="coarse", modes=1, jobs=1,
                       force=sys.argv[3] == "force")
except slosh.OutputError as e:
    print("OutputError:", e)
"""


def test_write_report_never_writes_through_a_link_nor_trusts_a_marker_naming_outside(tmp_path):
    """The hostile-inputs probes: D/data -> ../outside with force used to write the report into
    outside/; a marker naming an absolute path used to loop forever."""
    outside = tmp_path / "outside"
    outside.mkdir()
    theirs = outside / "sweep.csv"
    theirs.write_text("the user's sweep\n")
    linked = tmp_path / "linked"
    linked.mkdir()
    (linked / "data").symlink_to("../outside", target_is_directory=True)
    marked = tmp_path / "marked"
    marked.mkdir()
    (marked / ".slosh-report").write_text(f"slosh report\n{theirs}\n")
    for folder, force, refusal in ((linked, "force", "data is a symbolic link to ../outside"),
                                   (linked, "", "data is a symbolic link"),
                                   (marked, "", "holds files slosh did not write")):
        run = run_fresh(WRITE_REPORT, [CYLINDER, str(folder), force], timeout=120)
        assert run.returncode == 0, run.stderr
        assert refusal in run.stdout, (folder, force, run.stdout)
    assert [p.name for p in outside.iterdir()] == ["sweep.csv"]
    assert theirs.read_text() == "the user's sweep\n"
    assert sorted(p.name for p in linked.iterdir()) == ["data"]
    assert sorted(p.name for p in marked.iterdir()) == [".slosh-report"]


FIRST_CALLS_AT_ONCE = """
import sys, threading
import slosh
case = slosh.load_case(sys.argv[1])
start = threading.Barrier(2)
found = []
def first_call():
    start.wait()
    found.append(slosh.modes(case, fills=["1 m"], modes=1, preset="coarse")["fills"][0])
threads = [threading.Thread(target=first_call) for _ in range(2)]
for t in threads:
    t.start()
for t in threads:
    t.join()
print(len(found), found[0]["modes"]["kappa_per_m"][0] == found[1]["modes"]["kappa_per_m"][0])
"""
# Fresh interpreters tried: the deadlock needs the second thread to come back from its solve while
# the first is still importing numpy, which not every try gives.
FIRST_CALL_TRIES = 5


def test_two_threads_first_modes_calls_at_once_both_finish():
    """Two threads' first slosh.modes() used to deadlock: one holding the GIL, waiting for the
    function-local static (pybind11's NumPy API) the other was initialising by importing numpy."""
    for _ in range(FIRST_CALL_TRIES):
        run = run_fresh(FIRST_CALLS_AT_ONCE, [CYLINDER], timeout=120)
        assert run.returncode == 0, run.stderr
        assert run.stdout.split() == ["2", "True"]


def python_blocks(markdown):
    return re.findall(r"```python\n(.*?)```", markdown, flags=re.S)


def test_the_docs_example_runs(tmp_path, monkeypatch, capsys):
    """docs/python.md's code, run as written, so that it cannot rot."""
    blocks = python_blocks((SOURCE / "docs" / "python.md").read_text())
    assert blocks, "docs/python.md has no python code block"
    monkeypatch.chdir(SOURCE)
    namespace = {}
    for block in blocks:
        exec(compile(block, "docs/python.md", "exec"), namespace)
    # The study's table: one row per aspect ratio, each tank's own first slosh mass, a part of
    # its 2000 kg of liquid.
    study = namespace["study"]
    masses = study["slosh_mass_1_kg"]
    assert len(masses) == len(study["dome_aspect_ratio"]) >= 3
    assert np.all(np.diff(masses) != 0)
    assert np.all((masses > 0) & (masses < study["liquid_mass_kg"]))
    printed = capsys.readouterr().out
    assert "slosh_mass_1_kg" in printed
    # The sentence after the example states the run's numbers: each one equals the run's value
    # rounded to the digits it is printed with.
    text = " ".join((SOURCE / "docs" / "python.md").read_text().split())
    stated = {
        "fill_height_m": r"fill heights ([\d., and]+) m",
        "slosh_mass_1_kg": r"first slosh masses ([\d., and]+) kg",
        "slosh_mass_1_error_kg": r"estimated errors ([\d., and]+) kg",
        "frequency_1_hz": r"kg\) at ([\d., and]+) Hz",
    }
    for column, pattern in stated.items():
        found = re.search(pattern, text)
        assert found, f"docs/python.md states no {column}"
        numbers = re.findall(r"\d+\.\d+", found.group(1))
        assert len(numbers) == len(study[column]), column
        for shown, value in zip(numbers, study[column]):
            half_digit = 0.5 * 10.0 ** -len(shown.split(".")[1])
            assert abs(float(shown) - value) <= half_digit * (1 + 1e-9), (column, shown, value)


def test_the_documented_analog_keys_are_the_keys():
    """docs/python.md's row for analog() names every key it returns, and no other: the sweep's
    columns, the keys it names beside them, and those of `modes`."""
    row = next(line for line in (SOURCE / "docs" / "python.md").read_text().splitlines()
               if line.startswith("| `analog("))
    top, modes = row.split("and `modes`:")
    assert '`sweep(case, [fill], units="si")`' in top
    documented_top = set(re.findall(r"`([a-z0-9_]+)`", top.split("|")[2]))
    documented_modes = set(re.findall(r"`([a-z0-9_]+)`", modes))
    case = slosh.load_case(CYLINDER)
    a = slosh.analog(case, "1 m", modes=2, preset="coarse", jobs=1)
    columns = slosh.sweep(case, ["1 m"], modes=2, preset="coarse", jobs=1, units="si")
    assert documented_top.isdisjoint(columns)
    assert documented_top | set(columns) == set(a) - {"modes"}
    assert documented_modes == set(a["modes"])


def test_sweep_in_the_unit_system_asked_for():
    case = slosh.load_case(CYLINDER)
    si = slosh.sweep(case, fills=["1 m"], modes=1, preset="coarse", jobs=1, units="si")
    us = slosh.sweep(case, fills=["1 m"], modes=1, preset="coarse", jobs=1, units="us")
    inch, slug = 0.0254, 14.593902937206364  # exact inch; slug = lbf s^2/ft
    assert us["surface_height_in"][0] * inch == pytest.approx(si["surface_height_m"][0], rel=1e-15)
    assert us["slosh_mass_slug"][0] * slug == pytest.approx(si["slosh_mass_kg"][0], rel=1e-14)
    with pytest.raises(slosh.InputError, match="unit system"):
        slosh.sweep(case, fills=["1 m"], units="cgs")


def test_analog_and_sweep_take_the_axial_acceleration():
    """analog(acceleration=) and sweep(accelerations=), as `slosh sweep --accel`: the frequency
    scales as the root of the acceleration (omega^2 = kappa g), the masses do not change, and
    both give the same doubles."""
    case = slosh.load_case(CYLINDER)
    one = slosh.analog(case, "1 m", modes=2, preset="coarse", jobs=1)
    two = slosh.analog(case, "1 m", modes=2, preset="coarse", jobs=1, acceleration="2 g0")
    assert two["axial_acceleration_m_per_s2"] == 2 * 9.80665
    assert np.allclose(two["modes"]["frequency_hz"] / one["modes"]["frequency_hz"], math.sqrt(2),
                       rtol=1e-14, atol=0)  # a few roundings of sqrt(kappa g)
    assert np.array_equal(two["modes"]["slosh_mass_kg"], one["modes"]["slosh_mass_kg"])
    s = slosh.sweep(case, "1 m", modes=2, preset="coarse", jobs=1, accelerations=["1 g0", "2 g0"])
    assert list(s)[0] == "axial_acceleration_m_per_s2"
    assert np.array_equal(s["axial_acceleration_m_per_s2"], [9.80665, 19.6133])
    assert s["frequency_1_hz"][1] == two["modes"]["frequency_hz"][0]
    assert s["slosh_mass_2_kg"][1] == two["modes"]["slosh_mass_kg"][1]
    without = slosh.sweep(case, "1 m", modes=2, preset="coarse", jobs=1)
    assert list(without)[0] == "fluid_volume_m3"
    assert without["frequency_1_hz"][0] == one["modes"]["frequency_hz"][0]


def test_version_is_the_command_line_version():
    cli = subprocess.run([BINARY, "--version"], check=True, capture_output=True, text=True)
    assert cli.stdout == f"slosh {slosh.__version__}\n"
    assert re.fullmatch(r"\d+\.\d+\.\d+", slosh.__version__)
