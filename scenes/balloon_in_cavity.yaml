# A thin elastic sphere (Loop subdivision shell) inflated by a follower pressure until it
# presses on a rigid spherical cavity: the membrane solution u = pR^2(1-nu)/(2Eh) holds until
# the limit surface reaches the wall at R_c - h/2, then the wall takes the rest of the load.
# Runs in a few seconds; out/balloon/quantities.csv has the enclosed volume, area and wall
# contacts per step; open out/balloon/vtk/balloon.pvd in ParaView (membrane and bending strain
# fields on the limit surface).
scene: {name: balloon-in-cavity, description: "pressurised shell sphere inflating against a rigid wall"}

bodies:
  - name: balloon
    element: loop_shell
    mesh: {generator: icosphere, radius: 0.97, level: 3}   # 1280 triangles, 642 nodes
    material: {E: 1.0e6, nu: 0.3}
    thickness: 0.01
    pressure: {type: linear, slope: 2000}                  # p(t) in Pa; free inflation would add ~0.06 R
    boundary:                          # rigid motions, held without disturbing the symmetric state
      - {near: [0, 0, 0.97], fix: [ux, uy]}
      - {near: [0, 0, -0.97], fix: [ux, uy]}
      - {plane: {axis: y, at: 0, tol: 1.0e-9}, fix: [uy]}
      - {near: [0.9225, 0.2997, 0], fix: [uz]}

interactions:
  - {name: cavity, type: rigid_cavity, radius: 1.0, stiffness: 1.0e7}

integrator: {type: static, method: load, t_end: 1.0, steps: 20, tolerance: 1.0e-9}

observers:
  - {type: quantities}
  - {type: energy}
  - {type: vtk, every: 4}
  - {type: summary}

output: out/balloon
