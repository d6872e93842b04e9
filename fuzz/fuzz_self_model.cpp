// libFuzzer harness: a self-model file's bytes through SelfModel::deserialize.
#include "fuzz_common.hpp"
#include "selfmodel/model/self_model.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace selfmodel;
  return fuzz::run_one([&] { SelfModel::deserialize(fuzz::bytes(data, size), "fuzz.model"); });
}
