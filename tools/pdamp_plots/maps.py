"""Maps of a study over the excitation plane, like the paper's Fig. 7 (reduced loss factor and motion modes) and
Figs. 21/23 (normal over friction dissipation): log frequency along x, log Gamma along y.

- etastar: filled contours of eta* on one colour scale, dashed lines of constant stroke X = Gamma g0 / Omega^2
  (labelled in mm) and the design rule's optimal stroke X_opt = h / pi (h = kappa L, kappa = 1 - N/N_max) when
  the file records the container's numbers. Several cases: one panel each, one shared scale. Several
  realisations: the mean, and a second row with their standard deviation.
- modes: the eta* map beside the motion-mode map (a colour per mode), on the same axes.
- split: the ratio of normal to friction dissipation on a log colour scale, 1 marked.

Points on a full frequency x Gamma grid are drawn as contours (modes as cells); anything else (a list of points,
a grid still being computed) as markers coloured the same way.

Run by `pdamp plot` (which checks the file first), or directly:

    /usr/bin/python3 tools/pdamp_plots/maps.py RESULTS.h5 [--out-dir DIR] [--format png|pdf|both]
                     [--what etastar|modes|split|all]

It prints one summary line per case and the path of every file written. Exit codes: 0 written, 2 bad input
(message on stderr), 5 a Python package is missing.
"""

import argparse
import json
import math
import os
import sys
import textwrap
from collections import Counter
from dataclasses import dataclass, field
from typing import List, Optional

APT_PACKAGES = "python3-matplotlib python3-h5py python3-numpy"
EXIT_BAD_INPUT = 2
EXIT_MISSING_PACKAGE = 5

try:
    import numpy as np
    import matplotlib

    matplotlib.use("Agg")  # files only, no display needed
    import matplotlib.pyplot as plt
    from matplotlib.colors import BoundaryNorm, ListedColormap
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch, Rectangle
    from matplotlib.ticker import FixedLocator, FuncFormatter, MaxNLocator
except ImportError as e:
    print(f"pdamp plot: the Python module '{e.name}' is missing for {sys.executable}; "
          f"on Debian: apt-get install {APT_PACKAGES}", file=sys.stderr)
    sys.exit(EXIT_MISSING_PACKAGE)

if __package__ in (None, ""):  # run as a script: make the package importable
    sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
try:
    from pdamp_plots.results import Results, ResultsError
except ImportError as e:
    if e.name != "h5py":
        raise
    print(f"pdamp plot: the Python module 'h5py' is missing for {sys.executable}; "
          f"on Debian: apt-get install {APT_PACKAGES}", file=sys.stderr)
    sys.exit(EXIT_MISSING_PACKAGE)

G0 = 9.81  # the g0 of Gamma = X Omega^2 / g0 (docs/results-file.md)
ETA_CMAP = "turbo"  # blue (low) to red (high), as the paper's maps
SPREAD_CMAP = "viridis"
SPLIT_CMAP = "RdBu_r"  # red: normal contacts dominate, blue: friction dominates
XOPT_COLOUR = "#c00000"
# The motion modes of analysis/MotionModes (their names in the file), in the paper's order, with a colour each.
MODES = [
    ("solid-like", "solid-like", "#3a5fcd"),
    ("local-fluidization", "local fluidization", "#41ab5d"),
    ("global-fluidization", "global fluidization", "#fdb462"),
    ("bouncing-bed", "bouncing bed", "#d7301f"),
    ("decoupled", "decoupled", "#8c6bb1"),
    ("transition", "transition", "#bdbdbd"),
    ("", "not classified", "#ffffff"),
    ("?", "other", "#252525"),
]
MODE_INDEX = {name: i for i, (name, _, _) in enumerate(MODES)}
WHATS = ("etastar", "modes", "split")
PANEL_W, PANEL_H = 4.3, 3.5  # inches per panel


class BadInput(Exception):
    pass


# ---------------------------------------------------------------------------------------------------------
# The study: cases of excitation points, realisations averaged


@dataclass
class Case:
    index: int
    label: str
    f: np.ndarray  # per excitation point [Hz]
    gamma: np.ndarray
    eta_mean: np.ndarray
    eta_std: np.ndarray  # NaN where a point has one realisation
    realisations: np.ndarray  # per point
    normal: np.ndarray  # mean normal dissipation per cycle [J]
    friction: np.ndarray
    mode: np.ndarray  # the most frequent over the realisations (a tie: transition)
    nearest: np.ndarray  # of a transition: the mode the classifier found nearest ("" when unknown)
    mode_disagreements: int = 0
    grid: Optional[tuple] = None  # (f values, Gamma values, index of each point's cell) of a full grid
    notes: List[str] = field(default_factory=list)

    @property
    def u(self):
        return np.log10(self.f)

    @property
    def w(self):
        return np.log10(self.gamma)

    def on_grid(self, values):
        """values per point as a (n_gamma, n_f) array over the grid, NaN where a cell has none."""
        fs, gs, (i, j) = self.grid
        z = np.full((gs.size, fs.size), np.nan)
        z[j, i] = values
        return np.ma.masked_invalid(z)


