# The paper's rigid sphere past first self-contact (ring_in_rigid_sphere_contact.yaml) with the
# ring grown by injection, as in the experiments: the whole growth l = exp(lambda t) enters at
# node 0, into both arms, and elements of the seed's size are inserted as it grows
# (docs/reissner-beam.md, "Growth by injection"). The site is held as the experiments' pipe
# holds the wire: in place, its tangent along the wall. Compare with uniform growth at the
# same lambda (`tendril repro injection_vs_uniform --size full` runs both):
#   tendril run scenes/paper/ring_in_rigid_sphere_contact.yaml --set lambda=10 ...
#   tendril run scenes/paper/ring_injection_in_rigid_sphere_contact.yaml --set l_end=3 --out out/sphere_injection
scene: {name: ring-injection-in-rigid-sphere-contact, description: "the paper's ring filament fed by injection into a rigid sphere, past first self-contact"}

parameters:
  sigma: 20            # R / r: cavity radius over filament radius
  mu: 0                # static friction coefficient mu_s of wall and self contact (mu_d = 0.9 mu)
  l_end: 3             # final length over initial length, l = L(t) / L(0)
  lambda: 10           # growth rate (1/s): l = exp(lambda t); 1.4e-3 of the ring's m = 2 frequency (7e3 rad/s)
  seed: 1              # realization: seed of the random initial deflection
  resolution: 64       # elements of the seed ring; inserted elements have their length
  zeta: 0.05           # damping ratio of the ring's lowest (m = 2) mode: small, subcritical
  # The paper's materials: 2r = 1 mm, E_f = 1 GPa, rho_f = 1 g/cm^3, nu_f = 1/3.
  r: 0.0005            # m
  E_f: 1.0e9           # Pa
  rho_f: 1000          # kg/m^3
  nu_f: "1/3"
  R: "${sigma * r}"                 # cavity radius (m)
  R_f: "${R - r}"                   # the seed ring's centreline touches the wall
  deflection: "${0.02 * r}"         # the tiny random out-of-plane deflection of the seed ring (m)
  # Love's lowest (m = 2) bending frequency of the free ring, 6/sqrt(5) sqrt(EI/(rho A R_f^4)):
  # the damping frequency, the uniform scene's, so that both are damped alike.
  omega2: "${6 / sqrt(5) * sqrt(E_f * r^2 / (4 * rho_f * R_f^4))}"

bodies:
  - name: filament
    element: reissner_beam
    material: {E: "${E_f}", nu: "${nu_f}", rho: "${rho_f}"}
    section: {r: "${r}"}
    reference: straight               # the paper's filament: U_b R_f / EI = pi at l = 1 (eq. 1)
    growth: {type: exponential, rate: "${lambda}"}
    injection: {node: 0}
    # The deflection is the initial displacement that breaks the symmetry: with a straight
    # reference it is no stress-free imperfection, and a much larger zeta damps it out before
    # the ring buckles (at l ~ 1.003), leaving a planar ring that never buckles.
    mesh: {generator: ring, radius: "${R_f}", elements: "${resolution}", perturbation: "${deflection}", seed: "${seed}"}
    # The site is held as the pipe holds the wire (which also takes the rigid motions); every
    # other material point slides freely along the wall and along the filament.
    boundary:
      - {nodes: [0], fix: [ux, uy, uz, rx, ry, rz]}

interactions:
  - {type: rigid_cavity, radius: "${R}", friction: {mu_s: "${mu}", mu_d: "${0.9 * mu}"}}
  - type: hertz_coulomb             # the filament's self-contact
    bodies: [filament]
    pairs: [filament-filament]
    friction: {mu_s: "${mu}", mu_d: "${0.9 * mu}"}
    # Steps that drive a pair deeper than 0.5 r, or through each other, are refused and retried
    # shorter (the default). It was off while a contact pressed deeper by its own equilibrium
    # deadlocked the run (5 of 8 frictional runs failed); with admissibility.max_deepening
    # (contacts deepen beyond 0.5 r at most 0.05 r per step) 11 frictional runs to l = 3 (mu 0.3,
    # 0.6, 1; seeds 1-3 at 64 elements, seed 1 at 128) finished with no step refused.

integrator:
  type: newmark
  t_end: "${ln(l_end) / lambda}"
  dt: 1.0e-4
  # Local error / model size, with a rotation counted as the displacement it gives at the
  # section's radius of gyration. With friction the path (stick or slip at each contact) is
  # what the error must follow: at mu = 1 the earlier 3e-4 with rotations in rad was 21 % off
  # the converged U_b at l = 2.45 in 58,692 steps; this is 1.1 % off in 12,684
  # (bench/price_list/README.md, friction_price_list.py). In rad, the beam's rotary ringing
  # held the steps near 1e-5 s throughout.
  error_tolerance: 1.0e-4
  rotation_error: gyration
  rho_infinity: 0.5                 # generalized-alpha: damps the unresolved axial and contact modes
  newton: reuse                     # keep the factorization across iterations and steps
  damping: {ratio: "${zeta}", frequency: "${omega2}"}   # small subcritical viscous damping

observers:
  - {type: energy}                  # energy.csv: bending, torsion, axial, shear, wall, contact, kinetic
  # order_parameters.csv every 10th step: l, D, winding, self-contacts, far_distance and
  # U_b R_f / EI. The chirality 1 - S (and the phase, which needs it) is off: it costs seconds
  # per observation. Turn it on with --set observers.1.compute.chirality=true --set
  # observers.1.compute.phase=true --set observers.1.chirality.every=50.
  - {type: order_parameters, every: 10, material: {E: "${E_f}", nu: "${nu_f}"},
     compute: {chirality: false, phase: false}}
  - {type: quantities}              # contacts, stick / slip, dissipated energies
  - {type: summary}                 # summary.json

output: out/paper/ring_injection_in_rigid_sphere_contact
