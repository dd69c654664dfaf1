#pragma once
// The checkpoint file DIR/checkpoint.bin: a header (magic, format version, dimension, a hash
// of the resolved case text, the payload's length and hash) and the payload, the run's whole
// state as written by the runner. The hashes make a resume refuse a changed case and a
// damaged file with an InputError rather than continue from a wrong state.
#include <filesystem>

#include "sphcast/case/case.hpp"
#include "sphcast/core/binary_stream.hpp"

namespace sphcast {

inline constexpr std::uint32_t checkpoint_format_version = 5;

std::filesystem::path checkpoint_path(const std::filesystem::path& run_dir);

// Writes header + payload atomically, so an interrupted write keeps the previous checkpoint.
void write_checkpoint(const std::filesystem::path& path, const Case& c, const BinaryWriter& payload);

// Reads and checks the header against c; returns a reader positioned on the payload.
// Throws InputError for a missing, truncated, corrupted or foreign file, or another case.
BinaryReader read_checkpoint(const std::filesystem::path& path, const Case& c);

}  // namespace sphcast
