#!/usr/bin/python3
"""tendril repro CASE [--size quick|full] [--out DIR] [--keep]: a result of the paper, rerun.

Each case runs the scenes it needs with the installed tendril, prints what it reproduces, the
paper's value and ours side by side with the wall time, and writes the table it printed to
OUT/CASE.csv. `--size quick` (the default) is the smallest size that still shows the result
(seconds to a minute); `--size full` is the size the comparison in repro/README.md was made at.
`tendril repro --list` names the cases.
Exit status: 0 reproduced within the stated tolerance, 1 not reproduced or a run failed,
2 bad input.
"""
import argparse
import csv
import math
import os
import shutil
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.realpath(__file__))
# Scenes: installed beside the programs (share/tendril/scenes), else the source tree's
# (the build copies this script with the source folder written below).
SOURCE_SCENES = "@TENDRIL_SOURCE_SCENES@"


class InputError(Exception):
    pass


def scenes_dir():
    for d in (os.environ.get("TENDRIL_SCENES", ""), os.path.join(HERE, "..", "share", "tendril", "scenes"),
              SOURCE_SCENES):
        if d and os.path.isfile(os.path.join(d, "paper", "ring_in_rigid_sphere.yaml")):
            return os.path.realpath(d)
    raise InputError("cannot find the scenes (set TENDRIL_SCENES to the scenes/ folder)")


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def number(text):
    try:
        return float(text)
    except (TypeError, ValueError):
        return math.nan


class Runner:
    """Runs scenes with the tendril beside this script, each in its own folder under `root`."""

    def __init__(self, root):
        self.root = root
        self.tendril = os.path.join(HERE, "tendril")
        if not os.access(self.tendril, os.X_OK):
            raise InputError(self.tendril + ": not found (tendril repro runs the tendril installed beside it)")
        self.scenes = scenes_dir()

    def run(self, name, scene, settings):
        """Runs scene (relative to scenes/) with --set settings; returns (output folder, wall s)."""
        out = os.path.join(self.root, name)
        shutil.rmtree(out, ignore_errors=True)
        cmd = [self.tendril, "run", os.path.join(self.scenes, scene), "--out", out, "--quiet"]
        for k, v in settings.items():
            cmd += ["--set", "%s=%s" % (k, v)]
        start = time.monotonic()
        p = subprocess.run(cmd, capture_output=True, text=True)
        wall = time.monotonic() - start
        if p.returncode != 0:
            tail = "\n".join((p.stderr or p.stdout).strip().splitlines()[-5:])
            raise RuntimeError("%s failed (exit %d):\n%s\ncommand: %s" % (name, p.returncode, tail, " ".join(cmd)))
        return out, wall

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


# ---------------------------------------------------------------- cases

def first_contact(runner, size, out):
    """First self-contact l* of a ring growing in a rigid frictionless sphere, against sigma.

    The paper: l* = 2.127 for r -> 0 (the m = 2 saddle's far points meet; Guven & Vazquez-
    Montejo 2012). Ours: the l at which the smallest distance between far-apart centreline
    segments (order_parameters' far_distance) falls to 2r, for sigma = 20, 40, 80, against the
    finite-r reference of `tendril reference` at each sigma; then the r -> 0 limit by fitting
    l* = a + b / sigma through the runs.
    """
    quick = size == "quick"
    sigmas = [20, 40] if quick else [20, 40, 80]
    settings = {"resolution": 64, "steps": 60} if quick else {"resolution": 256, "steps": 400}
    tolerance = 0.01 if quick else 0.003  # relative, against the finite-r reference
    rows, ok, fit = [], True, []
    for sigma in sigmas:
        ref = runner.reference("--sigma", str(sigma), "--l", "1:1.01", "--points", "2")[0]
        lstar_ref, lstar_thin = number(ref["l_star"]), number(ref["l_star_thin"])
        # The costly chirality is not needed here (observers.1 is the template's order_parameters).
        run_dir, wall = runner.run("first_contact_sigma%d" % sigma, "paper/ring_in_rigid_sphere.yaml",
                                   dict(settings, sigma=sigma, l_end=round(lstar_thin + 0.1, 3),
                                        **{"observers.1.compute.chirality": "false", "observers.1.compute.phase": "false"}))
        r = 0.0005
        op = read_csv(os.path.join(run_dir, "order_parameters.csv"))
        lstar = crossing(op, "l", "far_distance", 2 * r)
        good = math.isfinite(lstar) and abs(lstar - lstar_ref) <= tolerance * lstar_ref
        ok &= good
        fit.append((1.0 / sigma, lstar))
        rows.append([sigma, "2.127", "%.4f" % lstar_ref, "%.4f" % lstar,
                     "%+.2f%%" % (100 * (lstar / lstar_ref - 1)), "%.1f s" % wall, "yes" if good else "NO"])
    # r -> 0: least squares of l* = a + b x, x = 1 / sigma.
    n = len(fit)
    mx, my = sum(x for x, _ in fit) / n, sum(y for _, y in fit) / n
    b = sum((x - mx) * (y - my) for x, y in fit) / sum((x - mx) ** 2 for x, _ in fit)
    a = my - b * mx
    limit_good = abs(a - 2.127) <= (0.02 if quick else 0.005) * 2.127
    ok &= limit_good
    rows.append(["r->0 (fit)", "2.127", "2.1268", "%.4f" % a, "%+.2f%%" % (100 * (a / 2.127 - 1)), "", "yes" if limit_good else "NO"])
    print_table("first self-contact in a rigid frictionless sphere (paper: l* = 2.127 as r -> 0); tolerance %.1f%% per "
                "sigma against the finite-r reference" % (100 * tolerance),
                ["sigma", "paper r->0", "reference(sigma)", "tendril", "vs reference", "wall", "within"], rows,
                os.path.join(out, "first_contact.csv"))
    return ok


CASES = {"first_contact": first_contact}


def main(argv):
    ap = argparse.ArgumentParser(prog="tendril repro", description=__doc__.split("\n")[0])
    ap.add_argument("case", nargs="?", help="what to reproduce (--list names them)")
    ap.add_argument("--size", choices=("quick", "full"), default="quick")
    ap.add_argument("--out", help="where the runs and tables go (default: a temporary folder, removed)")
    ap.add_argument("--list", action="store_true", help="name the cases and what they reproduce")
    args = ap.parse_args(argv)
    if args.list or not args.case:
        for name, fn in CASES.items():
            print("%-16s %s" % (name, fn.__doc__.strip().splitlines()[0]))
        return 0 if args.list else 2
    if args.case not in CASES:
        print("tendril repro: no case '%s' (known: %s)" % (args.case, ", ".join(CASES)), file=sys.stderr)
        return 2
    out = args.out or tempfile.mkdtemp(prefix="tendril_repro_")
    os.makedirs(out, exist_ok=True)
    try:
        runner = Runner(out)
        start = time.monotonic()
        ok = CASES[args.case](runner, args.size, out)
        print("%s: %s in %.1f s (size %s); tables in %s" % (args.case, "reproduced" if ok else "NOT reproduced",
                                                           time.monotonic() - start, args.size,
                                                           out if args.out else "(removed)"))
        return 0 if ok else 1
    except InputError as e:
        print("tendril repro: " + str(e), file=sys.stderr)
        return 2
    except RuntimeError as e:
        print("tendril repro: " + str(e), file=sys.stderr)
        return 1
    finally:
        if not args.out:
            shutil.rmtree(out, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
