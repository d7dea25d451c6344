#!/usr/bin/python3
"""tendril sweep SWEEP.yaml: many runs of one scene over a grid of parameters and seeds.

  tendril sweep SWEEP.yaml [--workers N]   run what is not done yet (a local pool), then gather
  tendril sweep SWEEP.yaml --gather        only write OUTPUT/results.csv from what is there
  tendril sweep SWEEP.yaml --list          print the runs and their state
  tendril sweep SWEEP.yaml --slurm [--shards N]   write OUTPUT/sweep.sbatch (a Slurm job array)
  tendril sweep SWEEP.yaml --shard I/N     run shard I (0-based) of N: runs I, I+N, I+2N, ...
  --retry-failed                           run failed runs again (they are skipped otherwise)

Each run lives in OUTPUT/runs/NAME/ with its resolved scene (scene.yaml), its log (log.txt),
what the scene's observers write, and run.json (status, exit status, reason, wall time).
The format of SWEEP.yaml and the table are described in docs/sweeps.md.
Exit status: 0 every run finished, 1 some runs failed or are missing, 2 bad input,
130 interrupted (running runs stop cleanly and resume next time).
"""
import argparse
import csv
import io
import itertools
import json
import os
import signal
import subprocess
import sys
import threading
import time

import yaml

SWEEP_KEYS = {"scene", "output", "grid", "list", "seeds", "seed_parameter", "set", "threads_per_run", "workers", "slurm"}
SLURM_KEYS = {"options", "shards", "workers_per_shard"}
# Stop reasons of runs that were cut short and may continue from a checkpoint.
INTERRUPTED = ("stopped by signal", "stopped on request", "wall_time reached")


class InputError(Exception):
    pass


def write_atomic(path, text):
    tmp = path + ".tmp%d" % os.getpid()
    with open(tmp, "w") as f:
        f.write(text)
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, path)


def number_text(v):
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float) and v.is_integer() and abs(v) < 1e15:
        return repr(v)  # keep 2.0 distinct from the integer 2 in what the scene receives
    return str(v)


# ---------------------------------------------------------------- the sweep file

