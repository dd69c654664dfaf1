#pragma once
// A fresh folder for scratch files, removed with everything in it at the end of its scope.
// Shared by the unit tests and the fuzz targets.
#include <algorithm>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include <unistd.h>

namespace sphcast::test {

class TempDir {
public:
    explicit TempDir(const std::string& tag = "test")
        : path_(std::filesystem::temp_directory_path() /
                ("sphcast-" + tag + "-" + std::to_string(::getpid()) + "-" + std::to_string(counter_++))) {
        std::filesystem::remove_all(path_);
        std::filesystem::create_directories(path_);
    }
    ~TempDir() {
        std::error_code ignored;
        std::filesystem::remove_all(path_, ignored);
    }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;

    const std::filesystem::path& path() const { return path_; }
    std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

    // The names of the files in the folder, sorted.
    std::vector<std::string> names() const {
        std::vector<std::string> out;
        for (const auto& e : std::filesystem::directory_iterator(path_)) out.push_back(e.path().filename().string());
        std::sort(out.begin(), out.end());
        return out;
    }

private:
    static inline int counter_ = 0;
    std::filesystem::path path_;
};

}  // namespace sphcast::test
