"""The speed-accuracy chart from the runs bench/speed_accuracy.py writes (docs/speed-accuracy-runs.csv).

Errors are against a converged reference of the same model variant (normal law and friction model): gear5 at
the finest step, t_c / 200, on the same bed. Every setting ran on K beds; for a quantity q:
- the error of a setting is |mean_k (q_k - q_ref,k)|, relative to |mean_k q_ref,k| for eta*, in units of
  m_bed for m_eff (m_eff/m_bed is already a fraction and crosses zero), drawn with the standard error of that
  mean over the beds;
- the chaos floor is the rms over the beds of the difference between a run and the same run from the bed
  with one sphere moved by 1 nm (gear5, t_c / 20), divided by sqrt(K) like the mean: what chaos alone does.
  An error near or below it cannot be told from chaos; well above it, it is the method's;
- the spread of q_ref over the beds (beds_sd) says how much the packing itself matters.
Different laws and friction models are different physics, not an error: the third column shows how far each
variant's reference is from the default model's (Gonthier, sliding) against its cost at dt auto.

    /usr/bin/python3 tools/pdamp_plots/speed_accuracy.py RUNS.csv [--out-dir DIR] [--note TEXT]

Writes DIR/speed-accuracy.csv (one line per setting), DIR/speed-accuracy.png (the full measurement) and
DIR/speed-accuracy-short.png (the short window), and prints the table of the cheapest setting per accuracy.
"""

import argparse
import csv
import math
import os
import statistics
import sys
from collections import defaultdict

try:
    import numpy as np
    import matplotlib

    matplotlib.use("Agg")  # files only, no display needed
    import matplotlib.pyplot as plt
    from matplotlib.lines import Line2D
    from matplotlib.ticker import FuncFormatter, LogLocator, NullFormatter
except ImportError as e:
    print(f"speed_accuracy: the Python module '{e.name}' is missing for {sys.executable}; "
          f"on Debian: apt-get install python3-matplotlib python3-numpy", file=sys.stderr)
    sys.exit(5)

DEFAULT = ("gonthier", "sliding")
REF_INTEGRATOR = "gear5"  # the reference: gear5 at the largest steps_per_contact that ran (t_c / 200)
MARKERS = {"gear5": "o", "verlet": "s"}
COLOURS = {("gonthier", "sliding"): "tab:blue", ("gonthier", "none"): "tab:orange",
           ("gonthier", "sticking"): "tab:green", ("linear", "sliding"): "tab:red",
           ("hertz-damped", "sliding"): "tab:purple", ("liggghts-hertz", "history"): "tab:brown"}
TARGETS = [0.01, 0.05, 0.10]
QUANTITIES = [("eta_star", "eta*", True), ("m_eff_ratio", "m_eff", False)]  # (column, label, relative)


def n_order(n):
    return 1e9 if n == "auto" else float(n)


def load(path):
    """(point, window, law, friction, integrator, N) -> bed -> row, for the beds and for the nudged beds."""
    with open(path, newline="") as fh:
        rows = list(csv.DictReader(fh))
    runs, nudged = defaultdict(dict), defaultdict(dict)
    for r in rows:
        key = (r["point"], r["window"], r["law"], r["friction"], r["integrator"], r["steps_per_contact"])
        if r["bed"].endswith("-nudged"):
            nudged[key][r["bed"][: -len("-nudged")]] = r
        else:
            runs[key][r["bed"]] = r
    return runs, nudged


def chaos(runs, nudged, point, window, law, friction, col, relative):
    """rms over the beds of (nudged run - run) at the chaos setting: the difference chaos alone makes."""
    for key, moved in nudged.items():
        if key[:4] != (point, window, law, friction):
            continue
        plain = runs.get(key, {})
        d = [float(moved[b][col]) - float(plain[b][col]) for b in moved
             if b in plain and moved[b]["status"] == "ok" and plain[b]["status"] == "ok"]
        if not d:
            return None
        scale = abs(statistics.fmean(float(plain[b][col]) for b in plain)) if relative else 1.0
        return math.sqrt(statistics.fmean(x * x for x in d)) / scale, len(d)
    return None


def finest(runs, point, window, law, friction):
    ns = [k[5] for k in runs if k[:5] == (point, window, law, friction, REF_INTEGRATOR) and k[5] != "auto"]
    return max(ns, key=float) if ns else None


