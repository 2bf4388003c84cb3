# NLopt (Debian's libnlopt-cxx-dev): the derivative-free optimisers of `hmp tune`.
pkg_check_modules(NLOPT REQUIRED IMPORTED_TARGET nlopt_cxx)
hmp_module(hmp_sim DIRS sim
  DEPS hmp_controllers hmp_planner hmp_kinematics hmp_path hmp_mujoco PkgConfig::OSMESA
       PkgConfig::PNG PkgConfig::NLOPT spdlog::spdlog yaml-cpp nlohmann_json::nlohmann_json)
