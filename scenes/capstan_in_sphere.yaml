# The capstan (Euler-Eytelwein) inside a rigid sphere: a naturally curved quarter circle of the
# paper's filament lies on the equator of a rigid spherical cavity, and both its ends are pushed
# along it, P0 at node 0 and P1 at the far end. The compressed arc presses on the wall with
# N / R_f per unit length, so Coulomb friction holds it while P0 / P1 <= exp(mu theta) and it
# slides towards the far end beyond. A test of wall friction on a curved wall against a closed
# form (tests/cli/test_cli_capstan.cpp runs it at ratio = 0.95 and 1.05).
#   tendril run scenes/capstan_in_sphere.yaml --set ratio=1.1 --out out/capstan
scene: {name: capstan-in-sphere, description: "a compressed arc held on a rigid curved wall by Coulomb friction"}

parameters:
  mu: 0.5              # static = dynamic coefficient, so the limit is one number
  ratio: 0.9           # P0 / (P1 exp(mu theta)): below 1 the arc is held, above it slides
  theta: 1.5707963267948966   # opening angle of the arc (rad)
  elements: 32
  r: 0.0005            # m, the paper's filament
  R: 0.01              # cavity radius (m): sigma = 20
  R_f: "${R - r}"      # the centreline touches the wall
  P1: 0.01             # N, well below the arc's buckling loads (EI / R_f^2 = 0.54 N)
  P0: "${ratio * P1 * exp(mu * theta)}"
  t_ramp: 0.002        # s: both loads rise together to their values, then stay

bodies:
  - name: arc
    element: reissner_beam
    material: {E: 1.0e9, nu: "${1/3}", rho: 1000}
    section: {r: "${r}"}
    reference: mesh                   # stress-free as meshed: no bending pressure on the wall
    mesh: {generator: arc, radius: "${R_f}", elements: "${elements}", angle: "${theta}"}
    loads:
      # Node 0 at (R_f, 0, 0), the arc leaving it along +y; the far end leaving along
      # (sin theta, -cos theta, 0) into the arc. Both push inwards along the arc.
      - {nodes: [0], force: [0, "${P0}", 0], scale: {type: ramp, t0: 0, t1: "${t_ramp}"}}
      - {nodes: ["${elements}"], force: ["${P1 * sin(theta)}", "${-P1 * cos(theta)}", 0],
         scale: {type: ramp, t0: 0, t1: "${t_ramp}"}}

interactions:
  - {type: rigid_cavity, radius: "${R}", friction: {mu_s: "${mu}", mu_d: "${mu}"}}

integrator:
  type: newmark
  t_end: "${2 * t_ramp}"
  dt: 1.0e-6
  rho_infinity: 0.5

observers:
  - {type: probe, nodes: [0, "${elements}"]}
  - {type: summary}

output: out/capstan
