"""Fig. 5 (upper half) at reduced resolution: spiral and folded phases over epsilon and gamma, sigma = 30, mu = 0.

The paper: in the low-friction regime the spiral and folded phases are separated by a smooth
phase boundary, well approximated by quadratic curves in log(epsilon)-log(gamma) space; a thin
enough sheet lets a filament fold without being much stiffer than it (the boundary's epsilon
falls as gamma grows); mixed states occur close to the boundary. Ours: one `tendril sweep` of
scenes/paper/ring_in_sheet.yaml over an epsilon x gamma grid (the sheet's level chosen per gamma
row), each run classified by the order-parameters observer at its end (l = 4, as the paper's
snapshots at sigma = 30); the
boundary in each gamma row lies between the stiffest-sheet run that folded and the softest that
coiled, and a quadratic (or, with two rows, a line) in log-log space is fitted through the
brackets' middles. Checked: the stiff thick corner coils, the soft thin corner folds, no run
coils at a weaker confinement (larger epsilon and gamma) than one that folded, and the boundary's
epsilon does not rise with gamma. The picture is phase_diagram.png beside the table.
"""
import math
import os
import textwrap

from .common import number, print_table

SCENE = "paper/ring_in_sheet.yaml"
SIZES = {
    # 2 x 2 in the rows a level-3 sheet resolves; 4 runs of 10-20 minutes.
    "quick": {"epsilon": [10, 10000], "levels": {100: 3, 1000: 3}},
    # 4 x 3; 12 runs. The sheet's level per gamma row: at gamma = 1e4 a level-3 sheet's bending
    # length is below the triangles' edge and the thin sheet crumples into itself (repro/README.md),
    # so that row runs on level 4 (four times the triangles, about 1-2 h per run).
    "full": {"epsilon": [10, 100, 1000, 10000], "levels": {100: 3, 1000: 3, 10000: 4}},
}
# wall_time: a run that stalls (the level-3 gamma = 1e4 row did, at dt ~ 1e-8) stops after two
# hours with its checkpoint and is reported as not finished instead of holding the sweep; a rerun
# continues it (the longest finished level-3 run took 34 minutes at load 4-6).
SETTINGS = {"sigma": 30, "mu": 0, "resolution": 64, "l_end": 4, "integrator.wall_time": 7200}
COLOURS = {"spiral": "tab:blue", "classical": "tab:green", "folded": "tab:red", "warped": "tab:orange",
           "mixed": "black", "ring": "tab:gray"}


def phases(results, axes=("epsilon", "gamma")):
    """{(x, y): row} over the two swept parameters `axes`, with row["phase"] the run's phase at its
    end (its status and reason when it did not finish: 'failed: ...', 'interrupted')."""
    out = {}
    for r in results:
        key = (number(r.get(axes[0])), number(r.get(axes[1])))
        phase = r.get("order_parameters.last.phase", "")
        finished = r.get("status") == "finished"
        if not finished:  # failed, or interrupted (a rerun continues it)
            reason = r.get("reason", "")
            l = number(r.get("order_parameters.last.l"))
            phase = (r.get("status", "?") + (" at l = %.2f" % l if math.isfinite(l) else "") +
                     (": " + (reason if len(reason) <= 60 else reason[:57] + "...") if reason else ""))
        out[key] = dict(r, phase=phase, finished=finished)
    return out


def boundary_brackets(grid):
    """Per gamma: (gamma, epsilon of the softest-sheet spiral, epsilon of the stiffest-sheet fold)
    when every spiral of that row lies below every fold in epsilon; rows without both phases, or
    out of order, are left out."""
    out = []
    for g in sorted({g for _, g in grid}):
        row = sorted((e, v["phase"]) for (e, gg), v in grid.items() if gg == g)
        spirals = [e for e, p in row if p == "spiral"]
        folds = [e for e, p in row if p == "folded"]
        if spirals and folds and max(spirals) < min(folds):
            out.append((g, max(spirals), min(folds)))
    return out


