# The shallow two-bar (von Mises) truss: snap-through of an arch under a vertical apex load.
#
#            P = 1e4 N · t (downward)
#                 |
#                 v  apex (0, 0.1)
#               /   \
#   (-1, 0)  /_________\  (1, 0)    supports, pinned
#
# St. Venant–Kirchhoff bars (E A = 2e7 N). The equilibrium path is known in closed form:
#   P(w) = E A / L³ · w (2h - w)(h - w),  L = sqrt(1.01) m, h = 0.1 m,
# with a load maximum P_max = 2 E A h³ / (3√3 L³) ≈ 7.58 kN at w = h (1 - 1/√3) ≈ 0.042 m.
# Arc-length control follows the load down the unstable branch (t decreases past the limit
# point), through the inverted configuration (w = 2h, P = 0) and up the stable inverted branch
# until the apex has moved 0.24 m. probe.csv holds t (= P / 1e4 N) and the apex displacement,
# i.e. the load–deflection curve; tests/static/von_mises_truss_test.cpp checks it against P(w).
#
#   tendril run scenes/von_mises_truss.yaml
bodies:
  - name: truss
    element: truss
    mesh:
      generator: explicit
      nodes: [[-1, 0, 0], [0, 0.1, 0], [1, 0, 0]]
      cells: [[0, 1], [1, 2]]
    material: {E: 2.0e11}         # Pa
    section: {A: 1.0e-4}          # m²
    boundary:
      - {nodes: [0, 2], fix: all} # pinned supports
      - {nodes: [1], fix: [uz]}   # the apex stays in the plane of the truss
    loads:
      - {nodes: [1], force: [0, -1.0e4, 0], scale: {type: linear, slope: 1}}

integrator:
  type: static
  method: arc_length
  steps: 60                       # first arc: the tangent predictor for Δt = t_end / steps
  t_end: 5
  max_increment: 0.01              # largest arc (adaptive from the Newton count below it)
  tolerance: 1.0e-10
  arc_length: {type: spherical, predictor: previous_increment}
  control: {node: 1, dof: uy}     # watched for the stop condition
  stop: {displacement: -0.24}     # m

observers:
  - {type: energy}
  - {type: probe, nodes: [1]}
  - {type: vtk}
  - {type: summary}

output: out/von_mises_truss
