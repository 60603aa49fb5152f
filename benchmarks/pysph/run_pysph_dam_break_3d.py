#!/usr/bin/env python
"""Reproducible benchmark of PySPH's ``pysph.examples.dam_break_3d``.

Run with the PySPH venv's python (see setup_venv.sh)::

    benchmarks/.venv-pysph/bin/python benchmarks/pysph/run_pysph_dam_break_3d.py

The parent process launches one fresh worker process per (thread count,
repetition) with ``OMP_NUM_THREADS`` set, because OpenMP reads it at start-up.
Each worker builds the example's ``DamBreak3D`` Application programmatically
(``--openmp --dx DX --max-steps N --disable-output``), runs it, and times
every step with ``time.perf_counter`` in a post-step callback, so code
generation / compilation / particle creation / the initial acceleration
evaluation are all excluded.  The first ``--warmup`` steps are dropped too.

Neighbour pairs are counted independently with ``scipy.spatial.cKDTree`` on
the particle arrays at the end of the run, for exactly the (destination,
source) loops present in the scheme's equation groups, using PySPH's own
selection rule (``|r_ij| < radius_scale * max(h_i, h_j)``, see
``pysph/base/linked_list_nnps.pyx``), and cross-checked against PySPH's NNPS
for a random sample of destination particles.
"""
import argparse
import datetime
import json
import os
import platform
import shlex
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
BENCH = os.path.dirname(HERE)
WORK = os.path.join(BENCH, '.work', 'pysph')
COUNT_STEPS = 2  # steps of the (untimed) compile + neighbour-counting run
DEFAULT_OUT = os.path.join(BENCH, 'results', 'pysph_dam_break_3d.json')


# --------------------------------------------------------------------------
# helpers
# --------------------------------------------------------------------------
def read_proc_stat_cpu():
    """Aggregate 'cpu' line of /proc/stat as a dict of jiffies."""
    names = ['user', 'nice', 'system', 'idle', 'iowait', 'irq', 'softirq',
             'steal', 'guest', 'guest_nice']
    with open('/proc/stat') as f:
        for line in f:
            if line.startswith('cpu '):
                vals = [int(v) for v in line.split()[1:]]
                return dict(zip(names, vals))
    return {}


def stat_delta(a, b):
    d = {k: b[k] - a[k] for k in a}
    # guest time is already included in user/nice.
    total = sum(d[k] for k in ['user', 'nice', 'system', 'idle', 'iowait',
                               'irq', 'softirq', 'steal'])
    return {
        'steal_jiffies': d['steal'],
        'total_jiffies': total,
        'steal_fraction': (d['steal'] / total) if total > 0 else 0.0,
        'clk_tck': os.sysconf('SC_CLK_TCK'),
    }


def interference(a, b, own_cpu_seconds):
    """Share of the machine's CPU capacity, between two /proc/stat samples,
    that was stolen by the hypervisor or used by processes other than ours."""
    d = {k: b[k] - a[k] for k in a}
    total = sum(d[k] for k in ['user', 'nice', 'system', 'idle', 'iowait',
                               'irq', 'softirq', 'steal'])
    busy = sum(d[k] for k in ['user', 'nice', 'system', 'irq', 'softirq'])
    own = own_cpu_seconds * os.sysconf('SC_CLK_TCK')
    foreign = max(0.0, busy - own)
    if total <= 0:
        return 0.0, 0.0
    return d['steal'] / total, foreign / total


def wait_for_quiet(max_wait, threshold=0.10, probe=2.0):
    """Wait (at most max_wait s) until other processes + steal use less than
    `threshold` of the machine over a `probe`-second window."""
    t0 = time.perf_counter()
    while True:
        a = read_proc_stat_cpu()
        time.sleep(probe)
        b = read_proc_stat_cpu()
        st, fo = interference(a, b, 0.0)
        waited = time.perf_counter() - t0
        if st + fo < threshold or waited >= max_wait:
            return {'waited_seconds': waited, 'steal_fraction': st,
                    'foreign_busy_fraction': fo,
                    'quiet': st + fo < threshold}


def app_argv(args):
    return ['--openmp', '--dx', repr(args.dx), '--max-steps',
            str(args.steps), '--disable-output', '-q',
            '-d', os.path.join(WORK, 'out_%d' % os.getpid())]


