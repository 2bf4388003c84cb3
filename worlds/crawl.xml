<!-- Crawl passage: x in [1.0, 3.5] (2.5 m long), walls with inner faces at y = +-0.8 (1.6 m apart),
     ceiling underside at z = 1.0 (a 1.69 m robot cannot pass upright; crawling, its top is at
     ~0.8 m). A front wall (x in [0.8, 1.0], |y| in [1.0, 4.0], 2 m high) leaves the passage as the
     only way ahead on the 10 m x 8 m floor. The passage floor is a crawl-only zone (purple).
     MuJoCo 2.2.2, z up, m. -->
<mujoco model="crawl">
  <include file="common/world_common.xml"/>
  <include file="../models/mhi_humanoid.xml"/>
  <worldbody>
    <light name="sun" directional="true" pos="0 0 10" dir="-0.3 0.2 -1" diffuse="0.6 0.6 0.6"
           specular="0.2 0.2 0.2" castshadow="true"/>
    <geom name="floor" class="support" type="plane" pos="1 0 0" size="5 4 0.1" material="world_floor"/>
    <geom name="passage_wall_left" class="obstacle" pos="2.25 0.9 0.55" size="1.25 0.1 0.55"/>
    <geom name="passage_wall_right" class="obstacle" pos="2.25 -0.9 0.55" size="1.25 0.1 0.55"/>
    <geom name="ceiling" class="obstacle" pos="2.25 0 1.05" size="1.25 1.0 0.05" rgba="0.55 0.5 0.45 0.6"/>
    <geom name="front_wall_left" class="obstacle" pos="0.9 2.5 1.0" size="0.1 1.5 1.0"/>
    <geom name="front_wall_right" class="obstacle" pos="0.9 -2.5 1.0" size="0.1 1.5 1.0"/>
    <geom name="crawl_passage" class="crawl_zone" pos="2.25 0 0.005" size="1.25 0.8 0.005"/>
    <site name="goal_exit" class="world" pos="4.5 0 0"/>
    <camera name="overview" pos="-2 -4 3.5" xyaxes="0.690 -0.724 0 0.333 0.317 0.888"/>
    <camera name="side" pos="2.2 -4.5 0.8" xyaxes="1 0 0 0 0.067 0.998"/>
    <camera name="passage" pos="4.6 0 0.85" xyaxes="0 1 0 -0.2 0 0.98"/>
  </worldbody>
</mujoco>
