"""Reading a pdamp results file (HDF5, layout in docs/results-file.md) for the plotting tools.

Only what the plots need, in SI units and numpy arrays. A file that is not a pdamp results file, of a newer
format version, or lacking what was asked for raises ResultsError with a message naming the file.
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
class Snapshot:
    index: int
    time_s: float
    position: np.ndarray  # (n, 3), lab frame [m]
    radius: np.ndarray  # (n,) [m]
    velocity: Optional[np.ndarray]  # (n, 3) [m/s] or None
    relative_velocity: Optional[np.ndarray]  # (n, 3) [m/s] or None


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
