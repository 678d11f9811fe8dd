"""Reading a pdamp results file (HDF5, layout in docs/results-file.md) for the plotting tools.

Only what the plots need, in SI units and numpy arrays. A file that is not a pdamp results file, of a newer
format version, or lacking what was asked for raises ResultsError with a message naming the file.

`Results.point(k)` and the snapshot readers address a point by its row (the `/series/NNNN` and
`/snapshots/NNNN` numbering). `Results.table()` reads every finished row at once, with its place in the study
(item, case, excitation point, realisation), sorted by item; files written before those datasets existed
read as one case, realisation 0, the points in row order.
"""

import os
from dataclasses import dataclass
from typing import Optional

import h5py
import numpy as np

FORMAT_NAME = "pdamp-results"
FORMAT_VERSION = 1
DEFAULT_GRAVITY = np.array([0.0, 0.0, -9.81])


class ResultsError(Exception):
    """Bad input: the message names the file and what is wrong."""


@dataclass
class Point:
    index: int
    frequency_hz: float
    gamma: float
    amplitude_m: float
    direction: np.ndarray  # unit excitation direction, lab frame
    motion_mode: str
    dt_s: float

    @property
    def omega(self) -> float:
        return 2.0 * np.pi * self.frequency_hz

    @property
    def speed_amplitude(self) -> float:
        """V = X Omega."""
        return self.amplitude_m * self.omega

    def container_position(self, t: float) -> np.ndarray:
        """The container frame's origin in the lab frame: x = X sin(Omega t) along the direction."""
        return self.amplitude_m * np.sin(self.omega * t) * self.direction

    def container_velocity(self, t: float) -> np.ndarray:
        return self.speed_amplitude * np.cos(self.omega * t) * self.direction

    def phase(self, t: float) -> float:
        """Omega t modulo 2 pi: 0 at an x = 0 crossing at +V, pi at one at -V."""
        return float(np.mod(self.omega * t, 2.0 * np.pi))


@dataclass
class PointTable:
    """Every finished row of /points as arrays of one length, sorted by item_id (row order without it).

    `row` is each entry's row in the file. `present` names the study datasets the file holds (item_id,
    case_index, point_index, realisation, case_label); the others were filled in: item_id and point_index
    with the row, case_index and realisation with 0, case_label with "".
    """

    row: np.ndarray  # int
    item_id: np.ndarray  # int
    case_index: np.ndarray  # int
    point_index: np.ndarray  # int
    realisation: np.ndarray  # int
    case_label: np.ndarray  # str (object)
    case_parameters: np.ndarray  # str (object)
    frequency_hz: np.ndarray
    gamma: np.ndarray
    amplitude_m: np.ndarray
    eta_star: np.ndarray
    loss_factor: np.ndarray
    m_eff_ratio: np.ndarray
    dissipation_normal_J: np.ndarray
    dissipation_friction_J: np.ndarray
    motion_mode: np.ndarray  # str (object)
    motion_mode_metrics: np.ndarray  # str (object): the classifier's numbers as JSON, "" when none
    present: frozenset

    def __len__(self) -> int:
        return int(self.row.size)

    def take(self, index) -> "PointTable":
        """The entries at `index` (an index array or a boolean mask), in that order."""
        values = {name: getattr(self, name)[index] for name in TABLE_ARRAYS}
        return PointTable(present=self.present, **values)


TABLE_ARRAYS = ("row", "item_id", "case_index", "point_index", "realisation", "case_label", "case_parameters",
                "frequency_hz", "gamma", "amplitude_m", "eta_star", "loss_factor", "m_eff_ratio",
                "dissipation_normal_J", "dissipation_friction_J", "motion_mode", "motion_mode_metrics")
STUDY_DATASETS = ("item_id", "case_index", "point_index", "realisation", "case_label")


