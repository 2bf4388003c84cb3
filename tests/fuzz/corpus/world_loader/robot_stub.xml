<mujoco model="robot_stub">
  <size nuser_geom="1"/>
  <default>
    <default class="world">
      <geom contype="1" conaffinity="2"/>
      <default class="support"><geom user="1" type="box"/></default>
      <default class="obstacle"><geom user="6" type="box"/></default>
    </default>
  </default>
  <worldbody>
    <geom name="floor" class="support" type="plane" size="5 5 0.1"/>
    <body name="box_stack" pos="2 0 0">
      <geom name="crate" class="obstacle" pos="0 0 0.2" size="0.2 0.2 0.2"/>
    </body>
    <body name="torso" pos="0 0 0.9">
      <freejoint/>
      <geom name="torso_geom" type="capsule" size="0.1 0.3" contype="2" conaffinity="1"/>
      <body name="left_thigh" pos="0 0.1 -0.3">
        <joint name="left_hip" type="hinge" axis="0 1 0"/>
        <geom type="capsule" size="0.05 0.2" contype="2" conaffinity="1"/>
      </body>
    </body>
    <site name="goal_ahead" pos="3 0 0"/>
  </worldbody>
</mujoco>
