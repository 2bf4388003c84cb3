# A tiny Table I sample for the tests of `hmp bench table1` (tests/cli/table1_test.sh) and the
# Slurm test: four standing starts on worlds/flat.xml, all to goal_ahead (3, 0).
world: worlds/flat.xml
goals: [goal_ahead]
starts:
  - {id: 0, x: 0.0, y: 0.0, yaw: 0.0, crawl_zone: null}
  - {id: 1, x: 0.5, y: 0.5, yaw: 0.3, crawl_zone: null}
  - {id: 2, x: 1.0, y: -0.5, yaw: -0.4, crawl_zone: null}
  - {id: 3, x: 1.5, y: 0.3, yaw: 0.0, crawl_zone: null}
