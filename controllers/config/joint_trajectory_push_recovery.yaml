# The joint-trajectory controller's push recovery (controllers/joint_trajectory_controller.h):
# off by default (README, "Joint-trajectory push recovery": it fired on undisturbed planned
# stair steps). `hmp execute ... --controller-config controllers/config/joint_trajectory_push_recovery.yaml`
joint_trajectory:
  push_recovery: true
