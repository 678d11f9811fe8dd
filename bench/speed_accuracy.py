#!/usr/bin/python3
"""Speed against accuracy: eta* and m_eff of two excitation points over integrators, time steps, friction
models and normal laws, each run timed, all from the same settled beds. Writes the runs as CSV; the chart and
the error table are drawn from that CSV by tools/pdamp_plots/speed_accuracy.py (run at the end).

    /usr/bin/python3 bench/speed_accuracy.py [--pdamp build/pdamp] [--beds 3] [--jobs 1] [--quick]

Design (docs/performance.md, "Speed against accuracy"):
- Points: the baseline (100 Hz, Gamma 10) and a fluidized point (250 Hz, Gamma 3); the JSON's motion mode is
  recorded for each run.
- Beds: K settled beds of the baseline scenario (seeds 1..K, default fill), exported once with
  --export-state and given to every run as initial_state.file, whatever its contact model.
- Settings: integrator gear5 and verlet; dt = t_c / N for N in 10, 20, 50, 100, 200 (`simulation.dt:
  {steps_per_contact: N}`, t_c the Hertz contact time of `dt: auto`), plus `dt: auto` itself; friction none,
  sliding, sticking with the Gonthier law; the other normal laws this build knows, with sliding friction
  (liggghts-hertz with its own history model).
- Windows: "full" is the scenario's measurement (25 periods, the first 5 discarded); "short" measures the
  second period only (periods 2, discard 1), before the chaos of the shaken bed has separated the runs.
- Chaos: each variant also runs at gear5, t_c / 20 from every bed with its highest sphere moved by 1 nm; the
  difference from the unmoved bed's run is chaos alone and gives the floor of the chart.
- Each setting runs on every bed; the K runs of one setting are also its timing repeats (same steps, nearly
  the same contacts): the chart uses their median. The time is the CPU time of the single-threaded pdamp
  process (what the point costs on a free core; on a shared machine the wall time mostly measures the other
  jobs); the point's own wall time from the JSON is kept beside it.
Runs that stop with a numerical error (exit 3) are recorded with status "failed" and its message.
"""

import argparse
import csv
import json
import os
import resource
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor

HERE = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SCENARIO = os.path.join(HERE, "scenarios", "baseline.yaml")

POINTS = {  # name: (frequency [Hz], Gamma)
    "baseline": (100.0, 10.0),
    "fluidized": (250.0, 3.0),
}
STEPS_PER_CONTACT = [10, 20, 50, 100, 200]
INTEGRATORS = ["gear5", "verlet"]
FRICTIONS = ["none", "sliding", "sticking"]
# Normal laws besides the default Gonthier law, each with the friction model it runs with (LIGGGHTS' Hertz law
# comes with its own tangential history model); those this pdamp refuses (exit 2) are skipped with a note.
OTHER_LAWS = {"linear": "sliding", "hertz-damped": "sliding", "liggghts-hertz": "history"}
WINDOWS = {"full": None, "short": ("2", "1")}  # (periods, discard_periods); None: the scenario's own

FIELDS = ["point", "frequency_hz", "gamma", "window", "law", "friction", "integrator", "steps_per_contact",
          "bed", "status", "dt_s", "steps", "cpu_s", "wall_s", "eta_star", "m_eff_ratio", "motion_mode",
          "ledger_residual_ratio", "damping_caps", "message"]


def run_pdamp(pdamp, sets, out_h5, extra=()):
    """Runs pdamp; returns (exit code, stdout, stderr, CPU seconds of the process)."""
    args = [pdamp, "run", SCENARIO, "--json", "--threads", "1", "--fresh", "--out", out_h5, *extra]
    for s in sets:
        args += ["--set", s]
    with tempfile.TemporaryFile("w+") as out, tempfile.TemporaryFile("w+") as err:
        p = subprocess.Popen(args, stdout=out, stderr=err, text=True)
        # wait4 gives this child's own CPU time, which other jobs at once do not change
        _, status, usage = os.wait4(p.pid, 0)
        p.returncode = os.waitstatus_to_exitcode(status)
        out.seek(0)
        err.seek(0)
        return p.returncode, out.read(), err.read(), usage.ru_utime + usage.ru_stime


