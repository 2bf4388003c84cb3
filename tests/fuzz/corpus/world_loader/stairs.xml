
<mujoco model="stairs">
  <size nuser_geom="1"/>
  <default>
    <default class="world">
      <geom contype="1" conaffinity="2" condim="3"/>
      <site type="sphere" size="0.08"/>
      <default class="support"><geom user="1" type="box"/></default>
      <default class="stair"><geom user="2" type="box"/></default>
      <default class="rung"><geom user="3" type="cylinder" size="0.02"/></default>
      <default class="handrail"><geom user="4" type="cylinder" size="0.02"/></default>
      <default class="crawl_zone"><geom user="5" type="box" contype="0" conaffinity="0"/></default>
      <default class="obstacle"><geom user="6" type="box"/></default>
    </default>
  </default>
  <worldbody>
    <geom name="floor" class="support" type="plane" size="5 5 0.1"/>
    <geom name="step_1" class="stair" pos="1.15 0 0.08333333333" size="0.15 0.6 0.08333333333"/>
    <geom name="step_2" class="stair" pos="1.45 0 0.16666666667" size="0.15 0.6 0.16666666667"/>
    <geom name="step_3" class="stair" pos="1.75 0 0.25" size="0.15 0.6 0.25"/>
    <geom name="step_4" class="stair" pos="2.05 0 0.33333333333" size="0.15 0.6 0.33333333333"/>
    <geom name="step_5" class="stair" pos="2.35 0 0.41666666667" size="0.15 0.6 0.41666666667"/>
    <geom name="landing" class="support" pos="3.5 0 0.5" size="1.0 1.5 0.5"/>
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
  </worldbody>
</mujoco>
