#pragma once
// A small JSON writer for run summaries and metadata: objects of scalars and nested
// objects, keys kept in insertion order so files diff cleanly between runs.
#include <concepts>
#include <filesystem>
#include <string>
#include <vector>

namespace sphcast {

class JsonObject {
public:
    // Each set() adds key at the end, or replaces its value in place if already present.
    JsonObject& set(const std::string& key, double value);  // non-finite -> null
    JsonObject& set(const std::string& key, bool value);
    JsonObject& set(const std::string& key, const std::string& value);
    JsonObject& set(const std::string& key, const char* value);  // else a literal would pick bool
    JsonObject& set(const std::string& key, const JsonObject& value);

    // All integer types (int, long long, std::size_t, ...), printed exactly.
    template <std::integral T>
        requires(!std::same_as<T, bool>)
    JsonObject& set(const std::string& key, T value) {
        return set_scalar(key, std::to_string(value));
    }

    // indent > 0: one member per line, nested objects indented further; indent <= 0: one line.
    std::string text(int indent = 2) const;
    void write(const std::filesystem::path& path) const;  // atomic, text() plus a newline

private:
    struct Member {
        std::string key;
        std::string scalar;               // JSON text of a scalar value
        std::vector<JsonObject> object;   // one element for an object value (vector allows the
                                          // incomplete type here)
    };

    JsonObject& set_scalar(const std::string& key, std::string json);
    Member& member(const std::string& key);
    void append_text(std::string& out, int indent, int depth) const;

    std::vector<Member> members_;
};

// key or string value as a quoted JSON string.
std::string json_quoted(const std::string& s);

}  // namespace sphcast
