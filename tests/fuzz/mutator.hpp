#pragma once
// Random edits of text or bytes, reproducible from one seed: the fuzz targets build their
// inputs from a known-good file and a handful of these edits.
#include <cstdint>
#include <random>
#include <string>
#include <string_view>
#include <vector>

namespace sphcast::fuzz {

class Mutator {
public:
    explicit Mutator(std::uint64_t seed) : rng_(seed) {}

    std::size_t below(std::size_t n);  // uniform in [0, n); 0 when n is 0
    bool chance(double p);
    template <typename T>
    const T& pick(const std::vector<T>& items) { return items[below(items.size())]; }

    // One random byte-level edit: flip, delete, insert one of `tokens`, duplicate a span,
    // swap two lines or truncate.
    void edit(std::string& bytes, const std::vector<std::string>& tokens);
    std::string garbage(std::size_t max_size, const std::vector<std::string>& tokens);

private:
    void flip_byte(std::string& s);
    void erase_span(std::string& s);
    void insert_token(std::string& s, const std::vector<std::string>& tokens);
    void duplicate_span(std::string& s);
    void swap_lines(std::string& s);
    void truncate(std::string& s);
    std::size_t span_length(std::size_t available);

    std::mt19937_64 rng_;
};

// Splits at '\n' (kept out of the pieces) and joins back; swap and replace edits work on lines.
std::vector<std::string> split_lines(std::string_view text);
std::string join_lines(const std::vector<std::string>& lines);

// A seed for case `index` of a run seeded `run_seed`, well mixed so neighbours differ.
std::uint64_t case_seed(std::uint64_t run_seed, std::uint64_t index);

}  // namespace sphcast::fuzz
