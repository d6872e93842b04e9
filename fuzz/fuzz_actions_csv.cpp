// libFuzzer harness: an action CSV file through read_action_csv (for the hopper: 3 columns).
#include "fuzz_common.hpp"
#include "selfmodel/experiment/replay.hpp"
#include "selfmodel/sim/robot_model.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace selfmodel;
  static const auto robot = load_robot("hopper");
  const auto path = fuzz::write_file("actions.csv", fuzz::bytes(data, size));
  return fuzz::run_one([&] { read_action_csv(path, *robot); });
}
