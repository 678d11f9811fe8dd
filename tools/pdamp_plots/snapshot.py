"""Velocity pictures of a particle snapshot, like Fig. 1 of Meyer & Seifried: the spheres as circles of their
true size in the plane of the excitation direction and the vertical, coloured by their in-plane speed over the
container's speed amplitude V = X Omega, the absolute velocity beside the velocity relative to the container.

Run by `pdamp snapshot` (which checks its arguments first), or directly:

    /usr/bin/python3 tools/pdamp_plots/snapshot.py RESULTS.h5 [--point K] [--crossing +|-] [--snapshot M]
                     [--view both|absolute|relative] --out FILE.png

Exit codes: 0 written, 2 bad input (message on stderr), 5 a Python package is missing.
"""

import argparse
import sys

APT_PACKAGES = "python3-matplotlib python3-h5py python3-numpy"
EXIT_BAD_INPUT = 2
EXIT_MISSING_PACKAGE = 5

try:
    import numpy as np
    import matplotlib

    matplotlib.use("Agg")  # files only, no display needed
    import matplotlib.pyplot as plt
    from matplotlib.collections import PatchCollection
    from matplotlib.patches import Circle, Polygon
except ImportError as e:
    print(f"pdamp snapshot: the Python module '{e.name}' is missing for {sys.executable}; "
          f"on Debian: apt-get install {APT_PACKAGES}", file=sys.stderr)
    sys.exit(EXIT_MISSING_PACKAGE)

if __package__ in (None, ""):  # run as a script: make the package importable
    import os

    sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
try:
    from pdamp_plots.results import Results, ResultsError
except ImportError as e:
    if e.name != "h5py":
        raise
    print(f"pdamp snapshot: the Python module 'h5py' is missing for {sys.executable}; "
          f"on Debian: apt-get install {APT_PACKAGES}", file=sys.stderr)
    sys.exit(EXIT_MISSING_PACKAGE)

# The paper's colours run from blue (slow) to red (fast).
COLORMAP = "jet"


def picture_frame(direction, gravity):
    """Unit vectors (along the excitation, up, towards the viewer) of the picture plane, and a note when gravity
    cannot define "up" (zero, or along the excitation)."""
    e = direction / np.linalg.norm(direction)
    g_perp = gravity - np.dot(gravity, e) * e
    note = ""
    if np.linalg.norm(g_perp) > 1e-9 * max(np.linalg.norm(gravity), 1e-300):
        up = -g_perp / np.linalg.norm(g_perp)
    else:
        # No vertical to use: the lab axis most nearly perpendicular to the excitation, preferring z.
        axes = np.eye(3)[[2, 1, 0]]
        a = axes[np.argmin([abs(np.dot(ax, e)) for ax in axes])]
        up = a - np.dot(a, e) * e
        up /= np.linalg.norm(up)
        note = "gravity gives no vertical here; the picture's up axis is the lab axis most nearly perpendicular"
    return e, up, np.cross(e, up), note


def crossing_of(point, t):
    """"+" or "-" when t is at an x = 0 crossing at +V or -V, else None. Snapshots are taken at the step
    nearest their time: allow a few steps, and at least 1 % of a period."""
    tolerance = max(0.02 * np.pi, 3.0 * point.omega * point.dt_s)
    phase = point.phase(t)
    for sign, target in (("+", 0.0), ("-", np.pi)):
        if abs(np.angle(np.exp(1j * (phase - target)))) <= tolerance:
            return sign
    return None


def select_snapshot(res, point, crossing, index):
    """The snapshot asked for: by index, or the last one at an x = 0 crossing with the given sign."""
    count = res.snapshot_count(point.index)
    if count == 0:
        raise ResultsError(f"{res.path}: point {point.index} has no particle snapshots; record them with "
                           "`pdamp run --snapshots crossings` (or output.snapshots in the scenario)")
    if index is not None:
        if not 0 <= index < count:
            raise ResultsError(f"{res.path}: point {point.index} has no snapshot {index} "
                               f"(it has {count}: 0 to {count - 1})")
        return index
    times = res.snapshot_times(point.index)
    matches = [m for m, t in enumerate(times) if crossing_of(point, t) == crossing]
    if not matches:
        phases = np.unique(np.round([point.phase(t) / np.pi for t in times], 2))
        seen = ", ".join(f"{p:.2f}" for p in phases[:12]) + (", ..." if phases.size > 12 else "")
        raise ResultsError(f"{res.path}: point {point.index} has no snapshot at an x = 0 crossing at "
                           f"{crossing}V (phases of its {count} snapshots, in units of pi: {seen}); "
                           f"choose one with --snapshot 0..{count - 1}")
    return matches[-1]


def convex_hull(points):
    """Counter-clockwise hull of 2-D points (Andrew's monotone chain)."""
    pts = sorted(set(map(tuple, np.round(points, 12))))
    if len(pts) < 3:
        return np.array(pts)

    def half(seq):
        out = []
        for p in seq:
            while len(out) >= 2 and np.cross(np.subtract(out[-1], out[-2]), np.subtract(p, out[-2])) <= 0:
                out.pop()
            out.append(p)
        return out[:-1]

    return np.array(half(pts) + half(reversed(pts)))


def container_outline(res, e, up):
    """The container's silhouette in the picture plane (container frame): the hull of its surface's vertices,
    exact for a box or a cylinder; None when the file has no surface."""
    surface = res.container_surface()
    if surface is None:
        return None
    vertices = surface[0]
    return convex_hull(np.column_stack((vertices @ e, vertices @ up)))


