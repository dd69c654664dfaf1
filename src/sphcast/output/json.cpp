#include "sphcast/output/json.hpp"

#include <cmath>
#include <cstdio>

#include "sphcast/output/atomic_file.hpp"
#include "sphcast/output/number_text.hpp"

namespace sphcast {

std::string json_quoted(const std::string& s) {
    std::string out = "\"";
    for (char c : s) {
        switch (c) {
            case '"': out += "\\\""; break;
            case '\\': out += "\\\\"; break;
            case '\b': out += "\\b"; break;
            case '\f': out += "\\f"; break;
            case '\n': out += "\\n"; break;
            case '\r': out += "\\r"; break;
            case '\t': out += "\\t"; break;
            default:
                if (static_cast<unsigned char>(c) < 0x20) {
                    char buf[8];
                    std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(c));
                    out += buf;
                } else {
                    out += c;  // UTF-8 bytes pass through unchanged
                }
        }
    }
    return out + "\"";
}

JsonObject::Member& JsonObject::member(const std::string& key) {
    for (Member& m : members_)
        if (m.key == key) return m;
    return members_.emplace_back(Member{key, {}, {}});
}

JsonObject& JsonObject::set_scalar(const std::string& key, std::string json) {
    Member& m = member(key);
    m.scalar = std::move(json);
    m.object.clear();
    return *this;
}

JsonObject& JsonObject::set(const std::string& key, double value) {
    return set_scalar(key, std::isfinite(value) ? shortest_text(value) : "null");
}

JsonObject& JsonObject::set(const std::string& key, bool value) {
    return set_scalar(key, value ? "true" : "false");
}

JsonObject& JsonObject::set(const std::string& key, const std::string& value) {
    return set_scalar(key, json_quoted(value));
}

JsonObject& JsonObject::set(const std::string& key, const char* value) {
    return set(key, std::string(value));
}

JsonObject& JsonObject::set(const std::string& key, const JsonObject& value) {
    // Copy first: value may be this object or one of its own members.
    JsonObject copy = value;
    Member& m = member(key);
    m.scalar.clear();
    m.object = {std::move(copy)};
    return *this;
}

void JsonObject::append_text(std::string& out, int indent, int depth) const {
    if (members_.empty()) {
        out += "{}";
        return;
    }
    const auto new_line = [&](int level) {
        if (indent > 0) out.append(1, '\n').append(static_cast<std::size_t>(indent) * level, ' ');
    };
    out += '{';
    for (std::size_t i = 0; i < members_.size(); ++i) {
        const Member& m = members_[i];
        if (i > 0) out += ',';
        new_line(depth + 1);
        out += json_quoted(m.key);
        out += indent > 0 ? ": " : ":";
        if (m.object.empty()) out += m.scalar;
        else m.object.front().append_text(out, indent, depth + 1);
    }
    new_line(depth);
    out += '}';
}

std::string JsonObject::text(int indent) const {
    std::string out;
    append_text(out, indent, 0);
    return out;
}

void JsonObject::write(const std::filesystem::path& path) const {
    write_file_atomic(path, text() + "\n");
}

}  // namespace sphcast
