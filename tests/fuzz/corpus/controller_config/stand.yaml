# Standing balance (controllers/stand_controller.h). Corrections are added to the held posture.
stand:
  ankle_kp: 0.8       # rad of ankle correction per rad of torso tilt
  ankle_kd: 0.08      # rad per rad/s of tilt rate
  hip_kp: 0.4
  hip_kd: 0.04
  max_correction: 0.25  # rad
