// libFuzzer harness: YAML text through the config loader and the sweep's option schema
// (Config::from_string, yaml-cpp, every key/type/range check of SweepConfig).
#include "fuzz_common.hpp"
#include "selfmodel/experiment/sweep.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace selfmodel;
  return fuzz::run_one([&] { load_sweep_config_text(fuzz::bytes(data, size), "fuzz.yaml", "", {}); });
}
