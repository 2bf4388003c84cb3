starts:
  - {id: 0, x: 0.0, y: 0.0, yaw: 0.0}
  - id: 7
    cell: 3
    x: -1.5
    y: 2
    yaw: 3.14
    crawl_zone: tunnel