# --------------------------------------------------------------------------
# neighbour counting
# --------------------------------------------------------------------------
def neighbour_loops(equations):
    """(group index, dest, [sources]) for every equation group that has at
    least one equation with sources, i.e. that runs a neighbour loop.
    PySPH generates, per group, per destination, one neighbour loop per
    source array in which all the group's equations with that source are
    evaluated together."""
    from pysph.sph.equation import Group
    loops = []

    def walk(groups, prefix):
        for gi, g in enumerate(groups):
            label = '%s%d' % (prefix, gi)
            if not isinstance(g, Group):
                continue
            if g.has_subgroups:
                walk(g.equations, label + '.')
                continue
            per_dest = {}
            for eq in g.equations:
                if eq.sources:
                    srcs = per_dest.setdefault(eq.dest, [])
                    for s in eq.sources:
                        if s not in srcs:
                            srcs.append(s)
                    per_dest.setdefault('__eqs__' + eq.dest, []).append(
                        '%s(%s)' % (type(eq).__name__, ','.join(eq.sources)))
            for dest, srcs in per_dest.items():
                if dest.startswith('__eqs__'):
                    continue
                loops.append({
                    'group': label, 'dest': dest, 'sources': srcs,
                    'equations': per_dest['__eqs__' + dest],
                    'real': bool(g.real),
                })
    walk(equations, '')
    return loops


def count_pairs(particles, loops, radius_scale):
    import numpy as np
    from scipy.spatial import cKDTree
    pa = {p.name: p for p in particles}
    data = {}
    for name, p in pa.items():
        n = p.get_number_of_particles()  # real (local) particles only
        x = np.c_[p.x[:n], p.y[:n], p.z[:n]]
        h = np.asarray(p.h[:n])
        data[name] = (x, h)
    hs = np.concatenate([d[1] for d in data.values()])
    h_const = float(hs.max() - hs.min()) < 1e-12 * float(hs.max())
    if not h_const:
        raise RuntimeError('variable h: counting needs max(h_i,h_j) rule')
    h = float(hs[0])
    r = radius_scale * h
    # PySPH uses a strict '<'; cKDTree counts '<=', so shrink by one ulp.
    r_q = np.nextafter(r, 0.0)
    trees = {k: cKDTree(v[0]) for k, v in data.items()}
    result = []
    for lp in loops:
        xd = data[lp['dest']][0]
        nd = len(xd)
        per_src = {}
        nbr_count = np.zeros(nd, dtype=np.int64)
        for s in lp['sources']:
            cnt = trees[s].query_ball_point(xd, r_q, return_length=True)
            cnt = np.asarray(cnt, dtype=np.int64)
            if s == lp['dest']:
                cnt = cnt - 1  # drop i == j
            per_src[s] = int(cnt.sum())
            nbr_count += cnt
        result.append(dict(lp, n_dest=nd, pairs_per_source=per_src,
                           pairs=int(sum(per_src.values())),
                           mean_neighbours=float(nbr_count.mean()),
                           mean_neighbours_of_dest_with_any=float(
                               nbr_count[nbr_count > 0].mean())
                           if (nbr_count > 0).any() else 0.0))
    return h, r, result


def crosscheck_with_pysph_nnps(app, loops, radius_scale, nsample=2000):
    """Compare cKDTree counts to PySPH's own NNPS (self pair removed) for a
    random sample of destination particles of every loop."""
    import numpy as np
    from scipy.spatial import cKDTree
    from cyarray.carray import UIntArray
    particles = app.particles
    names = [p.name for p in particles]
    nnps = app.solver.integrator.nnps
    nnps.update()
    rng = np.random.default_rng(1)
    out = []
    nbrs = UIntArray()
    for lp in loops:
        di = names.index(lp['dest'])
        dpa = particles[di]
        nd = dpa.get_number_of_particles()
        idx = rng.choice(nd, size=min(nsample, nd), replace=False)
        mism = 0
        tot_nnps = 0
        tot_kd = 0
        for s in lp['sources']:
            si = names.index(s)
            spa = particles[si]
            ns = spa.get_number_of_particles()
            tree = cKDTree(np.c_[spa.x[:ns], spa.y[:ns], spa.z[:ns]])
            xd = np.c_[dpa.x[idx], dpa.y[idx], dpa.z[idx]]
            r = radius_scale * float(dpa.h[0])
            kd = np.asarray(tree.query_ball_point(
                xd, np.nextafter(r, 0.0), return_length=True))
            nnps.set_context(si, di)
            for k, i in enumerate(idx):
                nbrs.reset()
                nnps.get_nearest_particles(si, di, int(i), nbrs)
                c = nbrs.length - (1 if si == di else 0)
                tot_nnps += c
                tot_kd += int(kd[k]) - (1 if si == di else 0)
                if c != int(kd[k]) - (1 if si == di else 0):
                    mism += 1
        out.append({'dest': lp['dest'], 'sources': lp['sources'],
                    'sampled_dest': int(len(idx)),
                    'pairs_pysph_nnps': tot_nnps, 'pairs_ckdtree': tot_kd,
                    'mismatching_particles': mism})
    return out


