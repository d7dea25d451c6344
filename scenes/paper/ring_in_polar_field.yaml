# The paper's polar-field confinement (Supplementary Note 3): the sheet replaced by an attractive
# central potential Phi = k rho^p on every filament node (plugins/polar_field); a naturally
# straight ring grows as l = exp(lambda t) and folds, with self-contact (Hertz, Coulomb friction
# mu_s = mu, mu_d = 0.9 mu). Quasi-static (static integrator, growth steps), rigid rotations held.
# The field strength is given by kappa = T R_f^2 / (E I) at l = 1, T = k N rho^(p-1) p / (2 pi) the hoop
# compression the field's pull puts into a ring of N nodes and radius rho = R_f:
#   k = kappa 2 pi E I / (p N R_f^(p+1)).
#   tendril check scenes/paper/ring_in_polar_field.yaml --set kappa=3 --set p=4
scene: {name: ring-in-polar-field, description: "the paper's ring filament growing in a polar force field"}

parameters:
  sigma: 20            # R_f / r of the seed ring
  kappa: 1             # field strength: hoop compression T R_f^2 / EI at l = 1
  p: 2                 # exponent of the potential k rho^p (>= 1)
  mu: 0                # static friction coefficient of self contact (mu_d = 0.9 mu)
  l_end: 2             # final l
  lambda: 1            # growth rate (1/s): l = exp(lambda t)
  seed: 1              # realization: seed of the random initial deflection
  resolution: 256      # elements of the filament (= nodes of the closed ring)
  steps: 100           # growth steps from l = 1 to l_end
  r: 0.0005            # m; the paper's materials: 2r = 1 mm, E_f = 1 GPa, nu = 1/3
  E_f: 1.0e9           # Pa
  nu: "1/3"
  R_f: "${sigma * r}"
  EI: "${E_f * _pi * r^4 / 4}"
  k: "${kappa * 2 * _pi * EI / (p * resolution * R_f^(p + 1))}"   # J/m^p per node

bodies:
  - name: filament
    element: reissner_beam
    material: {E: "${E_f}", nu: "${nu}"}
    section: {r: "${r}"}
    reference: straight
    growth: {type: exponential, rate: "${lambda}"}
    mesh: {generator: ring, radius: "${R_f}", elements: "${resolution}", perturbation: "${0.02 * r}", seed: "${seed}"}
    boundary:                          # the rotations the central field leaves free
      - {nodes: [0], fix: [uy, uz]}
      - {nodes: ["${rint(resolution / 2)}"], fix: [uy]}
      - {nodes: ["${rint(resolution / 4)}"], fix: [uz]}

interactions:
  - {type: polar_field, bodies: [filament], k: "${k}", p: "${p}", center: [0, 0, 0]}
  - type: hertz_coulomb
    bodies: [filament]
    material: {E: ["${E_f}"], nu: ["${nu}"]}
    pairs: {filament_sheet: false, sheet_sheet: false}
    friction: {mu_s: "${mu}", mu_d: "${0.9 * mu}"}

integrator:
  type: static
  method: load
  t_end: "${ln(l_end) / lambda}"
  steps: "${steps}"
  max_steps: "${50 * steps}"

observers:
  - {type: energy}                     # bending, torsion, field, contact
  - {type: quantities}
  - {type: vtk, every: 10}
  - {type: summary}

output: out/paper/ring_in_polar_field