@dataclass
class ContainerNumbers:
    """The first case's container against its bed (paper Eq. 21), as far as the file records them; None for
    what it does not."""

    n_max: Optional[int]
    kappa: Optional[float]
    clearance_m: Optional[float]  # h
    length_m: Optional[float]  # L along the excitation

    def clearance(self) -> Optional[float]:
        """h: as stored, else kappa L; None if neither is recorded (or not positive)."""
        if self.clearance_m is not None and self.clearance_m > 0:
            return self.clearance_m
        if self.kappa is not None and self.length_m is not None and self.kappa > 0 and self.length_m > 0:
            return self.kappa * self.length_m
        return None


@dataclass
class Snapshot:
    index: int
    time_s: float
    position: np.ndarray  # (n, 3), lab frame [m]
    radius: np.ndarray  # (n,) [m]
    velocity: Optional[np.ndarray]  # (n, 3) [m/s] or None
    relative_velocity: Optional[np.ndarray]  # (n, 3) [m/s] or None


def _int_attr(attrs, name) -> Optional[int]:
    v = attrs.get(name)
    if v is None or np.size(v) != 1:
        return None
    try:
        return int(np.asarray(v).item())
    except (TypeError, ValueError):
        return None


def _float_attr(attrs, name) -> Optional[float]:
    v = attrs.get(name)
    if v is None or np.size(v) != 1:
        return None
    try:
        x = float(np.asarray(v).item())
    except (TypeError, ValueError):
        return None
    return x if np.isfinite(x) else None


