# Ladder controller on the hook latch (controllers/ladder_controller.h, "Hook loads"): the load
# redistribution and unload phase that the defaults (ladder.yaml) leave off. With these, and the
# feet hooked toe up on the rungs (the fixture generator's --foot-tilt -0.5), the mount + climb of
# ladder_climb executes on the hook latch on 20 of seeds 0-19 (19 with hold_axial 0); on the
# declared pin they overload hooks (the pin holds what a hook would let go of). README, Reliability.
ladder:
  hold_gain: 0.0005          # m/(N s), hold target moved by its hook's load error
  hold_load: 100.0           # N, each holding hook's load into it, at least
  hold_friction_angle: 0.0   # rad, sector not widened: the loads kept between tip and bar
  hold_axial: 0.3            # along the bar at most 0.3 x the load across it (friction: 0.5)
  max_hold_offset: 0.1       # m
  unload_time: 1.0           # s, a limb's load to zero before it lets go
  rehook_angle: 0.3          # rad, the mount's steep hand hooks re-hooked once the climb starts
