# Walking (controllers/walking_controller.h): quasi-static weight shifting. Missing keys keep the
# defaults (`hmp config dump` lists every key with its unit, range and meaning).
walking:
  torso_height: 0.86      # m, torso frame above the soles while walking
  lift_height: 0.05       # m, swing clearance
  lower_time: 1.5         # s
  shift_time: 1.5         # s, COM onto the pivot sole
  hold_time: 0.3          # s
  swing_time: 1.4         # s
  land_time: 0.3          # s
  final_time: 1.2         # s
  final_hold_time: 1.5    # s
  com_inward_offset: 0.02 # m, single support: keeps more of the sole's outer half (push recovery)
  com_kp: 0.3
  com_ki: 1.0             # 1/s
  com_kd: 0.3             # s
  max_com_correction: 0.06
  ankle_kp: 0.8
  ankle_kd: 0.08
  hip_kp: 0.4
  hip_kd: 0.04
  max_tilt_correction: 0.2
  ankle_com_damping: 0.3       # s, COM velocity error (over its height) as an ankle lean
  # Push recovery (walking_controller.h, WalkingConfig::push_recovery): capture-point driven.
  push_recovery: true
  sole_half_length: 0.12      # m, the sole plate is 0.24 x 0.13
  sole_half_width: 0.065      # m
  com_integral_band: 0.01     # m, anti-windup: a push's error must not wind the COM integral up
  recovery_cp_margin: 0.0     # m, xi this close to the stance sole's inner/front/back edge: land
  recovery_swing_time: 0.45   # s, early landing (xi diverges with omega ~3.3 1/s)
  max_step_adjustment: 0.10   # m, bound on a recovery step's distance from its planned footprint
  sag_feedforward: true
  max_feedforward: 0.25
  feedforward_scale: 0.8  # fraction of the modelled sag fed forward (over-compensation tips it)
  joint_damping_time: 0.01  # s, extra leg joint damping through the servos
  max_step_length: 0.30   # m, active foot from its nominal spot beside the pivot
  max_relative_yaw: 0.5236  # rad
  max_swing_yaw: 1.0472     # rad
  max_reanchor_shift: 0.10  # m, measured vs planned start (pivot sole) still re-anchored
  max_reanchor_yaw: 0.1745  # rad (10 deg)
  reanchor_fade_waypoints: 6  # the start correction fades out over this many waypoints
  goal_tolerance: 0.05    # m
# Shared by walking, crawl and joint_trajectory (controllers/servo_model.h).
servo:
  kp: [2000, 2500, 2500, 2500, 1500, 1500, 600]  # N m/rad, the model's position-servo gains
