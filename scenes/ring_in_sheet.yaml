# The paper's setup at modest size (Fig. 1; Methods): a naturally straight ring filament closed
# into a circle grows, l = L/L(0), inside a closed elastic sheet: sigma = R/r = 20,
# gamma = (R/h)^2 = 400, epsilon = E_f/E_s = 1e4, mu = 0, the paper's materials (2r = 1 mm,
# E_f = 1 GPa, nu = 1/3), a level-4 icosphere (5120 triangles) and 256 beam elements.
#
# Path: quasi-static (static integrator, growth steps of l; rigid motions of both bodies held
# symmetrically). The ring starts a clearance c = 0.05 r inside the sheet's inner surface and
# touches it at l_c = (R - h/2 - r)/(R - h/2 - r - c) = 1.0027; from there it stretches the sheet.
# The sheet is meshed a little larger than R so that its Loop limit surface (which lies inside
# the control net, by 0.0231 R 4^(2 - level)) has radius R.
#
# Status: since the capsule-sheet law became a line contact the static path runs through first
# contact with the sheet (level 3 to l = 1.05: 54 steps, 320 Newton iterations, 90 s of CPU),
# but not to the ring's first self-contact: at l = 2.03 the ring snaps out of its plane, which
# a load-controlled path cannot follow. Growth to first self-contact and past it runs with
# newmark in scenes/paper/ring_in_sheet.yaml (the same setup in the paper's numbers; level 4:
# first self-contact at l = 2.7255, to l = 3.2 in 44 min, scenes/paper/README.md).
# Details and causes: scenes/README.md.
#   tendril run scenes/ring_in_sheet.yaml            # out/ring_in_sheet
scene: {name: ring-in-sheet, description: "the paper's ring filament growing inside a closed elastic sheet"}

parameters:
  r: 0.0005                     # filament radius (m)
  E_f: 1.0e9                    # Pa
  nu: "1/3"
  sigma: 20                     # R / r
  gamma: 400                    # (R / h)^2
  epsilon: 1.0e4                # E_f / E_s
  level: 4                      # icosphere level of the sheet (20 4^level triangles)
  elements: 256                 # beam elements of the ring
  clearance: "${0.05 * r}"      # initial gap between the ring's surface and the sheet's inner surface (m)
  l_end: 1.006                  # final l
  steps: 30                     # growth steps from l = 1 to l_end
  R: "${sigma * r}"             # radius of the sheet's middle surface (m)
  h: "${R / sqrt(gamma)}"       # sheet thickness (m)
  E_s: "${E_f / epsilon}"       # sheet modulus (Pa)
  R_mesh: "${R / (1 - 0.0231 * 4^(2 - level))}"   # control-net radius whose limit surface has radius R
  # Contact sees the flat triangles through the limit points, which sag inside the limit
  # surface by up to a^2/(6R), a ~ 1.0515 R / 2^level the edge length.
  sag: "${(1.0515 * R / 2^level)^2 / (6 * R)}"
  R_f: "${R - h / 2 - r - sag - clearance}"   # initial ring radius (centre line)

bodies:
  - name: filament
    element: reissner_beam
    material: {E: "${E_f}", nu: "${nu}"}
    section: {r: "${r}"}
    reference: straight                      # the paper's filament: a straight rod closed into a ring
    growth: {type: exponential, rate: 1}     # l = exp(t)
    mesh: {generator: ring, radius: "${R_f}", elements: "${elements}", perturbation: "${0.02 * r}", seed: 1}
    boundary:                                # the ring's rigid motions, as in scenes/paper/ring_in_rigid_sphere.yaml
      - {nodes: [0], fix: [ux, uy, uz]}
      - {nodes: ["${rint(elements / 2)}"], fix: [uy]}
      - {nodes: ["${rint(elements / 4)}"], fix: [uz]}
  - name: sheet
    element: loop_shell
    mesh: {generator: icosphere, radius: "${R_mesh}", level: "${level}"}
    material: {E: "${E_s}", nu: "${nu}"}
    thickness: "${h}"
    boundary:                                # the sheet's rigid motions, held without disturbing its symmetric state:
      - {near: [0, 0, "${R_mesh}"], fix: [ux, uy]}       # the poles move along z only
      - {near: [0, 0, "${-R_mesh}"], fix: [ux, uy]}
      - {near: ["${R_mesh}", 0, 0], fix: [uy, uz]}       # next to the ring's node 0, held likewise

interactions:
  - type: hertz_coulomb                      # mu = 0: no friction code runs
    bodies: [filament, sheet]
    material: {E: ["${E_f}", "${E_s}"], nu: ["${nu}"]}

integrator:
  type: static
  method: load                               # growth steps: t = ln l
  t_end: "${ln(l_end)}"
  steps: "${steps}"
  max_steps: "${20 * steps}"

observers:
  - {type: energy}                           # energy.csv: filament bending, torsion, ...; sheet membrane, bending; contact
  - {type: quantities}                       # quantities.csv: enclosed volume, contacts per pair type, contact energy
  - {type: vtk, every: 5}
  - {type: summary}

output: out/ring_in_sheet
