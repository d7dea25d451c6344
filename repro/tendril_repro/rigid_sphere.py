"""The rigid sphere past first self-contact: Fig. 3a (U_b and theta against l) and Fig. 4a (D against mu)."""
import json
import math
import os

from .common import grown_to, interpolate, number, print_table

# ------------------------------------------------ the rigid sphere past first self-contact
# Both cases run scenes/paper/ring_in_rigid_sphere_contact.yaml (Newmark, self-contact, wall and
# self friction mu, a naturally straight filament).

CONTACT_SCENE = "paper/ring_in_rigid_sphere_contact.yaml"


def bending_energy(runner, size, out):
    """Fig. 3a: U_b against l past first contact in a rigid frictionless sphere, with eq. 1 and eq. 2.

    The paper: U_b follows eq. 1 (the e-cone rim, an elastica on the sphere) up to the first
    self-contact l*, then eq. 2 (the spiral: a coil of inclination theta and four semicircles at
    the poles), "in excellent agreement" with its simulations, weakly oscillating. Ours: the
    order_parameters observer's `bending` (U_b R_f/(E_f I_f), the beam's bending energy part as in
    energy.csv) at a few l, against `tendril reference` at sigma = 20 (eq. 1 before l*, eq. 2 after).
    The coil inclination theta (the inset): eq. 2's relation l = (R_f/r) sin theta + pi/2 - theta
    against the observer's `coil_inclination`, the angular half-width of the band the coil's turns
    cover (docs/order-parameters.md); within [-0.25, 2] r/R_f of eq. 2's (repro/README.md says
    why). The picture (OUT/bending_energy.png) draws both.
    """
    quick = size == "quick"
    sigma = 20
    settings = {"resolution": 64, "l_end": 4} if quick else {"resolution": 128, "l_end": 4}
    points = [1.5, 2.0, 2.5, 3.0, 3.5, 3.85]
    theta_points = [2.5, 3.0, 3.5, 3.85]
    tol_eq1, tol_eq2 = 0.03, (0.08 if quick else 0.06)  # relative
    # 41 reference points (each eq. 1 point is a shooting solve: 200 took a minute); the checked l
    # are the reference's own points nearest to `points`, ours interpolated between observations.
    ref = runner.reference("--sigma", str(sigma), "--l", "1:%g" % settings["l_end"], "--points", "41")
    grid = [number(r["l"]) for r in ref]
    points = [min(grid, key=lambda g: abs(g - l)) for l in points]
    run_dir, wall = runner.run("bending_energy_sigma%d" % sigma, CONTACT_SCENE, dict(settings, sigma=sigma, mu=0))
    op, complete = grown_to(run_dir, settings["l_end"])
    lstar = number(ref[0]["l_star"])
    rows, ok = [], complete
    for l in points:
        eq = "eq1" if l < lstar else "eq2"
        paper, ours = number(ref[grid.index(l)][eq]), interpolate(op, "l", "bending", l)
        tol = tol_eq1 if eq == "eq1" else tol_eq2
        good = math.isfinite(ours) and abs(ours - paper) <= tol * paper
        ok &= good
        rows.append(["%.4f" % l, "eq. 1" if eq == "eq1" else "eq. 2", "%.3f" % paper, "%.3f" % ours,
                     "%+.1f%%" % (100 * (ours / paper - 1)), "%.0f%%" % (100 * tol), "yes" if good else "NO"])
    print_table("Fig. 3a: U_b R_f/EI of the ring in a rigid frictionless sphere, sigma = %d, %d elements, "
                "mu = 0 (paper: eq. 1 before l* = %.4f, eq. 2 after; run %.1f s%s)"
                % (sigma, settings["resolution"], lstar, wall, "" if complete else ", DID NOT REACH l_end"),
                ["l", "reference", "paper", "tendril", "vs paper", "tolerance", "within"], rows,
                os.path.join(out, "bending_energy.csv"))
    # The inset: theta in units of the tube's angular radius rho = r / R_f (one turn more in the
    # band moves its edge by rho). Eq. 2 counts theta R_f / r turns continuously and assumes the
    # densest coil, so ours is not below it (less the 0.25 rho the two resolutions differ by);
    # ours is wider by the packing's gaps, the shorter S-curves and rearrangements of one turn:
    # at most 2 rho (measured: 0.7 to 1.7 rho at 64 and 128 elements, repro/README.md).
    with open(os.path.join(run_dir, "order_parameters.json")) as f:
        used = json.load(f)  # the observer's r and R_f = L(0) / 2 pi (R - r in the rigid sphere)
    rho = number(used.get("radius")) / number(used.get("R_f"))
    low, high = -0.25, 2.0
    theta_rows = []
    for l in [min(grid, key=lambda g: abs(g - x)) for x in theta_points]:
        paper, ours = number(ref[grid.index(l)]["theta"]), interpolate(op, "l", "coil_inclination", l)
        diff = (ours - paper) / rho
        good = math.isfinite(diff) and low <= diff <= high
        ok &= good
        theta_rows.append(["%.4f" % l, "%.4f" % paper, "%.4f" % ours, "%+.2f" % diff, "%.3f" % interpolate(op, "l", "coil_fraction", l),
                           "%g..%g" % (low, high), "yes" if good else "NO"])
    print_table("Fig. 3a inset: coil inclination theta (rad) of the spiral, eq. 2's l = (R_f/r) sin theta + pi/2 - theta "
                "against the band half-width of our coil (r/R_f = %.4f)" % rho,
                ["l", "eq. 2", "tendril", "(tendril - eq. 2) R_f/r", "coil share", "tolerance", "within"], theta_rows,
                os.path.join(out, "bending_energy_theta.csv"))
    plot_bending_energy(ref, op, lstar, sigma, os.path.join(out, "bending_energy.png"), rho, low, high)
    return ok


