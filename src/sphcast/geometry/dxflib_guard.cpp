#include "sphcast/geometry/dxflib_guard.hpp"

#include <algorithm>
#include <cstdlib>
#include <string_view>

#include "sphcast/core/error.hpp"

namespace sphcast {
namespace {

// Mirrors dxflib 3.26's DL_Dxf::getStrippedLine on a FILE*: fgets into a 1024-byte buffer
// (longer lines come in pieces of 1023 bytes), text up to a NUL byte, trailing CR, LF, space
// and tab and leading space and tab stripped; a read that gets nothing or starts with a NUL
// byte leaves the previous text in place.
class LineReader {
public:
    explicit LineReader(const std::string& text) : text_(text) {}

    bool read(std::string& s) {
        if (eof_) return false;
        if (pos_ == text_.size()) {
            eof_ = true;
            return true;
        }
        const std::size_t limit = std::min(text_.size(), pos_ + 1023);
        std::size_t end = pos_;
        while (end < limit && text_[end] != '\n') ++end;
        if (end < limit) ++end;                       // the newline ends this read
        else if (end == text_.size()) eof_ = true;    // fgets ran into the end of the file
        std::string_view chunk(text_.data() + pos_, end - pos_);
        pos_ = end;
        ++line_;
        if (chunk.front() != '\0') s = stripped(chunk.substr(0, chunk.find('\0')));
        return true;
    }
    bool at_end() const { return eof_; }
    std::size_t line() const { return line_; }

private:
    static std::string stripped(std::string_view s) {
        while (!s.empty() && std::string_view("\r\n \t").find(s.back()) != std::string_view::npos) s.remove_suffix(1);
        while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
        return std::string(s);
    }

    const std::string& text_;
    std::size_t pos_ = 0;
    std::size_t line_ = 0;
    bool eof_ = false;
};

// dxflib's toInt: strtol, narrowed to int.
int to_int(const std::string& s) { return static_cast<int>(std::strtol(s.c_str(), nullptr, 10)); }

// What dxflib allocates for: its object type and the count groups of that type.
class CountCheck {
public:
    CountCheck(std::size_t text_size, const LineReader& lines) : max_count_(text_size / 4), lines_(lines) {}

    void group(int code, const std::string& value) {
        if (code == 0 || code == 9) object_ = value;  // dxflib starts a new object on both
        const bool counts = (object_ == "LWPOLYLINE" && code == 90) ||
                            (object_ == "SPLINE" && (code == 72 || code == 73 || code == 74)) ||
                            (object_ == "LEADER" && code == 76);
        if (counts) check(code, value);
    }

private:
    // A count can not exceed what the file could hold: at least one short group per item.
    // dxflib allocates nothing for a count below 1.
    void check(int code, const std::string& value) const {
        const int n = to_int(value);
        if (n < 1 || std::size_t(n) <= max_count_) return;
        throw InputError("line " + std::to_string(lines_.line()) + ": the " + object_ + " count in group " +
                         std::to_string(code) + " is " + std::to_string(n) +
                         ", more items than the whole file could hold; the file is damaged");
    }

    std::size_t max_count_;
    const LineReader& lines_;
    std::string object_;
};

}  // namespace

void check_dxflib_can_read(const std::string& text) {
    LineReader lines(text);
    CountCheck counts(text.size(), lines);
    std::string code, value;
    while (!lines.at_end())
        if (lines.read(code) && lines.read(value)) counts.group(to_int(code), value);
}

}  // namespace sphcast
