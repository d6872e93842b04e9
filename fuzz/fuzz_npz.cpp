// libFuzzer harness: a dataset file (.npz: zip container, .npy headers, our schema) through
// load_dataset.
#include "fuzz_common.hpp"
#include "selfmodel/model/dataset.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace selfmodel;
  const auto path = fuzz::write_file("data.npz", fuzz::bytes(data, size));
  return fuzz::run_one([&] { load_dataset(path); });
}
