<!-- Vertical ladder up a 2.1 m platform. The ladder faces the robot (-x): rungs are cylinders of
     radius 0.02 along y in [-0.3, 0.3] at x = 1.0, every 0.30 m from z = 0.3 to z = 2.1 (7 rungs;
     the top rung is level with the platform), 0.18 m out from the platform's front face
     (x = 1.18). The platform spans x in [1.18, 3.68], y in [-1.5, 1.5]. Stiles (y = +-0.32)
     run from the floor to 1.0 m above the platform. For the dismount, a grab bar along y over the
     platform, 0.8 m above it and 0.27 m behind its front face, on two posts outside the stiles:
     the hands hook it from the top of the ladder and hold it while the torso comes over the top
     rung and the feet step onto the platform. MuJoCo 2.2.2, z up, m. -->
<mujoco model="ladder">
  <include file="common/world_common.xml"/>
  <include file="../models/mhi_humanoid.xml"/>
  <worldbody>
    <light name="sun" directional="true" pos="0 0 10" dir="-0.3 0.2 -1" diffuse="0.6 0.6 0.6"
           specular="0.2 0.2 0.2" castshadow="true"/>
    <geom name="floor" class="support" type="plane" size="5 5 0.1" material="world_floor"/>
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
    <camera name="overview" pos="-2.5 -4 3.5" xyaxes="0.734 -0.679 0 0.254 0.275 0.927"/>
    <camera name="side" pos="0.8 -5 1.8" xyaxes="1 0 0 0 0.06 0.998"/>
  </worldbody>
</mujoco>
