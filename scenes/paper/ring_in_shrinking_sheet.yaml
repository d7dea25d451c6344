# The converse problem (paper, Discussion) in the elastic sheet: a naturally straight ring of
# fixed length inside a closed sheet whose stress-free reference shrinks, instead of a ring
# growing in a fixed sheet. The sheet's reference scale s(t) makes the room it leaves the ring
# shrink as R_f(t) = R_f(0) exp(-lambda t), so l := L / (2 pi R_f(t)) = exp(lambda t) as in
# scenes/paper/ring_in_sheet.yaml, whose numbers, materials, contact and integrator it shares;
# sigma and gamma are those at the start and fall as the sheet shrinks (the paper: "sigma (and
# possibly gamma) decrease over time and the phase diagram must be interpreted accordingly").
#   tendril run scenes/paper/ring_in_shrinking_sheet.yaml --set l_end=4 --out out/shrink
# tendril repro converse_sheet compares it with growth (repro/README.md).
scene: {name: ring-in-shrinking-sheet, description: "a fixed-length ring in a shrinking elastic sheet, past first self-contact"}

parameters:
  sigma: 20            # R / r: radius of the sheet's middle surface over the filament radius
  gamma: 400           # (R / h)^2: sheet slenderness
  epsilon: 1.0e4       # E_f / E_s: stiffness contrast
  mu: 0                # static friction coefficient mu_s (mu_d = 0.9 mu_s)
  l_end: 3             # final l = R_f(0) / R_f(t)
  lambda: 1            # shrinking rate (1/s): R_f(t) = R_f(0) exp(-lambda t)
  seed: 1              # realization: seed of the random initial deflection
  resolution: 128      # elements of the filament (fixed length)
  level: 3             # icosphere level of the sheet: 20 4^level triangles (paper: 5, 20480)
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
  # The sheet's reference shrinks by s(t) so that the room it leaves the ring, s (R - sag) - h/2
  # - 1.05 r (its limit surface's inner side, the sag and clearance as above, both scaling with
  # s), is R_f exp(-lambda t): l = exp(lambda t) as in growth. The thickness stays, so gamma
  # falls with sigma: sigma(t) = s sigma, gamma(t) = s^2 gamma.
  shrink_amplitude: "${R_f / (R - sag)}"
  shrink_offset: "${(h / 2 + 1.05 * r) / (R - sag)}"
  # Love's lowest (m = 2) in-plane bending frequency of the ring, 6/sqrt(5) sqrt(EI/(rho A R_f^4)):
  # the damping frequency (the model is free, so it cannot be found from the tangent).
  omega2: "${6 / sqrt(5) * sqrt(E_f * r^2 / (4 * rho * R_f^4))}"

bodies:
  - name: filament
    element: reissner_beam
    material: {E: "${E_f}", nu: "${nu}", rho: "${rho}"}
    section: {r: "${r}"}
    reference: straight
    mesh: {generator: ring, radius: "${R_f}", elements: "${resolution}", perturbation: "${deflection}", seed: "${seed}"}
  - name: sheet
    element: loop_shell
    mesh: {generator: icosphere, radius: "${R_mesh}", level: "${level}"}
    material: {E: "${E_s}", nu: "${nu}", density: "${rho}"}
    thickness: "${h}"
    reference_scale: {type: exponential, amplitude: "${shrink_amplitude}", rate: "${-lambda}", offset: "${shrink_offset}"}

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

output: out/paper/ring_in_shrinking_sheet
