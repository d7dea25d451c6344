# Growth by injection: a naturally straight ring fed in at one point (node 0, into both arms)
# at a fixed element size, from its meshed length to ten times it. The elements at the site
# take the whole growth and are split at twice the element size (docs/reissner-beam.md), so
# the ring goes from 32 to 320 elements of 19.6 mm; free, it stays the circle of radius l R0
# and stores pi EI / (l R0) of bending. The VTK files hold the current mesh at every step.
scene: {name: ring-injection, description: "a free ring growing by injection at one point to l = 10"}

bodies:
  - name: ring
    element: reissner_beam
    mesh: {generator: ring, radius: 0.1, elements: 32}
    material: {E: 1.0e9}
    section: {r: 0.002}
    reference: straight
    growth: {type: linear, value0: 1, slope: 1}       # l(t) = 1 + t
    injection: {node: 0}                             # element_size: the mesh's (0.0196 m)
    boundary:
      - {nodes: [0], fix: all}                       # the site holds the rigid motions

integrator: {type: static, method: load, t_end: 9, steps: 90}

observers:
  - {type: energy}
  - {type: vtk, every: 10}
  - {type: summary}

output: out/ring_injection