def summarise(runs, nudged):
    out = []
    for key, beds in sorted(runs.items(), key=lambda kv: (kv[0][:5], n_order(kv[0][5]))):
        point, window, law, friction, integrator, n = key
        ref_n = finest(runs, point, window, law, friction)
        ref = runs.get((point, window, law, friction, REF_INTEGRATOR, ref_n), {})
        ok = {b: r for b, r in beds.items() if r["status"] == "ok"}
        cpus = [float(r["cpu_s"]) for r in beds.values() if r["status"] == "ok"]
        walls = [float(r["wall_s"]) for r in beds.values() if r["status"] == "ok"]
        s = {"point": point, "window": window, "law": law, "friction": friction, "integrator": integrator,
             "steps_per_contact": n, "reference": f"{REF_INTEGRATOR} t_c/{ref_n}", "beds": len(beds), "failed": len(beds) - len(ok),
             "dt_s": next((r["dt_s"] for r in ok.values()), ""),
             "time_s": statistics.median(cpus) if cpus else "",
             "wall_median_s": statistics.median(walls) if walls else "",
             "motion_modes": " ".join(sorted({r["motion_mode"] for r in ok.values()})),
             "failure": next((r["message"] for r in beds.values() if r["status"] != "ok"), "")}
        common = [b for b in ok if b in ref and ref[b]["status"] == "ok"]
        for col, label, relative in QUANTITIES:
            vals = [float(ok[b][col]) for b in ok]
            s[f"{col}_mean"] = statistics.fmean(vals) if vals else ""
            if len(common) < 2 or len(ok) < len(beds):
                continue
            refs = [float(ref[b][col]) for b in common]
            d = [float(ok[b][col]) - float(ref[b][col]) for b in common]
            scale = abs(statistics.fmean(refs)) if relative else 1.0
            k = len(common)
            s[f"{col}_err"] = abs(statistics.fmean(d)) / scale
            s[f"{col}_se"] = statistics.stdev(d) / math.sqrt(k) / scale
            s[f"{col}_beds_sd"] = statistics.stdev(refs) / scale
            c = chaos(runs, nudged, point, window, law, friction, col, relative)
            if c:
                s[f"{col}_chaos"] = c[0]
                s[f"{col}_floor"] = c[0] / math.sqrt(c[1])
        out.append(s)
    return out


def model_differences(runs):
    """Each variant's reference against the default model's on the same beds, with its cost at dt auto."""
    out = []
    variants = sorted({(k[0], k[1], k[2], k[3]) for k in runs})
    for point, window, law, friction in variants:
        if window != "full" or (law, friction) == DEFAULT:
            continue
        ref = runs.get((point, window, law, friction, REF_INTEGRATOR, finest(runs, point, window, law, friction)), {})
        base = runs.get((point, window, *DEFAULT, REF_INTEGRATOR, finest(runs, point, window, *DEFAULT)), {})
        auto = runs.get((point, window, law, friction, "gear5", "auto"), {})
        common = [b for b in ref if b in base and ref[b]["status"] == "ok" and base[b]["status"] == "ok"]
        walls = [float(r["cpu_s"]) for r in auto.values() if r["status"] == "ok"]
        if len(common) < 2 or not walls:
            continue
        row = {"point": point, "law": law, "friction": friction, "time_auto_s": statistics.median(walls)}
        for col, label, relative in QUANTITIES:
            d = [float(ref[b][col]) - float(base[b][col]) for b in common]
            scale = abs(statistics.fmean(float(base[b][col]) for b in common)) if relative else 1.0
            row[f"{col}_diff"] = abs(statistics.fmean(d)) / scale
            row[f"{col}_se"] = statistics.stdev(d) / math.sqrt(len(common)) / scale
        out.append(row)
    return out


def write_summary(path, summary):
    fields = ["point", "window", "law", "friction", "integrator", "steps_per_contact", "reference", "dt_s", "beds", "failed",
              "time_s", "wall_median_s", "motion_modes"]
    for col, _, _ in QUANTITIES:
        fields += [f"{col}_mean", f"{col}_err", f"{col}_se", f"{col}_chaos", f"{col}_floor", f"{col}_beds_sd"]
    fields.append("failure")
    with open(path, "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=fields, restval="")
        w.writeheader()
        for s in summary:
            w.writerow({k: (f"{v:.6g}" if isinstance(v, float) else v) for k, v in s.items()})


def log_axes(ax):
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.xaxis.set_major_locator(LogLocator(subs=(1.0, 2.0, 5.0)))
    ax.xaxis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:g}"))
    ax.xaxis.set_minor_formatter(NullFormatter())


