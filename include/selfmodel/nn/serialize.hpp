#pragma once
/// @file
/// Versioned binary model files for Mlp (optionally with an input normaliser), on disk and as
/// in-memory byte strings other formats (self-model ensembles, PPO policies) can embed.
///
/// Layout (little-endian): magic "SMMLP\r\n\x1a" (8 bytes), format version u32 (= 1),
/// payload length u64, payload, CRC-32 of the payload u32. Payload: dtype u8 (4 = float32,
/// 8 = float64), layer count + 1 u32, widths u32 each, hidden and output activation u8,
/// parameter count u64, the flat parameters (dtype), normaliser flag u8 and, if 1, the
/// RunningMeanStd (see RunningMeanStd::write).
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "selfmodel/nn/mlp.hpp"
#include "selfmodel/nn/running_mean_std.hpp"

namespace selfmodel {

class BinaryWriter;
class BinaryReader;

/// Current model file format version.
inline constexpr std::uint32_t kMlpFormatVersion = 1;

/// The model as a self-contained byte string (header, payload, CRC). `normalizer` may be null.
template <typename Scalar>
std::string serialize_mlp(const Mlp<Scalar>& mlp, const RunningMeanStd* normalizer = nullptr);

/// Parses serialize_mlp() output. FormatError naming `source` and what was expected/found for
/// truncated data, wrong magic, unsupported version, CRC mismatch, a dtype other than Scalar's,
/// or (if `expected` is given) a different spec. If `normalizer` is non-null it receives the
/// stored normaliser, or std::nullopt if the file has none.
template <typename Scalar>
Mlp<Scalar> deserialize_mlp(std::string_view bytes, const std::string& source = "<memory>",
                            std::optional<RunningMeanStd>* normalizer = nullptr,
                            const MlpSpec* expected = nullptr);

/// Writes serialize_mlp(mlp, normalizer) to `path` atomically (write_atomic; IoError on failure).
template <typename Scalar>
void save_mlp(const std::filesystem::path& path, const Mlp<Scalar>& mlp,
              const RunningMeanStd* normalizer = nullptr);

/// Reads a file written by save_mlp (IoError if unreadable; FormatError, naming the path, as
/// for deserialize_mlp).
template <typename Scalar>
Mlp<Scalar> load_mlp(const std::filesystem::path& path,
                     std::optional<RunningMeanStd>* normalizer = nullptr,
                     const MlpSpec* expected = nullptr);

/// Low level, no envelope/CRC (for formats that checksum their own payload): appends the spec
/// and the parameters / reads them back (FormatError via `r`).
void write_mlp_spec(BinaryWriter& w, const MlpSpec& spec);
/// Reads what write_mlp_spec wrote; FormatError on bad sizes or activation codes.
MlpSpec read_mlp_spec(BinaryReader& r);

}  // namespace selfmodel
