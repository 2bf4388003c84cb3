
<mujoco model="facility">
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
    <geom name="floor" class="support" type="plane" pos="5 0 0" size="6.6 4.6 0.1"/>
    <geom name="wall_west" class="obstacle" pos="-1.1 0 0.6" size="0.1 4.2 0.6"/>
    <geom name="wall_east" class="obstacle" pos="11.1 0 0.6" size="0.1 4.2 0.6"/>
    <geom name="wall_south" class="obstacle" pos="5 -4.1 0.6" size="6 0.1 0.6"/>
    <geom name="wall_north" class="obstacle" pos="5 4.1 0.6" size="6 0.1 0.6"/>
    <geom name="step_1" class="stair" pos="6.15 -2.4 0.08333333333" size="0.15 0.6 0.08333333333"/>
    <geom name="step_2" class="stair" pos="6.45 -2.4 0.16666666667" size="0.15 0.6 0.16666666667"/>
    <geom name="step_3" class="stair" pos="6.75 -2.4 0.25" size="0.15 0.6 0.25"/>
    <geom name="step_4" class="stair" pos="7.05 -2.4 0.33333333333" size="0.15 0.6 0.33333333333"/>
    <geom name="step_5" class="stair" pos="7.35 -2.4 0.41666666667" size="0.15 0.6 0.41666666667"/>
    <geom name="stair_rail_south" class="handrail" fromto="6.0 -3.05 1.06666666667 7.5 -3.05 1.9"/>
    <geom name="stair_rail_south_top" class="handrail" fromto="7.5 -3.05 1.9 8.1 -3.05 1.9"/>
    <geom name="stair_rail_north" class="handrail" fromto="6.0 -1.75 1.06666666667 7.5 -1.75 1.9"/>
    <geom name="stair_rail_north_top" class="handrail" fromto="7.5 -1.75 1.9 8.1 -1.75 1.9"/>
    <geom name="stair_post_south_bottom" class="obstacle" type="cylinder" size="0.025"
          fromto="6.0 -3.05 0 6.0 -3.05 1.04"/>
    <geom name="stair_post_north_bottom" class="obstacle" type="cylinder" size="0.025"
          fromto="6.0 -1.75 0 6.0 -1.75 1.04"/>
    <geom name="stair_post_south_top" class="obstacle" type="cylinder" size="0.025"
          fromto="8.1 -3.05 1.0 8.1 -3.05 1.875"/>
    <geom name="stair_post_north_top" class="obstacle" type="cylinder" size="0.025"
          fromto="8.1 -1.75 1.0 8.1 -1.75 1.875"/>
    <geom name="mid_platform" class="support" pos="9.25 0 0.5" size="1.75 4 0.5"/>
    <geom name="top_platform" class="support" pos="9.75 2.5 1.9" size="1.25 1.5 0.9"/>
    <geom name="rung_1" class="rung" fromto="9.2 0.82 1.3 9.8 0.82 1.3"/>
    <geom name="rung_2" class="rung" fromto="9.2 0.82 1.6 9.8 0.82 1.6"/>
    <geom name="rung_3" class="rung" fromto="9.2 0.82 1.9 9.8 0.82 1.9"/>
    <geom name="rung_4" class="rung" fromto="9.2 0.82 2.2 9.8 0.82 2.2"/>
    <geom name="rung_5" class="rung" fromto="9.2 0.82 2.5 9.8 0.82 2.5"/>
    <geom name="rung_6" class="rung" fromto="9.2 0.82 2.8 9.8 0.82 2.8"/>
    <geom name="stile_west" class="handrail" fromto="9.18 0.82 1.0 9.18 0.82 3.8"/>
    <geom name="stile_east" class="handrail" fromto="9.82 0.82 1.0 9.82 0.82 3.8"/>
    <geom name="grab_rail_west" class="handrail" fromto="9.18 0.82 3.8 9.18 1.6 3.8"/>
    <geom name="grab_rail_east" class="handrail" fromto="9.82 0.82 3.8 9.82 1.6 3.8"/>
    <geom name="grab_post_west" class="handrail" fromto="9.18 1.6 2.8 9.18 1.6 3.8"/>
    <geom name="grab_post_east" class="handrail" fromto="9.82 1.6 2.8 9.82 1.6 3.8"/>
    <geom name="crawl_band" class="crawl_zone" pos="4.5 0 0.005" size="0.5 4 0.005"/>
    <geom name="crawl_patch" class="crawl_zone" pos="1.5 0 0.005" size="0.5 1.05 0.005"/>
    <site name="goal_mid" class="world" pos="9.5 -1.8 1.0"/>
    <site name="goal_top" class="world" pos="10.2 2.6 2.8"/>
  </worldbody>
</mujoco>
