# The polar-field ring of ring_in_polar_field.yaml grown by injection, as in the experiments:
# the whole growth l = exp(lambda t) enters at node 0 (into both arms) and elements of the
# mesh's size are inserted as it grows (docs/reissner-beam.md, "Growth by injection"); the
# field acts on every node, inserted ones too, so its pull per unit length stays that of the
# seed ring. Compare with uniform growth at the same pull per length:
#   tendril run scenes/paper/ring_in_polar_field.yaml --set per_length=1 ...
# (`tendril repro injection_vs_uniform`). The site and its antipode, which stay on the saddle's
# mirror plane y = 0 when a ring is fed into both arms, are the nodes held.
#   tendril run scenes/paper/ring_injection_in_polar_field.yaml --set l_end=3 --out out/polar_injection
scene: {name: ring-injection-in-polar-field, description: "the paper's ring filament fed by injection into a polar force field"}

parameters:
  sigma: 20            # R_f / r of the seed ring
  kappa: 3             # field strength: hoop compression T R_f^2 / EI at l = 1 (buckling: l = (4/kappa)^(1/(p+1)))
  p: 2                 # exponent of the potential k rho^p (>= 1)
  mu: 0                # static friction coefficient of self contact (mu_d = 0.9 mu)
  l_end: 8             # final l
  lambda: 10           # growth rate (1/s): l = exp(lambda t); 1e-3 of the ring's lowest frequency
  seed: 1              # realization: sign and size of the small fading load that seeds the saddle
  resolution: 64       # elements of the seed ring; inserted elements have their length
  zeta: 0.05           # damping ratio of the ring's m = 2 mode (small, subcritical)
  r: 0.0005            # m; the paper's materials: 2r = 1 mm, E_f = 1 GPa, rho_f = 1 g/cm^3, nu = 1/3
  E_f: 1.0e9           # Pa
  rho_f: 1000          # kg/m^3
  nu: "1/3"
  R_f: "${sigma * r}"
  EI: "${E_f * _pi * r^4 / 4}"
  k: "${kappa * 2 * _pi * EI / (p * resolution * R_f^(p + 1))}"   # J/m^p per node
  # Love's lowest (m = 2) bending frequency of the ring, 6/sqrt(5) sqrt(EI/(rho A R_f^4)).
  omega2: "${6 / sqrt(5) * sqrt(E_f * r^2 / (4 * rho_f * R_f^4))}"
  # A perturbed mesh is no imperfection for a straight reference (the first solve straightens
  # it): a small load in the saddle's pattern, fading as exp(-2 lambda t), seeds the buckling;
  # its size (and sign) is the realization.
  seed_load: "${1.0e-5 * (1 + 0.37 * (seed - 1)) * (-1)^(seed - 1)}"

bodies:
  - name: filament
    element: reissner_beam
    material: {E: "${E_f}", nu: "${nu}", rho: "${rho_f}"}
    section: {r: "${r}"}
    reference: straight
    growth: {type: exponential, rate: "${lambda}"}
    injection: {node: 0}
    mesh: {generator: ring, radius: "${R_f}", elements: "${resolution}"}
    boundary:                          # the site and its antipode stay on the saddle's mirror plane y = 0
      - {nodes: [0, "${rint(resolution / 2)}"], fix: [uy, rx, ry, rz]}
    loads:
      - {nodes: [0, "${rint(resolution / 2)}"], force: [0, 0, "${seed_load}"], scale: {type: exponential, rate: "${-2 * lambda}"}}
      - {nodes: ["${rint(resolution / 4)}", "${rint(3 * resolution / 4)}"], force: [0, 0, "${-seed_load}"],
         scale: {type: exponential, rate: "${-2 * lambda}"}}

interactions:
  - {type: polar_field, bodies: [filament], k: "${k}", p: "${p}", center: [0, 0, 0]}
  - type: hertz_coulomb
    bodies: [filament]
    material: {E: ["${E_f}"], nu: ["${nu}"]}
    pairs: {filament_sheet: false, sheet_sheet: false}
    friction: {mu_s: "${mu}", mu_d: "${0.9 * mu}"}

integrator:
  type: newmark
  t_end: "${ln(l_end) / lambda}"
  dt: 1.0e-5
  damping: {ratio: "${zeta}", frequency: "${omega2}"}   # small subcritical viscous damping
  max_steps: 2000000

observers:
  - {type: energy}                     # bending, torsion, field, contact
  - {type: quantities}
  # winding_number and strands give the folds (n = 1, 3, 5, ...); the costly chirality is off.
  - {type: order_parameters, material: {E: "${E_f}", nu: "${nu}"}, compute: {chirality: false, phase: false}}
  - {type: vtk, every: 200}
  - {type: summary}

output: out/paper/ring_injection_in_polar_field
