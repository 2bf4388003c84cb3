
<mujoco model="crawl">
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
    <geom name="floor" class="support" type="plane" pos="1 0 0" size="5 4 0.1"/>
    <geom name="passage_wall_left" class="obstacle" pos="2.25 0.9 0.55" size="1.25 0.1 0.55"/>
    <geom name="passage_wall_right" class="obstacle" pos="2.25 -0.9 0.55" size="1.25 0.1 0.55"/>
    <geom name="ceiling" class="obstacle" pos="2.25 0 1.05" size="1.25 1.0 0.05"/>
    <geom name="front_wall_left" class="obstacle" pos="0.9 2.5 1.0" size="0.1 1.5 1.0"/>
    <geom name="front_wall_right" class="obstacle" pos="0.9 -2.5 1.0" size="0.1 1.5 1.0"/>
    <geom name="crawl_passage" class="crawl_zone" pos="2.25 0 0.005" size="1.25 0.8 0.005"/>
    <site name="goal_exit" class="world" pos="4.5 0 0"/>
  </worldbody>
</mujoco>
