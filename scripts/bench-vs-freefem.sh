#!/usr/bin/env bash
# Side-by-side benchmark of slosh against FreeFem++ (Debian's freefem++ 4.11) on the same weak form
# (docs/theory.md, "Finite elements"): the axisymmetric order-m Laplace problem
#     int (Psi_r v_r + Psi_z v_z + m^2 Psi v / r^2) r dr dz = kappa int_F Psi v r dr,
# Psi = 0 on the axis for m >= 1, m = 1, at equal accuracy:
#   - flat cylinder R = 1 m, h/R = 1, first 10 modes, 1e-4, 1e-6, 1e-8 relative against the exact
#     kappa_n = e_n tanh(e_n h/R) / R (e_n the zeros of J1');
#   - half-full sphere R = 1 m, first 5 modes, 1e-4 and 1e-6 against a fine slosh P4 reference;
#   - four LWT LO2 fills (cases/et-lwt-lo2.toml), first 5 modes, 1e-4 against each tool's own
#     fine reference (FreeFem meshes the table rows as a polyline, slosh its shape-preserving
#     cubic: the two walls differ between the rows, so each tool is held to its own geometry).
# Each tool gets, for each element order it has (slosh P2..P5, FreeFem P2..P4: Debian's plugins
# end at Element_P4), the coarsest mesh of a fixed refinement sequence
# that meets the accuracy; the fastest of those is then timed over several whole-process runs
# (median wall time, by wait4; the peak RSS of one more run, by /usr/bin/time), the two tools'
# runs in turn, and the ratio is the median of the pair-by-pair ratios: a machine whose speed
# drifts (a shared host) moves both runs of a pair alike. FreeFem is tuned fairly: MUMPS
# (sparsesolver after load "MUMPS_seq"), quadrature order 10, P2..P4 (Element_P3/P4), ARPACK
# shift-invert at the same shift as slosh, a mesh graded toward the free surface.
#
# FreeFem is a benchmark comparison only: nothing in the build or the tests needs it.
# Usage: scripts/bench-vs-freefem.sh [runs] [build dir]   (from the top of the tree, after building)
# Environment: FF_MAX_UNKNOWNS (default 700000) bounds the FreeFem refinement sequence;
# PROBLEMS (default "cylinder sphere lwt") picks the problems.
set -euo pipefail
runs=${1:-5}
build=${2:-build}
slosh="$build/slosh"
[ -x "$slosh" ] || { echo "bench-vs-freefem: $slosh not found; build first" >&2; exit 2; }
command -v python3 >/dev/null || { echo "bench-vs-freefem: needs python3" >&2; exit 2; }
[ -x /usr/bin/time ] || { echo "bench-vs-freefem: needs /usr/bin/time (Debian package time)" >&2; exit 2; }

# FreeFem++ and its plugins (Element_P3/P4, MUMPS) come in two Debian packages.
ff_plugins=/usr/lib/freefem++
if ! command -v FreeFem++ >/dev/null || [ ! -e "$ff_plugins/Element_P4.so" ]; then
  echo "bench-vs-freefem: installing freefem++ libfreefem++"
  sudo_cmd=""
  [ "$(id -u)" -eq 0 ] || sudo_cmd="sudo"
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq freefem++ libfreefem++ >/dev/null
fi
# Debian's /etc/freefem++.pref points at /usr/lib/ff++/4.9/lib, which the packages do not ship;
# the plugins are in /usr/lib/freefem++. No .idp is packaged (getARGV.idp neither): the scripts
# read their parameters from ARGV directly.
export FF_LOADPATH="$ff_plugins"

work=$(mktemp -d "${TMPDIR:-/tmp}/slosh-vs-freefem.XXXXXX")
trap 'rm -rf "$work"' EXIT

# One FreeFem script per element order (the finite element is a compile-time name there).
# ARGV tail: mesh parameter n, modes, geometry file (cylinder: h; sphere: unused; polyline: rows).
for P in P2 P3 P4; do
  cat >"$work/slosh_$P.edp" <<EOF
