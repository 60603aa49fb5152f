"""The comparison kinds: one entry per kind, read by ``shipwave compare`` and by the campaign workflow.

An entry (a :class:`ComparisonKind`) holds everything that depends on the kind:

* ``summary`` and ``reference``: what it compares, and against which data;
* ``add_arguments`` and ``compare``: the options of ``shipwave compare KIND`` and how they reach the kind's
  function in :mod:`.kinds` (which draws the figures and returns the document the command line writes
  as ``metrics.json``);
* ``products``: the files of a campaign job, the run's products by their path below
  ``results/<case>/<scale>/`` and the reference files named in the config entry
  (``cases.<case>.compare.<name>`` of ``config/config.yaml``), which are the job's inputs in the workflow;
* ``arguments``: the ``shipwave compare`` command line of that job, from the config entry and those files.

:data:`KINDS` maps each name to its entry; ``shipwave compare --help`` lists them.
"""
import abc
from pathlib import Path

from . import kinds

#: the run record of a run, below results/<case>/<scale>/: every comparison job waits for the run it scores
RUN_RECORD = "run/run.json"


class ComparisonKind(abc.ABC):
    """One comparison kind.  A kind sets ``name`` (the sub-command and the config's ``kind``), ``summary``
    (its help line) and ``reference`` (the data it is compared against), and defines the methods below;
    :meth:`products` adds what the kind reads besides the run record."""

    name = None
    summary = None
    reference = None

    @abc.abstractmethod
    def add_arguments(self, parser):
        """Add the kind's own options to its ``shipwave compare KIND`` parser (the common ones,
        ``--out``, ``--case``, ``--target``, are added by :mod:`.cli`)."""

    @abc.abstractmethod
    def compare(self, args, out, case, targets):
        """Run the comparison of the parsed options ``args`` (figures into ``out``); return the metrics document."""

    def products(self, entry, results, resolve):
        """The input files of the campaign job of config ``entry``, name -> path: the run's products in
        ``results`` (its results folder, ``results/<case>/<scale>``) and the entry's reference files
        (``resolve`` makes a config path absolute)."""
        return {"record": f"{results}/{RUN_RECORD}"}

    @abc.abstractmethod
    def arguments(self, entry, files, resolve):
        """The kind's options in the job's ``shipwave compare`` command, from the config ``entry`` and the
        job's input ``files`` (:meth:`products`)."""


def _run_folder(files):
    """The run folder, for the kinds that read the run's snapshots (the folder of its run record)."""
    return str(Path(files["record"]).parent)


def _time_and_format(entry):
    """The cut/field options that pick the simulated time and the reference table's layout, if given."""
    return (f" --time {entry['time']}" if "time" in entry else "") + (
        f" --format {entry['format']}" if "format" in entry else "")


def _table_format(parser):
    """The layout of a reference table (shipwave.compare.reference.read_table)."""
    parser.add_argument("--format", default="csv", choices=["csv", "whitespace", "csv_decimal_comma"])


class Series(ComparisonKind):
    name = "series"
    summary = "probe time series against experimental gauges (matched by position)"
    reference = "the experimental gauges of a column-mapping file (--mapping, config/reference/*.yaml)"

    def add_arguments(self, p):
        p.add_argument("--sim", required=True, help="probes.csv (time_s,<probe>_<quantity>_<unit>,...) or eta_probes.nc")
        p.add_argument("--mapping", required=True, help="column mapping YAML, e.g. config/reference/spheric_test2.yaml")
        p.add_argument("--run-json", default=None, help="run.json of the run (probe positions from its scene)")

    def compare(self, a, out, case, targets):
        from .reference import load_mapping

        return kinds.compare_series(a.sim, load_mapping(a.mapping), out, case, a.run_json, targets)

    def products(self, entry, results, resolve):
        # the in-run gauges of the solver (cases with in_run_probes) or the level-set probes of extract
        sim = "run/probes.csv" if entry.get("sim", "probes") == "probes" else "extract/eta_probes.nc"
        return dict(super().products(entry, results, resolve), sim=f"{results}/{sim}", mapping=resolve(entry["mapping"]))

    def arguments(self, entry, f, resolve):
        return f"--sim {f['sim']} --mapping {f['mapping']} --run-json {f['record']}"


