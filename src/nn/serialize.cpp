#include "selfmodel/nn/serialize.hpp"


#include "selfmodel/core/binary_io.hpp"
#include "selfmodel/core/error.hpp"
#include "selfmodel/core/io.hpp"

namespace selfmodel {
namespace {

constexpr char kMagic[8] = {'S', 'M', 'M', 'L', 'P', '\r', '\n', '\x1a'};

template <typename S>
constexpr std::uint8_t dtype_code() {
  return static_cast<std::uint8_t>(sizeof(S));  // 4 = float32, 8 = float64
}
const char* dtype_name(std::uint8_t code) {
  return code == 4 ? "float32" : code == 8 ? "float64" : "unknown";
}

}  // namespace

void write_mlp_spec(BinaryWriter& w, const MlpSpec& spec) {
  w.u32(static_cast<std::uint32_t>(spec.sizes.size()));
  for (int s : spec.sizes) w.u32(static_cast<std::uint32_t>(s));
  w.u8(static_cast<std::uint8_t>(spec.hidden));
  w.u8(static_cast<std::uint8_t>(spec.output));
}

MlpSpec read_mlp_spec(BinaryReader& r) {
  const std::uint32_t n = r.u32("number of layer widths");
  if (n < 2 || n > 1024) r.fail("expected 2..1024 layer widths, found " + std::to_string(n));
  MlpSpec spec;
  spec.sizes.resize(n);
  for (auto& s : spec.sizes) {
    const std::uint32_t v = r.u32("layer width");
    if (v < 1 || v > (1u << 24)) r.fail("implausible layer width " + std::to_string(v));
    s = static_cast<int>(v);
  }
  const std::uint8_t h = r.u8("hidden activation"), o = r.u8("output activation");
  if (h > 3 || o > 3)
    r.fail("unknown activation code " + std::to_string(h > 3 ? h : o) + " (expected 0..3)");
  spec.hidden = static_cast<Activation>(h);
  spec.output = static_cast<Activation>(o);
  try {
    spec.validate();
  } catch (const ConfigError& e) {
    r.fail(std::string("invalid network spec: ") + e.what());
  }
  return spec;
}

template <typename Scalar>
std::string serialize_mlp(const Mlp<Scalar>& mlp, const RunningMeanStd* normalizer) {
  BinaryWriter payload;
  payload.u8(dtype_code<Scalar>());
  write_mlp_spec(payload, mlp.spec());
  payload.u64(static_cast<std::uint64_t>(mlp.num_params()));
  if constexpr (sizeof(Scalar) == 4)
    payload.f32_array(mlp.params().data(), static_cast<std::size_t>(mlp.num_params()));
  else
    payload.f64_array(mlp.params().data(), static_cast<std::size_t>(mlp.num_params()));
  payload.u8(normalizer ? 1 : 0);
  if (normalizer) normalizer->write(payload);

  return seal_envelope(std::string_view(kMagic, sizeof kMagic), kMlpFormatVersion, payload.data());
}

template <typename Scalar>
Mlp<Scalar> deserialize_mlp(std::string_view bytes, const std::string& source,
                            std::optional<RunningMeanStd>* normalizer, const MlpSpec* expected) {
  const std::string_view body = open_envelope(bytes, source, std::string_view(kMagic, sizeof kMagic),
                                               kMlpFormatVersion, "MLP");

  BinaryReader r(body, source + " (payload)");
  const std::uint8_t dtype = r.u8("dtype");
  if (dtype != dtype_code<Scalar>())
    r.fail(std::string("expected dtype ") + dtype_name(dtype_code<Scalar>()) + ", found " +
           dtype_name(dtype) + " (code " + std::to_string(dtype) + ")");
  const MlpSpec spec = read_mlp_spec(r);
  if (expected && *expected != spec)
    r.fail("expected network " + expected->to_string() + ", found " + spec.to_string());
  const std::uint64_t np = r.u64("parameter count");
  if (np != static_cast<std::uint64_t>(spec.num_params()))
    r.fail("expected " + std::to_string(spec.num_params()) + " parameters for " +
           spec.to_string() + ", found " + std::to_string(np));
  Mlp<Scalar> mlp(spec);
  if constexpr (sizeof(Scalar) == 4)
    r.f32_array(mlp.params().data(), static_cast<std::size_t>(np), "parameters");
  else
    r.f64_array(mlp.params().data(), static_cast<std::size_t>(np), "parameters");
  const std::uint8_t has_norm = r.u8("normaliser flag");
  if (has_norm > 1) r.fail("expected normaliser flag 0 or 1, found " + std::to_string(has_norm));
  std::optional<RunningMeanStd> norm;
  if (has_norm) {
    norm = RunningMeanStd::read(r);
    if (norm->dim() != spec.input_dim())
      r.fail("normaliser has " + std::to_string(norm->dim()) + " channels, network input " +
             std::to_string(spec.input_dim()));
  }
  r.expect_end();
  if (normalizer) *normalizer = std::move(norm);
  return mlp;
}

template <typename Scalar>
void save_mlp(const std::filesystem::path& path, const Mlp<Scalar>& mlp,
              const RunningMeanStd* normalizer) {
  write_atomic(path, serialize_mlp(mlp, normalizer));
}

template <typename Scalar>
Mlp<Scalar> load_mlp(const std::filesystem::path& path, std::optional<RunningMeanStd>* normalizer,
                     const MlpSpec* expected) {
  const std::string bytes = read_file(path);
  return deserialize_mlp<Scalar>(bytes, path.string(), normalizer, expected);
}

template std::string serialize_mlp<float>(const Mlp<float>&, const RunningMeanStd*);
template std::string serialize_mlp<double>(const Mlp<double>&, const RunningMeanStd*);
template Mlp<float> deserialize_mlp<float>(std::string_view, const std::string&,
                                           std::optional<RunningMeanStd>*, const MlpSpec*);
template Mlp<double> deserialize_mlp<double>(std::string_view, const std::string&,
                                             std::optional<RunningMeanStd>*, const MlpSpec*);
template void save_mlp<float>(const std::filesystem::path&, const Mlp<float>&,
                              const RunningMeanStd*);
template void save_mlp<double>(const std::filesystem::path&, const Mlp<double>&,
                               const RunningMeanStd*);
template Mlp<float> load_mlp<float>(const std::filesystem::path&, std::optional<RunningMeanStd>*,
                                    const MlpSpec*);
template Mlp<double> load_mlp<double>(const std::filesystem::path&,
                                      std::optional<RunningMeanStd>*, const MlpSpec*);

}  // namespace selfmodel
