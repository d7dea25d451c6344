# The converse problem (paper, Discussion) in the rigid sphere: a naturally straight ring of fixed
# length inside a rigid spherical cavity that shrinks, instead of a ring growing in a fixed one.
# The cavity's radius follows R(t) = (R0 - r) exp(-lambda t) + r, so that the ring's effective
# radius R_f(t) = R(t) - r shrinks as exp(-lambda t) and l := L / (2 pi R_f(t)) = exp(lambda t)
# grows as in ring_in_rigid_sphere_contact.yaml; sigma(t) = R(t) / r falls from sigma to
# (sigma - 1) / l + 1. The paper: the same morphologies as growth, with sigma (and l) read at
# the moment. Everything else is ring_in_rigid_sphere_contact.yaml's: Newmark, Hertz self-contact,
# Coulomb friction mu_s = mu, mu_d = 0.9 mu with the wall and between the filament's parts.
# The order_parameters observer measures l and U_b against the ring's own L(0) / 2 pi = R_f(0):
# its `l` stays 1, l(t) = exp(lambda t) is the growth column of the time, and U_b R_f(t) / EI is
# its `bending` / l(t) (what `tendril repro converse` compares).
#   tendril run scenes/paper/ring_in_shrinking_rigid_sphere.yaml --set l_end=3 --set mu=0
scene: {name: ring-in-shrinking-rigid-sphere, description: "a fixed-length ring in a shrinking rigid sphere, past first self-contact"}

parameters:
  sigma: 20            # R(0) / r: the cavity's radius over the filament's at the start
  mu: 0                # static friction coefficient mu_s of wall and self contact (mu_d = 0.9 mu)
  l_end: 3             # final R_f(0) / R_f(t)
  lambda: 1            # shrinking rate (1/s): R_f(t) = R_f(0) exp(-lambda t)
  seed: 1              # realization: seed of the random initial deflection
  resolution: 128      # elements of the filament (fixed length: 0.47 mm each at 128)
  zeta: 0.05           # damping ratio of the ring's lowest (m = 2) mode
  r: 0.0005            # m
  E_f: 1.0e9           # Pa
  rho_f: 1000          # kg/m^3
  nu_f: "1/3"
  R: "${sigma * r}"                 # the cavity's radius at the start (m)
  R_f: "${R - r}"                   # the seed ring's centreline touches the wall
  deflection: "${0.02 * r}"
  omega2: "${6 / sqrt(5) * sqrt(E_f * r^2 / (4 * rho_f * R_f^4))}"

bodies:
  - name: filament
    element: reissner_beam
    material: {E: "${E_f}", nu: "${nu_f}", rho: "${rho_f}"}
    section: {r: "${r}"}
    reference: straight
    mesh: {generator: ring, radius: "${R_f}", elements: "${resolution}", perturbation: "${deflection}", seed: "${seed}"}

interactions:
  # R(t) / R(0) = (1 - 1/sigma) exp(-lambda t) + 1/sigma
  - {type: rigid_cavity, radius: "${R}", friction: {mu_s: "${mu}", mu_d: "${0.9 * mu}"},
     radius_scale: {type: exponential, amplitude: "${1 - 1 / sigma}", rate: "${-lambda}", offset: "${1 / sigma}"}}
  - type: hertz_coulomb
    bodies: [filament]
    pairs: [filament-filament]
    friction: {mu_s: "${mu}", mu_d: "${0.9 * mu}"}

integrator:
  type: newmark
  t_end: "${ln(l_end) / lambda}"
  dt: 1.0e-4
  error_tolerance: 3.0e-4
  rho_infinity: 0.5
  newton: reuse
  damping: {ratio: "${zeta}", frequency: "${omega2}"}

observers:
  - {type: energy}
  - {type: order_parameters, every: 10, material: {E: "${E_f}", nu: "${nu_f}"},
     compute: {chirality: false, phase: false}}
  - {type: quantities}
  - {type: summary}

output: out/paper/ring_in_shrinking_rigid_sphere