def distinct(values, rel=1e-6):
    """The distinct values (sorted) up to a relative tolerance, and each value's index among them."""
    order = np.argsort(values)
    groups = []
    index = np.empty(values.size, dtype=int)
    for k in order:
        v = values[k]
        if groups and abs(v - groups[-1][-1]) <= rel * max(abs(v), abs(groups[-1][0])):
            groups[-1].append(v)
        else:
            groups.append([v])
        index[k] = len(groups) - 1
    return np.array([np.mean(g) for g in groups]), index


def detect_grid(case):
    """A full frequency x Gamma grid (at least 2 x 2, one point per cell) or None; notes why not."""
    fs, i = distinct(case.f)
    gs, j = distinct(case.gamma)
    cells = set(zip(i.tolist(), j.tolist()))
    if fs.size < 2 or gs.size < 2:
        case.notes.append(f"{case.f.size} point(s) on {fs.size} frequency and {gs.size} Gamma value(s): "
                          "markers, not contours")
        return None
    if len(cells) < fs.size * gs.size:
        case.notes.append(f"{len(cells)} of the {fs.size} x {gs.size} cells spanned by the points are filled: "
                          "a list of points (or an unfinished grid), drawn as markers")
        return None
    return fs, gs, (i, j)


def describe_parameters(text):
    """A case's swept values ({"particles.0.count": 40}) as words, or the text itself."""
    try:
        d = json.loads(text)
    except (ValueError, TypeError):
        return text
    if isinstance(d, dict) and d:
        return ", ".join(f"{k} = {v}" for k, v in d.items())
    return text


def nearest_mode(metrics):
    """The nearest mode the classifier names for a transition (its metrics JSON), or ""."""
    if not metrics:
        return ""
    try:
        d = json.loads(metrics)
    except ValueError:
        return ""
    v = d.get("nearest", "") if isinstance(d, dict) else ""
    return v if isinstance(v, str) else ""


def majority(modes):
    c = Counter(modes).most_common()
    if len(c) > 1 and c[0][1] == c[1][1]:
        return "transition", True
    return c[0][0], len(c) > 1


def excitation_keys(rows):
    """One key per distinct (frequency, Gamma) of the rows."""
    _, i = distinct(rows.frequency_hz)
    _, j = distinct(rows.gamma)
    return i.astype(np.int64) * (int(j.max()) + 1) + j


def aggregate(index, label, rows, keys):
    """A case of one point per distinct key: the mean and spread of eta* over its rows (the realisations), the
    mean dissipation shares and the most frequent mode."""
    f, g, mean, std, nr, normal, friction, mode, nearest = ([] for _ in range(9))
    disagree = 0
    for key in np.unique(keys):
        sel = np.flatnonzero(keys == key)
        eta = rows.eta_star[sel]
        good = eta[np.isfinite(eta)]
        f.append(rows.frequency_hz[sel[0]])
        g.append(rows.gamma[sel[0]])
        mean.append(np.mean(good) if good.size else np.nan)
        std.append(np.std(good, ddof=1) if good.size > 1 else np.nan)
        nr.append(sel.size)
        with np.errstate(all="ignore"):
            normal.append(np.nanmean(rows.dissipation_normal_J[sel]))
            friction.append(np.nanmean(rows.dissipation_friction_J[sel]))
        m, differ = majority(rows.motion_mode[sel].tolist())
        mode.append(m)
        disagree += int(differ)
        near = [nearest_mode(rows.motion_mode_metrics[k]) for k in sel if rows.motion_mode[k] == "transition"]
        near = [x for x in near if x]
        nearest.append(Counter(near).most_common(1)[0][0] if m == "transition" and near else "")
    return Case(index=index, label=label, f=np.array(f), gamma=np.array(g), eta_mean=np.array(mean),
                eta_std=np.array(std), realisations=np.array(nr), normal=np.array(normal),
                friction=np.array(friction), mode=np.array(mode, dtype=object),
                nearest=np.array(nearest, dtype=object), mode_disagreements=disagree)


