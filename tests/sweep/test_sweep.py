#!/usr/bin/python3
"""tendril sweep, run as a user runs it: the table against the closed form of a pulled bar,
failures recorded and not fatal, resuming (finished runs skipped, an interrupted dynamic run
continued from its checkpoint to the state of an uninterrupted one), shards gathered into the
same table, the Slurm array script, bad sweep files.

usage: test_sweep.py BIN_DIR   (the folder holding tendril and tendril-sweep)
"""
import csv
import json
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

BIN = None

# A bar of length 1 along x pulled by F at t = 1; its stored energy is F^2 L / (2 E A) to
# O(strain) (St. Venant-Kirchhoff). A and F are scene parameters.
BAR = """parameters:
  A: 1.0e-4
  F: 1000
  seed: 1
bodies:
  - name: bar
    element: truss
    mesh: {generator: explicit, nodes: [[0, 0, 0], [1, 0, 0]], cells: [[0, 1]]}
    material: {E: 2.0e11, density: 7800}
    section: {A: "${A}"}
    boundary:
      - {nodes: [0], fix: all}
      - {nodes: [1], fix: [uy, uz]}
    loads:
      - {nodes: [1], force: ["${F}", 0, 0], scale: {type: linear, slope: 1}}
integrator: {type: static, t_end: 1, steps: 2}
observers:
  - {type: summary}
"""

# The same bar, let go under a constant end force: an undamped oscillation (Newmark, fixed dt).
DYNAMIC_BAR = BAR.replace("integrator: {type: static, t_end: 1, steps: 2}",
                          "integrator: {type: newmark, t_end: 2.0e-3, dt: 1.0e-5, adaptive: false}") \
                 .replace(", scale: {type: linear, slope: 1}", "")

E, L = 2.0e11, 1.0


def read(path):
    with open(path) as f:
        return f.read()


