# Fig. 5's lower half at a thicker sheet than the paper's cut (gamma = 1e3 instead of 1e4), on a
# level-3 sheet, which resolves that gamma (repro/README.md, phase_diagram_friction, "A cut at
# gamma = 10^3"): the four corners epsilon = 10, 1e4 x mu = 0, 1, the frictional ones first
# (they take longest). About 30-60 minutes a run on one core; rerunning continues it.
#   tendril sweep repro/sweeps/phase_diagram_friction_gamma1e3.yaml
scene: ../../scenes/paper/ring_in_sheet.yaml
output: out/phase_diagram_friction_gamma1e3
list:
  - {epsilon: 10, mu: 1}
  - {epsilon: 10000, mu: 1}
  - {epsilon: 10, mu: 0}
  - {epsilon: 10000, mu: 0}
seeds: [1]
set: {sigma: 30, gamma: 1000, level: 3, integrator.newton: reuse, resolution: 64, l_end: 4, integrator.wall_time: 5400}
threads_per_run: 1