def build_cases(res, table):
    """Groups the rows into cases and excitation points, and averages over realisations."""
    notes = []
    ok = np.isfinite(table.frequency_hz) & np.isfinite(table.gamma) & (table.frequency_hz > 0) & (table.gamma > 0)
    if not ok.all():
        notes.append(f"{int((~ok).sum())} row(s) without a positive frequency and Gamma left out")
        table = table.take(np.flatnonzero(ok))
    if len(table) == 0:
        raise BadInput(f"{res.path}: no finished point with a positive frequency and Gamma to draw")
    case_of = table.case_index
    if "case_index" not in table.present:
        # An older file: one case, unless the rows name several swept cases.
        params = list(dict.fromkeys(table.case_parameters.tolist()))
        if len(params) > 1:
            case_of = np.array([params.index(p) for p in table.case_parameters], dtype=np.int64)
            notes.append("the file has no case_index: cases told apart by their swept values")
    cases = []
    for c in np.unique(case_of):
        rows = table.take(np.flatnonzero(case_of == c))
        labels = [x for x in rows.case_label if x]
        params = [x for x in rows.case_parameters if x]
        label = labels[0] if labels else (describe_parameters(params[0]) if params else "")
        if "point_index" in table.present:
            case = aggregate(int(c), label, rows, rows.point_index)
        else:
            # Without point_index, rows at the same excitation are realisations of one point.
            case = aggregate(int(c), label, rows, excitation_keys(rows))
        case.grid = detect_grid(case)
        if case.grid is not None and case.f.size > case.grid[0].size * case.grid[1].size:
            # Several points of the case at one excitation (a point list repeating it): pooled.
            notes_before = case.notes
            case = aggregate(int(c), label, rows, excitation_keys(rows))
            case.notes = notes_before + ["several excitation points share a grid cell: their rows are pooled"]
            case.grid = detect_grid(case)
        cases.append(case)
    if len(cases) == 1 and not cases[0].label:
        cases[0].label = res.scenario_name
    for c in cases:
        if not c.label:
            c.label = f"case {c.index}"
    return cases, notes


# ---------------------------------------------------------------------------------------------------------
# Axes: log10 f and log10 Gamma, ticked in plain numbers


def nice_ticks(lo, hi):
    """Values 1, 2, 5 x 10^k (or every integer multiple when that gives too few) within [10^lo, 10^hi]."""
    for mantissas in ((1, 2, 5), tuple(range(1, 10))):
        ticks = [m * 10.0 ** k for k in range(int(math.floor(lo)) - 1, int(math.ceil(hi)) + 1) for m in mantissas]
        ticks = [t for t in ticks if lo - 1e-9 <= math.log10(t) <= hi + 1e-9]
        if len(ticks) >= 3:
            return ticks
    return ticks


def number(x):
    return f"{x:g}"


def setup_axes(ax, limits, xlabel=True, ylabel=True):
    (u0, u1), (w0, w1) = limits
    ax.set_xlim(u0, u1)
    ax.set_ylim(w0, w1)
    for axis, (lo, hi) in ((ax.xaxis, (u0, u1)), (ax.yaxis, (w0, w1))):
        ticks = nice_ticks(lo, hi)
        axis.set_major_locator(FixedLocator(np.log10(ticks)))
        axis.set_major_formatter(FuncFormatter(lambda v, _: number(float(f"{10 ** v:.3g}"))))
        minor = [m * 10.0 ** k for k in range(int(math.floor(lo)) - 1, int(math.ceil(hi)) + 1) for m in range(1, 10)]
        axis.set_minor_locator(FixedLocator(np.log10(minor)))
    if xlabel:
        ax.set_xlabel("frequency f [Hz]")
        ax.xaxis.set_tick_params(labelbottom=True)  # also above an unused panel of a shared grid
    if ylabel:
        ax.set_ylabel("acceleration intensity $\\Gamma$")


def plot_limits(cases):
    u = np.concatenate([c.u for c in cases])
    w = np.concatenate([c.w for c in cases])
    limits = []
    grids = all(c.grid is not None for c in cases)
    for v in (u, w):
        lo, hi = float(v.min()), float(v.max())
        span = hi - lo
        pad = 0.0 if grids and span > 0 else max(0.06 * span, 0.05)
        limits.append((lo - pad, hi + pad))
    return limits


def log_stroke(u, w):
    """log10 of the stroke X = Gamma g0 / Omega^2 [m] at u = log10 f, w = log10 Gamma."""
    return w + math.log10(G0) - 2.0 * (math.log10(2.0 * math.pi) + u)