def read_table(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def without_wall_times(rows):
    return [{k: v for k, v in r.items() if not k.startswith("wall_time")} for r in rows]


class SweepTest(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp(prefix="tendril_sweep_")

    def tearDown(self):
        shutil.rmtree(self.dir, ignore_errors=True)

    def write(self, name, text):
        path = os.path.join(self.dir, name)
        with open(path, "w") as f:
            f.write(text)
        return path

    def sweep(self, *args):
        p = subprocess.run([os.path.join(BIN, "tendril"), "sweep"] + list(args), capture_output=True, text=True,
                           timeout=600)
        return p.returncode, p.stdout + p.stderr

    def bar_sweep(self, extra="", areas="[1.0e-4, 2.0e-4]"):
        self.write("bar.yaml", BAR)
        return self.write("sweep.yaml", "scene: bar.yaml\noutput: out\ngrid:\n  A: %s\n  F: [1000, 2000]\n" % areas + extra)

    def test_grid_table_matches_the_closed_form(self):
        sweep = self.bar_sweep()
        status, out = self.sweep(sweep, "--workers", "2")
        self.assertEqual(status, 0, out)
        self.assertIn("ETA", out)
        rows = read_table(os.path.join(self.dir, "out", "results.csv"))
        self.assertEqual([(r["A"], r["F"]) for r in rows],
                         [("0.0001", "1000"), ("0.0001", "2000"), ("0.0002", "1000"), ("0.0002", "2000")])
        for r in rows:
            self.assertEqual(r["status"], "finished")
            A, F = float(r["A"]), float(r["F"])
            expected = F * F * L / (2 * E * A)
            self.assertAlmostEqual(float(r["energy.total"]) / expected, 1.0, delta=1e-3)
            self.assertEqual(r["steps"], "2")
            # Each run keeps its resolved scene: the area it ran with, no expression left.
            resolved = read(os.path.join(self.dir, "out", "runs", r["run"], "scene.yaml"))
            self.assertIn("section: {A: %s}" % ("1e-04" if A == 1e-4 else "2e-04"), resolved)
            self.assertNotIn("${", resolved)

    def test_seeds_and_lists_multiply_the_grid(self):
        sweep = self.bar_sweep("list:\n  - {F: 500}\n  - {F: 700}\nseeds: 2\n")
        status, out = self.sweep(sweep, "--list")
        self.assertEqual(status, 0, out)
        names = [l.split()[1] for l in out.splitlines() if l.startswith("pending")]
        # A (2) x F (the list overrides the grid's F: 2 distinct) x seeds (2)
        self.assertEqual(len(names), 8, out)
        self.assertIn("A=0.0001_F=500_seed=2", names)

    def test_failures_are_recorded_not_fatal(self):
        sweep = self.bar_sweep(areas="[1.0e-4, -1.0e-4]")
        status, out = self.sweep(sweep)
        self.assertEqual(status, 1, out)
        rows = read_table(os.path.join(self.dir, "out", "results.csv"))
        failed = [r for r in rows if r["status"] == "failed"]
        self.assertEqual(len(failed), 2, rows)
        for r in failed:
            self.assertEqual(r["A"], "-0.0001")
            self.assertEqual(r["exit"], "2")  # bad input: the area is out of range
            self.assertIn("out of range", r["reason"])
            self.assertIn("bodies.0.section.A", r["reason"])
        self.assertEqual(sum(r["status"] == "finished" for r in rows), 2)

    def test_rerunning_skips_finished_runs_and_reruns_interrupted_ones(self):
        sweep = self.bar_sweep()
        self.assertEqual(self.sweep(sweep)[0], 0)
        runs = os.path.join(self.dir, "out", "runs")
        first = sorted(os.listdir(runs))
        stamps = {n: os.path.getmtime(os.path.join(runs, n, "run.json")) for n in first}
        status, out = self.sweep(sweep)
        self.assertEqual(status, 0, out)
        self.assertIn("4 runs, 0 to do", out)
        # An interrupted run has a folder but no record: only it runs again.
        os.remove(os.path.join(runs, first[1], "run.json"))
        status, out = self.sweep(sweep)
        self.assertEqual(status, 0, out)
        self.assertIn("4 runs, 1 to do", out)
        for n in first:
            if n != first[1]:
                self.assertEqual(os.path.getmtime(os.path.join(runs, n, "run.json")), stamps[n])

    def test_an_interrupted_dynamic_run_resumes_from_its_checkpoint(self):
        # Reference: the uninterrupted sweep.
        self.write("bar.yaml", DYNAMIC_BAR)
        ref = self.write("ref.yaml", "scene: bar.yaml\noutput: ref\ngrid: {F: [1000]}\n")
        self.assertEqual(self.sweep(ref)[0], 0)
        # The same sweep stopped after its first step (as a wall-time limit stops it) ...
        cut = self.write("cut.yaml", "scene: bar.yaml\noutput: cut\ngrid: {F: [1000]}\nset: {integrator.wall_time: 1.0e-9}\n")
        status, out = self.sweep(cut)
        self.assertEqual(status, 1, out)  # not every run finished
        self.assertEqual(read_table(os.path.join(self.dir, "cut", "results.csv"))[0]["status"], "interrupted")
        run = os.path.join(self.dir, "cut", "runs", "F=1000")
        self.assertFalse(os.path.exists(os.path.join(run, "run.json")), out)
        self.assertTrue(os.path.exists(os.path.join(run, "checkpoint.txt")), out)
        self.assertEqual(json.loads(read(os.path.join(run, "summary.json")))["stop_reason"], "wall_time reached")
        # ... then continued without the limit: it resumes, and ends where the reference ends.
        self.write("cut.yaml", "scene: bar.yaml\noutput: cut\ngrid: {F: [1000]}\n")
        status, out = self.sweep(cut)
        self.assertEqual(status, 0, out)
        self.assertIn("resumed from", read(os.path.join(run, "log.txt")))
        a = read_table(os.path.join(self.dir, "ref", "results.csv"))[0]
        b = read_table(os.path.join(self.dir, "cut", "results.csv"))[0]
        self.assertEqual(b["status"], "finished")
        self.assertEqual(a["time"], b["time"])
        self.assertEqual(a["steps"], b["steps"])
        self.assertEqual(a["energy.total"], b["energy.total"])  # a resumed run reproduces it to the bit

    def test_progress_lines_follow_the_runs(self):
        # Each run notes its progress in progress.json (fraction of its run, ETA), which the
        # sweep's progress line reads; without a terminal the line comes every --progress-every
        # seconds too, not only when a run ends.
        self.write("bar.yaml", DYNAMIC_BAR.replace("t_end: 2.0e-3", "t_end: 8.0"))
        sweep = self.write("sweep.yaml", "scene: bar.yaml\noutput: out\ngrid: {F: [1000]}\n")
        status, out = self.sweep(sweep, "--progress-every", "0.05")
        self.assertEqual(status, 0, out)
        periodic = [l for l in out.splitlines() if l.startswith("sweep: 0/1 done") and "1 running (" in l]
        self.assertGreaterEqual(len(periodic), 2, out)
        self.assertRegex(periodic[-1], r"1 running \(\d+ %\)")
        note = json.loads(read(os.path.join(self.dir, "out", "runs", "F=1000", "progress.json")))
        self.assertEqual(note["fraction"], 1)
        self.assertTrue(note["final"])
        self.assertEqual(note["step"], 800000)
        self.assertEqual(self.sweep(sweep, "--progress-every", "0")[0], 2)

    def test_shards_gather_into_the_table_of_the_local_run(self):
        sweep = self.bar_sweep()
        self.assertEqual(self.sweep(sweep)[0], 0)
        local = read_table(os.path.join(self.dir, "out", "results.csv"))
        shutil.rmtree(os.path.join(self.dir, "out"))
        status, out = self.sweep(sweep, "--slurm", "--shards", "3")
        self.assertEqual(status, 0, out)
        script = read(os.path.join(self.dir, "out", "sweep.sbatch"))
        self.assertIn("#SBATCH --array=0-2", script)
        self.assertIn("--shard ${SLURM_ARRAY_TASK_ID}/3", script)
        for i in range(3):
            status, out = self.sweep(sweep, "--shard", "%d/3" % i)
            self.assertEqual(status, 0, out)
        status, out = self.sweep(sweep, "--gather")
        self.assertEqual(status, 0, out)
        gathered = read_table(os.path.join(self.dir, "out", "results.csv"))
        self.assertEqual(without_wall_times(gathered), without_wall_times(local))

    def test_gather_before_the_end_marks_missing_runs(self):
        sweep = self.bar_sweep()
        self.assertEqual(self.sweep(sweep, "--shard", "0/2")[0], 0)
        status, out = self.sweep(sweep, "--gather")
        self.assertEqual(status, 1, out)
        rows = read_table(os.path.join(self.dir, "out", "results.csv"))
        self.assertEqual([r["status"] for r in rows], ["finished", "pending", "finished", "pending"])

    def test_bad_sweep_files_exit_two_with_line_and_key(self):
        sweep = self.bar_sweep("sedes: 3\n")
        status, out = self.sweep(sweep)
        self.assertEqual(status, 2, out)
        self.assertIn("sweep.yaml:6 (sedes): unknown key 'sedes'", out)
        sweep = self.write("s2.yaml", "scene: nothere.yaml\ngrid: {A: []}\n")
        status, out = self.sweep(sweep)
        self.assertEqual(status, 2, out)
        self.assertIn("s2.yaml:1 (scene): no such scene file", out)
        self.assertIn("s2.yaml:2 (grid.A): expected a non-empty list", out)
        status, out = self.sweep(self.bar_sweep(), "--shard", "2/2")
        self.assertEqual(status, 2, out)
        # A seed given in a list point beside seeds would be overwritten, folding the runs.
        sweep = self.bar_sweep("list:\n  - {seed: 1}\n  - {seed: 2}\nseeds: 3\n")
        status, out = self.sweep(sweep, "--list")
        self.assertEqual(status, 2, out)
        self.assertIn("sweep.yaml:7 (list.0.seed): 'seed' is the seed parameter, which seeds sets", out)
        self.assertIn("sweep.yaml:8 (list.1.seed)", out)


if __name__ == "__main__":
    BIN = os.path.abspath(sys.argv.pop(1))
    unittest.main(verbosity=2)