def weaker_spirals(grid):
    """Runs that coiled although a run at a stiffer or equal sheet on both axes (epsilon' <= epsilon,
    gamma' <= gamma) folded: the folded region should lie toward weak confinements."""
    folds = [k for k, v in grid.items() if v["phase"] == "folded"]
    return sorted(k for k, v in grid.items() if v["phase"] == "spiral"
                  and any(e <= k[0] and g <= k[1] and (e, g) != k for e, g in folds))


def fit_boundary(brackets):
    """log10 epsilon_c as a polynomial in log10 gamma through the brackets' geometric middles:
    quadratic from three rows on, a line through two; None below two."""
    if len(brackets) < 2:
        return None
    xs = [math.log10(g) for g, _, _ in brackets]
    ys = [0.5 * (math.log10(lo) + math.log10(hi)) for _, lo, hi in brackets]
    degree = 2 if len(xs) >= 3 else 1
    return polyfit(xs, ys, degree)


def polyfit(xs, ys, degree):
    """Least-squares polynomial coefficients c0 + c1 x + ... (normal equations; a handful of points)."""
    n = degree + 1
    A = [[sum(x ** (i + j) for x in xs) for j in range(n)] for i in range(n)]
    b = [sum(y * x ** i for x, y in zip(xs, ys)) for i in range(n)]
    for i in range(n):  # Gauss-Jordan with partial pivoting
        p = max(range(i, n), key=lambda k: abs(A[k][i]))
        A[i], A[p], b[i], b[p] = A[p], A[i], b[p], b[i]
        for k in range(n):
            if k != i and A[i][i] != 0:
                f = A[k][i] / A[i][i]
                A[k] = [a - f * c for a, c in zip(A[k], A[i])]
                b[k] -= f * b[i]
    return [b[i] / A[i][i] for i in range(n)]


def draw(grid, brackets, coeffs, path, title, ylabel="gamma = (R / h)^2", ylog=True, columns=()):
    """The phase picture (log epsilon across, gamma up, logarithmic unless ylog is False), with
    each row's boundary bracket (y, x_lo, x_hi), each column's (x, y_lo, y_hi) and the fitted
    boundary; skipped without matplotlib."""
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return False
    fig, ax = plt.subplots(figsize=(7, 4.2))
    seen = set()
    for (e, g), v in sorted(grid.items()):
        phase = v["phase"] if v["phase"] in COLOURS else "not finished"
        ax.scatter([e], [g], s=90, marker="x" if phase == "not finished" else "o", color=COLOURS.get(phase, "tab:purple"),
                   label=None if phase in seen else phase, zorder=3)
        seen.add(phase)
    for g, lo, hi in brackets:
        ax.plot([lo, hi], [g, g], color="0.6", lw=1, zorder=1)
    for e, lo, hi in columns:
        ax.plot([e, e], [lo, hi], color="0.6", lw=1, zorder=1)
    if coeffs:
        lg = [math.log10(g) for g, _, _ in brackets]
        xs = [min(lg) + (max(lg) - min(lg)) * i / 50 for i in range(51)]
        ax.plot([10 ** sum(c * x ** k for k, c in enumerate(coeffs)) for x in xs], [10 ** x for x in xs], "k--",
                label="phase boundary (fit)")
    ax.set_xscale("log")
    if ylog:
        ax.set_yscale("log")
    ax.set_xlabel("epsilon = E_f / E_s")
    ax.set_ylabel(ylabel)
    ax.set_title(textwrap.fill(title, 70), fontsize=9)  # the long titles ran off the figure
    ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.02, 1))
    fig.tight_layout()
    tmp = path + ".tmp%d.png" % os.getpid()
    fig.savefig(tmp, dpi=120)
    plt.close(fig)
    os.replace(tmp, path)
    return True


