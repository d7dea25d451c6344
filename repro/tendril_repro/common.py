"""What every case uses: running scenes through the CLI, reading their CSV, printing and
writing the comparison table."""
import csv
import glob
import hashlib
import json
import math
import os
import shutil
import signal
import subprocess
import tempfile
import time


class InputError(Exception):
    pass


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def read_json(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def write_json(path, value):
    tmp = path + ".tmp%d" % os.getpid()
    with open(tmp, "w") as f:
        json.dump(value, f, indent=1)
        f.write("\n")
    os.replace(tmp, path)


def number(text):
    try:
        return float(text)
    except (TypeError, ValueError):
        return math.nan


class Stopped(KeyboardInterrupt):
    """SIGINT or SIGTERM arrived (install_stop_handlers): the running child gets the same signal."""

    def __init__(self, signum):
        super().__init__(signal.Signals(signum).name)
        self.signum = signum


def install_stop_handlers():
    """SIGINT and SIGTERM raise Stopped. Set explicitly: a job started in the background
    inherits SIGINT ignored, and a scheduler's SIGTERM would otherwise end this process at once,
    leaving its `tendril run` or `tendril sweep` running without it."""
    def stop(signum, frame):
        raise Stopped(signum)
    for s in (signal.SIGINT, signal.SIGTERM):
        signal.signal(s, stop)


def run_to_end(cmd, capture=False):
    """subprocess.run, except that on SIGINT or SIGTERM (KeyboardInterrupt, Stopped) the child gets
    the same signal and is waited for -- subprocess.run would SIGKILL it, leaving a sweep's runs
    orphaned and a run without the checkpoint it writes when stopped -- before the interrupt goes
    on."""
    p = subprocess.Popen(cmd, stdout=subprocess.PIPE if capture else None, stderr=subprocess.PIPE if capture else None,
                         text=True)
    try:
        out, err = p.communicate()
    except KeyboardInterrupt as e:
        p.send_signal(getattr(e, "signum", signal.SIGINT))
        while True:
            try:
                p.wait()
                break
            except KeyboardInterrupt:  # a second signal while the child stops: keep waiting for it
                continue
        raise
    return subprocess.CompletedProcess(cmd, p.returncode, out, err)


class Runner:
    """Runs scenes (relative to the `scenes` folder) with the tendril in `bin_dir`, each in its
    own folder under `root`."""

    def __init__(self, root, bin_dir, scenes):
        self.root = root
        self.tendril = os.path.join(bin_dir, "tendril")
        if not os.access(self.tendril, os.X_OK):
            raise InputError(self.tendril + ": not found (tendril repro runs the tendril installed beside it)")
        self.scenes = scenes

    def run(self, name, scene, settings):
        """Runs scene (relative to scenes/) with --set settings in root/name; returns (output
        folder, wall s). A rerun continues what the folder holds from the same command: a
        finished run is kept, a stopped or killed one resumes from its checkpoint (the
        uninterrupted run's result to the bit: docs/dynamics.md); anything else starts afresh."""
        out = os.path.join(self.root, name)
        cmd = [self.tendril, "run", os.path.join(self.scenes, scene), "--out", out, "--quiet"]
        for k, v in settings.items():
            cmd += ["--set", "%s=%s" % (k, v)]
        stamp_path = os.path.join(out, "repro_run.json")
        stamp = read_json(stamp_path)
        same = bool(stamp) and stamp.get("command") == cmd and stamp.get("made_by") == self.made_by(scene)
        summary = read_json(os.path.join(out, "summary.json")) or {}
        status = summary.get("status")
        checkpoint = os.path.join(out, "checkpoint.txt")
        resume = []
        if same and status == "finished":
            return out, stamp.get("wall", math.nan)
        if same and status in ("stopped", "running") and os.path.isfile(checkpoint):
            resume = ["--set", "integrator.resume_from=" + checkpoint]
            stamp.setdefault("resumed", []).append({"status": status, "steps": summary.get("steps")})
        else:
            shutil.rmtree(out, ignore_errors=True)
            os.makedirs(out)
            stamp = {"command": cmd, "made_by": self.made_by(scene), "wall": 0.0}
        write_json(stamp_path, stamp)
        start = time.monotonic()
        try:
            p = run_to_end(cmd + resume, capture=True)
        finally:
            stamp["wall"] += time.monotonic() - start
            write_json(stamp_path, stamp)
        if p.returncode != 0:
            tail = "\n".join((p.stderr or p.stdout).strip().splitlines()[-5:])
            raise RuntimeError("%s failed (exit %d):\n%s\ncommand: %s" % (name, p.returncode, tail, " ".join(cmd + resume)))
        return out, stamp["wall"]

    def made_by(self, scene):
        """What a kept run must have been made with: the scene's text and the program and plugins
        (their sizes and times), so that a rebuilt tendril or an edited scene starts afresh."""
        with open(os.path.join(self.scenes, scene), "rb") as f:
            text = hashlib.sha256(f.read()).hexdigest()
        plugins = os.path.join(os.path.dirname(self.tendril), "..", "lib", "tendril", "plugins")
        files = [self.tendril] + sorted(glob.glob(os.path.join(plugins, "*.so")))
        return {"scene": text, "build": [[os.path.basename(p), os.path.getsize(p), os.path.getmtime(p)] for p in files]}

    def sweep(self, name, spec):
        """Runs a sweep (spec: a sweep file's keys, its scene relative to scenes/) in its own folder
        under `root` with `tendril sweep`, whose progress lines pass through; rerunning continues
        it (finished runs are kept). Returns (results.csv rows, wall s)."""
        out = os.path.join(self.root, name)
        os.makedirs(out, exist_ok=True)
        spec = dict(spec, scene=os.path.join(self.scenes, spec["scene"]), output=out)
        path = os.path.join(out, "sweep.yaml")
        write_json(path, spec)  # JSON is YAML
        start = time.monotonic()
        p = run_to_end([self.tendril, "sweep", path])
        wall = time.monotonic() - start
        if p.returncode not in (0, 1):  # 1: some run failed, recorded in the table
            raise RuntimeError("%s: tendril sweep %s exited with %d" % (name, path, p.returncode))
        return read_csv(os.path.join(out, "results.csv")), wall

    def resolved_scene(self, scene, settings):
        """The scene (relative to scenes/) as `tendril check --resolved` writes it with --set settings."""
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "scene.yaml")
            cmd = [self.tendril, "check", os.path.join(self.scenes, scene), "--resolved", path]
            for k, v in settings.items():
                cmd += ["--set", "%s=%s" % (k, v)]
            p = subprocess.run(cmd, capture_output=True, text=True)
            if p.returncode != 0:
                raise RuntimeError("tendril check failed: " + (p.stderr or p.stdout).strip())
            with open(path) as f:
                return f.read()

    def adopt(self, sweep, run, source, scene, settings, ignore=("wall_time",)):
        """Copies the finished sweep run in folder `source` into sweep `sweep` as its run `run`
        (which the sweep then keeps), when its resolved scene is the one `scene` with --set
        `settings` resolves to, but for lines of the keys `ignore` (limits, not physics): one
        simulation shared by two cases instead of made twice. Returns whether it copied."""
        target = os.path.join(self.root, sweep, "runs", run)
        record = read_json(os.path.join(source, "run.json")) or {}
        if os.path.exists(target) or record.get("status") != "finished":
            return False

        def physics(text):
            return [line for line in text.splitlines() if line.strip().split(":")[0] not in ignore]

        wanted = self.resolved_scene(scene, settings)
        try:
            with open(os.path.join(source, "scene.yaml")) as f:
                if physics(f.read()) != physics(wanted):
                    return False
        except OSError:
            return False
        partial = target + ".part"
        shutil.rmtree(partial, ignore_errors=True)
        shutil.copytree(source, partial)
        with open(os.path.join(partial, "scene.yaml"), "w") as f:
            f.write(wanted)
        write_json(os.path.join(partial, "run.json"), dict(record, adopted_from=os.path.abspath(source)))
        os.replace(partial, target)
        print("%s: run %s is %s (the same scene), kept rather than run again" % (sweep, run, source), flush=True)
        return True

    def reference(self, *args):
        p = subprocess.run([self.tendril, "reference"] + list(args), capture_output=True, text=True)
        if p.returncode != 0:
            raise RuntimeError("tendril reference failed: " + p.stderr.strip())
        return list(csv.DictReader(p.stdout.splitlines()))


