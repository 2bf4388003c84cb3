<!-- The paper's test environment (their Fig. 1, second example), our version.
     Building 12 m x 8 m: x in [-1, 11], y in [-4, 4], z up, metres, MuJoCo 2.2.2.
     - Ground floor z = 0; the start grid covers x in [-1, 6] (robot keyframes stand at the origin,
       facing +x, on free floor).
     - Stairs along +x: first riser at x = 6.0, 5 treads of 0.30 m, 6 risers of 1/6 m, 1.2 m wide
       (y in [-3.0, -1.8]), up to the mid platform. Handrails both sides (y = -3.05, -1.75),
       0.9 m above the tread noses, continuing 0.6 m level over the platform.
     - Mid platform z = 1.0: x in [7.5, 11], y in [-4, 4] (its part y > 1 lies beside the top block).
     - Top platform z = 2.8: x in [8.5, 11], y in [1, 4]; vertical faces all round, so the only way
       up is the ladder on its y = 1 face: rungs along x in [9.2, 9.8] at y = 0.82, every 0.30 m
       from z = 1.3 to 2.8, stiles to 1.0 m above the top and bent back as grab rails.
     - Crawl-only hazard zones (purple): a band x in [4.0, 5.0] across the whole width (every start
       west of it must crawl across), a patch x in [1.0, 2.0], y in [-1.05, 1.05] (can be walked
       around).
     - Goals: goal_mid (9.5, -1.8, 1.0) on the mid platform, goal_top (10.2, 2.6, 2.8) on top.
     - Perimeter walls 1.2 m high (low, so the cameras see the floor), outside the footprint. -->
<mujoco model="facility">
  <include file="common/world_common.xml"/>
  <include file="../models/mhi_humanoid.xml"/>
  <worldbody>
    <light name="sun" directional="true" pos="5 0 15" dir="-0.3 0.25 -1" diffuse="0.55 0.55 0.55"
           specular="0.2 0.2 0.2" castshadow="true"/>
    <light name="fill" directional="true" pos="5 0 15" dir="0.4 -0.3 -1" diffuse="0.25 0.25 0.25"
           specular="0 0 0" castshadow="false"/>
    <geom name="floor" class="support" type="plane" pos="5 0 0" size="6.6 4.6 0.1" material="world_floor"/>

    <geom name="wall_west" class="obstacle" pos="-1.1 0 0.6" size="0.1 4.2 0.6"/>
    <geom name="wall_east" class="obstacle" pos="11.1 0 0.6" size="0.1 4.2 0.6"/>
    <geom name="wall_south" class="obstacle" pos="5 -4.1 0.6" size="6 0.1 0.6"/>
    <geom name="wall_north" class="obstacle" pos="5 4.1 0.6" size="6 0.1 0.6"/>

    <!-- Stairs: step k spans x in [6.0 + 0.3 (k-1), 6.0 + 0.3 k], solid from the floor to k/6. -->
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

    <!-- Ladder, mid platform to top platform, facing -y. -->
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

    <camera name="overview" pos="-4.5 -9.5 10" xyaxes="0.707 -0.707 0 0.408 0.408 0.816"/>
    <camera name="top_down" pos="5 0 12" xyaxes="1 0 0 0 1 0"/>
    <camera name="stairs" pos="4.2 -5.5 2.8" xyaxes="0.766 -0.643 0 0.307 0.366 0.879"/>
    <camera name="ladder" pos="7.2 -2.5 3.0" xyaxes="0.820 -0.572 0 0.138 0.198 0.970"/>
  </worldbody>
</mujoco>
