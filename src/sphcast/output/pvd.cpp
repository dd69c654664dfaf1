#include "sphcast/output/pvd.hpp"

#include "sphcast/output/atomic_file.hpp"
#include "sphcast/output/number_text.hpp"

namespace sphcast {

namespace {

// Escapes text for a double-quoted XML attribute.
std::string xml_attribute(const std::string& s) {
    std::string out;
    for (char c : s) {
        switch (c) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            default: out += c;
        }
    }
    return out;
}

}  // namespace

void PvdIndex::add(double time, const std::string& relative_file) {
    entries_.push_back({time, relative_file});
}

void PvdIndex::write(const std::filesystem::path& path) const {
    std::string xml =
        "<?xml version=\"1.0\"?>\n"
        "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n<Collection>\n";
    for (const Entry& e : entries_)
        xml += "<DataSet timestep=\"" + shortest_text(e.time) + "\" group=\"\" part=\"0\" file=\"" +
               xml_attribute(e.file) + "\"/>\n";
    xml += "</Collection>\n</VTKFile>\n";
    write_file_atomic(path, xml);
}

}  // namespace sphcast
