# Helpers of the rules: the configured cases, their paths and the stage-CLI arguments.
# Paths in the config are relative to the repository root (the folder of the Snakefile).
import shlex

import yaml

REPO = Path(workflow.basedir)


def repo_path(p):
    p = Path(p)
    return str(p if p.is_absolute() else REPO / p)


def fmt_scale(s):
    return f"{float(s):.12g}"  # the scale as written (8.3333333333 must not become 8.33333)


ENABLED = {k: v for k, v in config["cases"].items() if v.get("enabled", True)}
PENDING = {k: v for k, v in config["cases"].items() if not v.get("enabled", True)}
for _name, _case in ENABLED.items():
    if not Path(repo_path(_case["scene"])).is_file():
        raise WorkflowError(
            f"config/config.yaml: cases.{_name}.scene = {_case['scene']!r}: the scene file does not exist. "
            f"Fix: correct the path, or set cases.{_name}.enabled: false until the case lands."
        )
PROBE_CASES = [k for k, v in ENABLED.items() if v.get("in_run_probes", False)]
PLAIN_CASES = [k for k in ENABLED if k not in PROBE_CASES]
RUNS = [(c, fmt_scale(s)) for c, v in ENABLED.items() for s in v.get("scales", [1])]
COMPARES = [(c, s, n) for c, s in RUNS for n in ENABLED[c].get("compare", {})]


def _alt(names):
    # a pattern that matches nothing when the list is empty
    return "|".join(names) if names else "(?!x)x"


wildcard_constraints:
    case=_alt(list(ENABLED)),
    scale=r"[0-9.eE+-]+",
    comparison=r"[A-Za-z0-9_-]+",


def case_cfg(wildcards):
    return ENABLED[wildcards.case]


def scene_file(wildcards):
    return repo_path(case_cfg(wildcards)["scene"])


def threads_of(wildcards):
    return int(case_cfg(wildcards).get("threads", config["solver"]["threads"]))


def tasks_of(wildcards):
    return int(case_cfg(wildcards).get("mpi_tasks", config["solver"]["mpi_tasks"]))


def mpi_of(wildcards):
    # empty for one rank: the SLURM plugin treats a non-empty `mpi` resource as an MPI job (needs tasks > 1)
    return config["solver"]["mpi_launcher"] if tasks_of(wildcards) > 1 else ""


def run_sets(wildcards):
    """--set arguments of the case's numerics overrides (part of the run's params: a change re-runs it),
    and the hull files meshed for this scale, as absolute paths (a scene resolves relative ones against
    its own folder)."""
    items = case_cfg(wildcards).get("set", {}) or {}
    sets = [f"--set {shlex.quote(f'{k}={v}')}" for k, v in sorted(items.items())]
    for body, path in zip(case_cfg(wildcards).get("hulls", {}), case_hulls(wildcards)):
        sets.append(f"--set {shlex.quote(f'bodies.{body_index(wildcards.case, body)}.file={Path(path).resolve()}')}")
    return " ".join(sets)


def checkpoint_option(wildcards):
    """--checkpoint-interval of the case's `checkpoint_interval` (none: no checkpoints)."""
    dt = case_cfg(wildcards).get("checkpoint_interval")
    return f"--checkpoint-interval {dt!r}" if dt is not None else ""


def case_hulls(wildcards):
    """The hull files of the case at this scale (outputs of the hull rule)."""
    return [f"results/{wildcards.case}/{wildcards.scale}/hull/{b}.h5" for b in case_cfg(wildcards).get("hulls", {})]


def body_index(case, body):
    """Position of body ``body`` in the case's scene file (for --set bodies.K.file)."""
    scene = repo_path(ENABLED[case]["scene"])
    names = [b.get("name") for b in (yaml.safe_load(Path(scene).read_text()).get("bodies") or [])]
    if body not in names:
        raise WorkflowError(
            f"config/config.yaml: cases.{case}.hulls.{body}: the scene {scene} has no body named {body!r} "
            f"(its bodies: {names}). Fix: use one of those names."
        )
    return names.index(body)



def extract_args(wildcards):
    e = case_cfg(wildcards).get("extract", {}) or {}
    out = []
    if "spacing" in e:
        out.append(f"--spacing {e['spacing']}")
    for key in ("x_range", "y_range", "z_range", "average"):
        if key in e:
            out.append(f"--{key.replace('_', '-')} {e[key][0]} {e[key][1]}")
    for name, (px, py) in sorted((e.get("probes") or {}).items()):
        out.append(f"--probe {shlex.quote(f'{name}={px},{py}')}")
    out += [f"--cut {y}" for y in e.get("cuts", [])]
    return " ".join(out)


