# The default scene: a ring filament grows inside a rigid spherical cavity (the paper's stiff-
# sheet limit, epsilon -> 0). Pressed against the wall it buckles out of plane into the m = 2
# saddle, the ground-state mode (Guven & Vazquez-Montejo 2012), as its length doubles.
# Paper materials: 2r = 1 mm, E = 1 GPa, nu = 1/3; sigma = R/r = 20.
# Runs in seconds; open out/default/vtk/filament.pvd in ParaView.
scene: {name: ring-in-rigid-cavity, description: "growing ring filament buckling into the m = 2 saddle"}

bodies:
  - name: filament
    element: reissner_beam
    material: {E: 1.0e9, nu: 0.3333333333}
    section: {r: 0.0005}                       # filament radius r (m)
    growth: {type: linear, value0: 1, slope: 1} # l(t) = L(t)/L(0) = 1 + t: doubles by t = 1
    # Centreline radius R - r: close-fitting; a tiny random out-of-plane deflection breaks the symmetry.
    mesh: {generator: ring, radius: 0.0095, elements: 128, perturbation: 1.0e-5, seed: 1}
    boundary:                                   # hold the rigid rotations a sphere leaves free
      - {nodes: [0], fix: [ux, uy, uz]}
      - {nodes: [64], fix: [uy]}
      - {nodes: [32], fix: [uz]}

interactions:
  - {type: rigid_cavity, radius: 0.010, wall: {E: 1.0e9}}   # wall radius R (m), Hertz contact

integrator:
  type: static
  method: arc_length              # path following in (shape, l): passes the buckling point
  load_rate: finite_difference    # the path is driven by growth, not by loads
  t_end: 1.0
  steps: 100
  max_steps: 5000

observers:
  - {type: energy}                # out/default/energy.csv: bending, torsion, axial, shear, wall
  - {type: probe, nodes: [16, 48]}
  - {type: vtk, every: 5}         # out/default/vtk/filament.pvd
  - {type: summary}               # out/default/summary.json

output: out/default