def stroke_range(limits):
    """(lowest, highest) log10 X on the map: at its lower right and upper left corners."""
    (u0, u1), (w0, w1) = limits
    return log_stroke(u1, w0), log_stroke(u0, w1)


def stroke_lines(ax, limits, x_opt=None):
    """Dashed lines of constant stroke X = Gamma g0 / Omega^2, labelled in mm, and the X_opt line."""
    (u0, u1), (w0, w1) = limits
    uu, ww = np.meshgrid(np.linspace(u0, u1, 60), np.linspace(w0, w1, 60))
    log_x = log_stroke(uu, ww)
    lo, hi = stroke_range(limits)
    for mantissas in ((1, 2, 5), (1, 3), (1,)):
        strokes = [m * 10.0 ** k for k in range(int(math.floor(lo)) - 1, int(math.ceil(hi)) + 1) for m in mantissas]
        strokes = [s for s in strokes if lo < math.log10(s) < hi]
        if len(strokes) <= 7:
            break
    if strokes:
        cs = ax.contour(uu, ww, log_x, levels=np.log10(strokes), colors="black", linestyles="--",
                        linewidths=0.7, alpha=0.75)
        ax.clabel(cs, fmt=lambda v: f"{number(float(f'{1e3 * 10 ** v:.3g}'))} mm", fontsize=7, inline=True)
    if x_opt is None:
        return
    label = f"$X_{{opt}} = h/\\pi$ = {1e3 * x_opt:.3g} mm"
    if lo < math.log10(x_opt) < hi:
        ax.contour(uu, ww, log_x, levels=[math.log10(x_opt)], colors="white", linewidths=3.4)
        ax.contour(uu, ww, log_x, levels=[math.log10(x_opt)], colors=XOPT_COLOUR, linestyles="-.",
                   linewidths=1.8)
        handle = Line2D([], [], color=XOPT_COLOUR, linestyle="-.", linewidth=1.8, label=label)
        ax.legend(handles=[handle], loc="best", fontsize=7.5, framealpha=0.9)
    else:
        ax.text(0.98, 0.02, label + " lies outside the map", transform=ax.transAxes, ha="right", fontsize=7,
                color=XOPT_COLOUR, bbox=dict(facecolor="white", alpha=0.85, edgecolor="none"))


# ---------------------------------------------------------------------------------------------------------
# Panels


def field_panel(ax, case, values, norm, levels, cmap, extend="neither"):
    """Filled contours of values over a full grid, markers otherwise; returns the mappable."""
    if case.grid is not None:
        fs, gs, _ = case.grid
        z = case.on_grid(values)
        uu, ww = np.meshgrid(np.log10(fs), np.log10(gs))
        m = ax.contourf(uu, ww, z, levels=levels, cmap=cmap, norm=norm, extend=extend)
        ax.contour(uu, ww, z, levels=levels, colors="black", linewidths=0.25, alpha=0.35)
        ax.plot(uu.ravel(), ww.ravel(), ".", color="black", markersize=1.5, alpha=0.5)
        return m
    good = np.isfinite(values)
    if (~good).any():
        ax.plot(case.u[~good], case.w[~good], "x", color="grey", markersize=5)
    return ax.scatter(case.u[good], case.w[good], c=values[good], cmap=cmap, norm=norm, s=70,
                      edgecolors="black", linewidths=0.5, zorder=3)


def mark_best(ax, case):
    """A star at the largest eta* of a contour map, a ring around its marker otherwise."""
    if not np.isfinite(case.eta_mean).any():
        return
    k = int(np.nanargmax(case.eta_mean))
    if case.grid is not None:
        ax.plot(case.u[k], case.w[k], marker="*", markersize=13, color="white", markeredgecolor="black", zorder=5,
                clip_on=False)
    else:
        ax.plot(case.u[k], case.w[k], marker="o", markersize=15, markerfacecolor="none", markeredgecolor="black",
                markeredgewidth=1.6, zorder=5, clip_on=False)


