# hmp tune: best of 30 evaluations (record 17 of docs/tune/tune.jsonl)
# A record of that run (2026-12): every key of then is written, so passed as --controller-config
# it restores the defaults of then, e.g. the crawl's tilt_kp 0.8 and sag_feedforward true (both
# off by default since 2026-12-23); keys added since keep today's defaults.
# hmp controller configuration (controllers/config_schema.h); read by --controller-config.
# Every key: value  # unit, range: meaning. Missing keys keep their defaults.
walking:
  torso_height: 0.86  # m, [0.6, 0.93]: torso frame above the soles while walking
  lift_height: 0.05  # m, [0.005, 0.2]: swing foot clearance
  lower_time: 1.5  # s, [0.1, 10]: from the start posture down to torso_height
  shift_time: 1.6619513485707738  # s, [0.1, 10]: COM onto the pivot foot
  hold_time: 0.3  # s, [0, 5]: settle before lift-off
  swing_time: 1.4  # s, [0.2, 10]: lift, move, land
  land_time: 0.3  # s, [0, 5]: both feet down before the next weight shift
  final_time: 1.2  # s, [0.1, 10]: COM back between the feet
  final_hold_time: 1.5  # s, [0, 10]: settle before judging success
  com_inward_offset: 0.01  # m, [-0.05, 0.05]: COM target in single support, towards the other foot
  com_kp: 0.3  # m/m, [0, 5]: torso correction per m of COM error
  com_ki: 1  # 1/s, [0, 10]: integral of the COM correction
  com_kd: 0.410064273393722  # s, [0, 5]: torso correction per m/s of COM velocity error
  max_com_correction: 0.06  # m, [0, 0.2]: clamp on the torso correction
  ankle_kp: 0.9548204033332373  # rad/rad, [0, 5]: ankle correction per rad of torso tilt
  ankle_kd: 0.08  # s, [0, 1]: ankle correction per rad/s of tilt rate
  hip_kp: 0.4  # rad/rad, [0, 5]: hip correction per rad of torso tilt
  hip_kd: 0.04  # s, [0, 1]: hip correction per rad/s of tilt rate
  max_tilt_correction: 0.2  # rad, [0, 0.5]: clamp on the tilt corrections
  sag_feedforward: true  # true|false: static servo-sag feedforward from the planned load
  max_feedforward: 0.25  # rad, [0, 0.5]: clamp of the feedforward per joint
  feedforward_scale: 0.805281297445704  # [0, 1.5]: fraction of the modelled sag fed forward (over 1 tips the stance)
  joint_damping_time: 0.01  # s, [0, 0.1]: leg joint velocity feedback through the servos (damping = kp * this)
  nominal_width: 0.22  # m, [0.14, 0.4]: sole-to-sole distance of the stance
  max_step_length: 0.3  # m, [0, 0.6]: active foot from its nominal spot beside the pivot (reach check)
  min_foot_separation: 0.14  # m, [0.05, 0.4]: lateral, in the pivot's frame
  max_foot_separation: 0.4  # m, [0.15, 0.8]: lateral, in the pivot's frame
  max_relative_yaw: 0.5236  # rad, [0, 1.570796326794895]: active foot heading vs the pivot's
  max_swing_yaw: 1.0472  # rad, [0, 3.14159265358979]: heading change of the swinging foot
  max_step_height: 0.03  # m, [0, 0.2]: sole height difference (even terrain)
  pivot_tolerance: 0.05  # m, [0, 0.5]: pivot foot vs where that foot is
  pivot_yaw_tolerance: 0.15  # rad, [0, 1]: pivot heading vs that foot's
  max_reanchor_shift: 0.1  # m, [0, 0.5]: measured vs planned start sole still re-anchored
  max_reanchor_yaw: 0.1745  # rad, [0, 1]: the same for the heading
  reanchor_fade_waypoints: 6  # [1, 100]: waypoints over which the start correction fades out
  final_correction_distance: 0.015  # m, [0, 0.5]: a final foot further than this from its planned pose steps onto it
  final_correction_yaw: 0.035  # rad, [0, 1]: the same for the heading
  max_final_corrections: 2  # [0, 10]: rounds of final correction steps
  goal_tolerance: 0.05  # m, [0.001, 1]: COM xy to the last feet mid-point
  timeout_factor: 1.5  # [1, 10]: allowed time = factor * planned + margin
  timeout_margin: 10  # s, [0, 600]: see timeout_factor
crawl:
  lift_height: 0.06  # m, [0.005, 0.2]: swing sole clearance
  shift_time: 0.9  # s, [0.1, 10]: COM into the next support triangle
  swing_time: 1  # s, [0.2, 10]: one limb up, across and down
  land_time: 0.15  # s, [0, 5]: all four down before the next shift
  body_time: 1.2  # s, [0.1, 10]: body onto the last pose after its four limbs
  final_hold_time: 1  # s, [0, 10]: settle before judging success
  max_cycle_translation: 0.1  # m, [0.01, 0.3]: body translation per creep cycle
  max_cycle_yaw: 0.3927  # rad, [0.01, 1.570796326794895]: body turn per creep cycle
  com_kp: 0.3  # m/m, [0, 5]: body correction per m of COM error
  com_ki: 1  # 1/s, [0, 10]: integral of the COM correction
  max_com_correction: 0.05  # m, [0, 0.2]: clamp on the body correction
  tilt_kp: 0.8  # rad/rad, [0, 5]: body counter-rotation per rad of tilt
  max_tilt_correction: 0.15  # rad, [0, 0.5]: clamp on the counter-rotation
  sag_feedforward: true  # true|false: static servo-sag feedforward from the planned load
  max_feedforward: 0.25  # rad, [0, 0.5]: clamp of the feedforward per joint
  max_translation: 0.15  # m, [0, 0.5]: between consecutive poses (reach check)
  max_yaw: 0.87  # rad, [0, 3.14159265358979]: between consecutive poses
  max_height_change: 0.05  # m, [0, 0.5]: COM height between consecutive poses
  start_tolerance: 0.08  # m, [0, 0.5]: robot COM to where the first pose starts
  goal_tolerance: 0.05  # m, [0.001, 1]: measured COM xy to the last pose
  timeout_factor: 1.5  # [1, 10]: allowed time = factor * planned + margin
  timeout_margin: 10  # s, [0, 600]: see timeout_factor
