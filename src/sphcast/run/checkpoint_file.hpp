#pragma once
// The checkpoint file DIR/checkpoint.bin: a header (magic, format version, dimension, a hash
// of the resolved case text, the payload's length and hash) and the payload, the run's state
// as written by the runner: whole, or in a distributed run all but the processes' particles,
// which each process writes to a part file of its own (DIR/checkpoint.stepS.partK.bin, with
// the same header), so that no process gathers them. The hashes make a resume refuse a
// changed case and a damaged file with an InputError rather than continue from a wrong state.
#include <filesystem>

#include "sphcast/case/case.hpp"
#include "sphcast/core/binary_stream.hpp"

namespace sphcast {

inline constexpr std::uint32_t checkpoint_format_version = 7;

// Where checkpoint.bin's particles are: in it (parts = 0), or in `parts` part files, written
// at step `step`; the first thing of its payload.
struct CheckpointParts {
    std::uint32_t parts = 0;
    std::uint64_t step = 0;

    template <class A>
    void archive(A& a) {
        a(parts);
        a(step);
    }
};

// A part file's first thing: the checkpoint it belongs to and which of its parts it is.
struct CheckpointPart {
    CheckpointParts of;
    std::uint32_t part = 0;

    template <class A>
    void archive(A& a) {
        a(of);
        a(part);
    }
};

std::filesystem::path checkpoint_path(const std::filesystem::path& run_dir);
std::filesystem::path checkpoint_part_path(const std::filesystem::path& run_dir, std::uint64_t step, std::uint32_t part);
// Removes the part files of every checkpoint but the one written at `step` (all of them for
// a checkpoint without parts), once checkpoint.bin no longer names them.
void remove_stale_checkpoint_parts(const std::filesystem::path& run_dir, const CheckpointParts& kept);

// Writes header + payload atomically, so an interrupted write keeps the previous checkpoint.
void write_checkpoint(const std::filesystem::path& path, const Case& c, const BinaryWriter& payload);

// Reads and checks the header against c; returns a reader positioned on the payload.
// Throws InputError for a missing, truncated, corrupted or foreign file, or another case.
BinaryReader read_checkpoint(const std::filesystem::path& path, const Case& c);

}  // namespace sphcast
