# Fig. 4a's transition against the ring's size with a frictionless wall (repro/README.md,
# disorder_friction, "The self-only transition does not rise with sigma"): turning disorder D
# at l = 4 over mu x sigma, four realizations each, the same element length over r at both
# sizes. 24 runs, about 8 minutes with two workers; rerunning continues it.
#   tendril sweep repro/sweeps/disorder_sigma.yaml     (results: OUTPUT/results.csv,
#   column order_parameters.last.turning_disorder)
scene: ../../scenes/paper/ring_in_rigid_sphere_contact.yaml
output: out/disorder_sigma
grid:
  mu: [0.1, 0.2, 0.3]
list:
  - {sigma: 20, resolution: 128}
  - {sigma: 40, resolution: 256}
seeds: 4
set: {mu_wall: 0, l_end: 4}
threads_per_run: 1
