<!-- Stairs: 6 risers of 1/6 m, 5 treads of 0.30 m, 1.2 m wide (y in [-0.6, 0.6]), first riser at
     x = 1.0, up to a landing at z = 1.0 (x in [2.5, 4.5], y in [-1.5, 1.5]). Handrails both sides
     (y = +-0.65), 0.9 m above the tread noses, continuing 0.6 m level over the landing.
     MuJoCo 2.2.2, z up, m. -->
<mujoco model="stairs">
  <include file="common/world_common.xml"/>
  <include file="../models/mhi_humanoid.xml"/>
  <worldbody>
    <light name="sun" directional="true" pos="0 0 10" dir="-0.3 0.2 -1" diffuse="0.6 0.6 0.6"
           specular="0.2 0.2 0.2" castshadow="true"/>
    <geom name="floor" class="support" type="plane" size="5 5 0.1" material="world_floor"/>
    <!-- Each step is a solid block from the floor to its tread: step k spans
         x in [1.0 + 0.3 (k-1), 1.0 + 0.3 k], top at k/6. -->
    <geom name="step_1" class="stair" pos="1.15 0 0.08333333333" size="0.15 0.6 0.08333333333"/>
    <geom name="step_2" class="stair" pos="1.45 0 0.16666666667" size="0.15 0.6 0.16666666667"/>
    <geom name="step_3" class="stair" pos="1.75 0 0.25" size="0.15 0.6 0.25"/>
    <geom name="step_4" class="stair" pos="2.05 0 0.33333333333" size="0.15 0.6 0.33333333333"/>
    <geom name="step_5" class="stair" pos="2.35 0 0.41666666667" size="0.15 0.6 0.41666666667"/>
    <geom name="landing" class="support" pos="3.5 0 0.5" size="1.0 1.5 0.5"/>
    <!-- Rails: from above the first nose (x 1.0, z 1/6 + 0.9) to above the landing edge
         (x 2.5, z 1.9), then level to x 3.1. -->
    <geom name="rail_left" class="handrail" fromto="1.0 0.65 1.06666666667 2.5 0.65 1.9"/>
    <geom name="rail_left_top" class="handrail" fromto="2.5 0.65 1.9 3.1 0.65 1.9"/>
    <geom name="rail_right" class="handrail" fromto="1.0 -0.65 1.06666666667 2.5 -0.65 1.9"/>
    <geom name="rail_right_top" class="handrail" fromto="2.5 -0.65 1.9 3.1 -0.65 1.9"/>
    <geom name="rail_post_left_bottom" class="obstacle" type="cylinder" size="0.025"
          fromto="1.0 0.65 0 1.0 0.65 1.04"/>
    <geom name="rail_post_right_bottom" class="obstacle" type="cylinder" size="0.025"
          fromto="1.0 -0.65 0 1.0 -0.65 1.04"/>
    <geom name="rail_post_left_top" class="obstacle" type="cylinder" size="0.025"
          fromto="3.1 0.65 1.0 3.1 0.65 1.875"/>
    <geom name="rail_post_right_top" class="obstacle" type="cylinder" size="0.025"
          fromto="3.1 -0.65 1.0 3.1 -0.65 1.875"/>
    <site name="goal_landing" class="world" pos="3.8 0 1.0"/>
    <camera name="overview" pos="-1.5 -4.5 3.5" xyaxes="0.772 -0.635 0 0.267 0.325 0.907"/>
    <camera name="side" pos="2.0 -5.5 1.5" xyaxes="1 0 0 0 0.126 0.992"/>
  </worldbody>
</mujoco>
