# The paper's ring filament in a rigid frictionless sphere, growing by injection as in the
# experiments: the whole growth l = exp(lambda t) enters at node 0 (into both arms) and
# elements of the mesh's size are inserted as it grows (docs/reissner-beam.md). Only the
# site and its antipode (node 64 of 128), which stay on the saddle's mirror plane y = 0 when
# a ring is fed into both arms, are held; a small fading load lifts them and lowers the
# quarter points, so the saddle's crests are at the site. The first self-contact is at the
# l* of uniform growth (tests/reissner_beam/injection_test.cpp); l_end stays below it.
#   tendril run scenes/paper/ring_injection_in_rigid_sphere.yaml --set sigma=40
scene: {name: ring-injection-in-rigid-sphere, description: "the paper's ring filament growing by injection in a rigid sphere"}

parameters:
  sigma: 20            # R / r: cavity radius over filament radius
  l_end: 2             # final length over initial length
  lambda: 1            # growth rate (1/s): l = exp(lambda t)
  r: 0.0005            # m (2r = 1 mm)
  E_f: 1.0e9           # Pa
  nu_f: "1/3"
  R: "${sigma * r}"

bodies:
  - name: filament
    element: reissner_beam
    material: {E: "${E_f}", nu: "${nu_f}"}
    section: {r: "${r}"}
    reference: straight
    growth: {type: exponential, rate: "${lambda}"}
    injection: {node: 0}
    # The centreline 0.1 um into the wall (its Hertz stiffness is in the first tangent).
    mesh: {generator: ring, radius: "${R - r + 1.0e-7}", elements: 128}
    boundary:
      - {nodes: [0, 64], fix: [uy, rx, ry, rz]}
    loads:
      - {nodes: [0, 64], force: [0, 0, 1.0e-3], scale: {type: exponential, amplitude: 1, rate: -10}}
      - {nodes: [32, 96], force: [0, 0, -1.0e-3], scale: {type: exponential, amplitude: 1, rate: -10}}

interactions:
  - {type: rigid_cavity, radius: "${R}", wall: {E: "${E_f}", nu: "${nu_f}"}}

integrator:
  type: static
  method: arc_length
  load_rate: finite_difference
  t_end: "${ln(l_end) / lambda}"
  steps: 100
  arc_length: {initial: 0.004}
  max_increment: 0.05
  max_steps: 5000

observers:
  - {type: energy}
  - {type: vtk, every: 10}
  - {type: summary}

output: out/paper/ring_injection_in_rigid_sphere
