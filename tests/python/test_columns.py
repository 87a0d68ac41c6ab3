"""One column scheme for every mode (issue 34, item 5): `slosh sweep`'s CSV and JSON, Python's
sweep() and analog() give the same keys and the same numbers to the last digit; every mode n has
frequency_n_hz, lambda_n, slosh_mass_n_<mass>, slosh_depth_n_<length> (and their errors, spring,
pendulum, hinge); fill_percent and ullage_volume_<volume> beside fluid_volume_<volume>; the
mode-1 names of the release before are aliases of mode 1's columns, documented as such.

Run by ctest (PythonModule) with PYTHONPATH the build's package folder, SLOSH_BINARY the slosh
executable and SLOSH_SOURCE_DIR the source tree."""

import csv
import io
import json
import math
import os
import re
import subprocess
from pathlib import Path

import numpy as np
import pytest

import slosh

SOURCE = Path(os.environ.get("SLOSH_SOURCE_DIR", Path(__file__).resolve().parents[2]))
BINARY = os.environ.get("SLOSH_BINARY", "slosh")
CYLINDER = str(SOURCE / "cases" / "cylinder-flat.toml")  # R = 1 m, flat bottom, 4 m tall
LO2 = str(SOURCE / "cases" / "et-lwt-lo2.toml")  # a case in inches: US columns
MODES = 3
# The old mode-1 names and the columns they stand for (docs/user-guide.md, "Column names").
ALIASES = {"slosh_mass_{M}": "slosh_mass_1_{M}", "slosh_xcg_from_surface_{L}": "slosh_depth_1_{L}",
           "lambda": "lambda_1", "lambda_error": "lambda_1_error",
           "slosh_mass_error_{M}": "slosh_mass_1_error_{M}",
           "slosh_xcg_error_{L}": "slosh_depth_1_error_{L}"}
SI = {"L": "m", "M": "kg", "V": "m3"}
US = {"L": "in", "M": "slug", "V": "ft3"}


def cli_sweep(case, fills, fmt, *extra):
    return subprocess.run([BINARY, "sweep", "--case", case, "--fills", fills, "--modes",
                           str(MODES), "--preset", "coarse", "-j", "1", "--quiet", "--format",
                           fmt, *extra], check=True, capture_output=True, text=True).stdout


def strict_csv(text):
    """The header and rows of a CSV whose every column is named once and every row is as long
    as the header and all numbers (the sweep has no text column)."""
    rows = list(csv.reader(io.StringIO(text)))
    header, body = rows[0], rows[1:]
    assert len(set(header)) == len(header), [h for h in header if header.count(h) > 1]
    assert all(len(r) == len(header) for r in body)
    return header, body


@pytest.fixture(scope="module", params=[(CYLINDER, "0.5 m,1 m", SI), (LO2, "50 %,90 %", US)],
                ids=["si", "us"])
def sweeps(request):
    case, fills, units = request.param
    py = slosh.sweep(case, fills=fills.split(","), modes=MODES, preset="coarse", jobs=1)
    return (py, strict_csv(cli_sweep(case, fills, "csv")),
            json.loads(cli_sweep(case, fills, "json")), units)


def test_csv_json_and_python_have_the_same_keys_and_numbers(sweeps):
    py, (header, rows), js, _ = sweeps
    assert list(py) == header
    assert all(list(row) == header for row in js["rows"])
    for i, row in enumerate(js["rows"]):
        for j, key in enumerate(header):
            # JSON prints each double to round trip: equal texts are equal doubles.
            assert py[key][i] == row[key], key
            # The CSV prints 10 significant digits: the same digits.
            assert rows[i][j] == f"{py[key][i]:.10g}", key