load "Element_P3"
load "Element_P4"
load "MUMPS_seq"
string kind = ARGV[ARGV.n - 4];
int n = atoi(ARGV[ARGV.n - 3]);
int nev = atoi(ARGV[ARGV.n - 2]);
string geometry = ARGV[ARGV.n - 1];
int m = 1;
// Labels: 1 bottom/wall, 3 free surface, 4 axis.
mesh Th;
real a = 1.;  // free-surface radius
if (kind == "cylinder") {
  // R = 1, h = 1; z graded toward the surface like slosh's size field (element height ~ (1-t)).
  Th = square(n, n, [x, 1 - (1 - y)^2]);
  a = 1.;
} else if (kind == "sphere") {
  // Half-full sphere R = 1: quarter disk below z = 0 (straight-sided boundary elements).
  border wall(t = 0, pi / 2) { x = sin(t); y = -cos(t); label = 1; }
  border surface(t = 0, 1) { x = 1 - t; y = 0; label = 3; }
  border axis(t = 0, 1) { x = 0; y = -t; label = 4; }
  Th = buildmesh(wall(ceil(n * pi / 2)) + surface(n) + axis(n));
  a = 1.;
} else {
  // Polyline: rows "r z" from the bottom corner on the axis, along the bottom and the wall, to
  // the contact line; then the free surface and the axis. n: boundary points per unit of the
  // free-surface radius.
  ifstream f(geometry);
  int rows; f >> rows;
  real[int] rr(rows), zz(rows);
  for (int i = 0; i < rows; i++) f >> rr[i] >> zz[i];
  a = rr[rows - 1];
  real hh = zz[rows - 1];
  int[int] counts(rows - 1);
  for (int i = 0; i < rows - 1; i++)
    counts[i] = max(1, int(ceil(n * sqrt((rr[i+1]-rr[i])^2 + (zz[i+1]-zz[i])^2) / a)));
  border wall(t = 0, 1; i) { x = rr[i] + t * (rr[i+1] - rr[i]); y = zz[i] + t * (zz[i+1] - zz[i]); label = 1; }
  border surface(t = 0, 1) { x = a * (1 - t); y = hh; label = 3; }
  border axis(t = 0, 1) { x = 0; y = hh * (1 - t); label = 4; }
  Th = buildmesh(wall(counts) + surface(n) + axis(max(1, int(ceil(n * hh / a)))));
}
fespace Vh(Th, $P);
real sigma = -0.1 / a;  // slosh's shift (docs/theory.md, "Eigen-solution")
varf vk(u, v) = int2d(Th, qforder = 10)((dx(u) * dx(v) + dy(u) * dy(v)) * x + m * m * u * v / x)
              - int1d(Th, 3, qforder = 10)(sigma * u * v * x) + on(4, u = 0);
varf vs(u, v) = int1d(Th, 3, qforder = 10)(u * v * x);
matrix OP = vk(Vh, Vh, solver = sparsesolver);
matrix B = vs(Vh, Vh);
real[int] ev(nev);
Vh[int] eV(nev);
int k = EigenValue(OP, B, sym = true, sigma = sigma, value = ev, vector = eV, tol = 1e-12, maxit = 0, ncv = 0);
cout.precision(17);
cout << "unknowns " << Vh.ndof << endl;
for (int i = 0; i < min(k, nev); i++) cout << "kappa " << ev[i] << endl;
EOF
done

SLOSH="$slosh" WORK="$work" RUNS="$runs" python3 - <<'PYTHON'
import json, os, pathlib, statistics, subprocess, sys, datetime, platform, time
if sys.version_info < (3, 9):
    sys.exit("bench-vs-freefem: needs Python 3.9 or later (os.waitstatus_to_exitcode)")

slosh, work, runs = os.environ["SLOSH"], os.environ["WORK"], int(os.environ["RUNS"])
ff_max_unknowns = int(os.environ.get("FF_MAX_UNKNOWNS", "700000"))
# Zeros e_n of J1' (n = 1..10), computed with mpmath 1.3.0 besseljzero(1, n, derivative=1) at 30
# digits and rounded to 17.
e1 = [1.8411837813406593, 5.3314427735250326, 8.5363163663462037, 11.706004902592064,
      14.863588633909033, 18.015527862681804, 21.164369859188788, 24.311326857210776,
      27.457050571059245, 30.601922972669094]
import math
cylinder_exact = [e * math.tanh(e) for e in e1]  # R = 1 m, h = 1 m: kappa in 1/m

def timed(cmd, for_peak=False):
    """One whole-process run: (stdout, wall s, peak RSS MiB or None). The wall time is a monotonic
    clock read around the child's start and its reaping by wait4: no process of the harness's own
    in between (/usr/bin/time added 3.5 ms to every run, a sixth of a small slosh run and a
    hundredth of FreeFem's). The peak comes from a run under /usr/bin/time (for_peak): a child
    the harness starts itself inherits the harness's own high-water mark at exec (13.9 MiB for
    `slosh --version`, whose peak is 7.9 MiB)."""
    out_path, err_path = os.path.join(work, "stdout.txt"), os.path.join(work, "stderr.txt")
    peak_path = os.path.join(work, "peak.txt")
    if for_peak:
        cmd = ["/usr/bin/time", "-f", "%M", "-o", peak_path] + cmd
    with open(out_path, "w") as out, open(err_path, "w") as err:
        t0 = time.perf_counter()
        p = subprocess.Popen(cmd, stdout=out, stderr=err)
        _, status, _ = os.wait4(p.pid, 0)
        wall = time.perf_counter() - t0
    p.returncode = os.waitstatus_to_exitcode(status)  # reaped here, not by Popen
    read = lambda path: pathlib.Path(path).read_text()
    if p.returncode != 0:
        raise RuntimeError(" ".join(cmd) + ": exit " + str(p.returncode) + ": " +
                           read(err_path)[-400:])
    peak = float(read(peak_path).split()[-1]) / 1024.0 if for_peak else None
    return read(out_path), wall, peak