# --------------------------------------------------------------------------
# worker: one run in this process
# --------------------------------------------------------------------------
def worker(args):
    os.makedirs(WORK, exist_ok=True)
    import pysph
    from pysph.examples import dam_break_3d as ex

    app = ex.DamBreak3D()
    t0 = time.perf_counter()
    app.setup(app_argv(args))
    t_setup = time.perf_counter() - t0

    solver = app.solver
    integ = solver.integrator
    n_eval = [0]
    orig_ca = integ.compute_accelerations

    def counting_ca(*a, **kw):
        n_eval[0] += 1
        return orig_ca(*a, **kw)
    integ.compute_accelerations = counting_ca

    # Time spent in the (serial) NNPS update, via a thin proxy around the
    # integrator's NNPS object (the acceleration evals keep the real one).
    nnps_time = [0.0]

    class NNPSProxy(object):
        def __init__(self, obj):
            self.__dict__['_obj'] = obj

        def update(self):
            t = time.perf_counter()
            r = self._obj.update()
            nnps_time[0] += time.perf_counter() - t
            return r

        def __getattr__(self, name):
            return getattr(self._obj, name)

    real_nnps = integ.nnps
    integ.nnps = NNPSProxy(real_nnps)

    stamps = []
    steal = []
    nnps_marks = []

    def pre_step(s):
        st = read_proc_stat_cpu()
        steal.append((st, time.process_time()))
        nnps_marks.append(nnps_time[0])
        stamps.append(('pre', time.perf_counter()))

    solver.add_pre_step_callback(pre_step)
    solver.add_post_step_callback(lambda s: stamps.append(
        ('post', time.perf_counter())))

    t0 = time.perf_counter()
    app.solve()
    t_solve = time.perf_counter() - t0

    pre = [t for k, t in stamps if k == 'pre']
    post = [t for k, t in stamps if k == 'post']
    nsteps = len(post)
    # Full loop time per step: pre-step(k) -> pre-step(k+1); the last step is
    # closed by its post-step stamp plus the (tiny) bookkeeping is omitted.
    loop = [pre[k + 1] - pre[k] for k in range(nsteps - 1)]
    integ_only = [post[k] - pre[k] for k in range(nsteps)]
    w = args.warmup
    intf = [interference(steal[k][0], steal[k + 1][0],
                         steal[k + 1][1] - steal[k][1])
            for k in range(nsteps - 1)]
    steal_frac = [x[0] for x in intf]
    foreign_frac = [x[1] for x in intf]
    nnps_step = [nnps_marks[k + 1] - nnps_marks[k] for k in range(nsteps - 1)]
    integ.nnps = real_nnps
    res = {
        'pysph_version': pysph.__version__,
        'omp_num_threads': os.environ.get('OMP_NUM_THREADS'),
        'setup_seconds': t_setup,
        'solve_seconds': t_solve,
        'steps': nsteps,
        'warmup_steps_dropped': w,
        'step_seconds_loop': loop[w:],
        'step_seconds_integrator': integ_only[w:],
        'step_steal_fraction': steal_frac[w:],
        'step_foreign_busy_fraction': foreign_frac[w:],
        'step_seconds_nnps_update': nnps_step[w:],
        'acceleration_evals_per_step': n_eval[0] / nsteps,
        'dt_final': float(solver.dt),
        't_final': float(solver.t),
        'n_particles': {p.name: int(p.get_number_of_particles())
                        for p in app.particles},
        'integrator': type(integ).__name__,
        'nnps': type(integ.nnps).__name__,
        'kernel': type(solver.kernel).__name__,
        'radius_scale': float(solver.kernel.radius_scale),
        'scheme': type(app.scheme.scheme if hasattr(app.scheme, 'scheme')
                       else app.scheme).__name__,
        'hdx': float(app.hdx),
        'dx': float(app.dx),
    }
    if args.count:
        loops = neighbour_loops(app.equations)
        h, r, counted = count_pairs(app.particles, loops,
                                    res['radius_scale'])
        res['h'] = h
        res['support_radius'] = r
        res['loops'] = counted
        res['nnps_crosscheck'] = crosscheck_with_pysph_nnps(
            app, loops, res['radius_scale'])
        res['equations_repr'] = repr(app.equations)
    with open(args.worker_out, 'w') as f:
        json.dump(res, f, indent=1)


