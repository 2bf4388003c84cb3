# Crawling (controllers/crawl_controller.h): statically stable creep on all fours. Missing keys
# keep the defaults (`hmp config dump` lists every key with its unit, range and meaning).
crawl:
  lift_height: 0.06           # m, swing clearance
  shift_time: 0.9             # s, COM to the centroid of the next support triangle
  swing_time: 1.0             # s
  land_time: 0.15             # s
  body_time: 1.2              # s, body onto the last pose
  final_hold_time: 1.0        # s
  max_cycle_translation: 0.11 # m per creep cycle (the planner's 10 cm moves, lattice-rounded)
  max_cycle_yaw: 0.3927       # rad per creep cycle (22.5 deg)
  com_kp: 0.3
  com_ki: 1.0                 # 1/s
  max_com_correction: 0.05    # m
  heading_kp: 0.5             # rad/rad, PI on the heading
  heading_ki: 0.5             # 1/s
  max_heading_correction: 0.15  # rad
  # Off: the tilt counter-rotation and the sag feedforward made the closed chain of four soles
  # slide (controllers/crawl_controller.h, CrawlConfig).
  tilt_kp: 0.0
  # Supports that slide less (controllers/crawl_controller.h, CrawlConfig): flat soles (ankle
  # pitch/roll admittance), damped limbs, the closed chain's internal horizontal force relaxed.
  ankle_admittance_rate: 10.0  # 1/s
  wrist_roll_admittance: false  # true: the hands spread more, the IMU estimate drifts less
  joint_damping_time: 0.05     # s, kd = kp * this
  max_damping_offset: 0.03     # rad
  force_relax_rate: 0.0005     # m/(N s)
  max_tilt_correction: 0.15   # rad
  sag_feedforward: false
  max_feedforward: 0.25
  max_translation: 0.15       # m between poses
  max_yaw: 0.87               # rad between poses (45 deg + margin)
  goal_tolerance: 0.05        # m
# Shared by walking, crawl and joint_trajectory (controllers/servo_model.h).
servo:
  kp: [2000, 2500, 2500, 2500, 1500, 1500, 600]  # N m/rad, the model's position-servo gains