class Sweep:
    def __init__(self, path):
        self.path = os.path.abspath(path)
        try:
            text = open(self.path).read()
        except OSError as e:
            raise InputError("%s: cannot read the sweep file (%s)" % (path, e.strerror))
        try:
            self.lines = {}
            self._index(yaml.compose(text), ())
            data = yaml.safe_load(text)
        except yaml.YAMLError as e:
            mark = getattr(e, "problem_mark", None)
            raise InputError("%s:%s: YAML syntax error: %s" % (path, mark.line + 1 if mark else 0, e))
        self.problems = []
        self._read(data if data is not None else {})
        if self.problems:
            raise InputError("\n".join(self.problems))

    def _index(self, node, key):
        self.lines[key] = node.start_mark.line + 1
        if isinstance(node, yaml.MappingNode):
            for k, v in node.value:
                self.lines[key + (k.value,)] = k.start_mark.line + 1
                self._index(v, key + (k.value,))
        elif isinstance(node, yaml.SequenceNode):
            for i, v in enumerate(node.value):
                self._index(v, key + (str(i),))

    def problem(self, key, msg):
        line = self.lines.get(tuple(key), self.lines.get(tuple(key[:1]), 0))
        self.problems.append("%s:%d (%s): %s" % (self.path, line, ".".join(key) or "sweep", msg))

    def _read(self, d):
        if not isinstance(d, dict):
            return self.problem([], "a sweep file is a map with scene, output, grid, list, seeds, set")
        for k in d:
            if k not in SWEEP_KEYS:
                self.problem([k], "unknown key '%s'; known keys: %s" % (k, ", ".join(sorted(SWEEP_KEYS))))
        here = os.path.dirname(self.path)
        if not isinstance(d.get("scene"), str):
            self.problem(["scene"], "the scene file to run (relative to the sweep file) is required")
            self.scene = ""
        else:
            self.scene = os.path.normpath(os.path.join(here, d["scene"]))
            if not os.path.isfile(self.scene):
                self.problem(["scene"], "no such scene file: %s" % self.scene)
        out = d.get("output", os.path.splitext(os.path.basename(self.path))[0])
        if not isinstance(out, str):
            self.problem(["output"], "expected a folder name")
            out = "."
        self.output = os.path.normpath(os.path.join(here, out))
        self.axes = []  # (name, values) of the grid, in order
        grid = d.get("grid") or {}
        if not isinstance(grid, dict):
            self.problem(["grid"], "expected a map of parameter: [values]")
            grid = {}
        for name, values in grid.items():
            if not isinstance(values, list) or not values:
                self.problem(["grid", name], "expected a non-empty list of values")
                continue
            for i, v in enumerate(values):
                if isinstance(v, (dict, list)) or v is None:
                    self.problem(["grid", name, str(i)], "expected a number or a word")
            self.axes.append((str(name), values))
        self.points = d.get("list") or [{}]
        if not isinstance(self.points, list) or not all(isinstance(p, dict) for p in self.points):
            self.problem(["list"], "expected a list of maps {parameter: value, ...}")
            self.points = [{}]
        seeds = d.get("seeds")
        if seeds is None:
            self.seeds = [None]
        elif isinstance(seeds, int) and not isinstance(seeds, bool) and seeds >= 1:
            self.seeds = list(range(1, seeds + 1))
        elif isinstance(seeds, list) and seeds and all(isinstance(s, int) and not isinstance(s, bool) for s in seeds):
            self.seeds = seeds
        else:
            self.problem(["seeds"], "expected a count (3 means seeds 1, 2, 3) or a list of integers")
            self.seeds = [None]
        self.seed_parameter = str(d.get("seed_parameter", "seed"))
        if self.seeds != [None]:
            # seeds would overwrite the value and the runs it names would silently fold into one.
            for name, _ in self.axes:
                if name == self.seed_parameter:
                    self.problem(["grid", name], "'%s' is the seed parameter, which seeds sets; "
                                 "give its values in seeds, or drop seeds" % name)
            for i, point in enumerate(self.points):
                if self.seed_parameter in point:
                    self.problem(["list", str(i), self.seed_parameter],
                                 "'%s' is the seed parameter, which seeds sets; give its values in "
                                 "seeds, or drop seeds" % self.seed_parameter)
        self.fixed = d.get("set") or {}
        if not isinstance(self.fixed, dict):
            self.problem(["set"], "expected a map of key.path: value (as --set)")
            self.fixed = {}
        self.threads = d.get("threads_per_run", 1)
        if not isinstance(self.threads, int) or self.threads < 1:
            self.problem(["threads_per_run"], "expected an integer >= 1")
            self.threads = 1
        self.workers = d.get("workers")
        if self.workers is not None and (not isinstance(self.workers, int) or self.workers < 1):
            self.problem(["workers"], "expected an integer >= 1")
            self.workers = None
        self.slurm = d.get("slurm") or {}
        if not isinstance(self.slurm, dict):
            self.problem(["slurm"], "expected a map with options, shards, workers_per_shard")
            self.slurm = {}
        for k in self.slurm:
            if k not in SLURM_KEYS:
                self.problem(["slurm", k], "unknown key '%s'; known keys: %s" % (k, ", ".join(sorted(SLURM_KEYS))))

    def runs(self):
        """Every run: (name, ordered {parameter: value}), grid x list x seeds, in a fixed order."""
        names = [a[0] for a in self.axes]
        result, seen = [], set()
        for combo in itertools.product(*[a[1] for a in self.axes]):
            for point in self.points:
                for seed in self.seeds:
                    values = dict(zip(names, combo))
                    values.update(point)
                    if seed is not None:
                        values[self.seed_parameter] = seed
                    name = "_".join("%s=%s" % (k, number_text(v)) for k, v in values.items()) or "run"
                    name = name.replace("/", "-").replace(" ", "")
                    if name not in seen:
                        seen.add(name)
                        result.append((name, values))
        return result


# ---------------------------------------------------------------- one run

