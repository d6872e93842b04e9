// libFuzzer harness: a URDF file through load_robot (pre-parse checks, urdfdom, our validation).
#include "fuzz_common.hpp"
#include "selfmodel/sim/robot_model.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace selfmodel;
  const auto path = fuzz::write_file("robot.urdf", fuzz::bytes(data, size));
  return fuzz::run_one([&] { load_robot(path.string()); });
}
