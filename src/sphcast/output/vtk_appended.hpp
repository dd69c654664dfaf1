#pragma once
// The raw <AppendedData> block shared by the VTK XML writers: each array's bytes follow a
// UInt64 byte count, in the host's byte order, which the writers declare LittleEndian.
#include <bit>
#include <cstdint>
#include <string>
#include <vector>

namespace sphcast {

static_assert(std::endian::native == std::endian::little, "VTK writers assume a little-endian host");

template <typename T> inline constexpr const char* vtk_type = nullptr;
template <> inline constexpr const char* vtk_type<float> = "Float32";
template <> inline constexpr const char* vtk_type<double> = "Float64";
template <> inline constexpr const char* vtk_type<std::uint8_t> = "UInt8";
template <> inline constexpr const char* vtk_type<std::uint32_t> = "UInt32";
template <> inline constexpr const char* vtk_type<std::int64_t> = "Int64";

// Collects arrays into the appended block; each array() returns the DataArray tag that
// points at its bytes.
class AppendedData {
public:
    template <typename T>
    std::string array(const char* name, int components, const std::vector<T>& values) {
        static_assert(vtk_type<T> != nullptr, "no VTK type name for this element type");
        const std::uint64_t size = values.size() * sizeof(T);
        std::string tag = std::string("<DataArray type=\"") + vtk_type<T> + "\" Name=\"" + name +
                          "\" NumberOfComponents=\"" + std::to_string(components) + "\" NumberOfTuples=\"" +
                          std::to_string(values.size() / components) + "\" format=\"appended\" offset=\"" +
                          std::to_string(bytes_.size()) + "\"/>\n";
        append_raw(&size, sizeof size);
        append_raw(values.data(), size);
        return tag;
    }
    const std::string& bytes() const { return bytes_; }

private:
    void append_raw(const void* data, std::size_t n) {
        bytes_.append(static_cast<const char*>(data), n);
    }
    std::string bytes_;
};

}  // namespace sphcast
