#!/usr/bin/python3
"""pdamp and LIGGGHTS side by side on the same scene, from the same settled beds.

For each seed, pdamp fills and settles a bed (`pdamp liggghts` writes it as state.csv beside the LIGGGHTS
deck); for each excitation point both codes start from that bed: `pdamp run` with
initial_state.file = state.csv, and LIGGGHTS with the deck `pdamp liggghts` writes (same container mesh,
materials, constant restitution, friction, dt, start velocities; all periods in one run). LIGGGHTS's
per-step bed force goes through `pdamp metrics`, the analysis `pdamp run` applies to its own force. Each
LIGGGHTS point runs twice: once writing the per-step force file (for eta* and m_eff) and once without it
(fix ave/time flushes a line per step, which would be timed as LIGGGHTS's own work), for the time per step.
The three runs of a point are back to back, on one core each, so their wall-time ratio is measured under the
same load.

Writes OUT/runs.csv (one row per point and seed) and OUT/summary.md (the table for docs/performance.md).
"""
import argparse
import json
import math
import os
import re
import resource
import shutil
import statistics
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(os.path.dirname(HERE)))


def cpu_of_children():
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def run(cmd, cwd=None, log=None):
    """Runs cmd; returns (stdout, CPU seconds of the process). Exits with the command's output if it fails.
    The CPU time is reported beside the wall time because the machine may be shared: a process that waits
    for a core does not use CPU meanwhile."""
    cpu0 = cpu_of_children()
    p = subprocess.run(cmd, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    cpu = cpu_of_children() - cpu0
    if log:
        with open(log, "w") as f:
            f.write(p.stdout)
    if p.returncode != 0:
        sys.exit("side_by_side: command failed (exit %d): %s\n%s" % (p.returncode, " ".join(cmd), p.stdout[-3000:]))
    return p.stdout, cpu


def json_line(text):
    """The last line of text that is a JSON object."""
    for line in reversed(text.splitlines()):
        line = line.strip()
        if line.startswith("{") and line.endswith("}"):
            return json.loads(line)
    sys.exit("side_by_side: no JSON line in:\n" + text[-2000:])


def point_overrides(f, gamma):
    return ["--set", "excitation.frequency_hz=%g" % f, "--set", "excitation.gamma=%g" % gamma]


def liggghts_loop_time(log_text):
    """Seconds and steps of the run's main loop, from LIGGGHTS's 'Loop time of T on P procs for N steps'."""
    m = re.findall(r"Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps", log_text)
    if not m:
        sys.exit("side_by_side: no 'Loop time' line in the LIGGGHTS log")
    t, procs, steps = m[-1]
    return float(t), int(steps)


def force_csv(deck_dir, dt):
    """LIGGGHTS's fix ave/time file (step, bed force) as pdamp's series CSV (time_s, bed_force_N).

    Step j of the deck's main run is pdamp's time (j + 1) dt: the deck's one-step `run 1` has already moved
    the mesh to X sin(Omega dt), and the mesh's clock goes on from there (README.md, "Start")."""
    src = os.path.join(deck_dir, "force.txt")
    dst = os.path.join(deck_dir, "force.csv")
    with open(src) as f, open(dst, "w") as out:
        out.write("# LIGGGHTS bed force (minus fix mesh/surface/stress), time = (step + 1) * dt\n")
        out.write("time_s,bed_force_N\n")
        for line in f:
            if line.startswith("#"):
                continue
            step, force = line.split()
            out.write("%.17g,%s\n" % ((int(step) + 1) * dt, force))
    return dst


def trajectory_check(pdamp, lig, scenario, state, f, gamma, common, out):
    """Both codes from the same state for 2 periods, every step recorded: the force difference per eighth of a
    period shows how long the two trajectories stay the same before the bed's chaos separates them."""
    import numpy as np  # Debian's python3-numpy and python3-h5py, as pdamp snapshot uses
    import h5py
    deck = os.path.join(out, "trajectory")
    short = common + point_overrides(f, gamma) + ["--set", "simulation.periods=2", "--set",
                                                  "simulation.discard_periods=0"]
    run([pdamp, "liggghts", scenario, deck, "--state", state] + short)
    run([pdamp, "run", scenario, "--out", os.path.join(deck, "pdamp.h5"), "--series", "--set",
         "output.series_stride=1", "--set", "initial_state.file=" + state] + short)
    run([lig, "-in", "in.liggghts", "-log", "record.log"], cwd=deck)
    with open(os.path.join(deck, "in.liggghts")) as fh:
        text = fh.read()
    dt = float(re.search(r"^timestep (\S+)$", text, re.M).group(1))
    n = int(re.search(r"^thermo (\d+)$", text, re.M).group(1))  # steps per period
    with h5py.File(os.path.join(deck, "pdamp.h5"), "r") as h:
        g = h["series/0000"]
        p = dict(zip(np.rint(g["t_s"][:] / dt).astype(int), g["container_force_N"][:]))
    data = np.loadtxt(os.path.join(deck, "force.txt"), comments="#")
    l = dict(zip(data[:, 0].astype(int) + 1, data[:, 1]))  # LIGGGHTS's step j is pdamp's step j + 1
    steps = sorted(set(p) & set(l))
    rows = []
    for k in range(16):
        sel = [j for j in steps if k * n // 8 < j <= (k + 1) * n // 8]
        a = np.array([p[j] for j in sel])
        b = np.array([l[j] for j in sel])
        rms = math.sqrt(float(np.mean(a * a)))
        rows.append(((k + 1) / 8, rms, math.sqrt(float(np.mean((a - b) ** 2))) / rms))
    with open(os.path.join(out, "trajectory.csv"), "w") as fh:
        fh.write("periods,pdamp_force_rms_N,relative_rms_difference\n")
        for r in rows:
            fh.write("%g,%.6g,%.6g\n" % r)
    return rows


def stats(values):
    mean = statistics.fmean(values)
    sd = statistics.stdev(values) if len(values) > 1 else 0.0
    return mean, sd


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--pdamp", default=os.path.join(ROOT, "build", "pdamp"), help="the pdamp program")
    ap.add_argument("--liggghts", default=shutil.which("liggghts") or "liggghts", help="the LIGGGHTS program")
    ap.add_argument("--scenario", default=os.path.join(HERE, "baseline_liggghts.yaml"))
    ap.add_argument("--points", default="40:1,60:15,100:10",
                    help="comma-separated f_Hz:Gamma points (default 40:1,60:15,100:10)")
    ap.add_argument("--seeds", type=int, default=5, help="settled beds (seeds 1..N) per point")
    ap.add_argument("--periods", type=int, default=None, help="override simulation.periods (quick checks)")
    ap.add_argument("--set", action="append", default=[], help="extra scenario override KEY=VALUE")
    ap.add_argument("--out", default=os.path.join(ROOT, "results", "liggghts-side-by-side"))
    ap.add_argument("--timing-repeats", type=int, default=1,
                    help="time each bed and point this many times, the two codes alternating; the table then "
                    "gives medians (a shared machine's load swings single runs by 10-50 %%)")
    ap.add_argument("--no-trajectory", action="store_true",
                    help="skip the step-by-step force comparison over the first 2 periods (first point, seed 1)")
    args = ap.parse_args()

    pdamp, lig = os.path.abspath(args.pdamp), args.liggghts
    if not os.access(pdamp, os.X_OK):
        sys.exit("side_by_side: no pdamp program at %s (build first, or pass --pdamp)" % pdamp)
    if not shutil.which(lig):
        sys.exit("side_by_side: no LIGGGHTS program '%s' (apt-get install liggghts, or run run.sh)" % lig)
    points = []
    for p in args.points.split(","):
        f, g = p.split(":")
        points.append((float(f), float(g)))
    common = []
    for kv in args.set:
        common += ["--set", kv]
    if args.periods:
        common += ["--set", "simulation.periods=%d" % args.periods]
    os.makedirs(args.out, exist_ok=True)
    scenario = os.path.abspath(args.scenario)

    rows = []
    for seed in range(1, args.seeds + 1):
        seed_set = common + ["--set", "simulation.seed=%d" % seed]
        state = None
        for f, gamma in points:
            tag = "f%g_G%g_seed%d" % (f, gamma, seed)
            deck = os.path.join(args.out, tag)
            # The first point of a seed settles the bed; the others start from the same state file.
            cmd = [pdamp, "liggghts", scenario, deck] + seed_set + point_overrides(f, gamma)
            if state:
                cmd += ["--state", state]
            text, _ = run(cmd, log=os.path.join(deck + ".deck.log"))
            if not state:
                state = os.path.join(args.out, "state_seed%d.csv" % seed)
                shutil.copyfile(os.path.join(deck, "state.csv"), state)
            # The deck's dt, to the last digit (the force file counts steps).
            with open(os.path.join(deck, "in.liggghts")) as fh:
                dt = float(re.search(r"^timestep (\S+)$", fh.read(), re.M).group(1))

            # pdamp from the same state, one thread, and LIGGGHTS without the per-step file (timing), back to
            # back, --timing-repeats times; then LIGGGHTS with the file (eta*, m_eff).
            rounds = []
            for _ in range(max(1, args.timing_repeats)):
                text, pcpu = run([pdamp, "run", scenario, "--json", "--threads", "1", "--out",
                               os.path.join(deck, "pdamp.h5"), "--set", "initial_state.file=" + state]
                              + seed_set + point_overrides(f, gamma), log=os.path.join(deck, "pdamp.log"))
                p = json_line(text)
                if abs(p["dt_s"] - dt) > 1e-9 * dt:  # the JSON has 10 digits
                    sys.exit("side_by_side: pdamp ran dt = %g s, the deck has %g s" % (p["dt_s"], dt))
                _, lcpu = run([lig, "-in", "in.liggghts", "-var", "record", "0", "-log", "timing.log"], cwd=deck)
                with open(os.path.join(deck, "timing.log")) as fh:
                    lt, lsteps = liggghts_loop_time(fh.read())
                rounds.append((p["wall_s"], p["step_s"], pcpu, lt, lcpu))
            med = lambda k: statistics.median(r[k] for r in rounds)
            ratio = lambda a, b: statistics.median(r[a] / r[b] for r in rounds)
            run([lig, "-in", "in.liggghts", "-log", "record.log"], cwd=deck)
            series = force_csv(deck, dt)
            text, _ = run([pdamp, "metrics", scenario, series, "--json"] + seed_set + point_overrides(f, gamma))
            m = json_line(text)
            row = {
                "frequency_hz": f, "gamma": gamma, "seed": seed, "dt_s": dt, "steps": p["steps"],
                "pdamp_eta_star": p["eta_star"], "liggghts_eta_star": m["eta_star"],
                "pdamp_m_eff_ratio": p["m_eff_ratio"], "liggghts_m_eff_ratio": m["m_eff_ratio"],
                "pdamp_us_per_step": 1e6 * med(0) / p["steps"],
                "pdamp_loop_us_per_step": 1e6 * med(1) / p["steps"],
                "liggghts_us_per_step": 1e6 * med(3) / lsteps,
                "pdamp_cpu_us_per_step": 1e6 * med(2) / p["steps"],
                "liggghts_cpu_us_per_step": 1e6 * med(4) / lsteps,
                "pdamp_motion_mode": p["motion_mode"],
                "timing_rounds": len(rounds),
            }
            # Each round's ratio (its two runs back to back), then their median.
            row["wall_ratio"] = ratio(3, 0) * p["steps"] / lsteps
            row["loop_ratio"] = ratio(3, 1) * p["steps"] / lsteps
            row["cpu_ratio"] = ratio(4, 2) * p["steps"] / lsteps
            rows.append(row)
            print("f = %g Hz, Gamma = %g, seed %d: eta* pdamp %.4f LIGGGHTS %.4f; m_eff/m_bed %.4f / %.4f; "
                  "us per step %.2f / %.2f (x%.1f; CPU x%.1f; pdamp's loop alone %.2f, x%.1f)" % (
                      f, gamma, seed, row["pdamp_eta_star"], row["liggghts_eta_star"], row["pdamp_m_eff_ratio"],
                      row["liggghts_m_eff_ratio"], row["pdamp_us_per_step"], row["liggghts_us_per_step"],
                      row["wall_ratio"], row["cpu_ratio"], row["pdamp_loop_us_per_step"], row["loop_ratio"]),
                  flush=True)

    trajectory = None
    if not args.no_trajectory:
        f, gamma = points[0]
        trajectory = trajectory_check(pdamp, lig, scenario, os.path.join(args.out, "state_seed1.csv"), f, gamma,
                                      common + ["--set", "simulation.seed=1"], args.out)

    keys = list(rows[0].keys())
    with open(os.path.join(args.out, "runs.csv"), "w") as f:
        f.write(",".join(keys) + "\n")
        for r in rows:
            f.write(",".join(str(r[k]) for k in keys) + "\n")

    lines = ["| f [Hz] | Gamma | beds | eta* pdamp | eta* LIGGGHTS | paired diff. mean (max) | t | m_eff/m_bed pdamp | "
             "m_eff/m_bed LIGGGHTS | us/step pdamp | us/step LIGGGHTS | LIGGGHTS/pdamp | CPU LIGGGHTS/pdamp | "
             "pdamp's loop alone: us/step, LIGGGHTS/pdamp |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for f, gamma in points:
        rs = [r for r in rows if r["frequency_hz"] == f and r["gamma"] == gamma]
        ep, el = stats([r["pdamp_eta_star"] for r in rs]), stats([r["liggghts_eta_star"] for r in rs])
        mp, ml = stats([r["pdamp_m_eff_ratio"] for r in rs]), stats([r["liggghts_m_eff_ratio"] for r in rs])
        diffs = [r["liggghts_eta_star"] / r["pdamp_eta_star"] - 1 for r in rs]
        diff, worst = statistics.fmean(diffs), max(diffs, key=abs)
        # Welch's t of the two means: within the ensembles' spread when |t| is below about 2.
        se = math.sqrt((ep[1] ** 2 + el[1] ** 2) / len(rs))
        t = (el[0] - ep[0]) / se if se > 0 else float("nan")
        tp = statistics.median([r["pdamp_us_per_step"] for r in rs])
        tl = statistics.median([r["liggghts_us_per_step"] for r in rs])
        ratio = statistics.median([r["wall_ratio"] for r in rs])
        cpu_ratio = statistics.median([r["cpu_ratio"] for r in rs])
        tloop = statistics.median([r["pdamp_loop_us_per_step"] for r in rs])
        loop_ratio = statistics.median([r["loop_ratio"] for r in rs])
        lines.append("| %g | %g | %d | %.4f ± %.4f | %.4f ± %.4f | %+.2f %% (%+.2f %%) | %.2f | %.3f ± %.3f | "
                     "%.3f ± %.3f | %.2f | %.2f | %.1f | %.1f | %.2f, %.1f |" % (
                         f, gamma, len(rs), ep[0], ep[1], el[0], el[1], 100 * diff, 100 * worst, t, mp[0], mp[1],
                         ml[0], ml[1], tp, tl, ratio, cpu_ratio, tloop, loop_ratio))
    note = ("\nmean ± sample standard deviation over the beds (seeds 1..%d); paired difference: LIGGGHTS/pdamp - 1 "
            "of eta* from the same bed, averaged (and the largest); t: Welch's t of the two means (difference over its "
            "standard error; |t| < 2: within the ensembles' spread); time per step: median over the beds (pdamp: whole point incl. "
            "analysis; LIGGGHTS: its 'Loop time', run without the per-step force file; pdamp's loop alone: its step loop, "
            "like LIGGGHTS's Loop time without set-up and analysis); ratio: median of the "
            "per-bed ratios, each measured back to back; CPU: the same with the processes' CPU time (user + system, "
            "whole process), which a shared machine inflates less than the wall time; timing rounds per bed: %d "
            "(each bed's times are the medians of its rounds, the two codes alternating, and its ratio the median "
            "of the rounds' ratios).\n" % (args.seeds, max(1, args.timing_repeats)))
    if trajectory:
        f, gamma = points[0]
        note += ("\nSame start, every step (f = %g Hz, Gamma = %g, seed 1): rms of the force difference over the rms "
                 "force, per eighth of a period: %s.\n" % (f, gamma, ", ".join(
                     "%g T: %.1e" % (t, d) for t, _, d in trajectory)))
    with open(os.path.join(args.out, "summary.md"), "w") as f:
        f.write("\n".join(lines) + "\n" + note)
    print("\n".join(lines) + "\n" + note)
    print("written: %s, %s" % (os.path.join(args.out, "runs.csv"), os.path.join(args.out, "summary.md")))


if __name__ == "__main__":
    main()