def draw_error_panel(ax, summary, point, window, col, label, relative):
    floors_drawn = set()
    failures = 0
    groups = defaultdict(list)
    for s in summary:
        if s["point"] == point and s["window"] == window:
            groups[(s["law"], s["friction"], s["integrator"])].append(s)
    top = 1.0
    for (law, friction, integrator), rows in sorted(groups.items()):
        colour = COLOURS.get((law, friction), "black")
        pts = [r for r in rows if f"{col}_err" in r and
               not (integrator == REF_INTEGRATOR and r["reference"].endswith(f"/{r['steps_per_contact']}"))]
        line = sorted((r for r in pts if r["steps_per_contact"] != "auto"),
                      key=lambda r: n_order(r["steps_per_contact"]))
        if line:
            x = [r["time_s"] for r in line]
            y = [max(r[f"{col}_err"], 1e-7) for r in line]
            e = [r[f"{col}_se"] for r in line]
            ax.errorbar(x, y, yerr=[[min(ei, yi * 0.9) for ei, yi in zip(e, y)], e], color=colour,
                        marker=MARKERS[integrator], ms=5, lw=0.8, capsize=2,
                        mfc=colour if integrator == "gear5" else "white")
            for r, xi, yi in zip(line, x, y):
                ax.annotate(f"/{r['steps_per_contact']}", (xi, yi), textcoords="offset points", xytext=(3, 3),
                            fontsize=6, color=colour)
            top = max(top, max(y))
        for r in rows:
            if r["steps_per_contact"] == "auto" and f"{col}_err" in r:
                ax.plot(r["time_s"], max(r[f"{col}_err"], 1e-7), marker="*", ms=11, mfc="none",
                        mec="black", mew=0.8, ls="none")
        for r in rows:
            if r["failed"]:  # a numerical stop: named in the corner, no marker
                ax.annotate(f"{integrator} t_c/{r['steps_per_contact']}: stops ({r['failed']}/{r['beds']})",
                            (0.02, 0.97 - 0.045 * failures), xycoords="axes fraction", fontsize=6,
                            color=colour, va="top")
                failures += 1
        floor = next((r.get(f"{col}_floor") for r in rows if r.get(f"{col}_floor") is not None), None)
        if floor and (law, friction) not in floors_drawn:
            ax.axhline(floor, color=colour, ls=":", lw=1.0)
            floors_drawn.add((law, friction))
    log_axes(ax)
    for t in TARGETS:
        ax.axhline(t, color="grey", lw=0.5, alpha=0.5)
    unit = "relative error" if relative else "error / m_bed"
    ax.set_ylabel(f"{label}: {unit}")
    ax.set_xlabel("time per point, one core [s] (CPU time, median over the beds)")
    ax.grid(True, which="major", alpha=0.3)


def draw_model_panel(ax, diffs, summary, point):
    for row in diffs:
        if row["point"] != point:
            continue
        colour = COLOURS.get((row["law"], row["friction"]), "black")
        for (col, label, _), mk in zip(QUANTITIES, ["D", "v"]):
            ax.errorbar(row["time_auto_s"], max(row[f"{col}_diff"], 1e-7), yerr=row[f"{col}_se"], color=colour,
                        marker=mk, ms=6, capsize=2, mfc=colour if mk == "D" else "white")
        ax.annotate(f"{row['law']}/{row['friction']}", (row["time_auto_s"], max(row["eta_star_diff"], 1e-7)),
                    textcoords="offset points", xytext=(4, -8), fontsize=6, color=colour)
    base = next((s for s in summary if s["point"] == point and s["window"] == "full" and
                 (s["law"], s["friction"]) == DEFAULT and s["integrator"] == "gear5" and
                 s["steps_per_contact"] == "auto"), None)
    if base and base["time_s"] != "":
        ax.axvline(base["time_s"], color=COLOURS[DEFAULT], ls="--", lw=0.8)
    log_axes(ax)
    ax.set_xlabel("time per point at gear5, dt auto [s] (dashed: default model)")
    ax.set_ylabel("difference from Gonthier/sliding\n(eta* relative: filled, m_eff / m_bed: open)")
    ax.grid(True, which="major", alpha=0.3)


def legend_handles(summary):
    variants = sorted({(s["law"], s["friction"]) for s in summary})
    h = [Line2D([], [], color=COLOURS.get(v, "black"), lw=2, label=f"{v[0]}, friction {v[1]}") for v in variants]
    h += [Line2D([], [], color="black", marker="o", ls="none", label="gear5"),
          Line2D([], [], color="black", marker="s", mfc="white", ls="none", label="verlet"),
          Line2D([], [], color="black", marker="*", mfc="none", ms=11, ls="none", label="dt auto"),
          Line2D([], [], color="black", ls=":", label="chaos floor (1 nm nudge, rms / sqrt K)")]
    return h


def point_title(summary, point, window):
    modes = sorted({m for s in summary if s["point"] == point and s["window"] == window and
                    (s["law"], s["friction"]) == DEFAULT for m in s["motion_modes"].split()})
    return f"{point} ({', '.join(modes)})"


