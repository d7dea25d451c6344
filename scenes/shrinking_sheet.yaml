# The converse problem (paper, Discussion) in the elastic sheet: a ring filament of fixed length
# inside a closed sheet whose stress-free reference shrinks, s(t) = 1 - t (loop_shell
# reference_scale), instead of a ring growing in a fixed sheet. The numbers are those of
# scenes/ring_in_sheet.yaml (sigma = 20, gamma = 400, epsilon = 1e4, mu = 0), on a level-3 sheet.
# The free sheet follows its reference (a sphere of radius s R) until its inner surface,
# s R - h/2, meets the ring at s_c = (R_f + r + h/2)/R = 1 - c/R = 0.9975 (c = r/20 the initial
# clearance); from there the ring holds the equator out and the sheet's membrane tightens
# around it. Quasi-static (static integrator, t = 1 - s); measured (64 elements): 9 steps to s = 0.99 in 15 s of CPU.
#   tendril run scenes/shrinking_sheet.yaml          # out/shrinking_sheet
scene: {name: ring-in-shrinking-sheet, description: "fixed-length ring inside a sheet whose reference shrinks"}

parameters:
  r: 0.0005                     # filament radius (m)
  E_f: 1.0e9                    # Pa
  nu: "1/3"
  sigma: 20                     # R / r
  gamma: 400                    # (R / h)^2
  epsilon: 1.0e4                # E_f / E_s
  level: 3                      # icosphere level (1280 triangles)
  elements: 128                 # beam elements
  s_end: 0.996                  # final reference scale of the sheet
  steps: 20
  R: "${sigma * r}"
  h: "${R / sqrt(gamma)}"
  E_s: "${E_f / epsilon}"
  R_mesh: "${R / (1 - 0.0231 * 4^(2 - level))}"   # limit surface of radius R (scenes/ring_in_sheet.yaml)
  # Contact sees the flat triangles through the limit points, which sag inside the limit
  # surface by up to a^2/(6R), a ~ 1.0515 R / 2^level the edge length.
  sag: "${(1.0515 * R / 2^level)^2 / (6 * R)}"
  R_f: "${R - h / 2 - r - sag - 0.05 * r}"   # initial ring radius (centre line)

bodies:
  - name: filament
    element: reissner_beam
    material: {E: "${E_f}", nu: "${nu}"}
    section: {r: "${r}"}
    reference: straight
    mesh: {generator: ring, radius: "${R_f}", elements: "${elements}", perturbation: "${0.02 * r}", seed: 1}
    boundary:
      - {nodes: [0], fix: [ux, uy, uz]}
      - {nodes: ["${rint(elements / 2)}"], fix: [uy]}
      - {nodes: ["${rint(elements / 4)}"], fix: [uz]}
  - name: sheet
    element: loop_shell
    mesh: {generator: icosphere, radius: "${R_mesh}", level: "${level}"}
    material: {E: "${E_s}", nu: "${nu}"}
    thickness: "${h}"
    reference_scale: {type: linear, value0: 1, slope: -1}   # s(t) = 1 - t
    boundary:
      - {near: [0, 0, "${R_mesh}"], fix: [ux, uy]}
      - {near: [0, 0, "${-R_mesh}"], fix: [ux, uy]}
      - {near: ["${R_mesh}", 0, 0], fix: [uy, uz]}

interactions:
  - type: hertz_coulomb
    bodies: [filament, sheet]
    material: {E: ["${E_f}", "${E_s}"], nu: ["${nu}"]}

integrator:
  type: static
  method: load
  t_end: "${1 - s_end}"
  steps: "${steps}"
  max_steps: "${20 * steps}"

observers:
  - {type: energy}
  - {type: quantities}
  - {type: vtk, every: 5}
  - {type: summary}

output: out/shrinking_sheet