def freefem(kind, P, n, modes, geometry="-", for_peak=False):
    out, wall, rss = timed(["FreeFem++", "-nw", "-v", "0", os.path.join(work, f"slosh_{P}.edp"),
                            kind, str(n), str(modes), geometry], for_peak)
    dofs = [int(l.split()[1]) for l in out.splitlines() if l.startswith("unknowns")][0]
    kap = [float(l.split()[1]) for l in out.splitlines() if l.startswith("kappa")]
    return dofs, kap, wall, rss

def slosh_run(args, modes, for_peak=False):
    out, wall, rss = timed([slosh, "modes"] + args + ["--orders", "1", "--modes", str(modes),
                                                    "--format", "json"], for_peak)
    f = json.loads(out)["fills"][0]
    return f["unknowns"], [md["kappa_per_m"] for md in f["modes"]], wall, rss

def max_rel(kap, ref):
    if len(kap) < len(ref):
        return math.inf
    return max(abs(k / r - 1.0) for k, r in zip(kap, ref))

def paired_timing(run_a, run_b):
    """runs of A and B in turn (A B A B ...): the median wall of each and the median of the
    pair-by-pair ratios B/A (robust to the machine's drift)."""
    walls_a, walls_b, ratios = [], [], []
    for _ in range(runs):
        wa = run_a()[2]
        wb = run_b()[2]
        walls_a.append(wa); walls_b.append(wb); ratios.append(wb / max(wa, 1e-3))
    return statistics.median(walls_a), statistics.median(walls_b), statistics.median(ratios)

def cheapest(candidates, ref, tol, run_of):
    """candidates: per element order, an increasing refinement sequence. The coarsest meeting tol
    per order, then the fastest of those (one run each): (P, parameter, unknowns, error, run)."""
    best = None
    for P, seq in candidates:
        for par in seq:
            try:
                d, k, w, r = run_of(P, par)
            except RuntimeError as e:  # too coarse for the modes asked (both tools refuse)
                print("    (", P, par, "failed:", str(e).splitlines()[0][:160], ")", file=sys.stderr)
                continue
            err = max_rel(k, ref)
            if err <= tol:
                if best is None or w < best[3]:
                    best = (P, par, d, w, err)
                break
            if d > ff_max_unknowns:
                break
    if best is None:
        return None
    P, par, d, _, err = best
    return P, par, d, err, lambda for_peak=False: run_of(P, par, for_peak)

def row(problem, tol, s, f):
    """Times the two tools' choices in turn (paired_timing), measures each one's peak in one run
    more, and prints one line."""
    def timed_alone(x):
        return statistics.median([x[4]()[2] for _ in range(runs)])
    ratio = None
    if s and f:
        ws, wf, ratio = paired_timing(s[4], f[4])
    else:
        ws = timed_alone(s) if s else None
        wf = timed_alone(f) if f else None
    def cell(x, wall):
        if x is None:
            return "%-34s" % "not reached"
        P, par, d, err = x[:4]
        peak = x[4](True)[3]
        return "%s %-7s %8d %8.3f s %7.1f MiB %8.1e" % (P, par, d, wall, peak, err)
    text = "%6.1f" % ratio if ratio is not None else "     -"
    print("%-22s %6.0e | %s | %s | %s" % (problem, tol, cell(s, ws), cell(f, wf), text), flush=True)

orders = ["P2", "P3", "P4"]          # FreeFem's
slosh_orders = orders + ["P5"]
slosh_sizes = ["0.5", "0.35", "0.25", "0.18", "0.125", "0.09", "0.0625", "0.045", "0.03", "0.02", "0.014", "0.01"]
ff_n = [4, 6, 8, 12, 16, 24, 32, 48, 64, 96, 128, 192, 256, 384, 512]

ff_version = subprocess.run(["dpkg-query", "-W", "-f", "${Version}", "freefem++"],
                            capture_output=True, text=True).stdout or "unknown version"
print("slosh against FreeFem++ (Debian %s), %s, host %s, %d runs each (median wall; peak RSS of one more run)"
      % (ff_version, datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC"),
         platform.node(), runs))
print("load average at start: %s; cores: %d" % (open("/proc/loadavg").read().split()[0], os.cpu_count()))
print("%-22s %6s | %-46s | %-46s | %6s" % ("problem", "tol", "slosh: P size[a] unknowns wall peak error",
                                         "FreeFem: P n unknowns wall peak error", "FF/sl"))

