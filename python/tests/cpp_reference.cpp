// The C++ side of the Python tests and benchmark (built as selfmodel_pyref):
//   env ROBOT TASK NUM_ENVS THREADS SEED ACTIONS.npy OUT.npz
//       BulletVecEnv with default options: reset(SEED), then one step per (N, A) slice of the
//       (T, N, A) f8 actions; writes obs0 (N, D), obs and final_obs (T, N, D), reward (T, N),
//       terminated and truncated (T, N, u1).
//   predict MODEL STATES.npy ACTIONS.npy OUT.npy
//       SelfModel::predict (ensemble mean) of (B, S) states and (B, A) actions into (B, S).
//   bench-env ROBOT NUM_ENVS THREADS STEPS      prints env steps per second (walk task)
//   bench-predict MODEL BATCH REPS              prints predicted samples per second
// Exit code 2 on a usage error, 1 on any exception (with its message on stderr).
#include <chrono>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "selfmodel/core/npy.hpp"
#include "selfmodel/core/rng.hpp"
#include "selfmodel/env/bullet_vec_env.hpp"
#include "selfmodel/model/self_model.hpp"
#include "selfmodel/sim/robot_model.hpp"

namespace {

using namespace selfmodel;
using Clock = std::chrono::steady_clock;

std::unique_ptr<BulletVecEnv> make_env(const std::string& robot_name, const std::string& task,
                                       int num_envs, int threads) {
  auto robot = load_robot(robot_name);
  BulletEnvOptions o;
  o.num_envs = num_envs;
  o.threads = threads;
  const StateLayout layout(*robot, o.state);
  TaskOptions t;
  t.name = enum_from_string<TaskName>(task);
  return std::make_unique<BulletVecEnv>(robot, o, make_task(*robot, layout, o.physics.control_dt, t));
}

int run_env(char** a) {
  const int n = std::stoi(a[3]);
  auto env = make_env(a[1], a[2], n, std::stoi(a[4]));
  const NpyArray acts = read_npy(a[6]);
  const int dim = env->obs_dim(), adim = env->action_dim();
  if (acts.shape.size() != 3 || acts.shape[1] != n || acts.shape[2] != adim)
    throw FormatError("actions must be (T, " + std::to_string(n) + ", " + std::to_string(adim) + ")");
  const auto T = acts.shape[0];
  const std::vector<double> av = acts.values<double>();
  Eigen::MatrixXd obs0(dim, n);
  env->reset(std::stoull(a[5]), obs0);
  std::vector<double> obs, final_obs, reward;
  std::vector<std::uint8_t> term, trunc;
  VecStep s;
  for (std::int64_t t = 0; t < T; ++t) {
    env->step(Eigen::Map<const Eigen::MatrixXd>(av.data() + t * n * adim, adim, n), s);
    obs.insert(obs.end(), s.obs.data(), s.obs.data() + s.obs.size());
    final_obs.insert(final_obs.end(), s.final_obs.data(), s.final_obs.data() + s.final_obs.size());
    reward.insert(reward.end(), s.reward.data(), s.reward.data() + n);
    term.insert(term.end(), s.terminated.begin(), s.terminated.end());
    trunc.insert(trunc.end(), s.truncated.begin(), s.truncated.end());
  }
  write_npz(a[7], std::vector<std::pair<std::string, NpyArray>>{
                      {"obs0", NpyArray::from<double>({n, dim}, obs0.data())},
                      {"obs", NpyArray::from<double>({T, n, dim}, obs.data())},
                      {"final_obs", NpyArray::from<double>({T, n, dim}, final_obs.data())},
                      {"reward", NpyArray::from<double>({T, n}, reward.data())},
                      {"terminated", NpyArray::from<std::uint8_t>({T, n}, term.data())},
                      {"truncated", NpyArray::from<std::uint8_t>({T, n}, trunc.data())}});
  return 0;
}

// (B, S) C-order array as the (S × B) column-major batch.
Eigen::MatrixXd batch_of(const NpyArray& a) {
  const std::vector<double> v = a.values<double>();
  return Eigen::Map<const Eigen::MatrixXd>(v.data(), a.shape.at(1), a.shape.at(0));
}

int run_predict(char** a) {
  const SelfModel model = load_self_model(a[1]);
  const Eigen::MatrixXd next = model.predict(batch_of(read_npy(a[2])), batch_of(read_npy(a[3])));
  write_npy(a[4], NpyArray::from<double>({next.cols(), next.rows()}, next.data()));
  return 0;
}

int bench_env(char** a) {
  const int n = std::stoi(a[2]);
  auto env = make_env(a[1], "walk", n, std::stoi(a[3]));
  const int steps = std::stoi(a[4]);
  Rng rng(1);
  Eigen::MatrixXd obs(env->obs_dim(), n), act(env->action_dim(), n);
  env->reset(0, obs);
  VecStep s;
  auto t0 = Clock::now();
  for (int t = 0; t < steps; ++t) {
    for (Eigen::Index i = 0; i < act.size(); ++i) act.data()[i] = rng.uniform(-1.0, 1.0);
    env->step(act, s);
  }
  const double sec = std::chrono::duration<double>(Clock::now() - t0).count();
  std::printf("%.1f\n", static_cast<double>(steps) * n / sec);
  return 0;
}

int bench_predict(char** a) {
  const SelfModel model = load_self_model(a[1]);
  const int batch = std::stoi(a[2]), reps = std::stoi(a[3]);
  Rng rng(1);
  Eigen::MatrixXd s(model.state_dim(), batch), act(model.action_dim(), batch), next(model.state_dim(), batch);
  for (Eigen::Index i = 0; i < s.size(); ++i) s.data()[i] = rng.uniform(-1.0, 1.0);
  for (Eigen::Index i = 0; i < act.size(); ++i) act.data()[i] = rng.uniform(-1.0, 1.0);
  PredictWorkspace ws;
  model.prepare(ws, batch);
  auto t0 = Clock::now();
  for (int r = 0; r < reps; ++r) model.predict(s, act, next, ws);
  const double sec = std::chrono::duration<double>(Clock::now() - t0).count();
  std::printf("%.1f\n", static_cast<double>(reps) * batch / sec);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string cmd = argc > 1 ? argv[1] : "";
  try {
    if (cmd == "env" && argc == 9) return run_env(argv + 1);
    if (cmd == "predict" && argc == 6) return run_predict(argv + 1);
    if (cmd == "bench-env" && argc == 6) return bench_env(argv + 1);
    if (cmd == "bench-predict" && argc == 5) return bench_predict(argv + 1);
  } catch (const std::exception& e) {
    std::cerr << "selfmodel_pyref: " << e.what() << "\n";
    return 1;
  }
  std::cerr << "usage: selfmodel_pyref env|predict|bench-env|bench-predict ... (see the source)\n";
  return 2;
}
