"""The pdamp Python module against the pdamp program.

The worked example of docs/python.md runs as written, and its numbers are the CLI's for the same study bit for
bit: every shared key of `pdamp run --json`, and every double of the CLI's results file read with h5py (an
independent reader). A single point's time series equals the one `pdamp run --series` stores; a results file
reads back through pdamp.read_results; Ctrl-C in the middle of a study raises KeyboardInterrupt with fewer
points run; bad input names the key. Run by ctest with the build's module on PYTHONPATH:
    /usr/bin/python3 tests/python/test_python_module.py BUILD_DIR
"""

import io
import json
import os
import re
import signal
import subprocess
import sys
import tempfile
import unittest
from contextlib import redirect_stdout

import h5py
import numpy as np

SOURCE = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BUILD = os.path.abspath(sys.argv.pop(1) if len(sys.argv) > 1 else os.path.join(SOURCE, "build"))
sys.path.insert(0, os.path.join(BUILD, "python"))
import pdamp  # noqa: E402

PDAMP = os.path.join(BUILD, "pdamp")
BASELINE = os.path.join(SOURCE, "scenarios", "baseline.yaml")
SHORT = ["particles.0.count=20", "simulation.periods=6", "simulation.discard_periods=2"]
DOCS = ["simulation.periods=8", "simulation.discard_periods=3"]  # what the example of docs/python.md sets


def docs_example():
    """The first Python block of docs/python.md."""
    with open(os.path.join(SOURCE, "docs", "python.md")) as f:
        return re.search(r"```python\n(.*?)```", f.read(), re.S).group(1)


def cli(args, tmp):
    """pdamp ARGS --out tmp/cli.h5: its JSON lines and the file's path."""
    out = os.path.join(tmp, "cli.h5")
    run = subprocess.run([PDAMP] + args + ["--out", out], capture_output=True, text=True, cwd=SOURCE)
    if run.returncode != 0:
        raise AssertionError(run.stderr)
    return [json.loads(line) for line in run.stdout.splitlines()], out


def sets(overrides):
    return [a for o in overrides for a in ("--set", o)]


class DocsExample(unittest.TestCase):
    def test_the_stroke_sweep_is_the_clis_bit_for_bit(self):
        namespace = {}
        cwd = os.getcwd()
        os.chdir(SOURCE)  # the example names scenarios/baseline.yaml from the repository's top
        try:
            printed = io.StringIO()
            with redirect_stdout(printed):
                exec(docs_example(), namespace)
        finally:
            os.chdir(cwd)
        results, strokes = namespace["results"], namespace["strokes"]
        self.assertEqual(len(results), 5)
        self.assertEqual(printed.getvalue().count("/5: X = "), 5)  # the progress lines
        np.testing.assert_array_equal(results.array("amplitude_m"), strokes)
        # Physics: the bouncing-bed rule (paper Eq. 18, h from the fill ratio 58/66 of the 4 cm cube) puts the
        # optimum at X_opt = h/pi = 1.543 mm; the simulated eta* peaks at the stroke of the grid nearest it.
        self.assertEqual(strokes[int(results.array("eta_star").argmax())], 1.5e-3)
        self.assertIn("eta* peaks at X = 1.50 mm", printed.getvalue())

        points = ", ".join(f"{{frequency_hz: 100, amplitude_m: {x!r}}}" for x in strokes)
        with tempfile.TemporaryDirectory() as tmp:
            lines, h5 = cli(["run", BASELINE, "--json"] + sets(DOCS) +
                            ["--set", f"excitation={{direction: [1, 0, 0], points: [{points}]}}"], tmp)
            self.assertEqual(len(lines), 5)
            lines.sort(key=lambda j: j["item_id"])
            for line, point in zip(lines, results):
                mine = json.loads(point.json())
                shared = [k for k in line if k in mine and k != "wall_s"]  # wall-clock time differs
                self.assertGreater(len(shared), 20)
                for key in shared:
                    self.assertEqual(line[key], mine[key], key)
            # Every double of the file, not only the JSON's ten digits.
            with h5py.File(h5, "r") as f:
                order = np.argsort(f["points/item_id"][:])
                for name in ("eta_star", "loss_factor", "m_eff_ratio", "e_diss_cycle_J", "dissipation_normal_J",
                             "dissipation_friction_J", "amplitude_m", "dt_s"):
                    np.testing.assert_array_equal(f["points/" + name][:][order], results.array(name), name)
            back = pdamp.read_results(h5)
            self.assertTrue(back.complete)
            for name, column in results.arrays().items():
                if name != "wall_s":
                    np.testing.assert_array_equal(back.array(name), column, name)
            self.assertEqual([p.motion_mode for p in back], [p.motion_mode for p in results])


