<!-- Shared by every world in worlds/: semantic geom classes, world materials, lighting defaults.
     Included by path relative to the world file: <include file="common/world_common.xml"/>.
     MuJoCo 2.2.2. z up, metres.

     Semantics live in the geom class. mjModel drops class names, so each class also writes a code
     into geom_user[0] (needs <size nuser_geom="1"/>), which sim/world_loader.cc reads:
       support=1 stair=2 rung=3 handrail=4 crawl_zone=5 obstacle=6 (robot geoms keep 0).
     Collision bits: world contype=1 conaffinity=2, robot contype=2 conaffinity=1, so the robot
     touches the world, and neither the world nor the robot collides with itself. -->
<mujoco model="world_common">
  <size nuser_geom="1"/>
  <visual>
    <headlight ambient="0.25 0.25 0.25" diffuse="0.45 0.45 0.45" specular="0.1 0.1 0.1"/>
  </visual>
  <asset>
    <texture name="world_sky" type="skybox" builtin="gradient" rgb1="0.55 0.7 0.9" rgb2="0.08 0.1 0.15"
             width="512" height="3072"/>
    <texture name="world_floor_tex" type="2d" builtin="checker" rgb1="0.32 0.35 0.38"
             rgb2="0.42 0.45 0.48" mark="edge" markrgb="0.55 0.58 0.6" width="512" height="512"/>
    <texture name="world_grid_tex" type="2d" builtin="checker" rgb1="0.6 0.6 0.58"
             rgb2="0.66 0.66 0.64" width="256" height="256"/>
    <material name="world_floor" texture="world_floor_tex" texrepeat="1 1" texuniform="true"
              reflectance="0.1"/>
    <material name="world_concrete" texture="world_grid_tex" texrepeat="2 2" texuniform="true"
              rgba="0.85 0.85 0.82 1"/>
    <material name="world_stair" rgba="0.72 0.72 0.7 1"/>
    <material name="world_metal_yellow" rgba="0.95 0.75 0.1 1" specular="0.6" shininess="0.6"/>
    <material name="world_metal_orange" rgba="0.9 0.45 0.1 1" specular="0.6" shininess="0.6"/>
    <material name="world_obstacle" rgba="0.55 0.5 0.45 1"/>
    <material name="world_hazard" rgba="0.6 0.15 0.85 0.45" emission="0.3"/>
  </asset>
  <default>
    <default class="world">
      <geom contype="1" conaffinity="2" group="0" condim="3" friction="1 0.005 0.0001"/>
      <site group="2" type="sphere" size="0.08" rgba="0.1 0.9 0.2 0.6"/>
      <default class="support">
        <geom user="1" type="box" material="world_concrete"/>
      </default>
      <default class="stair">
        <geom user="2" type="box" material="world_stair"/>
      </default>
      <default class="rung">
        <geom user="3" type="cylinder" size="0.02" material="world_metal_yellow"/>
      </default>
      <default class="handrail">
        <geom user="4" type="cylinder" size="0.02" material="world_metal_orange"/>
      </default>
      <!-- Semantic only: drawn, never touched. A thin box on the floor it marks. -->
      <default class="crawl_zone">
        <geom user="5" type="box" contype="0" conaffinity="0" material="world_hazard"/>
      </default>
      <default class="obstacle">
        <geom user="6" type="box" material="world_obstacle"/>
      </default>
    </default>
  </default>
</mujoco>
