#pragma once
// A tiny binary format for checkpoints: plain values and vectors of plain values, written in
// this machine's byte order (a checkpoint is resumed on the machine that wrote it). The reader
// checks every length against what is left, so a truncated or corrupted file gives an
// InputError instead of a crash or a silently wrong state.
#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

#include "sphcast/core/error.hpp"

namespace sphcast {

class BinaryWriter {
public:
    template <typename T>
    void pod(const T& value) {
        static_assert(std::is_trivially_copyable_v<T>);
        bytes_.append(reinterpret_cast<const char*>(&value), sizeof(T));
    }

    template <typename T>
    void vec(const std::vector<T>& values) {
        static_assert(std::is_trivially_copyable_v<T>);
        pod(std::uint64_t(values.size()));
        bytes_.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
    }

    void text(const std::string& s) {
        pod(std::uint64_t(s.size()));
        bytes_ += s;
    }

    void bytes_from(const void* data, std::size_t n) { bytes_.append(static_cast<const char*>(data), n); }

    const std::string& bytes() const { return bytes_; }

private:
    std::string bytes_;
};

class BinaryReader {
public:
    // `label` names the source in error messages (the checkpoint's path).
    BinaryReader(std::string bytes, std::string label) : bytes_(std::move(bytes)), label_(std::move(label)) {}

    template <typename T>
    T pod() {
        static_assert(std::is_trivially_copyable_v<T>);
        T value;
        std::memcpy(&value, take(sizeof(T)), sizeof(T));
        return value;
    }

    template <typename T>
    std::vector<T> vec() {
        static_assert(std::is_trivially_copyable_v<T>);
        const std::uint64_t n = count(sizeof(T));
        std::vector<T> values(n);
        if (n > 0) std::memcpy(values.data(), take(n * sizeof(T)), n * sizeof(T));
        return values;
    }

    void bytes_into(void* data, std::size_t n) {
        if (n > 0) std::memcpy(data, take(n), n);
    }

    std::string text() {
        const std::uint64_t n = count(1);
        return std::string(take(n), n);
    }

    // A length that must fit in what is left, element_size bytes per element.
    std::uint64_t count(std::size_t element_size) {
        const auto n = pod<std::uint64_t>();
        if (element_size > 0 && n > left() / element_size) fail("a length of " + std::to_string(n) + " runs past its end");
        return n;
    }

    bool at_end() const { return pos_ == bytes_.size(); }
    std::size_t left() const { return bytes_.size() - pos_; }

    [[noreturn]] void fail(const std::string& what) const {
        throw InputError(label_ + " is truncated or corrupt (" + what + " at byte " + std::to_string(pos_) +
                         "); resume from an intact checkpoint or start the run again");
    }

private:
    const char* take(std::size_t n) {
        if (n > left()) fail("needed " + std::to_string(n) + " more bytes, " + std::to_string(left()) + " left");
        const char* p = bytes_.data() + pos_;
        pos_ += n;
        return p;
    }

    std::string bytes_;
    std::string label_;
    std::size_t pos_ = 0;
};

}  // namespace sphcast