class Runner:
    def __init__(self, sweep, tendril):
        self.sweep = sweep
        self.tendril = tendril
        self.lock = threading.Lock()
        self.children = set()
        self.stopping = False

    def folder(self, name):
        return os.path.join(self.sweep.output, "runs", name)

    def record(self, name):
        try:
            with open(os.path.join(self.folder(name), "run.json")) as f:
                return json.load(f)
        except (OSError, ValueError):
            return None

    def state(self, name):
        r = self.record(name)
        if r:
            return r["status"]
        return "interrupted" if os.path.isdir(self.folder(name)) else "pending"

    def overrides(self, values):
        args = []
        for k, v in list(self.sweep.fixed.items()) + list(values.items()):
            args += ["--set", "%s=%s" % (k, number_text(v))]
        return args

    def _call(self, cmd, log):
        env = dict(os.environ, OMP_NUM_THREADS=str(self.sweep.threads))
        with self.lock:
            if self.stopping:
                return None
            p = subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT, env=env)
            self.children.add(p)
        try:
            return p.wait()
        finally:
            with self.lock:
                self.children.discard(p)

    def run(self, name, values):
        """Runs one run to its end; returns its status (finished, failed, interrupted)."""
        d = self.folder(name)
        os.makedirs(d, exist_ok=True)
        start = time.time()
        sets = self.overrides(values)
        log_path = os.path.join(d, "log.txt")
        with open(log_path, "a") as log:
            log.write("--- %s\n" % time.strftime("%Y-%m-%d %H:%M:%S"))
            log.flush()
            status = self._call([self.tendril, "check", self.sweep.scene, "--resolved", os.path.join(d, "scene.yaml")] + sets, log)
            if status == 0:
                resume = self._resume_args(d)
                if resume:
                    log.write("tendril-sweep: resuming from %s\n" % resume[-1].split("=", 1)[1])
                    log.flush()
                status = self._call([self.tendril, "run", self.sweep.scene, "--out", d, "--quiet"] + sets + resume, log)
        if status is None:
            return "interrupted"
        summary = read_json(os.path.join(d, "summary.json")) or {}
        reason = str(summary.get("stop_reason", ""))
        if status < 0 or self.stopping or reason.startswith(INTERRUPTED):
            return "interrupted"  # no record: the next sweep continues it
        ok = status == 0 and summary.get("success", True) is not False
        rec = {
            "status": "finished" if ok else "failed",
            "exit": status,
            "reason": reason if ok else last_line(log_path),
            "wall_time": round(time.time() - start, 3),
            "parameters": values,
        }
        write_atomic(os.path.join(d, "run.json"), json.dumps(rec, indent=2) + "\n")
        return rec["status"]

    def _resume_args(self, d):
        """--set integrator.resume_from=... when an interrupted dynamic run left a checkpoint."""
        scene = read_yaml(os.path.join(d, "scene.yaml")) or {}
        integ = scene.get("integrator") or {}
        if integ.get("type") not in ("newmark", "explicit") or integ.get("checkpoint") is False:
            return []
        cp = os.path.join(d, integ.get("checkpoint_file", "checkpoint.txt"))
        return ["--set", "integrator.resume_from=" + cp] if os.path.isfile(cp) else []

    def stop(self, signum):
        with self.lock:
            self.stopping = True
            for p in self.children:
                try:
                    p.send_signal(signum)
                except OSError:
                    pass


