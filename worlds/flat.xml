<!-- Flat floor. The robot's keyframes place it at the origin facing +x. MuJoCo 2.2.2, z up, m. -->
<mujoco model="flat">
  <include file="common/world_common.xml"/>
  <include file="../models/mhi_humanoid.xml"/>
  <worldbody>
    <light name="sun" directional="true" pos="0 0 10" dir="-0.3 0.2 -1" diffuse="0.6 0.6 0.6"
           specular="0.2 0.2 0.2" castshadow="true"/>
    <!-- The plane collides everywhere; its size (10 m x 10 m) is the walkable area for the planner. -->
    <geom name="floor" class="support" type="plane" size="5 5 0.1" material="world_floor"/>
    <site name="goal_ahead" class="world" pos="3 0 0"/>
    <camera name="overview" pos="-4 -4 3.5" xyaxes="0.625 -0.781 0 0.331 0.265 0.906"/>
    <camera name="side" pos="1.5 -5 1.2" xyaxes="1 0 0 0 0.1 0.995"/>
  </worldbody>
</mujoco>