class Cut(ComparisonKind):
    name = "cut"
    summary = "longitudinal wave cut against a reference table (x, eta)"
    reference = "a table x, eta (--reference)"

    def add_arguments(self, p):
        p.add_argument("--sim", required=True, help="eta_cuts.nc")
        p.add_argument("--reference", required=True, help="table with a header line and columns x [m], eta [m]")
        p.add_argument("--y", type=float, required=True, help="y of the cut [m] (the nearest simulated cut is used)")
        p.add_argument("--time", type=float, default=None, help="simulated time [s] (default: last snapshot)")
        _table_format(p)

    def compare(self, a, out, case, targets):
        return kinds.compare_cut(a.sim, a.reference, a.y, out, case, a.time, a.format, targets)

    def products(self, entry, results, resolve):
        return dict(super().products(entry, results, resolve), sim=f"{results}/extract/eta_cuts.nc",
                    reference=resolve(entry["reference"]))

    def arguments(self, entry, f, resolve):
        return f"--sim {f['sim']} --reference {f['reference']} --y {entry['y']}" + _time_and_format(entry)


class Field(ComparisonKind):
    name = "field"
    summary = "elevation map against a gridded (NetCDF) or scattered (x, y, eta) reference"
    reference = "a NetCDF eta(y, x) or a table x, y, eta (--reference)"

    def add_arguments(self, p):
        p.add_argument("--sim", required=True, help="eta_mean.nc or eta_grid.nc")
        p.add_argument("--reference", required=True, help="NetCDF with eta(y, x) or a table x, y, eta [m]")
        p.add_argument("--time", type=float, default=None, help="simulated time [s] (default: last record)")
        _table_format(p)

    def compare(self, a, out, case, targets):
        return kinds.compare_field(a.sim, a.reference, out, case, a.time, a.format, targets)

    def products(self, entry, results, resolve):
        return dict(super().products(entry, results, resolve), sim=f"{results}/extract/eta_mean.nc",
                    reference=resolve(entry["reference"]))

    def arguments(self, entry, f, resolve):
        return f"--sim {f['sim']} --reference {f['reference']}" + _time_and_format(entry)


class Front(ComparisonKind):
    name = "front"
    summary = "dam-break surge front against Martin & Moyce (1952)"
    reference = "Martin & Moyce 1952 (shipwave/data/martin_moyce1952/, shipwave.analysis.dam_break)"

    def add_arguments(self, p):
        p.add_argument("--run", required=True, help="run folder")
        p.add_argument("--column-width", type=float, required=True, help="water column width a [m]")
        p.add_argument("--z-max", type=float, default=None,
                       help="leave out points with Z_exp > z_max (far wall; default shipwave.analysis.dam_break.Z_MAX = 5)")

    def compare(self, a, out, case, targets):
        return kinds.compare_front(a.run, a.column_width, out, case, a.z_max, targets)

    def arguments(self, entry, f, resolve):
        return f"--run {_run_folder(f)} --column-width {entry['column_width']}" + (
            f" --z-max {entry['z_max']}" if "z_max" in entry else "")


class Hydrostatic(ComparisonKind):
    name = "hydrostatic"
    summary = "still-water tank: bottom pressure vs rho0 g H, surface drift"
    reference = "rho0 g H and the still-water depth H (shipwave.analysis.hydrostatic_tank)"

    def add_arguments(self, p):
        p.add_argument("--run", required=True, help="run folder")
        p.add_argument("--depth", type=float, required=True, help="still-water depth H [m]")
        p.add_argument("--eta-mean", default=None, help="eta_mean.nc of the run (level-set surface against H)")

    def compare(self, a, out, case, targets):
        return kinds.compare_hydrostatic(a.run, a.depth, out, case, a.eta_mean, targets)

    def products(self, entry, results, resolve):
        return dict(super().products(entry, results, resolve), eta_mean=f"{results}/extract/eta_mean.nc")

    def arguments(self, entry, f, resolve):
        return f"--run {_run_folder(f)} --depth {entry['depth']} --eta-mean {f['eta_mean']}"