def draw_panel(ax, u, w, depth, radius, ratio, norm, outline, title):
    # Far spheres first, so nearer ones are drawn over them. (No velocity arrows: those of hidden spheres
    # would be drawn over the visible ones.)
    order = np.argsort(depth)
    circles = [Circle((u[i], w[i]), radius[i]) for i in order]
    pc = PatchCollection(circles, cmap=COLORMAP, norm=norm, edgecolor="black", linewidth=0.4)
    pc.set_array(ratio[order])
    ax.add_collection(pc)
    if outline is not None:
        ax.add_patch(Polygon(outline, closed=True, fill=False, edgecolor="black", linewidth=1.5, zorder=4))
        (u0, w0), (u1, w1) = outline.min(axis=0), outline.max(axis=0)
        pad = 0.04 * max(u1 - u0, w1 - w0)
        ax.set_xlim(u0 - pad, u1 + pad)
        ax.set_ylim(w0 - pad, w1 + pad)
    else:
        r = float(np.max(radius))
        ax.set_xlim(u.min() - 2 * r, u.max() + 2 * r)
        ax.set_ylim(w.min() - 2 * r, w.max() + 2 * r)
    ax.set_aspect("equal")
    ax.set_title(title)
    ax.set_xlabel("along the excitation [mm]")
    ax.set_ylabel("up [mm]")
    ticks = lambda x, _: f"{1e3 * x:g}"
    ax.xaxis.set_major_formatter(ticks)
    ax.yaxis.set_major_formatter(ticks)
    return pc


def render(path, point_index, crossing, snapshot_index, view, out):
    with Results(path) as res:
        point = res.point(point_index)
        m = select_snapshot(res, point, crossing, snapshot_index)
        snap = res.snapshot(point_index, m)
        e, up, toward, note = picture_frame(point.direction, res.gravity)
        c = point.container_position(snap.time_s)
        rel = snap.position - c  # the picture is drawn in the container frame
        u, w, depth = rel @ e, rel @ up, rel @ toward
        V = point.speed_amplitude
        panels = []
        if view in ("both", "absolute"):
            if snap.velocity is None:
                raise ResultsError(f"{path}: snapshot {m} of point {point_index} has no velocities")
            panels.append(("absolute velocity", snap.velocity))
        if view in ("both", "relative"):
            v_rel = snap.relative_velocity
            if v_rel is None and snap.velocity is not None:
                v_rel = snap.velocity - point.container_velocity(snap.time_s)
            if v_rel is None:
                raise ResultsError(f"{path}: snapshot {m} of point {point_index} has no velocities")
            panels.append(("velocity relative to the container", v_rel))
        outline = container_outline(res, e, up)
        ratios = [np.hypot(v @ e, v @ up) / V for _, v in panels]
        vmax = max(1.0, float(np.ceil(10.0 * max(r.max() for r in ratios)) / 10.0))
        norm = matplotlib.colors.Normalize(vmin=0.0, vmax=vmax)

        fig, axes = plt.subplots(1, len(panels), figsize=(4.6 * len(panels) + 1.4, 5.2), squeeze=False,
                                 layout="constrained")
        pcs = [draw_panel(ax, u, w, depth, snap.radius, ratio, norm, outline, title)
               for ax, (title, _), ratio in zip(axes[0], panels, ratios)]
        bar = fig.colorbar(pcs[-1], ax=list(axes[0]), shrink=0.9)
        bar.set_label(f"in-plane speed / V   (V = X$\\Omega$ = {V:.3g} m/s)")
        sign = crossing_of(point, snap.time_s)
        where = f"x = 0, moving at {sign}V" if sign else f"phase {point.phase(snap.time_s) / np.pi:.2f} $\\pi$"
        mode = f", motion mode: {point.motion_mode}" if point.motion_mode else ""
        fig.suptitle(f"{res.scenario_name}, point {point_index}: f = {point.frequency_hz:.4g} Hz, "
                     f"$\\Gamma$ = {point.gamma:.3g}{mode}\nsnapshot {m} at t = {snap.time_s:.5g} s ({where})",
                     fontsize=10)
        if note:
            fig.text(0.01, 0.01, note, fontsize=7)
        if not res.complete:
            fig.text(0.99, 0.01, "INCOMPLETE run", fontsize=8, color="red", ha="right")
        fig.savefig(out, dpi=150)
        plt.close(fig)
        return m, snap.time_s, where


def main(argv=None):
    ap = argparse.ArgumentParser(prog="pdamp snapshot", description=__doc__.split("\n\n")[0])
    ap.add_argument("results")
    ap.add_argument("--point", type=int, default=0)
    ap.add_argument("--crossing", choices=["+", "-"], default="+")
    ap.add_argument("--snapshot", type=int, default=None)
    ap.add_argument("--view", choices=["both", "absolute", "relative"], default="both")
    ap.add_argument("--out", required=True)
    a = ap.parse_args(argv)
    try:
        m, t, where = render(a.results, a.point, a.crossing, a.snapshot, a.view, a.out)
    except ResultsError as err:
        print(f"pdamp snapshot: {err}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except OSError as err:
        print(f"pdamp snapshot: {err}", file=sys.stderr)
        return EXIT_BAD_INPUT
    print(f"velocity picture of snapshot {m} (t = {t:.6g} s, {where}) written to {a.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
