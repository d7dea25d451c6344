# The paper's rigid frictionless sphere (epsilon -> 0): a ring filament grows as l = exp(lambda t)
# inside a rigid spherical cavity of radius R = sigma r and buckles out of plane into the m = 2
# saddle. Written in the paper's numbers; everything else follows from them. Without
# self-contact (this template has no contact interaction between the filament's own parts) the
# run is meaningful up to the first self-contact l* (2.127 for r -> 0), so l_end stays below it
# by default. `tendril repro first_contact` runs it past l* to measure l* against sigma.
#   tendril run scenes/paper/ring_in_rigid_sphere.yaml --set sigma=40 --set seed=3
scene: {name: ring-in-rigid-sphere, description: "the paper's ring filament in a rigid frictionless sphere"}

parameters:
  sigma: 20            # R / r: cavity radius over filament radius
  l_end: 2             # final length over initial length, l = L(t) / L(0)
  lambda: 1            # growth rate (1/s): l = exp(lambda t)
  seed: 1              # realization: seed of the random initial deflection
  resolution: 128      # elements of the filament
  steps: 100           # path-following steps from l = 1 to l_end
  # The paper's materials: 2r = 1 mm, E_f = 1 GPa, rho_f = 1 g/cm^3, nu_f = 1/3.
  r: 0.0005            # m
  E_f: 1.0e9           # Pa
  rho_f: 1000          # kg/m^3
  nu_f: "1/3"
  R: "${sigma * r}"                 # cavity radius (m)
  deflection: "${0.02 * r}"         # the tiny random out-of-plane deflection of the seed ring (m)

bodies:
  - name: filament
    element: reissner_beam
    material: {E: "${E_f}", nu: "${nu_f}", rho: "${rho_f}"}
    section: {r: "${r}"}
    growth: {type: exponential, rate: "${lambda}"}
    # The centreline touches the wall: ring radius R - r.
    mesh: {generator: ring, radius: "${R - r}", elements: "${resolution}", perturbation: "${deflection}", seed: "${seed}"}
    boundary:                          # hold the rigid rotations a sphere leaves free
      - {nodes: [0], fix: [ux, uy, uz]}
      - {nodes: ["${rint(resolution / 2)}"], fix: [uy]}
      - {nodes: ["${rint(resolution / 4)}"], fix: [uz]}

interactions:
  - {type: rigid_cavity, radius: "${R}"}   # Hertz contact of the filament's material with a rigid wall

integrator:
  type: static
  method: arc_length                # path following in (shape, l): passes the buckling point
  load_rate: finite_difference      # the path is driven by growth, not by loads
  t_end: "${ln(l_end) / lambda}"
  steps: "${steps}"
  max_steps: "${50 * steps}"

observers:
  - {type: energy}                  # energy.csv: bending, torsion, axial, shear, wall
  # order_parameters.csv every step (far_distance gives the first self-contact l*); the costly
  # chirality 1 - S every 20th step and at the end.
  - {type: order_parameters, material: {E: "${E_f}", nu: "${nu_f}"}, chirality: {every: 20}}
  - {type: vtk, every: 10}          # vtk/filament.pvd
  - {type: summary}                 # summary.json

output: out/paper/ring_in_rigid_sphere
