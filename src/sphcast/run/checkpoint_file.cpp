#include "sphcast/run/checkpoint_file.hpp"

#include <fstream>
#include <iterator>
#include <vector>

#include "sphcast/case/reader.hpp"
#include "sphcast/core/error.hpp"
#include "sphcast/output/atomic_file.hpp"

namespace sphcast {

namespace {

constexpr char magic[8] = {'S', 'P', 'H', 'C', 'K', 'P', 'T', '1'};

// FNV-1a, 64 bit: enough to tell a changed case or a damaged payload, not a security check.
std::uint64_t fnv1a(const std::string& bytes) {
    std::uint64_t h = 14695981039346656037ull;
    for (unsigned char ch : bytes) { h ^= ch; h *= 1099511628211ull; }
    return h;
}

// The thread count is left out: results do not depend on it, so a resume may change it.
std::uint64_t case_hash(const Case& c) {
    Case k = c;
    k.threads = 0;
    return fnv1a(case_to_yaml(k));
}

}  // namespace

std::filesystem::path checkpoint_path(const std::filesystem::path& run_dir) { return run_dir / "checkpoint.bin"; }

std::filesystem::path checkpoint_part_path(const std::filesystem::path& run_dir, std::uint64_t step, std::uint32_t part) {
    return run_dir / ("checkpoint.step" + std::to_string(step) + ".part" + std::to_string(part) + ".bin");
}

void remove_stale_checkpoint_parts(const std::filesystem::path& run_dir, const CheckpointParts& kept) {
    const std::string keep = "checkpoint.step" + std::to_string(kept.step) + ".part";
    std::error_code ec;
    std::vector<std::filesystem::path> stale;
    for (const auto& entry : std::filesystem::directory_iterator(run_dir, ec)) {
        const std::string name = entry.path().filename().string();
        const bool part = name.rfind("checkpoint.step", 0) == 0 && name.find(".part") != std::string::npos;
        if (part && (kept.parts == 0 || name.rfind(keep, 0) != 0)) stale.push_back(entry.path());
    }
    for (const auto& path : stale) std::filesystem::remove(path, ec);
}

void write_checkpoint(const std::filesystem::path& path, const Case& c, const BinaryWriter& payload) {
    BinaryWriter header;
    for (char ch : magic) header.pod(ch);
    header.pod(checkpoint_format_version);
    header.pod(std::int32_t(c.dimension));
    header.pod(case_hash(c));
    header.pod(std::uint64_t(payload.bytes().size()));
    header.pod(fnv1a(payload.bytes()));
    write_file_atomic(path, header.bytes() + payload.bytes());
}

BinaryReader read_checkpoint(const std::filesystem::path& path, const Case& c) {
    std::ifstream file(path, std::ios::binary);
    if (!file) throw InputError("cannot read the checkpoint " + path.string() + "; is this the folder of a run?");
    std::string bytes(std::istreambuf_iterator<char>(file), {});
    BinaryReader in(bytes, "checkpoint " + path.string());
    for (char ch : magic)
        if (in.pod<char>() != ch) throw InputError(path.string() + " is not an sphcast checkpoint");
    const auto version = in.pod<std::uint32_t>();
    if (version != checkpoint_format_version)
        throw InputError(path.string() + " has checkpoint format " + std::to_string(version) + ", this sphcast reads " +
                         std::to_string(checkpoint_format_version) + "; resume it with the sphcast that wrote it");
    const auto dimension = in.pod<std::int32_t>();
    if (dimension != c.dimension || in.pod<std::uint64_t>() != case_hash(c))
        throw InputError(path.string() + " was written for another case than " + c.source_file +
                         " (the case changed since the run started); restore that case.yaml or start a new run");
    const auto size = in.pod<std::uint64_t>();
    const auto hash = in.pod<std::uint64_t>();
    if (size != in.left()) in.fail("a payload of " + std::to_string(size) + " bytes, " + std::to_string(in.left()) + " there");
    std::string payload = bytes.substr(bytes.size() - size);
    if (fnv1a(payload) != hash) in.fail("the payload's hash does not match");
    return BinaryReader(std::move(payload), "checkpoint " + path.string());
}

}  // namespace sphcast