# --------------------------------------------------------------------------
# parent: repetitions over thread counts
# --------------------------------------------------------------------------
def launch(args, threads, count, log, steps=None):
    fd, out = tempfile.mkstemp(suffix='.json', dir=WORK)
    os.close(fd)
    cmd = [sys.executable, os.path.abspath(__file__), '--worker',
           '--worker-out', out, '--dx', repr(args.dx), '--steps',
           str(steps or args.steps), '--warmup',
           str(0 if steps else args.warmup)]
    if count:
        cmd.append('--count')
    env = dict(os.environ, OMP_NUM_THREADS=str(threads))
    quiet = wait_for_quiet(args.max_wait_quiet)
    s0 = read_proc_stat_cpu()
    t0 = time.perf_counter()
    with open(log, 'a') as lf:
        lf.write('\n### OMP_NUM_THREADS=%d %s\n' % (threads, shlex.join(cmd)))
        lf.flush()
        subprocess.run(cmd, env=env, stdout=lf, stderr=subprocess.STDOUT,
                       check=True)
    wall = time.perf_counter() - t0
    s1 = read_proc_stat_cpu()
    with open(out) as f:
        res = json.load(f)
    os.unlink(out)
    res['process_wall_seconds'] = wall
    res['proc_stat'] = stat_delta(s0, s1)
    res['quiet_check_before_run'] = quiet
    return res


