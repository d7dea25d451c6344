# The paper's rigid sphere (epsilon -> 0) past first self-contact: a naturally straight ring
# grows as l = exp(lambda t) inside a rigid spherical cavity of radius R = sigma r, buckles into
# the m = 2 saddle, touches itself at l* and goes on to the spiral (mu small) or the classical
# morphology (mu large; Fig. 3a, Fig. 4a). Hertz contact with the wall and between the
# filament's own parts, Coulomb friction mu_s = mu, mu_d = 0.9 mu on both. Newmark with
# adaptive steps and small subcritical viscous damping, as in the paper's Methods.
#   tendril run scenes/paper/ring_in_rigid_sphere_contact.yaml --set l_end=5 --set mu=0.8 --set seed=2
# Why these integrator settings (scenes/paper/README.md has the measurements): generalized-alpha
# with rho_infinity 0.5 and a kept factorization take a 64-element ring to l = 3 in seconds; the
# default rho_infinity 0.9 with full Newton took 100 s for the same run. Rotations enter the
# error at the radius of gyration, which with friction takes a fifth of the steps rotations in
# rad took, on the converged path (below).
scene: {name: ring-in-rigid-sphere-contact, description: "the paper's ring filament in a rigid sphere, past first self-contact"}

parameters:
  sigma: 20            # R / r: cavity radius over filament radius
  mu: 0                # static friction coefficient mu_s of wall and self contact (mu_d = 0.9 mu)
  mu_wall: "${mu}"     # the wall's own mu_s (the paper: the same for every contact type); 0 keeps
                       # the ring from being pinned in its plane (repro/README.md, disorder_friction)
  l_end: 3             # final length over initial length, l = L(t) / L(0)
  lambda: 1            # growth rate (1/s): l = exp(lambda t); slow against the ring's modes (~7e3 rad/s)
  seed: 1              # realization: seed of the random initial deflection
  resolution: 128      # elements of the filament (their length grows with l); bench/price_list:
                       # l* within 7.6e-4 and U_b within 4.5e-4 at 128, 3.7e-3 at 64, for 2.1x the time
  zeta: 0.05           # damping ratio of the ring's lowest (m = 2) mode: small, subcritical
  # The paper's materials: 2r = 1 mm, E_f = 1 GPa, rho_f = 1 g/cm^3, nu_f = 1/3.
  r: 0.0005            # m
  E_f: 1.0e9           # Pa
  rho_f: 1000          # kg/m^3
  nu_f: "1/3"
  R: "${sigma * r}"                 # cavity radius (m)
  R_f: "${R - r}"                   # the seed ring's centreline touches the wall
  deflection: "${0.02 * r}"         # the tiny random out-of-plane deflection of the seed ring (m)
  # Love's lowest (m = 2) bending frequency of the ring, 6/sqrt(5) sqrt(EI/(rho A R_f^4)): the
  # damping frequency (no supports, so it cannot come from the tangent).
  omega2: "${6 / sqrt(5) * sqrt(E_f * r^2 / (4 * rho_f * R_f^4))}"

bodies:
  - name: filament
    element: reissner_beam
    material: {E: "${E_f}", nu: "${nu_f}", rho: "${rho_f}"}
    section: {r: "${r}"}
    reference: straight               # the paper's filament: U_b R_f / EI = pi at l = 1 (eq. 1)
    growth: {type: exponential, rate: "${lambda}"}
    # The deflection is the initial displacement that breaks the symmetry: with a straight
    # reference it is no stress-free imperfection, and a much larger zeta damps it out before
    # the ring buckles (at l ~ 1.003), leaving a planar ring that never buckles.
    mesh: {generator: ring, radius: "${R_f}", elements: "${resolution}", perturbation: "${deflection}", seed: "${seed}"}
    # No supports: inertia holds the rigid motions the sphere leaves free, and any support
    # would pin material points that slide along the wall and along the filament.

interactions:
  - {type: rigid_cavity, radius: "${R}", friction: {mu_s: "${mu_wall}", mu_d: "${0.9 * mu_wall}"}}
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

output: out/paper/ring_in_rigid_sphere_contact
