hmp_module(hmp_sim DIRS sim
  DEPS hmp_controllers hmp_planner hmp_kinematics hmp_path hmp_mujoco PkgConfig::OSMESA
       PkgConfig::PNG spdlog::spdlog yaml-cpp nlohmann_json::nlohmann_json)