def export_beds(pdamp, work, count):
    beds = []
    for seed in range(1, count + 1):
        path = os.path.join(work, f"bed_seed{seed}.csv")
        if not os.path.exists(path):
            rc, _, err, _ = run_pdamp(pdamp, [f"simulation.seed={seed}", "simulation.periods=1",
                                           "simulation.discard_periods=0"],
                                   os.path.join(work, "bed.h5"), ["--export-state", path])
            if rc != 0:
                sys.exit(f"speed_accuracy: preparing bed {seed} failed (exit {rc}): {err.strip()}")
        beds.append(path)
    return beds


def nudged_bed(path):
    """The same bed with its highest sphere moved by 1 nm along x: runs from it differ from the bed's only by
    the chaos of the shaken bed, which sets the floor below which a method error cannot be told from it."""
    out = path.replace(".csv", "-nudged.csv")
    with open(path, newline="") as fh:
        rows = list(csv.reader(fh))
    head, body = rows[0], rows[1:]
    x, z = head.index("x"), head.index("z")
    top = max(body, key=lambda r: float(r[z]))
    top[x] = repr(float(top[x]) + 1e-9)
    with open(out, "w", newline="") as fh:
        csv.writer(fh).writerows([head] + body)
    return out


def law_known(pdamp, law, bed, work):
    """A law this build accepts: one short period of it runs (exit 0 or 3), an unknown name exits 2."""
    if law == "gonthier":
        return True
    rc, _, err, _ = run_pdamp(pdamp, [f"contact.normal={law}", f"contact.friction.model={OTHER_LAWS[law]}",
                                      f"initial_state.file={bed}",
                                   "simulation.periods=1", "simulation.discard_periods=0"],
                           os.path.join(work, f"probe-{law}.h5"))
    if rc == 2:
        print(f"speed_accuracy: normal law '{law}' is not available here, left out ({err.strip()})",
              file=sys.stderr)
        return False
    return True


CHAOS_SETTING = ("gear5", 20)  # where the nudged beds run: chaos hardly depends on the step, so the cheap one


def settings(laws, quick, only):
    """Every (window, law, friction, integrator, N, nudged) to run; N = 'auto' for dt: auto."""
    spc = [20, 100] if quick else STEPS_PER_CONTACT
    out = []
    for window in WINDOWS:
        variants = [("gonthier", f) for f in FRICTIONS] + [(law, OTHER_LAWS[law]) for law in laws if law != "gonthier"]
        for law, friction in variants:
            if only and f"{law}/{friction}" not in only:
                continue
            for integrator in INTEGRATORS:
                for n in spc + ["auto"]:
                    out.append((window, law, friction, integrator, n, False))
            out.append((window, law, friction, *CHAOS_SETTING, True))
    return out