class Jet(ComparisonKind):
    name = "jet"
    summary = "Break1/Break2: plunging-jet height, crest and mass balance (seed Table I)"
    reference = "the seed's Table I (H_pj = 0.5 H) and the inflow mass flux (shipwave.analysis.breaking)"

    def add_arguments(self, p):
        p.add_argument("--run", required=True, help="run folder of an open-channel run with the ruled wall")
        p.add_argument("--window", type=float, nargs=2, default=None, metavar=("T0", "T1"),
                       help="time window of the mass balance [s] (default: t > 4 s to the end)")

    def compare(self, a, out, case, targets):
        return kinds.compare_jet(a.run, out, case, a.window, targets)

    def arguments(self, entry, f, resolve):
        return f"--run {_run_folder(f)}" + (" --window {} {}".format(*entry["window"]) if "window" in entry else "")


class ShipKind(ComparisonKind):
    """A comparison of a ship run: it reads a product that ``shipwave extract`` writes beside
    ``eta_mean.nc`` (``product``, in ``extract/``; only ship runs have it, so the extract rule cannot
    declare it and the job waits for ``eta_mean.nc``) and depends on the thin-ship field of the
    ``reference`` rule."""

    product = None

    def products(self, entry, results, resolve):
        return dict(super().products(entry, results, resolve), mean=f"{results}/extract/eta_mean.nc",
                    michell=f"{results}/reference/michell.nc")

    def arguments(self, entry, f, resolve):
        sim = Path(f["mean"]).parent / self.product.format(body=entry.get("body", "hull"))
        return f"--sim {sim} --fn {entry['fn']}" + self.ship_arguments(entry, f, resolve)

    @abc.abstractmethod
    def ship_arguments(self, entry, f, resolve):
        """The kind's options after ``--sim`` and ``--fn``."""


class HullProfile(ShipKind):
    name = "hull-profile"
    summary = "wave profile along a hull against the Wigley experiments (U. Tokyo, SRI)"
    reference = "U. Tokyo / SRI Wigley profiles at Fn (shipwave/data/wigley/), or the table --reference"
    product = "eta_hull.nc"

    def add_arguments(self, p):
        p.add_argument("--sim", required=True, help="eta_hull.nc of shipwave extract (eta_mean_<body>(x_<body>))")
        p.add_argument("--fn", type=float, required=True, help="Froude number U/sqrt(g L) (selects the experiment)")
        p.add_argument("--body", default=None, help="body name in eta_hull.nc (default: the only one)")
        p.add_argument("--length", type=float, default=None, help="ship length L [m] (default: from the run's scene)")
        p.add_argument("--gravity", type=float, default=None, help="g [m/s^2] (default: from the run's scene)")
        p.add_argument("--bow-x", type=float, default=None,
                       help="x of the bow in the scene frame [m] (default: from the scene's Wigley body, else 0)")
        p.add_argument("--reference", default=None,
                       help="profile table instead of the packaged one: '%%x,Curve1[,Curve2]', x/L with the bow at "
                            "-0.5, 2 g zeta/U^2")

    def compare(self, a, out, case, targets):
        return kinds.compare_hull_profile(a.sim, a.fn, out, case, a.body, a.length, a.gravity, a.reference, a.bow_x,
                                          targets)

    def ship_arguments(self, entry, f, resolve):
        return f" --body {entry.get('body', 'hull')}" + (
            f" --reference {resolve(entry['reference'])}" if "reference" in entry else "")


