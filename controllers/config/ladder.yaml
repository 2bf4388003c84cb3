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
  # Hook loads (off here; controllers/config/ladder_hook.yaml turns them on for the hook latch)
  hold_gain: 0.0             # m/(N s), hold target moved by its hook's load error; 0: off
  hold_load: 100.0           # N, each holding hook's load into it, at least
  hold_friction_angle: 0.2   # rad, the hook's load sector widened by this much
  hold_axial: 0.3            # load along the bar / across it, at most
  max_hold_offset: 0.1       # m, hold target from where the hook latched
  unload_time: 0.0           # s, a limb's load to zero before it lets go; 0: at once
  sole_friction: 0.4         # standing sole's load, horizontal / vertical, at most
  rehook_angle: 0.0          # rad, a hook asked to turn more than this is re-hooked; 0: never
