#pragma once
// Private: a policy file with the settings it was trained under, and a self-model with what the
// imagined env needs, as selfmodel-eval and selfmodel-view load them (eval_run.cpp).
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "selfmodel/core/config.hpp"
#include "selfmodel/env/bullet_vec_env.hpp"
#include "selfmodel/env/task.hpp"
#include "selfmodel/model/model_vec_env.hpp"
#include "selfmodel/model/self_model.hpp"
#include "selfmodel/rl/gaussian_policy.hpp"

namespace selfmodel::eval_detail {

/// A policy (empty for a baseline) and the robot, state, physics and task it runs with.
struct PolicySetup {
  GaussianPolicy policy;
  Config config;  ///< the policy's state/physics/task YAML, then the overrides
  std::shared_ptr<const RobotModel> robot;
  BulletEnvOptions env;
  TaskOptions task;
};

/// Loads `policy_path` (empty: a baseline with default settings) and its metadata's settings,
/// then `sets`, then `task`; `robot` overrides the robot the policy names. ConfigError naming
/// the policy file if its layout or dimensions do not fit the robot.
PolicySetup load_policy_setup(const std::string& policy_path, const std::optional<std::string>& robot,
                              const std::optional<std::string>& task, const std::vector<std::string>& sets);

/// A self-model for the imagined episodes of a PolicySetup: the mean member, the clip box from
/// its dataset's first |D| transitions, dyna.model_env keys of the config.
struct ModelSetup {
  std::shared_ptr<const SelfModel> model;
  ModelEnvData data;
  ModelEnvOptions options;
  std::shared_ptr<const Task> task;
};

/// Loads `model_path` (ConfigError naming it if it was trained on another state layout) and
/// `data_path` for `setup`.
ModelSetup load_model_setup(const std::string& model_path, const std::string& data_path, const PolicySetup& setup);

}  // namespace selfmodel::eval_detail