def mode_panel(ax, case):
    idx = np.array([MODE_INDEX.get(m, MODE_INDEX["?"]) for m in case.mode])
    cmap = ListedColormap([c for _, _, c in MODES])
    norm = BoundaryNorm(np.arange(len(MODES) + 1) - 0.5, len(MODES))
    if case.grid is not None:
        fs, gs, _ = case.grid
        z = case.on_grid(idx.astype(float))
        ue, we = edges(np.log10(fs)), edges(np.log10(gs))
        ax.pcolormesh(ue, we, z, cmap=cmap, norm=norm, edgecolors="white", linewidth=0.25)
        # A transition is hatched in the colour of the mode the classifier found nearest.
        _, _, (i, j) = case.grid
        for k in np.flatnonzero(case.mode == "transition"):
            if case.nearest[k] in MODE_INDEX:
                ax.add_patch(Rectangle((ue[i[k]], we[j[k]]), ue[i[k] + 1] - ue[i[k]], we[j[k] + 1] - we[j[k]],
                                       facecolor="none", edgecolor=MODES[MODE_INDEX[case.nearest[k]]][2],
                                       hatch="////", linewidth=0))
    else:
        edge = [MODES[MODE_INDEX[n]][2] if m == "transition" and n in MODE_INDEX else "black"
                for m, n in zip(case.mode, case.nearest)]
        ax.scatter(case.u, case.w, c=idx, cmap=cmap, norm=norm, s=90, marker="s", edgecolors=edge,
                   linewidths=[2.0 if e != "black" else 0.5 for e in edge], zorder=3)
    return sorted(set(idx.tolist()))


def edges(centres):
    """Cell edges halfway between grid values (in log space), the outer ones half a step beyond."""
    if centres.size == 1:
        return np.array([centres[0] - 0.05, centres[0] + 0.05])
    mid = 0.5 * (centres[1:] + centres[:-1])
    return np.concatenate(([2 * centres[0] - mid[0]], mid, [2 * centres[-1] - mid[-1]]))


def eta_levels(cases, values):
    v = np.concatenate([getattr(c, values) for c in cases])
    v = v[np.isfinite(v)]
    if v.size == 0:
        return np.linspace(0, 1, 11)
    lo = min(0.0, float(np.floor(10 * v.min()) / 10))
    hi = max(float(np.ceil(20 * v.max()) / 20), lo + 0.05)
    return MaxNLocator(nbins=12, steps=[1, 2, 2.5, 5, 10]).tick_values(lo, hi)


def split_ratio(case):
    with np.errstate(divide="ignore", invalid="ignore"):
        r = case.normal / case.friction
    return np.where(np.isfinite(r) & (r > 0), np.log10(np.where(r > 0, r, 1.0)), np.nan)


# ---------------------------------------------------------------------------------------------------------
# Figures


class Context:
    def __init__(self, res, cases, notes):
        self.res = res
        self.cases = cases
        self.notes = list(notes)
        self.limits = plot_limits(cases)
        self.x_opt, self.x_opt_note = design_stroke(res, len(cases))
        for c in cases:
            prefix = f"{c.label}: " if len(cases) > 1 else ""
            self.notes.extend(prefix + n for n in c.notes)
        self.realisations = max(int(c.realisations.max()) for c in cases)
        self.title_tail = ""
        if not res.complete:
            got = f"{res.point_count} of {res.item_count} items" if res.item_count else f"{res.point_count} points"
            self.title_tail = f"\nINCOMPLETE ({res.status or 'no status'}; {got})"

    def x_opt_for(self, case):
        return self.x_opt if case.index == self.cases[0].index else None

    def title(self, what):
        return f"{self.res.scenario_name}: {what}{self.title_tail}"


def design_stroke(res, n_cases):
    """X_opt = h / pi from the container numbers the file records, and a note for the figure."""
    c = res.container
    h = c.clearance()
    if h is None:
        if c.n_max is not None and c.n_max >= 0 and (c.kappa == 0 or c.clearance_m == 0):
            return None, "no X_opt line: the bed fills the container (kappa = 0, no clearance)"
        return None, ("no X_opt line: the file records no container numbers (n_max, kappa, clearance_m); "
                      "`pdamp design SCENARIO` gives them")
    parts = [f"h = {1e3 * h:.3g} mm"]
    if c.kappa is not None and c.length_m:
        parts = [f"h = kappa L = {1e3 * h:.3g} mm", f"kappa = {c.kappa:.3g}", f"L = {1e3 * c.length_m:.3g} mm"]
    if c.n_max is not None and c.n_max > 0:
        parts.append(f"N_max = {c.n_max}")
    which = " (the first case's container: drawn on its panel only)" if n_cases > 1 else ""
    return h / math.pi, f"design rule: X_opt = h/pi = {1e3 * h / math.pi:.3g} mm, " + ", ".join(parts) + which


def new_figure(rows, cols, extra_w=1.3):
    fig, axes = plt.subplots(rows, cols, figsize=(PANEL_W * cols + extra_w, PANEL_H * rows + 0.9),
                             squeeze=False, layout="constrained", sharex=True, sharey=True)
    return fig, axes


def panel_grid(n):
    cols = min(n, 3)
    return (n + cols - 1) // cols, cols


