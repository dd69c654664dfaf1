#pragma once
// ParaView collection (.pvd) listing the snapshot files of a run with their times, so the
// whole run opens as one time series.
#include <filesystem>
#include <string>
#include <vector>

namespace sphcast {

class PvdIndex {
public:
    // relative_file is stored as given; ParaView resolves it against the .pvd's folder.
    void add(double time, const std::string& relative_file);
    // Rewrites the whole collection atomically, so it is valid even if the run stops later.
    void write(const std::filesystem::path& path) const;

    struct Entry {
        double time;
        std::string file;
        template <class A> void archive(A& a) { a(time); a(file); }
    };
    const std::vector<Entry>& entries() const { return entries_; }
    template <class A> void archive(A& a) { a(entries_); }

private:
    std::vector<Entry> entries_;
};

}  // namespace sphcast
