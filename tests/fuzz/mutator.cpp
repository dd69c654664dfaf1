#include "mutator.hpp"

#include <algorithm>

namespace sphcast::fuzz {

std::size_t Mutator::below(std::size_t n) {
    if (n == 0) return 0;
    return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng_);
}

bool Mutator::chance(double p) { return std::bernoulli_distribution(p)(rng_); }

// Mostly short spans: long ones destroy the structure the reader should get deep into.
std::size_t Mutator::span_length(std::size_t available) {
    const std::size_t cap = chance(0.9) ? 8 : 256;
    return std::min(available, 1 + below(cap));
}

void Mutator::flip_byte(std::string& s) {
    if (s.empty()) return;
    const std::size_t i = below(s.size());
    s[i] = chance(0.5) ? char(s[i] ^ (1 << below(8))) : char(below(256));
}

void Mutator::erase_span(std::string& s) {
    if (s.empty()) return;
    const std::size_t i = below(s.size());
    s.erase(i, span_length(s.size() - i));
}

void Mutator::insert_token(std::string& s, const std::vector<std::string>& tokens) {
    s.insert(below(s.size() + 1), tokens.empty() ? std::string(1, char(below(256))) : pick(tokens));
}

void Mutator::duplicate_span(std::string& s) {
    if (s.empty()) return;
    const std::size_t i = below(s.size());
    const std::string span = s.substr(i, span_length(s.size() - i));
    s.insert(below(s.size() + 1), span);
}

void Mutator::swap_lines(std::string& s) {
    auto lines = split_lines(s);
    if (lines.size() < 2) return;
    std::swap(lines[below(lines.size())], lines[below(lines.size())]);
    s = join_lines(lines);
}

void Mutator::truncate(std::string& s) { s.resize(below(s.size() + 1)); }

void Mutator::edit(std::string& bytes, const std::vector<std::string>& tokens) {
    switch (below(12)) {
        case 0: case 1: flip_byte(bytes); break;
        case 2: case 3: erase_span(bytes); break;
        case 4: case 5: case 6: case 7: insert_token(bytes, tokens); break;
        case 8: duplicate_span(bytes); break;
        case 9: case 10: swap_lines(bytes); break;
        default: truncate(bytes); break;
    }
}

std::string Mutator::garbage(std::size_t max_size, const std::vector<std::string>& tokens) {
    std::string s;
    const std::size_t size = below(max_size + 1);
    while (s.size() < size)
        s += chance(0.5) && !tokens.empty() ? pick(tokens) : std::string(1, char(below(256)));
    return s;
}

std::vector<std::string> split_lines(std::string_view text) {
    std::vector<std::string> lines;
    std::size_t start = 0;
    for (std::size_t nl; (nl = text.find('\n', start)) != std::string_view::npos; start = nl + 1)
        lines.emplace_back(text.substr(start, nl - start));
    lines.emplace_back(text.substr(start));
    return lines;
}

std::string join_lines(const std::vector<std::string>& lines) {
    std::string out;
    for (std::size_t i = 0; i < lines.size(); ++i) out += (i ? "\n" : "") + lines[i];
    return out;
}

std::uint64_t case_seed(std::uint64_t run_seed, std::uint64_t index) {
    // splitmix64 of the pair
    std::uint64_t z = run_seed + 0x9E3779B97F4A7C15ull * (index + 1);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

}  // namespace sphcast::fuzz
