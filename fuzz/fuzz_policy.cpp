// libFuzzer harness: a policy file's bytes through GaussianPolicy::deserialize.
#include "fuzz_common.hpp"
#include "selfmodel/rl/gaussian_policy.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace selfmodel;
  return fuzz::run_one([&] { GaussianPolicy::deserialize(fuzz::bytes(data, size), "fuzz.smpol"); });
}