ladder:
  release_time: 0.3  # s, [0, 5]: after a release before the limb moves
  lift_time: 0.8  # s, [0.1, 10]: hook out of its bar
  move_time: 1.5  # s, [0.1, 10]: hook to before-above its target
  seat_time: 0.8  # s, [0.1, 10]: hook onto its target
  settle_time: 0.5  # s, [0, 5]: after seating before latching
  latch_timeout: 1.5  # s, [0.1, 10]: latch requests before a re-seat
  torso_time: 1.5  # s, [0.1, 10]: torso shift between limb moves (at least)
  torso_speed: 0.15  # m/s, [0.01, 1]: longer torso shifts take longer
  handover_time: 0.5  # s, [0, 5]: an arrived limb goes over from the measured to the commanded torso
  across_rise: 0.06  # m, [0, 0.3]: long sideways hook moves go this much higher
  clearance: 0.06  # m, [0, 0.3]: hook above the bar while it moves
  standoff: 0.08  # m, [0, 0.3]: hook away from the ladder while it moves
  torso_back: 0.6  # m, [0, 1.2]: torso frame behind the mean hook target
  torso_up: -0.15  # m, [-0.8, 0.8]: torso frame above the mean hook target
  reach_tolerance: 0.03  # m, [0.001, 0.2]: hook site to target at the end
  max_limb_step: 0.75  # m, [0.1, 2]: one limb's target change (reach check)
  max_hook_correction: 0.06  # m, [0, 0.2]: clamp of a re-seat's move by the measured miss
  torso_gain: 1  # m/m, [0, 5]: torso pose error into the holding limbs
  torso_integral_gain: 1  # 1/s, [0, 10]: integral of the torso pose error
  torso_damping: 0.2  # s, [0, 2]: torso velocity out of the torso command
  max_torso_correction: 0.1  # m, [0, 0.5]: clamp on the torso integral (m, rad)
  latch_retries: 2  # [0, 10]: re-seats of a hook that did not latch
joint_trajectory:
  velocity_fraction: 0.5  # [0.05, 1]: of each joint's velocity limit, at the min-jerk peak
  min_duration: 0.4  # s, [0.01, 10]: per waypoint when none is given
  error_gain: 2  # rad/rad, [0, 10]: proportional correction of the tracking error (stairs need 2)
  max_correction: 0.15  # rad, [0, 0.5]: clamp per joint correction
  balance_ankle_kp: 0.8  # rad/rad, [0, 5]: legs-only support: ankle correction per rad of tilt error
  balance_ankle_kd: 0.08  # s, [0, 1]: per rad/s of tilt rate
  balance_hip_kp: 0.4  # rad/rad, [0, 5]: hip correction per rad of tilt
  balance_hip_kd: 0.04  # s, [0, 1]: per rad/s of tilt rate
  max_balance_correction: 0.2  # rad, [0, 0.5]: clamp per joint
  balance_com_gain: 1  # [0, 5]: COM error (measured vs planned) as an equivalent lean
  sag_feedforward: true  # true|false: servo-sag feedforward of the legs in legs-only support
  max_feedforward: 0.25  # rad, [0, 0.5]: clamp of the feedforward
  swing_placement: true  # true|false: swing sole to its planned world pose from the measured torso
  max_swing_correction: 0.3  # rad, [0, 1]: clamp per joint
  swing_release_time: 0.5  # s, [0, 5]: fade-out after touch-down
  joint_tolerance: 0.05  # rad, [0.001, 1]: final joints (max)
  root_position_tolerance: 0.1  # m, [0.001, 1]: final torso vs the last root
  root_orientation_tolerance: 0.2  # rad, [0.001, 3.14159265358979]: final torso orientation vs the last root
  settle_velocity: 0.2  # rad/s, m/s, [0.001, 5]: at rest below this
  settle_timeout: 4  # s, [0, 60]: after the last waypoint's time
  abort_root_distance: 0.35  # m, [0.01, 5]: measured vs planned torso: tracking_error
  max_root_step: 0.45  # m, [0.01, 5]: root move between consecutive waypoints
  limit_margin: 0.001  # rad, [0, 0.1]: joint targets may exceed the range by this much
stand:
  ankle_kp: 0.8  # rad/rad, [0, 5]: ankle correction per rad of torso tilt
  ankle_kd: 0.08  # s, [0, 1]: per rad/s of tilt rate
  hip_kp: 0.4  # rad/rad, [0, 5]: hip correction per rad of torso tilt
  hip_kd: 0.04  # s, [0, 1]: per rad/s of tilt rate
  max_correction: 0.25  # rad, [0, 0.5]: clamp on each joint's correction
servo:
  kp: [2000, 2500, 2500, 2500, 1500, 1500, 600]  # N m/rad, [1, 100000]: position-servo gains per limb joint, hip yaw to ankle yaw (the MJCF's)