class Module(unittest.TestCase):
    def test_a_points_series_is_the_one_pdamp_run_series_stores(self):
        s = pdamp.Scenario.load(BASELINE, set=SHORT)
        r = pdamp.run(s, series=True)
        series = r.series(0)
        with tempfile.TemporaryDirectory() as tmp:
            lines, h5 = cli(["run", BASELINE, "--json", "--series", "--snapshots", "crossings"] + sets(SHORT), tmp)
            self.assertEqual(lines[0]["eta_star"], json.loads(r[0].json())["eta_star"])
            stored = pdamp.read_results(h5).series(0)
            snapshot = pdamp.read_results(h5).snapshot(0, 0)  # the bed at the window's first x = 0 crossing
            self.assertEqual(snapshot["position_m"].shape, (20, 3))
            np.testing.assert_array_equal(snapshot["radius_m"], np.full(20, 0.005))
            self.assertTrue(np.all(np.abs(snapshot["position_m"]) < 0.02))  # inside the 4 cm cube
            with h5py.File(h5, "r") as f:
                np.testing.assert_array_equal(f["points"]["eta_star"][:], r.array("eta_star"))
        self.assertGreater(len(series["t_s"]), 100)
        for name, values in series.items():
            np.testing.assert_array_equal(values, stored[name], name)
        # Over the window the cumulative normal dissipation grows by the point's per-cycle share times its
        # measured periods; 1 % covers the last steps a sample every 10th step may leave out.
        periods = 6 - 2
        grown = series["dissipation_normal_J"][-1] - series["dissipation_normal_J"][0]
        self.assertAlmostEqual(grown, periods * r[0].dissipation_normal_J, delta=1e-2 * grown)

    def test_a_dict_with_overrides_is_the_file_with_the_same_overrides(self):
        d = {  # scenarios/baseline.yaml without its comments
            "name": "baseline",
            "container": {"shape": "box", "size": [0.04, 0.04, 0.04], "material": "AL6060"},
            "particles": [{"count": 58, "radius": 0.005, "material": "S235"}],
            "materials": {"S235": {"density": 7800, "youngs_modulus": 208e9, "poisson_ratio": 0.30},
                          "AL6060": {"density": 2702, "youngs_modulus": 67.7e9, "poisson_ratio": 0.33}},
            "contact": {"normal": "gonthier", "restitution": 0.8, "friction": {"model": "sliding", "mu": 0.1}},
            "excitation": {"direction": [1, 0, 0], "frequency_hz": 100, "gamma": 10},
            "gravity": [0, 0, -9.81],
            "simulation": {"periods": 25, "discard_periods": 5, "integrator": "gear5", "dt": "auto", "seed": 1},
        }
        a = pdamp.Scenario.from_dict(d, base_dir=os.path.dirname(BASELINE), set={"excitation.gamma": 5})
        b = pdamp.Scenario.load(BASELINE, set=["excitation.gamma=5"])
        self.assertEqual(a.points, b.points)
        self.assertAlmostEqual(a.points[0]["amplitude_m"], 5 * 9.81 / (2 * np.pi * 100) ** 2, delta=1e-4 * 1.24e-4)
        self.assertEqual(a.set({"excitation.frequency_hz": 50}).points[0]["frequency_hz"], 50)

    def test_bad_input_names_the_key_and_what_is_allowed(self):
        with self.assertRaisesRegex(pdamp.InputError, "excitation.frequncy_hz.*allowed: direction, frequency_hz"):
            pdamp.Scenario.load(BASELINE, set={"excitation.frequncy_hz": 60})
        with self.assertRaisesRegex(ValueError, "no such file"):
            pdamp.Scenario.load(os.path.join(SOURCE, "no-such.yaml"))

    def test_ctrl_c_lets_running_points_finish_and_raises_keyboard_interrupt(self):
        grid = "excitation={direction: [1, 0, 0], grid: {frequency_hz: [100, 200, 300, 400], gamma: [5, 10]}}"
        s = pdamp.Scenario.load(BASELINE, set=SHORT + ["particles.0.count=8", "simulation.periods=3", grid])
        seen = []

        def progress(done, total, point):
            seen.append(point.item_id)
            if done == 1:
                os.kill(os.getpid(), signal.SIGINT)

        with self.assertRaises(KeyboardInterrupt):
            pdamp.run(s, threads=1, progress=progress)
        self.assertGreaterEqual(len(seen), 1)
        self.assertLess(len(seen), 8)  # one thread: at most the point running when the signal came


if __name__ == "__main__":
    unittest.main(verbosity=2)
