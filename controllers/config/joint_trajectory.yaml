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
  balance_com_lead: 0.3        # s, the COM error taken ahead by its velocity error (1/omega)
  support_fade_time: 0.5       # s, legs-only terms fade as the arms touch or leave the world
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
  push_recovery: false         # plan time to a double-support waypoint on a push (header; off: README)
  recovery_trigger: 0.05       # m, capture error on one leg
  recovery_rate: 2.0           # plan s per s
  resume_error: 0.04           # m, calm: COM error below this
  calm_speed: 0.05             # m/s, calm: COM velocity error below this
  resume_hold: 0.5             # s of calm before the plan runs again or a sole lifts off
  max_pause: 3.0               # s
