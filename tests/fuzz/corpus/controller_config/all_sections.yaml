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
  com_inward_offset: 0.01 # m
  com_kp: 0.3
  com_ki: 1.0             # 1/s
  com_kd: 0.3             # s
  max_com_correction: 0.06
  ankle_kp: 0.8
  ankle_kd: 0.08
  hip_kp: 0.4
  hip_kd: 0.04
  max_tilt_correction: 0.2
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
# Crawling (controllers/crawl_controller.h): statically stable creep on all fours. Missing keys
# keep the defaults (`hmp config dump` lists every key with its unit, range and meaning).
crawl:
  lift_height: 0.06           # m, swing clearance
  shift_time: 0.9             # s, COM to the centroid of the next support triangle
  swing_time: 1.0             # s
  land_time: 0.15             # s
  body_time: 1.2              # s, body onto the last pose
  final_hold_time: 1.0        # s
  max_cycle_translation: 0.10 # m per creep cycle
  max_cycle_yaw: 0.3927       # rad per creep cycle (22.5 deg)
  com_kp: 0.3
  com_ki: 1.0                 # 1/s
  max_com_correction: 0.05    # m
  tilt_kp: 0.8
  max_tilt_correction: 0.15   # rad
  sag_feedforward: true
  max_feedforward: 0.25
  max_translation: 0.15       # m between poses
  max_yaw: 0.87               # rad between poses (45 deg + margin)
  goal_tolerance: 0.05        # m
# Ladder controller (controllers/ladder_controller.h): the defaults. Units: s, m, rad.
ladder:
  release_time: 0.3
  lift_time: 0.8
  move_time: 1.5
  seat_time: 0.8
  settle_time: 0.5
  latch_timeout: 1.5
  torso_time: 1.5
  torso_speed: 0.15      # m/s, longer torso shifts take longer than torso_time
  handover_time: 0.5     # s, an arrived limb goes over from the measured to the commanded torso
  across_rise: 0.06      # m, long sideways hook moves go this much higher (over bar ends)
  clearance: 0.06        # hook above the bar while it moves
  standoff: 0.08         # hook away from the ladder while it moves
  torso_back: 0.6        # torso frame behind the mean hook target (knees clear of the rungs)
  torso_up: -0.15        # torso frame above the mean hook target
  reach_tolerance: 0.03
  max_limb_step: 0.75
  max_hook_correction: 0.06  # m, clamp of a re-seat's move by the measured miss
  torso_gain: 1.0            # torso pose error into the holding limbs' torso command
  torso_integral_gain: 1.0   # 1/s
  torso_damping: 0.2         # s, torso velocity out of it
  max_torso_correction: 0.1  # m / rad, on the integral
  latch_retries: 2           # re-seats of a hook that did not latch
# Joint trajectory controller (controllers/joint_trajectory_controller.h): the defaults.
# Pass a file like this with `hmp execute ... --controller-config F.yaml`; missing keys keep
# their defaults. Units: rad, s, m.
joint_trajectory:
  velocity_fraction: 0.5       # of each joint's URDF velocity limit, at the min-jerk peak
  min_duration: 0.4            # s per waypoint when the path gives none
  error_gain: 2.0              # proportional correction of the measured tracking error (stairs need 2)
  max_correction: 0.15         # rad
  balance_ankle_kp: 0.8        # legs-only support: ankle correction per rad of torso tilt error
  balance_ankle_kd: 0.08
  balance_hip_kp: 0.4
  balance_hip_kd: 0.04
  max_balance_correction: 0.2  # rad
  balance_com_gain: 1.0        # COM error (URDF FK, measured vs planned) as an equivalent lean
  swing_placement: true        # swing sole to its planned world pose from the measured torso
  max_swing_correction: 0.3    # rad per joint
  swing_release_time: 0.5      # s, fade-out after touch-down
  joint_tolerance: 0.05        # rad, final joints
  root_position_tolerance: 0.10     # m, final torso vs the last root
  root_orientation_tolerance: 0.20  # rad
  settle_velocity: 0.2         # rad/s and m/s: at rest
  settle_timeout: 4.0          # s after the last waypoint's time
  abort_root_distance: 0.35    # m, measured torso vs planned root: tracking_error
  max_root_step: 0.45          # m, root move between consecutive waypoints
  limit_margin: 0.001          # rad
# Standing balance (controllers/stand_controller.h). Corrections are added to the held posture.
stand:
  ankle_kp: 0.8       # rad of ankle correction per rad of torso tilt
  ankle_kd: 0.08      # rad per rad/s of tilt rate
  hip_kp: 0.4
  hip_kd: 0.04
  max_correction: 0.25  # rad
# Shared by walking, crawl and joint_trajectory (controllers/servo_model.h).
servo:
  kp: [2000, 2500, 2500, 2500, 1500, 1500, 600]