def compare_cfg(wildcards):
    return case_cfg(wildcards)["compare"][wildcards.comparison]


def run_dir(wildcards):
    return f"results/{wildcards.case}/{wildcards.scale}/run"


def extract_dir(wildcards):
    return f"results/{wildcards.case}/{wildcards.scale}/extract"


def launch(wildcards, resources):
    return f"{resources.mpi} -n {resources.tasks}" if resources.mpi else ""


def compare_inputs(wildcards):
    c = compare_cfg(wildcards)
    base = f"results/{wildcards.case}/{wildcards.scale}"
    inp = {"record": f"{base}/run/run.json"}
    if c["kind"] == "hydrostatic":
        inp["eta_mean"] = f"{base}/extract/eta_mean.nc"
    elif c["kind"] == "series":
        inp["sim"] = f"{base}/run/probes.csv" if c.get("sim", "probes") == "probes" else f"{base}/extract/eta_probes.nc"
        inp["mapping"] = repo_path(c["mapping"])
    elif c["kind"] == "cut":
        inp["sim"] = f"{base}/extract/eta_cuts.nc"
        inp["reference"] = repo_path(c["reference"])
    elif c["kind"] == "field":
        inp["sim"] = f"{base}/extract/eta_mean.nc"
        inp["reference"] = repo_path(c["reference"])
    elif c["kind"] in SHIP_KINDS:  # the ship products sit beside eta_mean.nc (extract writes them with it)
        inp["mean"] = f"{base}/extract/eta_mean.nc"
        inp["michell"] = f"{base}/reference/michell.nc"
    return inp


#: comparisons of a ship run (shipwave compare): the extract product each reads
SHIP_KINDS = {"hull-profile": "eta_hull.nc", "resistance": "wave_resistance_{body}.nc", "wave-pattern": "eta_mean_full.nc"}


def compare_args(wildcards, input):
    c = compare_cfg(wildcards)
    k = c["kind"]
    run = str(Path(input.record).parent)
    if k == "front":
        a = f"--run {run} --column-width {c['column_width']}" + (f" --z-max {c['z_max']}" if "z_max" in c else "")
    elif k == "hydrostatic":
        a = f"--run {run} --depth {c['depth']} --eta-mean {input.eta_mean}"
    elif k == "series":
        a = f"--sim {input.sim} --mapping {input.mapping} --run-json {input.record}"
    elif k == "jet":
        a = f"--run {run}" + (" --window {} {}".format(*c["window"]) if "window" in c else "")
    elif k in SHIP_KINDS:
        sim = str(Path(input.mean).parent / SHIP_KINDS[k].format(body=c.get("body", "hull")))
        a = f"--sim {sim} --fn {c['fn']}"
        a += {"hull-profile": f" --body {c.get('body', 'hull')}" + (f" --reference {repo_path(c['reference'])}"
                                                                   if "reference" in c else ""),
              "resistance": f" --michell {input.michell}", "wave-pattern": f" --reference {input.michell}"}[k]
    else:
        a = f"--sim {input.sim} --reference {input.reference}" + (f" --y {c['y']}" if k == "cut" else "")
        a += (f" --time {c['time']}" if "time" in c else "") + (f" --format {c['format']}" if "format" in c else "")
    targets = " ".join(f"--target {m}={v}" for m, v in sorted((c.get("targets") or {}).items()))
    return f"{k} {a} {targets}"


def pending_item(name, case):
    return f"{name}:{case.get('pending_reason', 'disabled')}"


def tables_args(wildcards, input):
    runs = [
        f"--run {c}:{s}:results/{c}/{s}/run:results/{c}/{s}/benchmarks/run.tsv:"
        f"{int(ENABLED[c].get('mpi_tasks', config['solver']['mpi_tasks']))}"
        for c, s in RUNS
    ]
    cmps = [f"--compare {c}:{s}:results/{c}/{s}/compare/{n}/metrics.json" for c, s, n in COMPARES]
    pend = [f"--pending {shlex.quote(pending_item(c, v))}" for c, v in PENDING.items()]
    return " ".join(runs + cmps + pend)