def crossing(rows, x_key, y_key, level):
    """The x at which y first falls to `level`, linear between the two rows around it."""
    prev = None
    for r in rows:
        x, y = number(r.get(x_key)), number(r.get(y_key))
        if not (math.isfinite(x) and math.isfinite(y)):
            continue
        if y <= level:
            if prev is None:
                return x
            w = (prev[1] - level) / (prev[1] - y)
            return prev[0] + w * (x - prev[0])
        prev = (x, y)
    return math.nan


def print_table(title, header, rows, csv_path):
    widths = [max(len(str(h)), *(len(str(r[i])) for r in rows)) for i, h in enumerate(header)]
    print(title)
    print("  " + "  ".join(str(h).rjust(w) for h, w in zip(header, widths)))
    for r in rows:
        print("  " + "  ".join(str(c).rjust(w) for c, w in zip(r, widths)))
    tmp = csv_path + ".tmp%d" % os.getpid()
    with open(tmp, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header)
        w.writerows(rows)
    os.replace(tmp, csv_path)


def interpolate(rows, x_key, y_key, x):
    """y at x, linear between the two rows around it (rows ordered by x); nan outside."""
    pts = [(number(r.get(x_key)), number(r.get(y_key))) for r in rows]
    pts = [(a, b) for a, b in pts if math.isfinite(a) and math.isfinite(b)]
    for (x0, y0), (x1, y1) in zip(pts, pts[1:]):
        if x0 <= x <= x1 and x1 > x0:
            return y0 + (y1 - y0) * (x - x0) / (x1 - x0)
    return math.nan


def grown_to(run_dir, l_end, lam=1.0):
    """The run reached l_end: the last observation's growth exp(lam t) (lam: the scene's growth
    rate lambda), and its l."""
    op = read_csv(os.path.join(run_dir, "order_parameters.csv"))
    last = op[-1] if op else {}
    # The length may fall short of the growth by the axial compression (2 % in a ring stuck to
    # the wall by friction); a ring that never buckled stays near l = 1.
    return op, math.exp(lam * number(last.get("time"))) >= 0.999 * l_end and number(last.get("l")) >= 0.9 * l_end
