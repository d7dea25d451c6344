# A spring chain pulled along its axis (transverse DOFs held: a straight spring has no
# transverse stiffness), solved statically with the out-of-tree linear_spring element.
bodies:
  - name: chain
    element: linear_spring
    stiffness: 1000.0
    mesh: {generator: line, start: [0, 0, 0], end: [1, 0, 0], elements: 4}
    boundary:
      - {nodes: [0], fix: all}
      - {all: true, fix: [uy, uz]}
    loads:
      - {nodes: [4], force: [50, 0, 0], scale: {type: linear, slope: 1}}
integrator: {type: static, method: load, t_end: 1.0, steps: 4}
observers:
  - {type: summary}
