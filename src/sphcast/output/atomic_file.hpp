#pragma once
// Whole-file writes that survive interruption: readers (ParaView, a restarted run, a
// post-processing script) only ever see the previous complete file or the new one.
#include <filesystem>
#include <string>

namespace sphcast {

// Writes bytes to path + ".tmp-<pid>" next to the target, then renames it over path.
// Throws RunError naming the path and the OS reason; no temporary is left behind.
void write_file_atomic(const std::filesystem::path& path, const std::string& bytes);

}  // namespace sphcast
