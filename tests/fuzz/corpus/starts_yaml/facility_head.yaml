world: worlds/facility.xml
goals: [goal_mid, goal_top]
num_cells: 77
headings_deg: [0, 120, 240]
starts:
# radians about +z from +x. crawl_zone: the crawl-only zone the start lies in, or null.
  - {id: 1, cell: 0, x: -0.5, y: -3.5, yaw: 2.0943951023931953, crawl_zone: null}
  - {id: 2, cell: 0, x: -0.5, y: -3.5, yaw: 4.1887902047863905, crawl_zone: null}
  - {id: 3, cell: 1, x: -0.5, y: -2.8, yaw: 0.0, crawl_zone: null}
  - {id: 4, cell: 1, x: -0.5, y: -2.8, yaw: 2.0943951023931953, crawl_zone: null}