def read_json(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def read_yaml(path):
    try:
        with open(path) as f:
            return yaml.safe_load(f)
    except (OSError, yaml.YAMLError):
        return None


def last_line(path):
    try:
        lines = [l.strip() for l in open(path, errors="replace").read().splitlines() if l.strip()]
    except OSError:
        return ""
    return lines[-1] if lines else ""


# ---------------------------------------------------------------- the pool and the progress line

def hms(s):
    s = int(round(s))
    return "%d:%02d:%02d" % (s // 3600, s // 60 % 60, s % 60) if s >= 3600 else "%d:%02d" % (s // 60, s % 60)


class Progress:
    """The sweep's progress line. Runs in progress count by the fraction their progress.json
    reports (each `tendril run` writes it every 10 s), so the ETA moves while a long run does,
    and a sweep that prints to a file (no terminal) writes the line every `every` seconds too,
    not only when a run ends."""

    def __init__(self, runner, total, pending, every):
        self.runner, self.total, self.pending, self.done, self.failed = runner, total, pending, 0, 0
        self.start = time.time()
        self.every, self.last_line = every, self.start
        self.tty = sys.stderr.isatty()

    def fractions(self, running):
        out = []
        for name in running:
            f = (read_json(os.path.join(self.runner.folder(name), "progress.json")) or {}).get("fraction")
            out.append(min(max(float(f), 0.0), 1.0) if isinstance(f, (int, float)) else 0.0)
        return out

    def update(self, running, status=None, name=None):
        if status is not None:
            self.done += 1
            self.failed += status == "failed"
        now = time.time()
        elapsed = now - self.start
        parts = self.fractions(running)
        units = self.done + sum(parts)  # runs' worth of work done since this sweep started
        eta = "?" if units <= 0 else hms(elapsed / units * (self.pending - units))
        line = "sweep: %d/%d done (%d failed), %d running%s, %s elapsed, ETA %s" % (
            self.total - self.pending + self.done, self.total, self.failed, len(running),
            " (%s)" % ", ".join("%d %%" % round(100 * f) for f in parts) if parts else "", hms(elapsed), eta)
        if self.tty:
            sys.stderr.write("\r\033[K" + line)
        elif status is not None:
            sys.stderr.write(line + ("  [%s: %s]" % (name, status)) + "\n")
        elif now - self.last_line >= self.every:
            sys.stderr.write(line + "\n")
        else:
            return
        self.last_line = now
        sys.stderr.flush()

    def finish(self):
        if self.tty:
            sys.stderr.write("\n")


def run_pool(runner, pending, workers, total, progress_every=600.0):
    progress = Progress(runner, total, len(pending), progress_every)
    queue = list(pending)
    running = []
    lock = threading.Lock()
    cond = threading.Condition(lock)
    results = {}

    def work(name, values):
        try:
            status = runner.run(name, values)
        except Exception as e:  # a bug or an I/O error in one run must not stop the others
            status = "failed"
            write_atomic(os.path.join(runner.folder(name), "run.json"),
                         json.dumps({"status": "failed", "exit": -1, "reason": "tendril-sweep: %s" % e,
                                     "wall_time": 0, "parameters": values}) + "\n")
        with cond:
            results[name] = status
            running.remove(name)
            if status != "interrupted":
                progress.update(running, status, name)
            cond.notify()

    progress.update([])
    with cond:
        while (queue or running):
            while queue and len(running) < workers and not runner.stopping:
                name, values = queue.pop(0)
                running.append(name)
                threading.Thread(target=work, args=(name, values), daemon=True).start()
            if runner.stopping and not running:
                break
            cond.wait(min(1.0, progress_every))
            progress.update(list(running))
    progress.finish()
    return results


# ---------------------------------------------------------------- the table

def flatten(prefix, value, out):
    if isinstance(value, dict):
        for k, v in value.items():
            if prefix == "wall_time" and k == "phases":
                continue
            flatten(prefix + "." + k if prefix else k, v, out)
    elif isinstance(value, (int, float, str, bool)) or value is None:
        out[prefix] = value
    # lists (plugins, bodies) are not table material


def gather(sweep, runner, runs):
    names = []
    for _, values in runs:
        for k in values:
            if k not in names:
                names.append(k)
    rows, columns = [], []
    for name, values in runs:
        row = {"run": name}
        row.update({k: number_text(v) for k, v in values.items()})
        rec = runner.record(name) or {}
        row["status"] = rec.get("status", runner.state(name))
        row["exit"] = rec.get("exit", "")
        row["reason"] = rec.get("reason", "")
        numbers = {}
        d = runner.folder(name)
        for file, prefix in (("summary.json", ""), ("order_parameters.json", "order_parameters")):
            data = read_json(os.path.join(d, file))
            if isinstance(data, dict):
                data.pop("scene_file", None)
                data.pop("status", None)  # the run's status column says it (and more)
                flatten(prefix, data, numbers)
        for k in numbers:
            if k not in columns:
                columns.append(k)
        row.update({k: ("" if v is None else number_text(v)) for k, v in numbers.items()})
        rows.append(row)
    header = ["run"] + names + ["status", "exit", "reason"] + [c for c in columns if c not in names]
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=header, restval="", lineterminator="\n")
    w.writeheader()
    w.writerows(rows)
    os.makedirs(sweep.output, exist_ok=True)
    path = os.path.join(sweep.output, "results.csv")
    write_atomic(path, buf.getvalue())
    return path, rows


# ---------------------------------------------------------------- Slurm

def write_sbatch(sweep, runs, shards, self_path):
    n = len(runs)
    shards = max(1, min(shards or n, n))
    workers = int(sweep.slurm.get("workers_per_shard", 1))
    os.makedirs(os.path.join(sweep.output, "slurm"), exist_ok=True)
    options = {"job-name": "tendril-sweep", "output": os.path.join(sweep.output, "slurm", "%A_%a.log"),
               "cpus-per-task": str(sweep.threads * workers)}
    options.update({str(k): str(v) for k, v in (sweep.slurm.get("options") or {}).items()})
    lines = ["#!/bin/bash", "# Written by tendril sweep --slurm for %s: %d runs in %d array tasks." % (sweep.path, n, shards),
             "# Submit with: sbatch %s" % os.path.join(sweep.output, "sweep.sbatch"),
             "# When it is done: tendril sweep %s (or --gather)" % sweep.path,
             "#SBATCH --array=0-%d" % (shards - 1)]
    lines += ["#SBATCH --%s=%s" % (k, v) for k, v in options.items()]
    lines += ["exec %s %s --shard ${SLURM_ARRAY_TASK_ID}/%d --workers %d" % (
        sh_quote(sys.executable), " ".join(sh_quote(a) for a in (self_path, sweep.path)), shards, workers)]
    path = os.path.join(sweep.output, "sweep.sbatch")
    write_atomic(path, "\n".join(lines) + "\n")
    os.chmod(path, 0o755)
    return path, shards


def sh_quote(s):
    return "'" + s.replace("'", "'\\''") + "'"


# ---------------------------------------------------------------- main

def default_workers(sweep):
    try:
        cores = len(os.sched_getaffinity(0))
    except AttributeError:
        cores = os.cpu_count() or 1
    return max(1, cores // sweep.threads)


def main(argv):
    ap = argparse.ArgumentParser(prog="tendril sweep", description=__doc__.split("\n")[0])
    ap.add_argument("sweep")
    ap.add_argument("--workers", type=int, help="parallel runs (default: cores / threads_per_run)")
    ap.add_argument("--gather", action="store_true", help="only write the results table")
    ap.add_argument("--list", action="store_true", help="print the runs and their state")
    ap.add_argument("--slurm", action="store_true", help="write the sbatch array script")
    ap.add_argument("--shards", type=int, default=0, help="with --slurm: array tasks (default: one per run)")
    ap.add_argument("--shard", help="I/N: run only shard I (0-based) of N")
    ap.add_argument("--retry-failed", action="store_true", help="run failed runs again")
    ap.add_argument("--progress-every", type=float, default=600.0, metavar="SECONDS",
                    help="without a terminal: a progress line this often as well as when a run ends (default 600)")
    ap.add_argument("--tendril", default=os.path.join(os.path.dirname(os.path.realpath(__file__)), "tendril"),
                    help="the tendril program (default: next to this one)")
    a = ap.parse_args(argv)
    try:
        sweep = Sweep(a.sweep)
        if a.workers is not None and a.workers < 1:
            raise InputError("--workers must be >= 1")
        if not a.progress_every > 0:
            raise InputError("--progress-every must be > 0 seconds")
        shard = None
        if a.shard:
            try:
                i, n = (int(x) for x in a.shard.split("/"))
                assert 0 <= i < n
            except (ValueError, AssertionError):
                raise InputError("--shard %s: expected I/N with 0 <= I < N" % a.shard)
            shard = (i, n)
    except InputError as e:
        print("tendril sweep: error: %s" % e, file=sys.stderr)
        return 2
    if not os.access(a.tendril, os.X_OK):
        print("tendril sweep: error: cannot run %s (--tendril)" % a.tendril, file=sys.stderr)
        return 2
    runs = sweep.runs()
    runner = Runner(sweep, os.path.abspath(a.tendril))
    if a.list:
        for name, _ in runs:
            print("%-12s %s" % (runner.state(name), name))
        return 0
    if a.slurm:
        path, shards = write_sbatch(sweep, runs, a.shards or int(sweep.slurm.get("shards", 0)), os.path.realpath(__file__))
        print("%s: %d runs in %d array tasks; submit with: sbatch %s" % (path, len(runs), shards, path))
        return 0
    if not a.gather:
        mine = [r for k, r in enumerate(runs) if shard is None or k % shard[1] == shard[0]]
        skip = {"finished"} | (set() if a.retry_failed else {"failed"})
        pending = [r for r in mine if runner.state(r[0]) not in skip]
        print("tendril sweep: %d runs%s, %d to do (%s)" % (
            len(mine), "" if shard is None else " in shard %d/%d" % shard, len(pending), sweep.output), file=sys.stderr)
        for s in (signal.SIGINT, signal.SIGTERM):
            signal.signal(s, lambda signum, frame: runner.stop(signum))
        run_pool(runner, pending, a.workers or sweep.workers or default_workers(sweep), len(mine), a.progress_every)
        if runner.stopping:
            print("tendril sweep: interrupted; run the same command to continue", file=sys.stderr)
            return 130
        if shard is not None:
            states = [runner.state(n) for n, _ in mine]
            return 0 if all(s == "finished" for s in states) else 1
    path, rows = gather(sweep, runner, runs)
    counts = {}
    for r in rows:
        counts[r["status"]] = counts.get(r["status"], 0) + 1
    print("tendril sweep: %s (%s)" % (path, ", ".join("%d %s" % (v, k) for k, v in sorted(counts.items()))), file=sys.stderr)
    return 0 if counts.get("finished", 0) == len(rows) else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