def slosh_of(base, modes):
    return lambda P, size, for_peak=False: slosh_run(
        base + ["--element-order", P[1], "--mesh-size", size], modes, for_peak)

def ff_of(kind, modes, geometry="-"):
    return lambda P, n, for_peak=False: freefem(kind, P, n, modes, geometry, for_peak)

problems = os.environ.get("PROBLEMS", "cylinder sphere lwt").split()
cyl = ["--case", "cases/cylinder-flat.toml", "--fill", "1 m"]
for tol in (1e-4, 1e-6, 1e-8) if "cylinder" in problems else ():
    s = cheapest([(P, slosh_sizes) for P in slosh_orders], cylinder_exact, tol, slosh_of(cyl, 10))
    f = cheapest([(P, ff_n) for P in orders], cylinder_exact, tol, ff_of("cylinder", 10))
    row("cylinder h/R=1, 10", tol, s, f)

sph = ["--case", "cases/sphere.toml", "--fill", "0 m"]
ref_out = "" if "sphere" not in problems else subprocess.run(
    [slosh, "modes"] + sph + ["--orders", "1", "--modes", "5", "--tol", "1e-9", "--format", "json"],
    capture_output=True, text=True, check=True).stdout
for tol in (1e-4, 1e-6) if "sphere" in problems else ():
    sphere_ref = [md["kappa_per_m"] for md in json.loads(ref_out)["fills"][0]["modes"]]
    s = cheapest([(P, slosh_sizes) for P in slosh_orders], sphere_ref, tol, slosh_of(sph, 5))
    f = cheapest([(P, ff_n) for P in orders], sphere_ref, tol, ff_of("sphere", 5))
    row("half sphere, 5", tol, s, f)

# LWT LO2: the table rows slosh uses (every "ok" row of the CSV less those `cases --show` lists as
# left out; the LWT LO2 table has no corrections), in inches. FreeFem meshes the polyline through
# them below each fill, closed by the flat bottom z = 0 to the axis.
import csv, re
show = subprocess.run([slosh, "cases", "--show", "cases/et-lwt-lo2.toml"], capture_output=True,
                      text=True, check=True).stdout
left_out = {int(x) for x in re.findall(r"left out: row (\d+)", show)}
rows = [(float(r["surface_radius_in"]), float(r["surface_height_in"]))
        for r in csv.DictReader(open("tables/lwt-lo2-slosh.csv"))
        if r["status"] == "ok" and int(r["row"]) not in left_out]
lwt_fills_in = [float(x) for x in os.environ.get("LWT_FILLS_IN", "60 200 400 580").split()]
slosh_ref_tol = "1e-7"   # the slosh reference: --tol, two decades below the compared accuracy
ff_ref = ("P4", 128)     # the FreeFem reference: P4 at 128 boundary points per surface radius
lwt_tol = 1e-4
for h in lwt_fills_in if "lwt" in problems else ():
    below = [(r, z) for r, z in rows if z < h - 1e-9]
    above = next((r, z) for r, z in rows if z >= h - 1e-9)
    r0, z0 = below[-1]
    rh = r0 + (above[0] - r0) * (h - z0) / (above[1] - z0) if above[1] > z0 else above[0]
    poly = [(0.0, 0.0)] + below + [(rh, h)]
    geometry = os.path.join(work, "lwt_%g.txt" % h)
    with open(geometry, "w") as g:
        g.write("%d\n" % len(poly) + "".join("%.17g %.17g\n" % p for p in poly))
    base = ["--case", "cases/et-lwt-lo2.toml", "--fill", "%g in" % h]
    out = subprocess.run([slosh, "modes"] + base + ["--orders", "1", "--modes", "5", "--tol",
                          slosh_ref_tol, "--format", "json"], capture_output=True, text=True,
                         check=True).stdout
    s_ref = [md["kappa_per_m"] for md in json.loads(out)["fills"][0]["modes"]]
    f_ref = freefem("polyline", ff_ref[0], ff_ref[1], 5, geometry)[1]
    s = cheapest([(P, slosh_sizes) for P in slosh_orders], s_ref, lwt_tol, slosh_of(base, 5))
    f = cheapest([(P, ff_n[:ff_n.index(ff_ref[1])]) for P in orders], f_ref, lwt_tol,
                 ff_of("polyline", 5, geometry))
    row("LWT LO2 %g in, 5" % h, lwt_tol, s, f)
print("errors: largest relative error of the modes against the exact roots (cylinder), slosh "
      "--tol 1e-9 P4 (sphere), each tool's own reference (LWT: slosh --tol %s; FreeFem %s n = %d "
      "on the polyline). FF/sl: median of the pair-by-pair ratios of wall times (the two tools run in "
      "turn)." % (slosh_ref_tol, ff_ref[0], ff_ref[1]))
PYTHON
