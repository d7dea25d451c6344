# The converse problem (paper, Discussion): a filament of fixed length in a rigid spherical
# cavity that shrinks, R(t) = R0 (1 - t/2), instead of a filament growing in a fixed one.
# sigma = R/r falls from 20 to 10.5 and l = L / (2 pi R_f(t)), R_f = R(t) - r, rises from 1 to 2;
# the ring buckles into the m = 2 saddle and first touches itself (at l* = 2.03, sigma = 10.4)
# where a ring growing in a fixed cavity of the sigma of that moment does
# (tests/reissner_beam/ring_in_sphere_test.cpp).
# Self-contact is not modelled here: past first contact the strands pass through each other.
# Runs in seconds; open out/shrinking_cavity/vtk/filament.pvd in ParaView.
scene: {name: ring-in-shrinking-cavity, description: "fixed-length ring in a shrinking rigid sphere"}

bodies:
  - name: filament
    element: reissner_beam
    material: {E: 1.0e9, nu: 0.3333333333}
    section: {r: 0.0005}                       # filament radius r (m)
    reference: straight                         # the paper's filament: a straight rod closed into a ring
    mesh: {generator: ring, radius: 0.0095001, elements: 128}   # R0 - r, touching the wall
    boundary:                                   # as in default.yaml (128 elements): no node pinned
      - {nodes: [0], fix: [uy, uz, ry]}
      - {nodes: [64], fix: [uy, uz]}
      - {nodes: [32, 96], fix: [ux, uz]}
    loads:                                      # the fading m = 2 imperfection of default.yaml
      - {nodes: [16, 80], force: [0, 0, 1.0e-3], scale: {type: exponential, amplitude: 1, rate: -10}}
      - {nodes: [48, 112], force: [0, 0, -1.0e-3], scale: {type: exponential, amplitude: 1, rate: -10}}

interactions:
  - type: rigid_cavity
    radius: 0.010                               # R0 (m)
    radius_scale: {type: linear, value0: 1, slope: -0.5}   # R(t) / R0

integrator:
  type: static
  method: arc_length              # path following in (shape, t): passes the buckling point
  load_rate: finite_difference    # the path is driven by the wall, not by loads
  t_end: 0.95                     # R = 0.525 R0: l = 2.0, just before first contact
  arc_length: {initial: 0.004}    # short first arcs through the buckling point
  max_increment: 0.2
  max_steps: 5000

observers:
  - {type: energy}                # out/shrinking_cavity/energy.csv: bending, torsion, axial, shear, wall
  - {type: vtk, every: 5}
  - {type: summary}

output: out/shrinking_cavity