def plot_bending_energy(ref, op, lstar, sigma, path, rho, low, high):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (ax, axt) = plt.subplots(1, 2, figsize=(10, 4.2))
    col = lambda rows, k: [number(r.get(k)) for r in rows]
    ax.plot(col(ref, "l"), col(ref, "eq1"), "k-", label="eq. 1 (e-cone rim)")
    ax.plot(col(ref, "l"), col(ref, "eq2"), "k--", label="eq. 2 (spiral)")
    ax.plot(col(op, "l"), col(op, "bending"), "C0.", ms=3, label="tendril, mu = 0")
    ax.axvline(lstar, color="0.6", lw=0.8)
    ax.set(xscale="log", yscale="log", xlabel="l", ylabel="U_b R_f / (E_f I_f)", title="sigma = %d" % sigma)
    ax.legend()
    eq2 = [r for r in ref if math.isfinite(number(r.get("theta")))]
    axt.plot(col(eq2, "l"), col(eq2, "theta"), "k-", label="eq. 2: l = (R_f/r) sin theta + pi/2 - theta")
    axt.fill_between(col(eq2, "l"), [t + low * rho for t in col(eq2, "theta")], [t + high * rho for t in col(eq2, "theta")],
                     color="0.85", label="checked: eq. 2 %+g .. %+g r/R_f" % (low, high))
    after = [r for r in op if number(r.get("l")) > lstar]
    axt.plot(col(after, "l"), col(after, "coil_inclination"), "C0.", ms=3, label="tendril: band half-width of the coil")
    axt.axvline(lstar, color="0.6", lw=0.8)
    # Just past l* the saddle is no coil yet (its lobes read up to 0.7 rad): the axis stops at 0.3.
    axt.set(xlabel="l", ylabel="coil inclination theta (rad)", title="inset of Fig. 3a", ylim=(0, 0.3),
            xlim=(lstar - 0.1, max(col(ref, "l"))))
    axt.legend(loc="upper left", fontsize=8)
    fig.tight_layout()
    tmp = path + ".tmp%d.png" % os.getpid()
    fig.savefig(tmp, dpi=120)
    os.replace(tmp, path)
    plt.close(fig)


