
<mujoco model="flat">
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
    <site name="goal_ahead" class="world" pos="3 0 0"/>
  </worldbody>
</mujoco>
