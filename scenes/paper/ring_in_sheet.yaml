# The paper's ring filament in a closed elastic sheet (Fig. 1, Fig. 5; Methods): a naturally
# straight ring grows as l = exp(lambda t) inside a spherical Loop-subdivision sheet, with
# Hertz-Kelvin-Voigt contact and Coulomb friction (mu_s = mu, mu_d = 0.9 mu) between all
# surfaces, integrated by Newmark with adaptive steps as in the paper. Written in the paper's
# numbers; everything else follows from them.
#   tendril check scenes/paper/ring_in_sheet.yaml --set sigma=30 --set mu=0.5
#   tendril run   scenes/paper/ring_in_sheet.yaml --set seed=2 --out out/sheet_s2
# Cost: steps of 1e-3 s and more after the start, a GMRES solve per Newton iteration. With these
# defaults (level 4) growth to l = 3.2 took 1927 steps and 44 min on 2 shared cores, through the
# snap out of the plane at l = 2.03 and first self-contact at l = 2.7255 (scenes/paper/README.md);
# the paper's size (level 5, 4000 elements) about 8.5 s per step.
scene: {name: ring-in-sheet, description: "the paper's ring filament growing in a closed elastic sheet"}

parameters:
  sigma: 20            # R / r: radius of the sheet's middle surface over the filament radius
  gamma: 400           # (R / h)^2: sheet slenderness
  epsilon: 1.0e4       # E_f / E_s: stiffness contrast
  mu: 0                # static friction coefficient mu_s (mu_d = 0.9 mu_s)
  l_end: 3             # final l = L(t) / L(0)
  lambda: 1            # growth rate (1/s): l = exp(lambda t)
  seed: 1              # realization: seed of the random initial deflection
  resolution: 256      # elements of the filament
  level: 4             # icosphere level of the sheet: 20 4^level triangles (paper: 5, 20480);
                       # against level 5, U_b within 6e-4 and U_m 3.5 % off, at a quarter of
                       # its cost (bench/price_list/README.md)
  # The paper's materials: 2r = 1 mm, E_f = 1 GPa, rho_f = rho_s = 1 g/cm^3, nu_f = nu_s = 1/3.
  r: 0.0005            # m
  E_f: 1.0e9           # Pa
  rho: 1000            # kg/m^3
  nu: "1/3"
  R: "${sigma * r}"                       # m
  h: "${R / sqrt(gamma)}"                 # sheet thickness (m)
  E_s: "${E_f / epsilon}"                 # Pa
  # The Loop limit surface of an icosphere lies inside its control net by 0.0231 R 4^(2 - level)
  # (measured from the enclosed volume, levels 3 and 4): mesh it larger so the limit surface is R.
  R_mesh: "${R / (1 - 0.0231 * 4^(2 - level))}"
  # Contact sees the flat triangles through the limit points, which sag inside the limit
  # surface by up to a^2/(6R), a ~ 1.0515 R / 2^level the edge length.
  sag: "${(1.0515 * R / 2^level)^2 / (6 * R)}"
  R_f: "${R - h / 2 - r - sag - 0.05 * r}"   # initial ring radius (centre line)
  deflection: "${0.02 * r}"               # the tiny random deflection of the seed ring (m)
  # Love's lowest (m = 2) in-plane bending frequency of the ring, 6/sqrt(5) sqrt(EI/(rho A R_f^4)):
  # the damping frequency (the model is free, so it cannot be found from the tangent).
  omega2: "${6 / sqrt(5) * sqrt(E_f * r^2 / (4 * rho * R_f^4))}"

bodies:
  - name: filament
    element: reissner_beam
    material: {E: "${E_f}", nu: "${nu}", rho: "${rho}"}
    section: {r: "${r}"}
    reference: straight
    growth: {type: exponential, rate: "${lambda}"}
    mesh: {generator: ring, radius: "${R_f}", elements: "${resolution}", perturbation: "${deflection}", seed: "${seed}"}
  - name: sheet
    element: loop_shell
    mesh: {generator: icosphere, radius: "${R_mesh}", level: "${level}"}
    material: {E: "${E_s}", nu: "${nu}", density: "${rho}"}
    thickness: "${h}"

interactions:
  - type: hertz_coulomb
    bodies: [filament, sheet]
    material: {E: ["${E_f}", "${E_s}"], nu: ["${nu}"]}
    friction: {mu_s: "${mu}", mu_d: "${0.9 * mu}"}
    damping: {restitution: 0.5}            # Kelvin-Voigt
    # Beyond 0.5 min(r, h) a step may deepen a contact by 0.25 min(r, h) (the interaction's
    # default: 0.05). In the thin sheets of Fig. 5 (h = 0.15 mm at gamma = 1e4) the snap out of
    # the plane presses the ring into the soft sheet, and 0.05 h per step held a level-4 run to
    # steps of 1e-5 s: from the same checkpoint 0.25 went 8.2x as far in 15 minutes, refusing 59
    # steps against 300 (scenes/paper/README.md). Tunnelling is still refused by the swept test.
    admissibility: {max_deepening: 0.25}

integrator:
  type: newmark
  t_end: "${ln(l_end) / lambda}"
  dt: 1.0e-5           # the first step (the seed deflection's start transient); adaptive from there
  # up to dt_max = 100 dt
  # Growth is slow (inertia does not matter), so every mode a step does not resolve -- the
  # beam's rotary and axial modes, the seed deflection's out-of-plane oscillation, the ring's
  # bending modes once the steps pass 1/omega2 -- is annihilated within a step (generalized-
  # alpha with rho_infinity 0: still second order on the resolved motion). With 0.9 the
  # start's rotary ringing holds the step near 1e-4 s before contact (scenes/paper/README.md).
  rho_infinity: 0
  # Each iteration assembles the tangent and solves it by GMRES preconditioned with a kept
  # factorization, refactorized only when GMRES does not converge: 0.04 factorizations per step
  # on a level-4 sheet against 3.1 with full Newton, 5.3x less wall time to l = 1.1, the same
  # trajectory (scenes/paper/README.md "Factorizations").
  newton: krylov
  # A rotation error counts as the displacement it gives at the node's radius of gyration (about
  # 0.58 r for the filament), not in rad: in rad the rotary ringing held the step at 1e-6 s.
  rotation_error: gyration
  damping: {ratio: 0.05, frequency: "${omega2}"}   # small subcritical viscous damping

observers:
  - {type: energy}
  - {type: quantities}
  - {type: vtk, every: 50}
  - {type: order_parameters, sheet: sheet, material: {E: "${E_f}", nu: "${nu}"}, chirality: {every: 50},
     compute: {contact_fraction: true}}
  - {type: summary}

output: out/paper/ring_in_sheet