# Fig. 4a's sizes. With friction D follows the path each realization takes (stick or slip,
# contact by contact), and at 64 elements it spreads widely between seeds (0.25-0.91 at mu = 1,
# l = 2.5): the statistics need seeds. The paper has 6-10 realizations at l = 10; the full size
# is at its l, on 128 elements (each turn of the coil about 12 elements at l = 10; the 16 runs
# took 37 min with two workers, repro/README.md).
DISORDER_SIZES = {
    "quick": {"mu": [0.0, 1.0], "seeds": [1, 2, 3, 4], "resolution": 64, "l_end": 2.5},
    "full": {"mu": [0.0, 0.3, 0.6, 1.0], "seeds": [1, 2, 3, 4], "resolution": 128, "l_end": 10},
}


def disorder_friction(runner, size, out):
    """Fig. 4a: turning disorder D against friction mu in a rigid sphere, several realizations.

    The paper (Fig. 4a, at l = 10, 6-10 realizations): D ~ 0 in the spiral phase at low mu, clearly
    positive in the classical phase, the transition near mu ~ 0.5. Ours: D of the last state of
    runs at sigma = 20 with wall and self friction mu_s = mu, mu_d = 0.9 mu, one per seed, mean and
    standard error per mu, from one sweep (DISORDER_SIZES: the full size at the paper's l = 10).
    Reproduced when the lowest mu is ordered (mean D below the classifier's 0.2) and the highest is
    clearly more disordered: mean D(high) - mean D(low) > 0.2 and > 2 combined standard errors.
    """
    grid = DISORDER_SIZES[size]
    settings = {"sigma": 20, "resolution": grid["resolution"], "l_end": grid["l_end"]}
    # Only the last state is used: observe every 50th step (the files are rewritten as they
    # grow, which took a quarter of a frictional run's 50,000 steps).
    settings.update({"observers.%d.every" % i: 50 for i in range(3)})
    spec = {"scene": CONTACT_SCENE, "grid": {"mu": grid["mu"]}, "seeds": grid["seeds"], "set": settings,
            "threads_per_run": 1}
    results, wall = runner.sweep("disorder_friction_%s" % size, spec)
    rows, stats = [], {}
    for mu in grid["mu"]:
        runs = sorted((r for r in results if number(r.get("mu")) == mu), key=lambda r: number(r.get("seed")))
        values = [number(r.get("order_parameters.last.turning_disorder")) for r in runs]
        # Finished, and grown to l_end: the length may fall short of the growth by the axial
        # compression (2 % in a ring stuck to the wall by friction).
        reached = len(runs) == len(grid["seeds"]) and all(
            r.get("status") == "finished" and number(r.get("order_parameters.last.l")) >= 0.9 * grid["l_end"]
            for r in runs)
        n = len(values)
        mean = sum(values) / n if n else math.nan
        se = math.sqrt(sum((v - mean) ** 2 for v in values) / (n - 1) / n) if n > 1 else math.nan
        stats[mu] = (mean, se, reached)
        walls = sum(number(r.get("wall_time.total")) for r in runs)
        rows.append(["%g" % mu, "spiral (D ~ 0)" if mu < 0.5 else "classical (D > 0)", "%.3f" % mean, "%.3f" % se,
                     " ".join("%.3f" % v for v in values), "%.0f s" % walls, "yes" if reached else "NO"])
    (lo, lo_se, lo_ok), (hi, hi_se, hi_ok) = stats[grid["mu"][0]], stats[grid["mu"][-1]]
    gap = hi - lo
    ok = lo_ok and hi_ok and lo < 0.2 and gap > 0.2 and gap > 2 * math.hypot(lo_se, hi_se)
    print_table("Fig. 4a: turning disorder D against mu, rigid sphere (epsilon -> 0), sigma = 20, %d elements, "
                "l = %g (paper: l = 10), %d seeds (paper: spiral at low mu, classical above mu ~ 0.5); "
                "D(mu = %g) - D(mu = %g) = %.3f, 2 SE = %.3f: %s (sweep %.0f s)"
                % (grid["resolution"], grid["l_end"], len(grid["seeds"]), grid["mu"][-1], grid["mu"][0], gap,
                   2 * math.hypot(lo_se, hi_se), "ordered below, disordered above" if ok else "NOT separated", wall),
                ["mu", "paper", "mean D", "SE", "runs", "wall", "reached l"], rows,
                os.path.join(out, "disorder_friction.csv"))
    return ok
