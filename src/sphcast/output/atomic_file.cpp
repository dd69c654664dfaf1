#include "sphcast/output/atomic_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <system_error>

#include <unistd.h>

#include "sphcast/core/error.hpp"

namespace sphcast {

namespace {

// Removes the temporary so failed writes leave nothing behind, then reports the failure.
[[noreturn]] void discard_and_fail(const std::filesystem::path& path, const std::filesystem::path& tmp,
                                   const std::string& step, const std::string& reason) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    throw RunError("cannot write '" + path.string() + "': " + step + " '" + tmp.string() + "': " + reason);
}

// errno after a failed stdio call; EIO where the library left it unset.
int last_error() { return errno != 0 ? errno : EIO; }

// Writes and closes the temporary; returns the errno of the first failure, 0 on success.
// C stdio rather than iostreams because POSIX guarantees errno for these calls.
int write_whole(const std::filesystem::path& tmp, const std::string& bytes) {
    std::FILE* f = std::fopen(tmp.c_str(), "wb");
    if (!f) return last_error();
    errno = 0;
    const bool written = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size() && std::fflush(f) == 0;
    const int err = written ? 0 : last_error();
    const bool closed = std::fclose(f) == 0;
    if (err != 0) return err;
    return closed ? 0 : last_error();
}

}  // namespace

void write_file_atomic(const std::filesystem::path& path, const std::string& bytes) {
    // Same folder as the target so the rename stays on one file system and is atomic.
    std::filesystem::path tmp = path;
    tmp += ".tmp-" + std::to_string(::getpid());

    if (int err = write_whole(tmp, bytes); err != 0) discard_and_fail(path, tmp, "writing", std::strerror(err));
    std::error_code ec;
    std::filesystem::rename(tmp, path, ec);
    if (ec) discard_and_fail(path, tmp, "renaming", ec.message());
}

}  // namespace sphcast