def parent(args):
    os.makedirs(WORK, exist_ok=True)
    log = os.path.join(WORK, 'run.log')
    open(log, 'w').close()
    date = datetime.datetime.now(datetime.timezone.utc).isoformat()
    # Warm the generated-code cache (~/.pysph/source) so that compile time
    # never lands in a timed run (it is excluded anyway, this just makes the
    # timed runs uniform).  This run also does the neighbour counting.
    print('compile / count run ...', flush=True)
    ref = launch(args, max(args.threads), True, log, steps=COUNT_STEPS)
    runs = {t: [] for t in args.threads}
    # Interleave thread counts so that slow phases of a noisy host (CPU steal)
    # hit both alike.
    for rep in range(args.reps):
        for t in args.threads:
            r = launch(args, t, False, log)
            med = statistics.median(r['step_seconds_loop'])
            print('threads=%d rep=%d median step %.4f s (steal %.2f%%, '
                  'other procs %.1f%%, nnps update %.3f s/step)'
                  % (t, rep, med, 100 * r['proc_stat']['steal_fraction'],
                     100 * statistics.median(r['step_foreign_busy_fraction']),
                     statistics.median(r['step_seconds_nnps_update'])),
                  flush=True)
            runs[t].append(r)

    loops = ref['loops']
    pairs_per_eval = sum(lp['pairs'] for lp in loops)
    evals = ref['acceleration_evals_per_step']
    pairs_per_step = pairs_per_eval * evals
    fl = [lp for lp in loops if lp['dest'] == 'fluid']
    n = ref['n_particles']
    results = {}
    for t, rs in runs.items():
        meds = [statistics.median(r['step_seconds_loop']) for r in rs]
        imeds = [statistics.median(r['step_seconds_integrator']) for r in rs]
        sps = statistics.median(meds)
        st = [r['proc_stat'] for r in rs]
        pooled = [(d, f + g) for r in rs for d, f, g in zip(
            r['step_seconds_loop'], r['step_steal_fraction'],
            r['step_foreign_busy_fraction'])]
        low = [d for d, f in pooled if f < args.low_steal]
        nn = [statistics.median(r['step_seconds_nnps_update']) for r in rs]
        results[str(t)] = {
            'omp_num_threads': t,
            'seconds_per_step_median': sps,
            'seconds_per_step_per_repetition': meds,
            'seconds_per_step_integrator_only_median': statistics.median(
                imeds),
            'pair_evaluations_per_second': pairs_per_step / sps,
            'seconds_per_step_min_of_repetition_medians': min(meds),
            'pair_evaluations_per_second_best_repetition':
                pairs_per_step / min(meds),
            'low_steal_steps': {
                'threshold_steal_fraction': args.low_steal,
                'n_steps': len(low),
                'n_steps_total': len(pooled),
                'seconds_per_step_median': statistics.median(low)
                if low else None,
                'pair_evaluations_per_second':
                    pairs_per_step / statistics.median(low) if low else None,
                'note': 'steps (pooled over repetitions) during which '
                        'steal + CPU used by other processes was below the '
                        'threshold share of the whole machine (2 cores); a '
                        'less noise-sensitive estimate',
            },
            'nnps_update_seconds_per_step_median': statistics.median(nn),
            'particle_steps_per_second': (sum(n.values()) / sps),
            'fluid_particle_steps_per_second': n['fluid'] / sps,
            'setup_seconds_per_repetition': [r['setup_seconds'] for r in rs],
            'cpu_steal': {
                'steal_jiffies_per_repetition': [s['steal_jiffies']
                                                 for s in st],
                'steal_fraction_per_repetition': [s['steal_fraction']
                                                  for s in st],
                'steal_fraction_max': max(s['steal_fraction'] for s in st),
                'note': 'whole-machine /proc/stat cpu line, delta over the '
                        'worker process lifetime (setup included); '
                        'fraction = steal / (user+nice+system+idle+iowait+'
                        'irq+softirq+steal)',
            },
        }
    cmdline = shlex.join([sys.executable] + sys.argv)
    out = {
        'benchmark': 'pysph.examples.dam_break_3d',
        'date_utc': date,
        'pysph_version': ref['pysph_version'],
        'python': platform.python_version(),
        'machine': {'nproc': os.cpu_count(), 'platform': platform.platform(),
                    'cpu': _cpu_model()},
        'command_line': cmdline,
        'pysph_application_argv': ['--openmp', '--dx', repr(args.dx),
                                   '--max-steps', str(args.steps),
                                   '--disable-output'],
        'steps_per_run': args.steps,
        'warmup_steps_dropped': args.warmup,
        'repetitions_per_thread_count': args.reps,
        'scheme': ref['scheme'] + ' (example defaults: alpha=0.25, beta=0, '
                  'gamma=7, hg_correction=True, no delta-SPH, continuity '
                  'density, XSPH, adaptive dt, n_damp=50)',
        'integrator': ref['integrator'],
        'nnps': ref['nnps'],
        'kernel': ref['kernel'],
        'radius_scale': ref['radius_scale'],
        'dx': ref['dx'],
        'hdx': ref['hdx'],
        'h': ref['h'],
        'h_over_dx': ref['h'] / ref['dx'],
        'support_radius': ref['support_radius'],
        'n_particles': {'fluid': n['fluid'],
                        'boundary': n['boundary'] + n.get('obstacle', 0),
                        'boundary_walls': n['boundary'],
                        'boundary_obstacle': n.get('obstacle', 0),
                        'total': sum(n.values())},
        'neighbours_per_particle_mean': {
            'fluid_dest_all_sources': sum(
                lp['mean_neighbours'] * lp['n_dest'] for lp in fl)
            / n['fluid'],
            'per_loop': {'%s<-%s' % (lp['dest'], '+'.join(lp['sources'])):
                         lp['mean_neighbours'] for lp in loops},
            'note': 'i != j; at the end of the first (counting) run',
        },
        'neighbour_loops_per_acceleration_eval': [
            {k: lp[k] for k in ('group', 'dest', 'sources', 'equations',
                                'n_dest', 'pairs_per_source', 'pairs')}
            for lp in loops],
        'acceleration_evals_per_step': evals,
        'passes_per_step': evals,
        'pairs_per_pass': pairs_per_eval,
        'pairs_per_step': pairs_per_step,
        'nnps_crosscheck': ref['nnps_crosscheck'],
        'counting': (
            'A "pass" is one acceleration evaluation (integrator.'
            'compute_accelerations, counted by wrapping it: %g per step for '
            '%s, the predictor and the corrector). Each pass runs the '
            'scheme\'s equation groups; the only groups with neighbour loops '
            'are listed in neighbour_loops_per_acceleration_eval (PySPH runs '
            'one loop per (dest, source) array pair in which all equations '
            'of that group for that pair are evaluated together, e.g. '
            'fluid<-fluid evaluates ContinuityEquation+MomentumEquation+'
            'XSPHCorrection in one loop). Pairs are ordered pairs (i in dest, '
            'j in source), i != j, with |r_ij| < radius_scale*h = %g m '
            '(PySPH NNPS rule r < radius_scale*max(h_i,h_j); h is constant), '
            'counted with scipy cKDTree on the particle positions at the end '
            'of a separate untimed counting run of %d steps (positions are '
            'then still essentially the initial lattice; the timed runs '
            'cover < 0.001 s of physical time, so the counts apply). pairs_per_step = pairs_per_pass * passes; '
            'pair_evaluations_per_second = pairs_per_step / '
            'seconds_per_step_median. Note PySPH also includes j == i in its '
            'neighbour lists (that self pair is NOT counted here). Seconds '
            'per step = median over steps (after dropping %d warm-up steps) '
            'of the time between successive pre-step callbacks (whole solver '
            'loop iteration: NNPS update x2, both acceleration evals, '
            'integrator stages, adaptive-dt reduction); the reported value '
            'is the median over repetitions of those per-run medians. '
            'Compile, setup and the initial acceleration evaluation are '
            'excluded.' % (evals, ref['integrator'], ref['support_radius'],
                           COUNT_STEPS, args.warmup)),
        'results_by_threads': results,
        'raw_runs': {str(t): [{k: r[k] for k in (
            'step_seconds_loop', 'step_steal_fraction',
            'step_foreign_busy_fraction', 'quiet_check_before_run',
            'step_seconds_nnps_update', 'setup_seconds', 'solve_seconds',
            'process_wall_seconds', 'proc_stat', 'dt_final', 't_final')}
            for r in rs] for t, rs in runs.items()},
    }
    os.makedirs(os.path.dirname(args.out), exist_ok=True)
    with open(args.out, 'w') as f:
        json.dump(out, f, indent=1)
    print(json.dumps({t: {k: v[k] for k in (
        'seconds_per_step_median', 'pair_evaluations_per_second',
        'seconds_per_step_min_of_repetition_medians', 'low_steal_steps')}
        for t, v in results.items()}, indent=1))
    print('pairs per step:', pairs_per_step, ' written', args.out)


