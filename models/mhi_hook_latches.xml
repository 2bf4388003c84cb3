<!-- The MHI humanoid's hook latches: one connect equality per hook, all inactive at load.
     Include it in every world with rungs or handrails, after the robot:
       <include file="../models/mhi_hook_latches.xml"/>
     It emulates the mechanical hook closing on a bar (DESIGN.md, "Honest physics"): sim/hook_latch.cc
     switches one on (m->eq_active, MuJoCo 2.2.2) only on the controller's request and only when
     the hook site is within 2 cm of a rung or handrail axis, re-anchoring it (eq_data) at the hook
     site in the limb's last link and at the closest axis point in the world; it switches it off on
     release or above the hook's rated load, and logs every change. Anchors here are placeholders:
     body1 anchor = the <limb>_hook site offset in that link (models/mhi_humanoid.xml). -->
<mujoco>
  <equality>
    <connect name="left_leg_hook_latch" body1="left_leg_ankle_yaw_link" anchor="0.18 0 -0.05" active="false"/>
    <connect name="right_leg_hook_latch" body1="right_leg_ankle_yaw_link" anchor="0.18 0 -0.05" active="false"/>
    <connect name="left_arm_hook_latch" body1="left_arm_wrist_yaw_link" anchor="0.18 0 -0.05" active="false"/>
    <connect name="right_arm_hook_latch" body1="right_arm_wrist_yaw_link" anchor="0.18 0 -0.05" active="false"/>
  </equality>
</mujoco>
