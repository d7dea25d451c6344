# The default scene: a ring filament grows inside a rigid spherical cavity (the paper's stiff-
# sheet limit, epsilon -> 0). Pressed against the wall it buckles out of plane into the m = 2
# saddle, the ground-state mode (Guven & Vazquez-Montejo 2012), as its length doubles.
# Paper materials: 2r = 1 mm, E = 1 GPa, nu = 1/3; sigma = R/r = 20.
# The filament is the paper's: a naturally straight rod closed into a ring (reference:
# straight), so filament.bending starts at pi EI / R_f and follows eq. 1 (docs/reissner-beam.md).
# Runs in seconds; open out/default/vtk/filament.pvd in ParaView.
scene: {name: ring-in-rigid-cavity, description: "growing ring filament buckling into the m = 2 saddle"}

bodies:
  - name: filament
    element: reissner_beam
    material: {E: 1.0e9, nu: 0.3333333333}
    section: {r: 0.0005}                       # filament radius r (m)
    reference: straight                         # stress-free shape: straight and untwisted
    growth: {type: linear, value0: 1, slope: 1} # l(t) = L(t)/L(0) = 1 + t: doubles by t = 1
    # Centreline radius R - r, plus 0.1 um: the ring starts touching the wall, so the first
    # tangent already feels it.
    mesh: {generator: ring, radius: 0.0095001, elements: 128}
    boundary:
      # (Node numbers below are for 128 elements: node i sits at 360 i / 128 degrees.)
      # Nodes 0, 64 stay on the x axis and 32, 96 on the y axis (the saddle's two-fold axes):
      # that holds the rigid motions the sphere leaves free without pinning the ring anywhere.
      - {nodes: [0], fix: [uy, uz, ry]}         # ry: the sections' free roll about the centreline
      - {nodes: [64], fix: [uy, uz]}
      - {nodes: [32, 96], fix: [ux, uz]}
    loads:
      # The imperfection that breaks the ring's symmetry (the static counterpart of the paper's
      # tiny random deflection): 1 mN up and down in the pattern of the m = 2 mode, fading out.
      - {nodes: [16, 80], force: [0, 0, 1.0e-3], scale: {type: exponential, amplitude: 1, rate: -10}}
      - {nodes: [48, 112], force: [0, 0, -1.0e-3], scale: {type: exponential, amplitude: 1, rate: -10}}

interactions:
  - {type: rigid_cavity, radius: 0.010}   # wall radius R (m); Hertz contact of the ring's material on a rigid wall

integrator:
  type: static
  method: arc_length              # path following in (shape, l): passes the buckling point
  load_rate: finite_difference    # the path is driven by growth, not by loads
  t_end: 1.0
  arc_length: {initial: 0.004}    # short first arcs: the ring buckles already at l ~ 1.003
  max_increment: 0.2              # and long ones once the saddle has formed
  max_steps: 5000

observers:
  - {type: energy}                # out/default/energy.csv: bending, torsion, axial, shear, wall
  - {type: probe, nodes: [16, 48]}
  - {type: vtk, every: 5}         # out/default/vtk/filament.pvd
  - {type: summary}               # out/default/summary.json
  - {type: order_parameters, every: 5, material: {E: 1.0e9}}  # D, 1 - S, torsion, U_b R_f/EI, phase

output: out/default