def plot(summary, diffs, window, path, note, points):
    with_models = window == "full"
    cols = 3 if with_models else 2
    fig, axes = plt.subplots(len(points), cols, figsize=(5.2 * cols, 4.3 * len(points)), squeeze=False)
    for i, point in enumerate(points):
        for j, (col, label, relative) in enumerate(QUANTITIES):
            ax = axes[i][j]
            draw_error_panel(ax, summary, point, window, col, label, relative)
            ax.set_title(f"{point_title(summary, point, window)}: {label}", fontsize=9)
        if with_models:
            draw_model_panel(axes[i][2], diffs, summary, point)
            axes[i][2].set_title(f"{point}: other physics (reference runs)", fontsize=9)
    what = ("full measurement (25 periods, 5 discarded)" if window == "full"
            else "short window (period 2 only, from the same bed)")
    fig.suptitle(f"Speed against accuracy, {what}\nerror against gear5 at the finest dt of the same model, "
                 f"mean over the beds; {note}", fontsize=10)
    fig.legend(handles=legend_handles(summary), loc="lower center", ncol=5, fontsize=7)
    fig.tight_layout(rect=(0, 0.06, 1, 0.96))
    fig.savefig(path, dpi=110)
    plt.close(fig)
    print(path)


def picks(summary):
    """Cheapest setting of the default model whose error (mean + standard error) meets each target."""
    lines = []
    for point in sorted({s["point"] for s in summary}):
        for window in ["full", "short"]:
            cand = [s for s in summary if s["point"] == point and s["window"] == window and
                    (s["law"], s["friction"]) == DEFAULT and s["time_s"] != ""]
            for col, label, _ in QUANTITIES:
                for t in TARGETS:
                    best = None
                    floor = None
                    for s in cand:
                        if f"{col}_err" not in s:
                            continue
                        floor = s[f"{col}_floor"]
                        if s[f"{col}_err"] + s[f"{col}_se"] <= t and (best is None or
                                                                      s["time_s"] < best["time_s"]):
                            best = s
                    # the reference itself meets any target
                    ref = next((s for s in cand if s["integrator"] == REF_INTEGRATOR and
                                s["reference"].endswith(f"/{s['steps_per_contact']}")), None)
                    if best is None:
                        best = ref
                    if best is None:
                        continue
                    chaos = " (below the chaos floor %.3g: not verifiable)" % floor if floor and floor > t else ""
                    n = best["steps_per_contact"]
                    dt = "dt auto" if n == "auto" else f"t_c/{n}"
                    lines.append(f"| {point} | {window} | {label} | {100 * t:g} % | {best['integrator']} {dt} | "
                                 f"{best['time_s']:.3g} s |{chaos}")
    return lines


def main():
    ap = argparse.ArgumentParser(description="speed-accuracy chart from bench/speed_accuracy.py's runs")
    ap.add_argument("runs")
    ap.add_argument("--out-dir", default=".")
    ap.add_argument("--note", default="")
    a = ap.parse_args()
    runs, nudged = load(a.runs)
    if not a.note:
        rows = [r for beds in list(runs.values()) + list(nudged.values()) for r in beds.values()]
        cpu = sum(float(r["cpu_s"]) for r in rows if r["cpu_s"])
        a.note = f"{len(rows)} runs, {cpu / 60:.1f} min of CPU"
    summary = summarise(runs, nudged)
    diffs = model_differences(runs)
    write_summary(os.path.join(a.out_dir, "speed-accuracy.csv"), summary)
    print(os.path.join(a.out_dir, "speed-accuracy.csv"))
    points = [p for p in ["baseline", "fluidized"] if any(s["point"] == p for s in summary)]
    plot(summary, diffs, "full", os.path.join(a.out_dir, "speed-accuracy.png"), a.note, points)
    if any(s["window"] == "short" for s in summary):
        plot(summary, diffs, "short", os.path.join(a.out_dir, "speed-accuracy-short.png"), a.note, points)
    print("| point | window | quantity | accuracy | cheapest setting | time per point |")
    print("|---|---|---|---|---|---|")
    for line in picks(summary):
        print(line)
    for d in diffs:
        print(f"model {d['point']} {d['law']}/{d['friction']}: eta* {100 * d['eta_star_diff']:.3g} % "
              f"(+- {100 * d['eta_star_se']:.2g}), m_eff {d['m_eff_ratio_diff']:.3g} m_bed "
              f"(+- {d['m_eff_ratio_se']:.2g}), time at dt auto {d['time_auto_s']:.3g} s")


if __name__ == "__main__":
    main()