def finish(fig, ctx, notes, title):
    width = max(80, int(fig.get_figwidth() * 19))
    notes = [line for n in dict.fromkeys(notes) if n for line in textwrap.wrap(n, width, subsequent_indent="  ")]
    fig.suptitle(title, fontsize=11, color="#b00000" if ctx.title_tail else "black")
    if notes:
        height = fig.get_figheight()
        bottom = (0.14 * len(notes) + 0.12) / height
        fig.get_layout_engine().set(rect=(0, bottom, 1, 1 - bottom))
        fig.text(0.01, bottom - 0.02 / height, "\n".join(notes), fontsize=7, va="top", ha="left",
                 color="#333333")
    return fig


def hide_unused(axes, n):
    for ax in axes.flat[n:]:
        ax.set_visible(False)


def best_note(case, many):
    if not np.isfinite(case.eta_mean).any():
        return f"{case.label}: no finite eta*" if many else "no finite eta*"
    k = int(np.nanargmax(case.eta_mean))
    x = case.gamma[k] * G0 / (2 * math.pi * case.f[k]) ** 2
    prefix = f"{case.label}: " if many else ""
    mark = "star" if case.grid is not None else "ringed"
    return (f"{prefix}max eta* = {case.eta_mean[k]:.3g} ({mark}) at f = {case.f[k]:.4g} Hz, Gamma = "
            f"{case.gamma[k]:.3g}, X = {1e3 * x:.3g} mm")


def bouncing_note(case, many, x_opt):
    """Where the bouncing bed (with the transitions nearest to it) dissipates most, against X_opt; "" if the case
    has no such point."""
    sel = np.flatnonzero(((case.mode == "bouncing-bed") | (case.nearest == "bouncing-bed"))
                         & np.isfinite(case.eta_mean))
    if sel.size == 0:
        return ""
    k = sel[int(np.argmax(case.eta_mean[sel]))]
    x = case.gamma[k] * G0 / (2 * math.pi * case.f[k]) ** 2
    versus = f" = {x / x_opt:.2g} X_opt" if x_opt else ""
    prefix = f"{case.label}: " if many else ""
    return (f"{prefix}bouncing bed and transitions nearest it: max eta* = {case.eta_mean[k]:.3g} at f = "
            f"{case.f[k]:.4g} Hz, Gamma = {case.gamma[k]:.3g}, X = {1e3 * x:.3g} mm{versus}")


