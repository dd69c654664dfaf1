#pragma once
// One component of one particle field: a contiguous, 64-byte aligned array with a zeroed tail
// of at least a SIMD pack, so that a loop may load a whole pack from any index below size().
#include <algorithm>
#include <cstddef>
#include <cstring>
#include <memory>
#include <new>

#include "sphcast/core/simd.hpp"
#include "sphcast/exec/parallel_for.hpp"

namespace sphcast {

class Column {
public:
    explicit Column(std::size_t element_bytes = 4) : element_(element_bytes) {}
    Column(const Column& o) : element_(o.element_) { assign(o); }
    Column& operator=(const Column& o) {
        if (this != &o) { element_ = o.element_; assign(o); }
        return *this;
    }
    Column(Column&&) noexcept = default;
    Column& operator=(Column&&) noexcept = default;

    std::size_t size() const { return size_; }
    std::size_t element_bytes() const { return element_; }
    std::size_t bytes_held() const { return data_ ? (capacity_ + pad) * element_ : 0; }

    std::byte* data() { return data_.get(); }
    const std::byte* data() const { return data_.get(); }
    template <class T> T* as() { return reinterpret_cast<T*>(data_.get()); }
    template <class T> const T* as() const { return reinterpret_cast<const T*>(data_.get()); }

    // Elements past the old size are zero.
    void resize(std::size_t n) {
        if (n > capacity_) reallocate(std::max(n, capacity_ + capacity_ / 2));
        if (n > size_) std::memset(data_.get() + size_ * element_, 0, (n - size_) * element_);
        else if (data_) std::memset(data_.get() + n * element_, 0, (size_ - n) * element_);
        size_ = n;
    }
    void reserve(std::size_t n) { if (n > capacity_) reallocate(n); }
    void shrink_to_fit() { if (capacity_ > size_) reallocate(size_); }

    // Keeps the elements whose flag is 0, in order.
    void erase_flagged(const char* flagged) {
        std::size_t out = 0;
        for (std::size_t i = 0; i < size_; ++i)
            if (!flagged[i]) { if (out != i) std::memcpy(at(out), at(i), element_); ++out; }
        resize(out);
    }

    // Element k becomes old element order[k], through `scratch` (a column of this element
    // size, reused across fields so a sort holds one extra copy of one component at a time).
    void permute(const std::uint32_t* order, Column& scratch) {
        scratch.element_ = element_;
        scratch.resize(size_);
        if (element_ == 4) gather_copy<std::uint32_t>(order, scratch);
        else gather_copy<std::uint8_t>(order, scratch);
        std::memcpy(data_.get(), scratch.data_.get(), size_ * element_);
    }

    std::byte* at(std::size_t i) { return data_.get() + i * element_; }
    const std::byte* at(std::size_t i) const { return data_.get() + i * element_; }

private:
    template <class T>
    void gather_copy(const std::uint32_t* order, Column& scratch) const {
        const T* from = as<T>();
        T* to = scratch.as<T>();
        for_each_particle(size_, [&](std::size_t k) { to[k] = from[order[k]]; });
    }

    // The tail a pack may read past size().
    static constexpr std::size_t pad = 2 * pack_width;

    struct Free { void operator()(std::byte* p) const { ::operator delete[](p, std::align_val_t(64)); } };

    void reallocate(std::size_t capacity) {
        std::unique_ptr<std::byte[], Free> fresh(
            static_cast<std::byte*>(::operator new[]((capacity + pad) * element_, std::align_val_t(64))));
        std::memset(fresh.get(), 0, (capacity + pad) * element_);
        if (data_ && size_ > 0) std::memcpy(fresh.get(), data_.get(), std::min(size_, capacity) * element_);
        data_ = std::move(fresh);
        capacity_ = capacity;
    }

    void assign(const Column& o) {
        data_.reset();
        size_ = capacity_ = 0;
        if (o.size_ > 0) {
            reallocate(o.size_);
            std::memcpy(data_.get(), o.data_.get(), o.size_ * element_);
            size_ = o.size_;
        }
    }

    std::size_t element_;
    std::size_t size_ = 0, capacity_ = 0;
    std::unique_ptr<std::byte[], Free> data_;
};

}  // namespace sphcast
