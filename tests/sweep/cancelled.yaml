# Two points, the second slow enough (its platen 200 times slower) to be cancelled while it runs: for the test
# of a Slurm task that ends without its exit file.
sweep: cancelled
scenario: ../tradeoff/small_uniaxial.yaml
axes:
  - {key: phases.1.controllers.0.velocity, values: [0.1 m/s, 0.0005 m/s]}
seeds: ["1"]
figures: [ucs]