def etastar_figure(ctx):
    cases, many = ctx.cases, len(ctx.cases) > 1
    spread = ctx.realisations > 1
    rows, cols = panel_grid(len(cases))
    fig, axes = new_figure(rows * (2 if spread else 1), cols)
    levels = eta_levels(cases, "eta_mean")
    norm = BoundaryNorm(levels, plt.get_cmap(ETA_CMAP).N)
    mean_axes, spread_axes = [], []
    for k, case in enumerate(cases):
        ax = axes[k // cols, k % cols]
        m = field_panel(ax, case, case.eta_mean, norm, levels, ETA_CMAP)
        stroke_lines(ax, ctx.limits, ctx.x_opt_for(case))
        mark_best(ax, case)
        setup_axes(ax, ctx.limits, xlabel=not spread and k + cols >= len(cases))
        what = f"mean of {realisation_words(case)}" if spread else ""
        ax.set_title(", ".join(x for x in (case.label if many else "", what) if x), fontsize=9)
        mean_axes.append(ax)
    bar = fig.colorbar(m, ax=mean_axes, shrink=0.95)
    bar.set_label("reduced loss factor $\\eta^*$" + (" (mean)" if spread else ""))
    hide_unused(axes[:rows], len(cases))
    notes = [best_note(c, many) for c in cases]
    notes += [bouncing_note(c, many, ctx.x_opt_for(c)) for c in cases]
    if spread:
        s_levels = eta_levels(cases, "eta_std")
        s_levels = s_levels[s_levels >= 0]
        if s_levels.size < 2:
            s_levels = np.linspace(0, 0.05, 6)
        s_norm = BoundaryNorm(s_levels, plt.get_cmap(SPREAD_CMAP).N)
        for k, case in enumerate(cases):
            ax = axes[rows + k // cols, k % cols]
            m = field_panel(ax, case, case.eta_std, s_norm, s_levels, SPREAD_CMAP)
            stroke_lines(ax, ctx.limits, ctx.x_opt_for(case))
            setup_axes(ax, ctx.limits, xlabel=k + cols >= len(cases))
            ax.set_title(", ".join(x for x in (case.label if many else "", "standard deviation over "
                                               + realisation_words(case)) if x), fontsize=9)
            spread_axes.append(ax)
        bar = fig.colorbar(m, ax=spread_axes, shrink=0.95)
        bar.set_label("standard deviation of $\\eta^*$")
        hide_unused(axes[rows:], len(cases))
        if any(c.realisations.min() == 1 for c in cases):
            notes.append("spread left blank (or crossed): points with a single finished realisation")
    return finish(fig, ctx, [ctx.x_opt_note] + ctx.notes + notes, ctx.title("reduced loss factor $\\eta^*$"))


def realisation_words(case):
    lo, hi = int(case.realisations.min()), int(case.realisations.max())
    n = f"{lo}" if lo == hi else f"{lo}-{hi}"
    return f"{n} realisation" + ("" if hi == 1 else "s")


def modes_figure(ctx):
    cases, many = ctx.cases, len(ctx.cases) > 1
    fig, axes = new_figure(len(cases), 2, extra_w=2.9)
    levels = eta_levels(cases, "eta_mean")
    norm = BoundaryNorm(levels, plt.get_cmap(ETA_CMAP).N)
    shown = set()
    notes = []
    for k, case in enumerate(cases):
        ax = axes[k, 0]
        m = field_panel(ax, case, case.eta_mean, norm, levels, ETA_CMAP)
        stroke_lines(ax, ctx.limits, ctx.x_opt_for(case))
        mark_best(ax, case)
        setup_axes(ax, ctx.limits, xlabel=k == len(cases) - 1)
        ax.set_title((f"{case.label}: " if many else "") + "reduced loss factor $\\eta^*$", fontsize=9)
        ax = axes[k, 1]
        shown.update(mode_panel(ax, case))
        stroke_lines(ax, ctx.limits, ctx.x_opt_for(case))
        setup_axes(ax, ctx.limits, xlabel=k == len(cases) - 1, ylabel=False)
        ax.set_title((f"{case.label}: " if many else "") + "motion mode", fontsize=9)
        if case.mode_disagreements:
            notes.append((f"{case.label}: " if many else "") + f"{case.mode_disagreements} point(s) whose "
                         "realisations differ in mode: the most frequent is drawn (a tie: transition)")
    bar = fig.colorbar(m, ax=list(axes[:, 0]), shrink=min(0.95, 0.5 + 0.45 / len(cases)), location="left",
                       pad=0.04)
    bar.set_label("reduced loss factor $\\eta^*$")
    handles = [Patch(facecolor=MODES[i][2], edgecolor="black", linewidth=0.5, label=MODES[i][1])
               for i in sorted(shown)]
    if any((c.nearest != "").any() for c in cases):
        handles.append(Patch(facecolor=MODES[MODE_INDEX["transition"]][2], edgecolor="black", linewidth=0.5,
                             hatch="////", label="hatched: nearest mode"))
    lo, hi = stroke_range(ctx.limits)
    if ctx.x_opt is not None and lo < math.log10(ctx.x_opt) < hi:
        handles.append(Line2D([], [], color=XOPT_COLOUR, linestyle="-.", linewidth=1.8,
                              label=f"$X_{{opt}}$ = {1e3 * ctx.x_opt:.3g} mm"))
    axes[0, 1].legend(handles=handles, loc="upper left", bbox_to_anchor=(1.02, 1.0), fontsize=8,
                      title="motion mode", title_fontsize=8, frameon=False)
    notes += [bouncing_note(c, many, ctx.x_opt_for(c)) for c in cases]
    if MODE_INDEX[""] in shown:
        notes.append("not classified: the run recorded no motion mode for these points")
    return finish(fig, ctx, [ctx.x_opt_note] + ctx.notes + notes,
                  ctx.title("reduced loss factor and motion modes"))


def split_figure(ctx):
    cases, many = ctx.cases, len(ctx.cases) > 1
    ratios = [split_ratio(c) for c in cases]
    finite = np.concatenate([r[np.isfinite(r)] for r in ratios])
    if finite.size == 0:
        raise BadInput(f"{ctx.res.path}: no point has both normal and friction dissipation > 0, so there is no "
                       "ratio to draw (frictionless contacts dissipate nothing by friction)")
    top = max(float(np.max(np.abs(finite))), math.log10(2.0))
    top = math.ceil(top * 10) / 10
    levels = np.linspace(-top, top, 17)
    norm = BoundaryNorm(levels, plt.get_cmap(SPLIT_CMAP).N)
    rows, cols = panel_grid(len(cases))
    fig, axes = new_figure(rows, cols)
    notes = []
    for k, (case, r) in enumerate(zip(cases, ratios)):
        ax = axes[k // cols, k % cols]
        m = field_panel(ax, case, r, norm, levels, SPLIT_CMAP)
        if case.grid is not None and np.nanmin(r) < 0 < np.nanmax(r):
            fs, gs, _ = case.grid
            uu, ww = np.meshgrid(np.log10(fs), np.log10(gs))
            cs = ax.contour(uu, ww, case.on_grid(r), levels=[0.0], colors="black", linewidths=1.4)
            ax.clabel(cs, fmt=lambda v: "1", fontsize=8)
        stroke_lines(ax, ctx.limits, None)
        setup_axes(ax, ctx.limits, xlabel=k + cols >= len(cases))
        if many:
            ax.set_title(case.label, fontsize=9)
        bad = int(np.sum(~np.isfinite(r)))
        if bad:
            notes.append((f"{case.label}: " if many else "") + f"{bad} point(s) without a ratio (a share <= 0 "
                         "or not finite) left blank")
    hide_unused(axes, len(cases))
    bar = fig.colorbar(m, ax=list(axes.flat[:len(cases)]), shrink=0.95)
    ticks = [t for t in (0.01, 0.02, 0.05, 0.1, 0.2, 0.3, 0.5, 1, 2, 3, 5, 10, 20, 50, 100)
             if -top - 1e-9 <= math.log10(t) <= top + 1e-9]
    bar.set_ticks(np.log10(ticks))
    bar.set_ticklabels([number(t) for t in ticks])
    bar.set_label("normal / friction dissipation (log scale)")
    notes.append("above 1 (red) normal contacts dissipate more, below 1 (blue) friction does; "
                 "the black line is 1; realisations: ratio of the mean shares")
    return finish(fig, ctx, ctx.notes + notes, ctx.title("dissipation split, normal over friction"))


FIGURES = {"etastar": etastar_figure, "modes": modes_figure, "split": split_figure}


def summary(case, many):
    fs = case.grid[0].size if case.grid is not None else 0
    gs = case.grid[1].size if case.grid is not None else 0
    shape = f"{fs} x {gs} grid (f x Gamma)" if case.grid is not None else "list of points"
    name = f"case {case.index} ({case.label})" if many else case.label
    return f"{name}: {case.f.size} point(s), {shape}, {realisation_words(case)}; {best_note(case, False)}"


def render(path, out_dir, formats, whats):
    with Results(path) as res:
        if res.point_count == 0:
            why = "" if res.complete else f"; its run did not finish ({res.status})"
            raise BadInput(f"{path}: the file has no finished points to draw{why}")
        cases, notes = build_cases(res, res.table())
        ctx = Context(res, cases, notes)
        if not res.complete:
            print(f"pdamp plot: warning: {path} is INCOMPLETE ({res.status}); drawing the "
                  f"{res.point_count} point(s) it holds", file=sys.stderr)
        for c in cases:
            print(summary(c, len(cases) > 1))
        print(ctx.x_opt_note)
        for c in cases:
            line = bouncing_note(c, len(cases) > 1, ctx.x_opt_for(c))
            if line:
                print(line)
        stem = os.path.splitext(os.path.basename(path))[0]
        written = []
        for what in whats:
            try:
                fig = FIGURES[what](ctx)
            except BadInput as err:
                if len(whats) == 1:
                    raise
                print(f"pdamp plot: note: no {what} map: {err}", file=sys.stderr)
                continue
            for fmt in formats:
                out = os.path.join(out_dir, f"{stem}_{what}.{fmt}")
                fig.savefig(out, dpi=150)
                written.append(out)
                print(f"wrote {out}")
            plt.close(fig)
        return written


def main(argv=None):
    ap = argparse.ArgumentParser(prog="pdamp plot", description=__doc__.split("\n\n")[0])
    ap.add_argument("results")
    ap.add_argument("--out-dir", default=None)
    ap.add_argument("--format", choices=["png", "pdf", "both"], default="png")
    ap.add_argument("--what", choices=list(WHATS) + ["all"], default="all")
    a = ap.parse_args(argv)
    out_dir = a.out_dir if a.out_dir is not None else (os.path.dirname(a.results) or ".")
    formats = ["png", "pdf"] if a.format == "both" else [a.format]
    whats = list(WHATS) if a.what == "all" else [a.what]
    try:
        if not os.path.isdir(out_dir):
            raise BadInput(f"{out_dir}: no such folder for the maps")
        render(a.results, out_dir, formats, whats)
    except (ResultsError, BadInput, OSError) as err:
        print(f"pdamp plot: {err}", file=sys.stderr)
        return EXIT_BAD_INPUT
    return 0


if __name__ == "__main__":
    sys.exit(main())
