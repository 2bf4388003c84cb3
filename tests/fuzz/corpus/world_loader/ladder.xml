
<mujoco model="ladder">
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
    <geom name="platform" class="support" pos="2.43 0 1.05" size="1.25 1.5 1.05"/>
    <geom name="rung_1" class="rung" fromto="1.0 -0.3 0.3 1.0 0.3 0.3"/>
    <geom name="rung_2" class="rung" fromto="1.0 -0.3 0.6 1.0 0.3 0.6"/>
    <geom name="rung_3" class="rung" fromto="1.0 -0.3 0.9 1.0 0.3 0.9"/>
    <geom name="rung_4" class="rung" fromto="1.0 -0.3 1.2 1.0 0.3 1.2"/>
    <geom name="rung_5" class="rung" fromto="1.0 -0.3 1.5 1.0 0.3 1.5"/>
    <geom name="rung_6" class="rung" fromto="1.0 -0.3 1.8 1.0 0.3 1.8"/>
    <geom name="rung_7" class="rung" fromto="1.0 -0.3 2.1 1.0 0.3 2.1"/>
    <geom name="stile_left" class="handrail" fromto="1.0 0.32 0 1.0 0.32 3.1"/>
    <geom name="stile_right" class="handrail" fromto="1.0 -0.32 0 1.0 -0.32 3.1"/>
    <geom name="grab_bar" class="handrail" fromto="1.45 -0.55 2.9 1.45 0.55 2.9"/>
    <geom name="grab_post_left" class="handrail" fromto="1.45 0.55 2.1 1.45 0.55 2.9"/>
    <geom name="grab_post_right" class="handrail" fromto="1.45 -0.55 2.1 1.45 -0.55 2.9"/>
    <site name="goal_platform" class="world" pos="2.8 0 2.1"/>
  </worldbody>
</mujoco>
