<!-- A world that is not in worlds/ (tests only): flat floor and one post 0.30 m high on the
     straight line from the origin to the goal, lower than the planner's standing body box
     (0.35 m above the feet). A planned walk used to straddle it and a knee hit it.
     MuJoCo 2.2.2, z up, m. -->
<mujoco model="low_post">
  <include file="../../../worlds/common/world_common.xml"/>
  <include file="../../../models/mhi_humanoid.xml"/>
  <worldbody>
    <light name="sun" directional="true" pos="0 0 10" dir="-0.3 0.2 -1" diffuse="0.6 0.6 0.6"/>
    <geom name="floor" class="support" type="plane" size="5 5 0.1" material="world_floor"/>
    <geom name="post" class="obstacle" type="cylinder" size="0.03 0.15" pos="1.5 0 0.15"/>
    <site name="goal_ahead" class="world" pos="3 0 0"/>
  </worldbody>
</mujoco>
