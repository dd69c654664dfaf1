#include "sphcast/output/vtu.hpp"

#include <cstdint>
#include <cstring>
#include <numeric>
#include <vector>

#include "sphcast/output/atomic_file.hpp"
#include "sphcast/output/vtk_appended.hpp"

namespace sphcast {

namespace {

constexpr std::uint8_t vtk_vertex = 1;

template <typename T>
std::vector<T> counting(std::size_t n, T first) {
    std::vector<T> v(n);
    std::iota(v.begin(), v.end(), first);
    return v;
}

// The particles a document holds: each group's own ones (not ghost copies), the inlet set's
// only if asked.
template <int D>
struct Shown {
    const Particles<D>& p;
    bool inlet;

    bool holds(const ParticleGroup& g) const { return inlet || &g != &p.inlet; }
    std::size_t count(const ParticleGroup& g) const { return holds(g) ? owned_count(g) : 0; }
    std::size_t size() const { return count(p.fluid) + count(p.inlet) + count(p.wall); }
    // f(i) for each shown particle i of g, in order.
    template <class F>
    void each(const ParticleGroup& g, F&& f) const {
        if (!holds(g)) return;
        const std::uint8_t* ghost = halo_markers(g);
        for (std::size_t i = 0; i < g.size(); ++i)
            if (!ghost || !ghost[i]) f(i);
    }
};

// One field over the shown particles of every group, in group order, D-vectors padded to 3
// components; zero where a group lacks it.
template <int D, typename T>
std::vector<T> gathered(const Shown<D>& shown, const FieldSpec& f, int out_components) {
    std::vector<T> out(shown.size() * std::size_t(out_components), T(0));
    std::size_t first = 0;
    shown.p.for_each_group([&](const ParticleGroup& g) {
        if (g.has(f.name)) {
            const FieldId id = g.id(f.name);
            for (int k = 0; k < f.components; ++k) {
                const T* c = g.column(id, k).template as<T>();
                std::size_t m = first;
                shown.each(g, [&](std::size_t i) { out[m++ * out_components + k] = c[i]; });
            }
        }
        first += shown.count(g);
    });
    return out;
}

template <int D>
std::vector<std::uint8_t> kinds(const Shown<D>& shown) {
    const Particles<D>& p = shown.p;
    std::vector<std::uint8_t> out;
    out.reserve(shown.size());
    out.insert(out.end(), shown.count(p.fluid), std::uint8_t(Kind::fluid));
    const float* control = p.inlet.scalar_data("control_row");
    shown.each(p.inlet, [&](std::size_t i) {
        out.push_back(std::uint8_t(control[i] > 0 ? Kind::inlet_control : Kind::inlet_virtual));
    });
    out.insert(out.end(), shown.count(p.wall), std::uint8_t(Kind::wall));
    return out;
}

// The output fields of all groups, each once, in the order the groups declare them.
template <int D>
std::vector<FieldSpec> output_fields(const Particles<D>& p) {
    std::vector<FieldSpec> out;
    p.for_each_group([&](const ParticleGroup& g) {
        for (const FieldSpec& f : g.fields()) {
            if (!f.output || f.name == "position") continue;
            bool seen = false;
            for (const FieldSpec& o : out) seen = seen || o.name == f.name;
            if (!seen) out.push_back(f);
        }
    });
    return out;
}

}  // namespace

template <int D>
std::string vtu_document(const Particles<D>& p, double time, bool with_inlet) {
    const Shown<D> shown{p, with_inlet};
    const std::size_t n = shown.size();
    const std::string count = std::to_string(n);
    AppendedData data;

    std::string xml =
        "<?xml version=\"1.0\"?>\n"
        "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
        "<UnstructuredGrid>\n<FieldData>\n";
    xml += data.array("TimeValue", 1, std::vector<double>{time});
    xml += "</FieldData>\n<Piece NumberOfPoints=\"" + count + "\" NumberOfCells=\"" + count + "\">\n";
    xml += "<PointData Scalars=\"pressure\" Vectors=\"velocity\">\n";
    for (const FieldSpec& f : output_fields(p)) {
        const int components = f.components == D ? 3 : f.components;  // VTK's vectors are 3D
        if (f.type == FieldType::f32) xml += data.array(f.name.c_str(), components, gathered<D, float>(shown, f, components));
        else if (f.type == FieldType::u32) xml += data.array(f.name.c_str(), components, gathered<D, std::uint32_t>(shown, f, components));
        else xml += data.array(f.name.c_str(), components, gathered<D, std::uint8_t>(shown, f, components));
    }
    xml += data.array("kind", 1, kinds(shown));
    xml += "</PointData>\n<Points>\n";
    xml += data.array("Points", 3, gathered<D, float>(shown, p.fluid.spec(p.fluid.id("position")), 3));
    xml += "</Points>\n<Cells>\n";
    xml += data.array("connectivity", 1, counting<std::int64_t>(n, 0));
    xml += data.array("offsets", 1, counting<std::int64_t>(n, 1));
    xml += data.array("types", 1, std::vector<std::uint8_t>(n, vtk_vertex));
    xml += "</Cells>\n</Piece>\n</UnstructuredGrid>\n<AppendedData encoding=\"raw\">\n_";
    xml += data.bytes();
    xml += "\n</AppendedData>\n</VTKFile>\n";
    return xml;
}

template <int D>
void write_vtu(const std::filesystem::path& path, const Particles<D>& p, double time, bool with_inlet) {
    write_file_atomic(path, vtu_document(p, time, with_inlet));
}

template <int D>
std::string pvtu_document(const Particles<D>& p, const std::vector<std::string>& pieces) {
    std::string xml =
        "<?xml version=\"1.0\"?>\n"
        "<VTKFile type=\"PUnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
        "<PUnstructuredGrid GhostLevel=\"0\">\n<PPointData Scalars=\"pressure\" Vectors=\"velocity\">\n";
    auto declare = [&](const char* type, const std::string& name, int components) {
        xml += std::string("<PDataArray type=\"") + type + "\" Name=\"" + name + "\" NumberOfComponents=\"" +
               std::to_string(components) + "\"/>\n";
    };
    for (const FieldSpec& f : output_fields(p)) {
        const int components = f.components == D ? 3 : f.components;
        declare(f.type == FieldType::f32   ? vtk_type<float>
                : f.type == FieldType::u32 ? vtk_type<std::uint32_t>
                                           : vtk_type<std::uint8_t>,
                f.name, components);
    }
    declare(vtk_type<std::uint8_t>, "kind", 1);
    xml += "</PPointData>\n<PPoints>\n";
    declare(vtk_type<float>, "Points", 3);
    xml += "</PPoints>\n";
    for (const std::string& piece : pieces) xml += "<Piece Source=\"" + piece + "\"/>\n";
    xml += "</PUnstructuredGrid>\n</VTKFile>\n";
    return xml;
}

template std::string vtu_document<2>(const Particles<2>&, double, bool);
template std::string vtu_document<3>(const Particles<3>&, double, bool);
template void write_vtu<2>(const std::filesystem::path&, const Particles<2>&, double, bool);
template void write_vtu<3>(const std::filesystem::path&, const Particles<3>&, double, bool);
template std::string pvtu_document<2>(const Particles<2>&, const std::vector<std::string>&);
template std::string pvtu_document<3>(const Particles<3>&, const std::vector<std::string>&);

}  // namespace sphcast
