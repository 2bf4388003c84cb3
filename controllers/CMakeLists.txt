# Controllers see the robot only through robot_interface.h. No MuJoCo, no GL.
hmp_module(hmp_controllers DIRS controllers
  DEPS hmp_kinematics hmp_path yaml-cpp spdlog::spdlog)
