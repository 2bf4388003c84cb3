<!-- A world that is not in worlds/ (tests only): flat floor, and two handrails at shoulder height
     (1.3 m) 0.54 m apart, 1 m long, on the straight way from the origin to the goal. The robot's
     shoulders (0.66 m) do not pass between them facing the goal; turned sideways it does.
     MuJoCo 2.2.2, z up, m. -->
<mujoco model="rail_gap">
  <include file="../../../worlds/common/world_common.xml"/>
  <include file="../../../models/mhi_humanoid.xml"/>
  <worldbody>
    <light name="sun" directional="true" pos="0 0 10" dir="-0.3 0.2 -1" diffuse="0.6 0.6 0.6"/>
    <geom name="floor" class="support" type="plane" size="5 5 0.1" material="world_floor"/>
    <geom name="rail_left" class="handrail" fromto="1.0 0.27 1.3 2.0 0.27 1.3"/>
    <geom name="rail_right" class="handrail" fromto="1.0 -0.27 1.3 2.0 -0.27 1.3"/>
    <site name="goal_ahead" class="world" pos="3 0 0"/>
  </worldbody>
</mujoco>
