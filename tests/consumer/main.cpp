// Links selfmodel::selfmodel from an install prefix and exercises the public API as a user
// would: a shipped robot from the installed data directory on Bullet, an MLP, the RNG.
#include <selfmodel/selfmodel.hpp>

#include <cstdio>
#include <cstdlib>

int main() {
  using namespace selfmodel;
  // The package config tells where the installed configs/ and robots/ are.
  ::setenv("SELFMODEL_DATA_DIR", SELFMODEL_DATA_DIR, 1);
  std::printf("selfmodel %s (%s)\n", version().c_str(), git_revision().c_str());

  auto robot = load_robot("hopper");
  World world(robot);
  Rng rng(42);
  world.reset(ResetMode::kNoisy, rng);
  Eigen::VectorXd action = Eigen::VectorXd::Constant(robot->num_motors(), 0.2);
  for (int t = 0; t < 20; ++t) world.step(action);
  const auto p = world.torso_position();
  std::printf("hopper after 20 steps: torso z = %.4f m, ok = %d\n", p[2], world.numerically_ok());

  Mlp<float> net(MlpSpec{{4, 16, 2}, Activation::kTanh, Activation::kIdentity}, rng);
  Eigen::MatrixXf x = Eigen::MatrixXf::Ones(4, 3);
  const Eigen::MatrixXf y = net.predict(x);
  std::printf("mlp output %ldx%ld\n", static_cast<long>(y.rows()), static_cast<long>(y.cols()));
  return (world.numerically_ok() && p[2] > 0.0 && y.allFinite()) ? 0 : 1;
}