def analyse(results, out, title, wall):
    """Classifies the sweep's runs, finds and fits the boundary, prints and writes the table and
    the picture; returns whether the paper's picture is reproduced."""
    grid = phases(results)
    eps = sorted({e for e, _ in grid})
    gam = sorted({g for _, g in grid})
    rows, ok = [], True
    for (e, g), v in sorted(grid.items(), key=lambda kv: (kv[0][1], kv[0][0])):
        paper = ""
        if (e, g) == (eps[0], gam[0]):
            paper = "spiral (stiff thick sheet)"
        elif (e, g) == (eps[-1], gam[-1]):
            paper = "folded (soft thin sheet)"
        good = (not paper or v["phase"] == paper.split()[0]) and v["finished"]
        ok &= good
        rows.append(["epsilon = %g, gamma = %g" % (e, g), paper, v["phase"],
                     "%.3f" % number(v.get("order_parameters.last.winding_number")),
                     v.get("order_parameters.last.strands", ""),
                     "%.3f" % number(v.get("order_parameters.last.turning_disorder")),
                     "%.3f" % number(v.get("order_parameters.last.chirality")),
                     "%.0f" % number(v.get("wall_time.total")), "yes" if good else "NO"])
    out_of_place = weaker_spirals(grid)
    ok &= not out_of_place
    rows.append(["no spiral at a weaker confinement than a fold", "smooth boundary",
                 "none" if not out_of_place else ", ".join("(%g, %g)" % k for k in out_of_place),
                 "", "", "", "", "", "yes" if not out_of_place else "NO"])
    brackets = boundary_brackets(grid)
    for g, lo, hi in brackets:
        rows.append(["boundary at gamma = %g" % g, "", "epsilon in (%g, %g)" % (lo, hi), "", "", "", "", "", ""])
    falling = all(b[2] <= a[2] and b[1] <= a[1] for a, b in zip(brackets, brackets[1:]))
    ok &= falling
    if len(brackets) >= 2:
        rows.append(["the boundary's epsilon against gamma", "falls (thin sheets fold soon)",
                     "falls" if falling else "rises", "", "", "", "", "", "yes" if falling else "NO"])
    coeffs = fit_boundary(brackets)
    if coeffs:
        rows.append(["fit: log10 epsilon_c = " + " ".join("%+.3f x^%d" % (c, k) for k, c in enumerate(coeffs)),
                     "quadratic in log-log", "x = log10 gamma", "", "", "", "", "", ""])
    picture = os.path.join(out, "phase_diagram.png")
    drawn = draw(grid, brackets, coeffs, picture, title)
    print_table(title + " (sweep %.0f s%s)" % (wall, "; picture " + picture if drawn else ""),
                ["what", "paper", "tendril", "winding", "strands", "D", "1 - S", "wall s", "within"], rows,
                os.path.join(out, "phase_diagram.csv"))
    return ok


def sweep_points(size):
    """The sweep's runs, one point each (epsilon, gamma, the row's sheet level), the finest rows first
    so that the longest runs start first. Newton as the price list has it per level
    (bench/price_list/README.md): past contact `reuse` went 1.6x as fast as the template's `krylov`
    on a level-3 sheet, and `krylov` 1.4x as far as `reuse` on level 4."""
    grid = SIZES[size]
    rows = sorted(grid["levels"].items(), key=lambda gl: (-gl[1], gl[0]))
    return [dict({"epsilon": e, "gamma": g, "level": level}, **({"integrator.newton": "reuse"} if level <= 3 else {}))
            for g, level in rows for e in grid["epsilon"]]


def levels_text(levels):
    """'level 3 sheet' or 'level 3 sheet (level 4 at gamma = 10000)'."""
    common = max(set(levels.values()), key=lambda v: (list(levels.values()).count(v), -v))
    other = ", ".join("level %d at gamma = %g" % (lv, g) for g, lv in sorted(levels.items()) if lv != common)
    return "level %d sheet" % common + (" (%s)" % other if other else "")


def phase_diagram(runner, size, out):
    spec = {"scene": SCENE, "list": sweep_points(size), "seeds": [1], "set": dict(SETTINGS), "threads_per_run": 1}
    results, wall = runner.sweep("phase_diagram", spec)
    title = ("Fig. 5 (upper half): phases at sigma = %g, mu = %g, l = %g; %s, %d elements"
             % (SETTINGS["sigma"], SETTINGS["mu"], SETTINGS["l_end"], levels_text(SIZES[size]["levels"]),
                SETTINGS["resolution"]))
    return analyse(results, out, title, wall)


phase_diagram.__doc__ = __doc__
