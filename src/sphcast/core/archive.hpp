#pragma once
// One description of a state for both directions of a checkpoint. An object lists what it
// carries once, in `template <class A> void archive(A& a)`, as a(x), a(y), ...; a Saver writes
// those members and a Loader reads them back in the same order, so the two cannot drift apart.
// A member that must match the running case on load checks it under `if constexpr (A::loading)`.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "sphcast/core/binary_stream.hpp"

namespace sphcast {

template <class T, class A>
concept Archived = requires(T& t, A& a) { t.archive(a); };

class Saver {
public:
    static constexpr bool loading = false;
    explicit Saver(BinaryWriter& out) : out_(out) {}

    template <class T>
    void operator()(const T& v) {
        if constexpr (Archived<T, Saver>) const_cast<T&>(v).archive(*this);
        else out_.pod(v);
    }
    template <class T>
    void operator()(const std::vector<T>& v) {
        if constexpr (std::is_trivially_copyable_v<T> && !Archived<T, Saver>) {
            out_.vec(v);
        } else {
            out_.pod(std::uint64_t(v.size()));
            for (const T& x : v) (*this)(x);
        }
    }
    void operator()(const std::string& s) { out_.text(s); }

    BinaryWriter& stream() { return out_; }
    [[noreturn]] void fail(const std::string& what) const { throw std::logic_error("saving a checkpoint: " + what); }

    // Whether the melt and the walls travel (without them, the rest of a distributed run's
    // state, whose processes hold its particles in parts), and process 0's outputs (series,
    // snapshot sheet, fill history: not what it sends the other processes at a resume).
    bool particles = true;
    bool outputs = true;

private:
    BinaryWriter& out_;
};

class Loader {
public:
    static constexpr bool loading = true;
    explicit Loader(BinaryReader& in) : in_(in) {}

    template <class T>
    void operator()(T& v) {
        if constexpr (Archived<T, Loader>) v.archive(*this);
        else v = in_.pod<T>();
    }
    template <class T>
    void operator()(std::vector<T>& v) {
        if constexpr (std::is_trivially_copyable_v<T> && !Archived<T, Loader>) {
            v = in_.vec<T>();
        } else {
            const std::uint64_t n = in_.count(1);
            v.resize(n);
            for (T& x : v) (*this)(x);
        }
    }
    void operator()(std::string& s) { s = in_.text(); }

    BinaryReader& stream() { return in_; }
    [[noreturn]] void fail(const std::string& what) const { in_.fail(what); }

    bool particles = true;  // as Saver's: false leaves the melt and the walls empty
    bool outputs = true;

private:
    BinaryReader& in_;
};

}  // namespace sphcast