class Results:
    """An open results file; use as a context manager."""

    def __init__(self, path: str):
        self.path = path
        if not os.path.exists(path):
            raise ResultsError(f"{path}: no such results file")
        if not h5py.is_hdf5(path):
            raise ResultsError(f"{path}: not an HDF5 file, so not a pdamp results file")
        try:
            # No file lock: a run may still be writing the file.
            self.file = h5py.File(path, "r", locking=False)
        except (OSError, TypeError):
            self.file = h5py.File(path, "r")
        attrs = self.file.attrs
        if attrs.get("format") != FORMAT_NAME:
            self.close()
            raise ResultsError(f'{path}: an HDF5 file but not a pdamp results file (no format = "{FORMAT_NAME}")')
        version = int(attrs.get("format_version", 0))
        if version > FORMAT_VERSION:
            self.close()
            raise ResultsError(f"{path}: results format version {version} is newer than these tools read "
                               f"({FORMAT_VERSION})")
        self.scenario_name = str(attrs.get("scenario_name", ""))
        self.status = str(attrs.get("status", ""))
        self.complete = int(attrs.get("complete", 0)) == 1 and self.status == "complete"
        g = attrs.get("gravity_m_s2")
        self.gravity = np.asarray(g, dtype=float) if g is not None and np.size(g) == 3 else DEFAULT_GRAVITY
        self.point_count = int(self.file["points"].attrs.get("count", 0)) if "points" in self.file else 0
        # Items of the whole study (0 or absent: not recorded), to tell how far a run got.
        self.item_count = int(attrs.get("item_count", 0) or 0)
        self.container = ContainerNumbers(n_max=_int_attr(attrs, "n_max"), kappa=_float_attr(attrs, "kappa"),
                                          clearance_m=_float_attr(attrs, "clearance_m"),
                                          length_m=_float_attr(attrs, "length_m"))

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def close(self):
        self.file.close()

    def require_point(self, k: int) -> None:
        if not 0 <= k < self.point_count:
            allowed = f"0 to {self.point_count - 1}" if self.point_count > 0 else "none: the file has no points"
            raise ResultsError(f"{self.path}: no point {k}; the file has {self.point_count} point(s) ({allowed})")

    def point(self, k: int) -> Point:
        self.require_point(k)
        p = self.file["points"]
        mode = p["motion_mode"][k]
        return Point(index=k, frequency_hz=float(p["frequency_hz"][k]), gamma=float(p["gamma"][k]),
                     amplitude_m=float(p["amplitude_m"][k]), direction=np.asarray(p["direction"][k], dtype=float),
                     motion_mode=mode.decode() if isinstance(mode, bytes) else str(mode), dt_s=float(p["dt_s"][k]))

    def table(self) -> PointTable:
        """Every finished row (the first `count` of /points), sorted by item_id when the file has it."""
        if "points" not in self.file:
            raise ResultsError(f"{self.path}: damaged results file: the group /points is missing")
        p = self.file["points"]
        n = self.point_count
        for name in ("frequency_hz", "gamma", "eta_star"):
            if name not in p:
                raise ResultsError(f"{self.path}: damaged results file: dataset /points/{name} is missing")
            if p[name].shape[0] < n:
                raise ResultsError(f"{self.path}: damaged results file: /points/{name} has {p[name].shape[0]} "
                                   f"rows, the table counts {n}")

        def usable(name):
            return name in p and p[name].shape[0] >= n

        def floats(name):
            return np.asarray(p[name][:n], dtype=float) if usable(name) else np.full(n, np.nan)

        def ints(name, default):
            return np.asarray(p[name][:n], dtype=np.int64) if usable(name) else default.copy()

        def strings(name):
            if not usable(name):
                return np.full(n, "", dtype=object)
            return np.array([v.decode() if isinstance(v, bytes) else str(v) for v in p[name][:n]], dtype=object)

        rows = np.arange(n, dtype=np.int64)
        zeros = np.zeros(n, dtype=np.int64)
        t = PointTable(row=rows, item_id=ints("item_id", rows), case_index=ints("case_index", zeros),
                       point_index=ints("point_index", rows), realisation=ints("realisation", zeros),
                       case_label=strings("case_label"), case_parameters=strings("case_parameters"),
                       frequency_hz=floats("frequency_hz"), gamma=floats("gamma"), amplitude_m=floats("amplitude_m"),
                       eta_star=floats("eta_star"), loss_factor=floats("loss_factor"),
                       m_eff_ratio=floats("m_eff_ratio"), dissipation_normal_J=floats("dissipation_normal_J"),
                       dissipation_friction_J=floats("dissipation_friction_J"), motion_mode=strings("motion_mode"),
                       motion_mode_metrics=strings("motion_mode_metrics"),
                       present=frozenset(name for name in STUDY_DATASETS if usable(name)))
        if "item_id" in t.present:
            # Threads and ranks finish out of order: the item is the point's fixed place in the study.
            t = t.take(np.argsort(t.item_id, kind="stable"))
        return t

    def _snapshot_groups(self, k: int):
        """The whole snapshots of point k (those whose `particles` attribute was written), in order."""
        name = f"snapshots/{k:04d}"
        if name not in self.file:
            return []
        g = self.file[name]
        groups = []
        while f"{len(groups):04d}" in g and "particles" in g[f"{len(groups):04d}"].attrs:
            groups.append(g[f"{len(groups):04d}"])
        return groups

    def snapshot_count(self, k: int) -> int:
        self.require_point(k)
        return len(self._snapshot_groups(k))

    def snapshot_times(self, k: int) -> np.ndarray:
        self.require_point(k)
        return np.array([float(g.attrs["time_s"]) for g in self._snapshot_groups(k)])

    def snapshot(self, k: int, m: int) -> Snapshot:
        groups = self._snapshot_groups(k)
        if not groups:
            raise ResultsError(f"{self.path}: point {k} has no particle snapshots")
        if not 0 <= m < len(groups):
            raise ResultsError(f"{self.path}: point {k} has no snapshot {m} "
                               f"(it has {len(groups)}: 0 to {len(groups) - 1})")
        g = groups[m]

        def array(name):
            return np.asarray(g[name][...], dtype=float) if name in g else None

        return Snapshot(index=m, time_s=float(g.attrs["time_s"]), position=array("position_m"),
                        radius=array("radius_m"), velocity=array("velocity_m_s"),
                        relative_velocity=array("relative_velocity_m_s"))

    def container_surface(self):
        """(vertices (n, 3) [m] in the container frame, triangles (m, 3)), or None if the file has none."""
        if "container_surface" not in self.file or "triangle_count" not in self.file["container_surface"].attrs:
            return None
        g = self.file["container_surface"]
        return np.asarray(g["vertices_m"][...], dtype=float), np.asarray(g["triangles"][...], dtype=int)