def test_every_mode_has_the_same_columns_and_the_aliases_are_mode_1(sweeps):
    py, _, _, u = sweeps
    for n in range(1, MODES + 1):
        for name in ("frequency_{n}_hz", "lambda_{n}", "lambda_{n}_error", "slosh_mass_{n}_{M}",
                     "slosh_mass_{n}_error_{M}", "slosh_depth_{n}_{L}",
                     "slosh_depth_{n}_error_{L}", "pendulum_length_{n}_{L}",
                     "hinge_below_surface_{n}_{L}"):
            assert name.format(n=n, **u) in py, name.format(n=n, **u)
    assert f"frequency_{MODES + 1}_hz" not in py
    for old, new in ALIASES.items():
        assert np.array_equal(py[old.format(**u)], py[new.format(**u)]), old
    # Higher modes sit at higher frequencies, each from its own lambda: f_n / f_1 = lambda_n /
    # lambda_1 (omega^2 = kappa a_x, lambda^2 = kappa a; a few roundings of the roots).
    f = np.array([py[f"frequency_{n}_hz"] for n in range(1, MODES + 1)])
    lam = np.array([py[f"lambda_{n}"] for n in range(1, MODES + 1)])
    assert np.all(np.diff(f, axis=0) > 0)
    assert np.allclose(f / f[0], lam / lam[0], rtol=1e-14, atol=0)


def test_fill_percent_and_ullage_on_the_cylinder():
    """The flat cylinder (R = 1 m, 4 m tall) holds 4 pi m^3: 1 m of liquid is 25 % of it, with
    3 pi m^3 of ullage; a fill "60 %" reads back as 60 (the volume-height relation solves to
    1e-12 of the tank size, fill_level.hpp)."""
    py = slosh.sweep(CYLINDER, fills=["1 m", "60 %"], modes=1, preset="coarse", jobs=1)
    assert py["fill_percent"][0] == pytest.approx(25.0, rel=1e-12)
    assert py["ullage_volume_m3"][0] == pytest.approx(3 * math.pi, rel=1e-12)
    assert py["fill_percent"][1] == pytest.approx(60.0, rel=1e-11)
    assert np.allclose(py["fluid_volume_m3"] + py["ullage_volume_m3"], 4 * math.pi, rtol=1e-12,
                       atol=0)


def test_analog_gives_the_sweep_columns_with_the_same_doubles():
    """analog() at one fill: every column of `slosh sweep --units si --format json` under its
    name with its double, and per mode the same numbers as arrays."""
    a = slosh.analog(LO2, "50 %", modes=MODES, preset="coarse", jobs=1)
    row = json.loads(cli_sweep(LO2, "50 %", "json", "--units", "si"))["rows"][0]
    for key, value in row.items():
        assert a[key] == value, key
    md = a["modes"]
    for n in range(1, MODES + 1):
        assert md["frequency_hz"][n - 1] == a[f"frequency_{n}_hz"]
        assert md["slosh_mass_kg"][n - 1] == a[f"slosh_mass_{n}_kg"]
        assert md["slosh_depth_error_m"][n - 1] == a[f"slosh_depth_{n}_error_m"]
        assert md["spring_n_per_m"][n - 1] == a[f"spring_{n}_n_per_m"]


def test_the_user_guide_and_python_docs_name_the_scheme_and_every_alias():
    guide = (SOURCE / "docs" / "user-guide.md").read_text()
    section = " ".join(guide[guide.index("## Column names"):].split("\n## ")[0].split())
    for old, new in ALIASES.items():
        pair = f"`{old.format(L='<L>', M='<M>')}` (`{new.format(L='<L>', M='<M>')}`)"
        assert pair in section, pair
    for name in ("frequency_N_hz", "slosh_mass_N_<M>", "slosh_depth_N_<L>", "fill_percent",
                 "ullage_volume_<V>"):
        assert f"`{name}`" in section, name
    assert re.search(r"aliases? .*one release", section)
    python = " ".join((SOURCE / "docs" / "python.md").read_text().split())
    assert "frequency_N_hz" in python and "one release" in python