def _cpu_model():
    try:
        with open('/proc/cpuinfo') as f:
            for line in f:
                if line.startswith('model name'):
                    return line.split(':', 1)[1].strip()
    except OSError:
        pass
    return platform.processor()


def main():
    p = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    p.add_argument('--dx', type=float, default=0.0188,
                   help='particle spacing (0.0188 -> 99905 fluid particles; '
                        'the example default is 0.02 -> 80703)')
    p.add_argument('--steps', type=int, default=20,
                   help='time steps per timed run (default 20)')
    p.add_argument('--warmup', type=int, default=3,
                   help='leading steps dropped from the timing')
    p.add_argument('--reps', type=int, default=4)
    p.add_argument('--low-steal', type=float, default=0.05,
                   help='steal + foreign-CPU fraction below which a step '
                        'counts in the extra low_steal_steps estimate')
    p.add_argument('--max-wait-quiet', type=float, default=60.0,
                   help='before each run wait up to this many seconds for '
                        'the machine to be quiet (other processes + steal '
                        '< 10%%)')
    p.add_argument('--threads', type=int, nargs='+', default=[1, 2])
    p.add_argument('--out', default=DEFAULT_OUT)
    p.add_argument('--worker', action='store_true', help=argparse.SUPPRESS)
    p.add_argument('--worker-out', help=argparse.SUPPRESS)
    p.add_argument('--count', action='store_true', help=argparse.SUPPRESS)
    args = p.parse_args()
    if args.worker:
        worker(args)
    else:
        parent(args)


if __name__ == '__main__':
    main()