class Resistance(ShipKind):
    name = "resistance"
    summary = "wave resistance Cw against the Wigley resistance tests and Michell"
    reference = "SRI / U. Tokyo resistance tests (shipwave/data/wigley/) and Michell's Cw of the thin-ship field (--michell)"
    product = "wave_resistance_{body}.nc"

    def add_arguments(self, p):
        p.add_argument("--sim", required=True, help="wave_resistance.nc of the run (cw_pressure_mean, cw_reaction_mean)")
        p.add_argument("--fn", type=float, required=True, help="Froude number U/sqrt(g L)")
        p.add_argument("--michell", default=None, help="thin-ship reference file of 'shipwave reference' (Michell Cw)")

    def compare(self, a, out, case, targets):
        return kinds.compare_resistance(a.sim, a.fn, out, case, a.michell, targets)

    def ship_arguments(self, entry, f, resolve):
        return f" --michell {f['michell']}"


class WavePattern(ShipKind):
    name = "wave-pattern"
    summary = ("time-mean map against the thin-ship map: Kelvin angle, lambda_T, correlation, upstream noise, "
               "contour map (seed Fig. 13)")
    reference = "the Michell/Kelvin field of the same hull, Fn and grid (--reference, of shipwave reference)"
    product = "eta_mean_full.nc"

    def add_arguments(self, p):
        p.add_argument("--sim", required=True, help="eta_mean_full.nc (or eta_mean.nc) of shipwave extract")
        p.add_argument("--reference", required=True, help="thin-ship reference map of 'shipwave reference --out FILE.nc'")
        p.add_argument("--fn", type=float, required=True, help="Froude number U/sqrt(g L)")
        p.add_argument("--x-window", type=float, nargs=2, default=None, metavar=("X0", "X1"),
                       help="x range analysed [m] (default: the bow to the steady-region limit of the run)")
        p.add_argument("--y-window", type=float, nargs=2, default=None, metavar=("Y0", "Y1"),
                       help="|y| range of the cuts of the Kelvin-angle fit [m] (default: away from the hull, inside "
                            "the x window)")
        p.add_argument("--length", type=float, default=None, help="ship length L [m] (default: from the reference file)")
        p.add_argument("--gravity", type=float, default=None, help="g [m/s^2] (default: from the files)")
        p.add_argument("--upstream-margin", type=float, default=None,
                       help="upstream noise over x <= -margin [m] (default 0.1 L)")

    def compare(self, a, out, case, targets):
        return kinds.compare_wave_pattern(a.sim, a.reference, a.fn, out, case, a.x_window, a.y_window, a.length,
                                          a.gravity, a.upstream_margin, targets)

    def ship_arguments(self, entry, f, resolve):
        windows = "".join(f" --{k.replace('_', '-')} {entry[k][0]} {entry[k][1]}" for k in ("x_window", "y_window")
                          if k in entry)  # a domain too short for the default window (Test4's)
        return f" --reference {f['michell']}" + windows


#: every comparison kind by name, in the order of ``shipwave compare --help``
KINDS = {k.name: k for k in (Series(), Cut(), Field(), Front(), Hydrostatic(), Jet(), HullProfile(), Resistance(),
                             WavePattern())}


def comparison_kind(name):
    """The entry of kind ``name``; a ValueError naming the kinds if there is none."""
    try:
        return KINDS[name]
    except KeyError:
        raise ValueError(f"comparison kind {name!r}: there is none of that name (kinds: {', '.join(KINDS)})") from None


def job_arguments(entry, files, resolve):
    """The arguments of ``shipwave compare`` (before ``--out`` and ``--case``) of the campaign job of config
    ``entry`` with input ``files`` (:meth:`ComparisonKind.products`): the kind, its options and the
    entry's targets."""
    kind = comparison_kind(entry["kind"])
    targets = " ".join(f"--target {m}={v}" for m, v in sorted((entry.get("targets") or {}).items()))
    return f"{kind.name} {kind.arguments(entry, files, resolve)} {targets}"