def one_run(pdamp, work, point, window, law, friction, integrator, n, nudged, bed_index, bed):
    f, gamma = POINTS[point]
    if nudged:
        bed = bed.replace(".csv", "-nudged.csv")
        bed_index = f"{bed_index}-nudged"
    dt = "auto" if n == "auto" else f"{{steps_per_contact: {n}}}"
    sets = [f"excitation={{direction: [1, 0, 0], frequency_hz: {f:g}, gamma: {gamma:g}}}",
            f"initial_state.file={bed}", f"simulation.integrator={integrator}", f"simulation.dt={dt}",
            f"contact.normal={law}", f"contact.friction.model={friction}"]
    if WINDOWS[window]:
        periods, discard = WINDOWS[window]
        sets += [f"simulation.periods={periods}", f"simulation.discard_periods={discard}"]
    tag = f"{point}-{window}-{law}-{friction}-{integrator}-{n}-{bed_index}"
    h5 = os.path.join(work, f"run-{os.getpid()}-{tag}.h5")
    started = time.monotonic()
    rc, out, err, cpu = run_pdamp(pdamp, sets, h5)
    row = {"point": point, "frequency_hz": f, "gamma": gamma, "window": window, "law": law,
           "friction": friction, "integrator": integrator, "steps_per_contact": n, "bed": bed_index}
    if os.path.exists(h5):
        os.remove(h5)
    if rc == 0:
        j = json.loads(out.strip().splitlines()[-1])
        row.update(status="ok", dt_s=j["dt_s"], steps=j["steps"], cpu_s=f"{cpu:.4g}", wall_s=j["wall_s"], eta_star=j["eta_star"],
                   m_eff_ratio=j["m_eff_ratio"], motion_mode=j["motion_mode"],
                   ledger_residual_ratio=j["ledger_residual_ratio"], damping_caps=j["damping_caps"], message="")
    elif rc == 3:
        lines = [l for l in err.strip().splitlines() if l.strip()]
        row.update(status="failed", cpu_s=f"{cpu:.4g}", wall_s=f"{time.monotonic() - started:.4g}", message=lines[-1] if lines else "")
    else:
        sys.exit(f"speed_accuracy: pdamp run {tag} exited {rc}: {err.strip()}")
    return row


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--pdamp", default=os.path.join(HERE, "build", "pdamp"))
    ap.add_argument("--beds", type=int, default=3, help="settled beds (initial states) per setting")
    ap.add_argument("--jobs", type=int, default=1, help="runs at once (timings are cleaner with 1)")
    ap.add_argument("--quick", action="store_true", help="N = 20 and 100 only, for trying the script")
    ap.add_argument("--out-dir", default=os.path.join(HERE, "docs"))
    ap.add_argument("--work", default=os.path.join(HERE, "build", "speed-accuracy"))
    ap.add_argument("--no-plot", action="store_true")
    ap.add_argument("--variants", default="",
                    help="only these LAW/FRICTION, comma-separated (e.g. linear/sliding); default all")
    ap.add_argument("--append", action="store_true",
                    help="keep the runs file's other variants (same --work, so the same beds) and replace these")
    a = ap.parse_args()
    os.makedirs(a.work, exist_ok=True)
    os.makedirs(a.out_dir, exist_ok=True)
    start = time.monotonic()

    beds = export_beds(a.pdamp, a.work, a.beds)
    for bed in beds:
        nudged_bed(bed)
    laws = ["gonthier"] + [law for law in OTHER_LAWS if law_known(a.pdamp, law, beds[0], a.work)]
    only = {v.strip() for v in a.variants.split(",") if v.strip()}
    jobs = [(point, *s, k + 1, bed) for point in POINTS for s in settings(laws, a.quick, only)
            for k, bed in enumerate(beds)]
    print(f"speed_accuracy: {len(jobs)} runs, laws {', '.join(laws)}, {a.beds} beds, {a.jobs} at once",
          file=sys.stderr)
    rows = []
    with ThreadPoolExecutor(max_workers=max(1, a.jobs)) as pool:
        for i, row in enumerate(pool.map(lambda j: one_run(a.pdamp, a.work, *j), jobs)):
            rows.append(row)
            if (i + 1) % 25 == 0 or i + 1 == len(jobs):
                print(f"  {i + 1}/{len(jobs)} runs, {time.monotonic() - start:.0f} s", file=sys.stderr)

    runs_csv = os.path.join(a.out_dir, "speed-accuracy-runs.csv")
    if a.append and os.path.exists(runs_csv):
        done = {(r["law"], r["friction"]) for r in rows}
        with open(runs_csv, newline="") as fh:
            rows = [r for r in csv.DictReader(fh) if (r["law"], r["friction"]) not in done] + rows
    with open(runs_csv, "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=FIELDS, restval="")
        w.writeheader()
        w.writerows(rows)
    total = time.monotonic() - start
    children = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = children.ru_utime + children.ru_stime  # every pdamp run and the bed preparation
    print(f"speed_accuracy: {len(rows)} runs in {total:.0f} s wall, {cpu:.0f} s CPU; {runs_csv}", file=sys.stderr)
    if not a.no_plot:
        plot = os.path.join(HERE, "tools", "pdamp_plots", "speed_accuracy.py")
        subprocess.run([sys.executable, plot, runs_csv, "--out-dir", a.out_dir], check=True)


if __name__ == "__main__":
    main()
