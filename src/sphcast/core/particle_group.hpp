#pragma once
// A group of particles of one kind (the melt, the inlet set, the die's walls) as a structure
// of arrays whose fields are declared at run time by the models that need them. Sorting,
// erasing, the leapfrog, the VTU writer and the checkpoint all walk the declared fields, so a
// new field (a temperature, a tracer) is one declare() call.
//
// A field is one or more float (or integer) components, each its own Column; a vector field
// has D components, a symmetric tensor D(D+1)/2 (core/vec.hpp's order: xx, yy, zz, xy, xz, yz).
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "sphcast/core/archive.hpp"
#include "sphcast/core/column.hpp"
#include "sphcast/core/vec.hpp"

namespace sphcast {

enum class FieldType : std::uint8_t { f32, u32, u8 };

enum class FieldRole : std::uint8_t {
    state,      // the state at time t that the step evolves (position, velocity, density)
    half_step,  // the leapfrog's copy of a state field at t - dt/2 (Eqs. 10-12)
    rate,       // the time derivative of a state field, summed by the passes of a step
    property,   // set at set-up and carried along (mass, id, a wall's normal)
    derived,    // recomputed from the state each step before it is read (pressure, strain rate)
    marker,     // travels with its particle through a sort, never saved (a decomposition's ghost flag)
};

struct FieldSpec {
    std::string name;
    FieldType type = FieldType::f32;
    int components = 1;
    FieldRole role = FieldRole::derived;
    bool output = false;  // written to the VTU snapshots
    // The leapfrog integrates a state field that names its rate, through a half-step field
    // called name + "_half" (declared with it by ParticleGroup::declare_integrated).
    std::string rate;

    // State, half-step and property fields travel with their particle when the group is
    // sorted and are kept in checkpoints; rates and derived fields are rebuilt every step.
    bool kept() const { return role == FieldRole::state || role == FieldRole::half_step || role == FieldRole::property; }
    bool moves() const { return kept() || role == FieldRole::marker; }
    bool operator==(const FieldSpec&) const = default;
};

using FieldId = std::uint16_t;

// Columns of one float field, read and written a particle at a time or a pack at a time.
struct ScalarRef {
    float* v = nullptr;
    float& operator[](std::size_t i) const { return v[i]; }
    template <class R> R load(std::size_t j) const { return sphcast::load<R>(v, j); }
};

template <int D>
struct VectorRef {
    float* c[D] = {};
    Vec<D> operator[](std::size_t i) const {
        Vec<D> x;
        for (int a = 0; a < D; ++a) x[a] = c[a][i];
        return x;
    }
    void set(std::size_t i, const Vec<D>& x) const { for (int a = 0; a < D; ++a) c[a][i] = x[a]; }
    template <class R> Vec<D, R> load(std::size_t j) const {
        Vec<D, R> x;
        for (int a = 0; a < D; ++a) x[a] = sphcast::load<R>(c[a], j);
        return x;
    }
};

template <int D>
struct TensorRef {
    float* c[sym_size<D>] = {};
    SymTensor<D> operator[](std::size_t i) const {
        SymTensor<D> t;
        for (int k = 0; k < sym_size<D>; ++k) t.c[k] = c[k][i];
        return t;
    }
    void set(std::size_t i, const SymTensor<D>& t) const { for (int k = 0; k < sym_size<D>; ++k) c[k][i] = t.c[k]; }
    template <class R> SymTensor<D, R> load(std::size_t j) const {
        SymTensor<D, R> t;
        for (int k = 0; k < sym_size<D>; ++k) t.c[k] = sphcast::load<R>(c[k], j);
        return t;
    }
};

class ParticleGroup {
public:
    explicit ParticleGroup(std::string name = "") : name_(std::move(name)) {}

    const std::string& name() const { return name_; }
    std::size_t size() const { return size_; }
    bool empty() const { return size_ == 0; }

    // Declares a field (again: it must match) and returns its id; new columns are zero.
    FieldId declare(const FieldSpec& spec) {
        for (FieldId f = 0; f < specs_.size(); ++f) {
            if (specs_[f].name != spec.name) continue;
            if (!(specs_[f] == spec))
                throw std::logic_error("field '" + spec.name + "' of group '" + name_ + "' declared twice, differently");
            return f;
        }
        if (spec.components < 1) throw std::logic_error("field '" + spec.name + "' has no components");
        specs_.push_back(spec);
        first_.push_back(columns_.size());
        const std::size_t bytes = spec.type == FieldType::u8 ? 1 : 4;
        for (int k = 0; k < spec.components; ++k) {
            columns_.emplace_back(bytes);
            columns_.back().resize(size_);
        }
        return FieldId(specs_.size() - 1);
    }

    // A state field with its half-step copy and its rate (Eqs. 10-12 integrate it).
    FieldId declare_integrated(const std::string& name, int components, const std::string& rate, bool output) {
        declare({rate, FieldType::f32, components, FieldRole::rate, false, ""});
        declare({name + "_half", FieldType::f32, components, FieldRole::half_step, false, ""});
        return declare({name, FieldType::f32, components, FieldRole::state, output, rate});
    }

    bool has(std::string_view name) const { return find(name) >= 0; }
    FieldId id(std::string_view name) const {
        const int f = find(name);
        if (f < 0) throw std::logic_error("group '" + name_ + "' has no field '" + std::string(name) + "'");
        return FieldId(f);
    }
    const FieldSpec& spec(FieldId f) const { return specs_[f]; }
    const std::vector<FieldSpec>& fields() const { return specs_; }

    Column& column(FieldId f, int component = 0) { return columns_[first_[f] + component]; }
    const Column& column(FieldId f, int component = 0) const { return columns_[first_[f] + component]; }

    ScalarRef scalar(FieldId f) { return {column(f).as<float>()}; }
    ScalarRef scalar(std::string_view name) { return scalar(id(name)); }
    const float* scalar_data(std::string_view name) const { return column(id(name)).as<float>(); }

    // Grows or shrinks every field; new particles are zero in every component.
    void resize(std::size_t n) {
        for (Column& c : columns_) c.resize(n);
        size_ = n;
    }
    void reserve(std::size_t n) { for (Column& c : columns_) c.reserve(n); }
    void shrink_to_fit() { for (Column& c : columns_) c.shrink_to_fit(); }
    // Appends n zeroed particles; returns the index of the first.
    std::size_t append(std::size_t n = 1) {
        const std::size_t first = size_;
        resize(size_ + n);
        return first;
    }

    // Removes the particles whose flag is set, keeping the order of the others.
    void erase_flagged(const std::vector<char>& flagged) {
        for (Column& c : columns_) c.erase_flagged(flagged.data());
        std::size_t n = 0;
        for (std::size_t i = 0; i < size_; ++i) n += !flagged[i];
        size_ = n;
    }

    // Particle k becomes old particle order[k] in every kept field and marker; rates and
    // derived fields, rebuilt before they are read, are left as they are.
    void permute(const std::vector<std::uint32_t>& order) {
        for (FieldId f = 0; f < specs_.size(); ++f)
            if (specs_[f].moves())
                for (int k = 0; k < specs_[f].components; ++k) column(f, k).permute(order.data(), scratch_);
        scratch_ = Column();
    }

    // The kept fields (FieldSpec::kept) in a checkpoint: their names, types and sizes, then
    // their columns. A checkpoint whose fields differ from the ones declared is refused.
    template <class A>
    void archive(A& a) {
        if constexpr (A::loading) resize(0);
        archive_part(a, nullptr);
    }

    // As archive, but saving leaves out the particles flagged in leave_out (none where null),
    // and loading appends to the particles held: a process's own particles without the ghost
    // copies, or several processes' parts read into one.
    template <class A>
    void archive_part(A& a, const std::uint8_t* leave_out) {
        std::vector<std::string> names;
        std::vector<std::uint8_t> shapes;  // type and components of each kept field
        for (const FieldSpec& f : specs_)
            if (f.kept()) { names.push_back(f.name); shapes.push_back(std::uint8_t(int(f.type) * 16 + f.components)); }
        std::vector<std::string> saved_names = names;
        std::vector<std::uint8_t> saved_shapes = shapes;
        std::uint64_t n = size_;
        if (leave_out && !A::loading)
            for (std::size_t i = 0; i < size_; ++i) n -= leave_out[i] != 0;
        a(saved_names);
        a(saved_shapes);
        a(n);
        const std::size_t first = A::loading ? size_ : 0;
        if constexpr (A::loading) {
            if (saved_names != names || saved_shapes != shapes)
                a.fail("the particle group '" + name_ + "' was saved with the fields " + joined(saved_names) +
                       ", this sphcast declares " + joined(names) + " (a checkpoint of another version or another physics)");
            if (n > a.stream().left()) a.fail("a group of " + std::to_string(n) + " particles runs past its end");
            resize(first + std::size_t(n));
            for (FieldId f = 0; f < specs_.size(); ++f)  // markers are not saved: they load as zero
                if (specs_[f].role == FieldRole::marker)
                    for (int k = 0; k < specs_[f].components; ++k) {
                        Column& c = column(f, k);
                        if (n > 0) std::memset(c.data() + first * c.element_bytes(), 0, std::size_t(n) * c.element_bytes());
                    }
        }
        std::vector<char> kept;
        for (FieldId f = 0; f < specs_.size(); ++f) {
            if (!specs_[f].kept()) continue;
            for (int k = 0; k < specs_[f].components; ++k) {
                Column& c = column(f, k);
                const std::size_t e = c.element_bytes();
                if constexpr (A::loading) {
                    a.stream().bytes_into(c.data() + first * e, std::size_t(n) * e);
                } else if (!leave_out) {
                    a.stream().bytes_from(c.data(), size_ * e);
                } else {
                    kept.resize(std::size_t(n) * e);
                    std::size_t m = 0;
                    for (std::size_t i = 0; i < size_; ++i)
                        if (!leave_out[i]) std::memcpy(kept.data() + e * m++, c.data() + i * e, e);
                    a.stream().bytes_from(kept.data(), kept.size());
                }
            }
        }
    }

    // Bytes held by the fields (capacity, not only size).
    std::size_t bytes() const {
        std::size_t b = 0;
        for (const Column& c : columns_) b += c.bytes_held();
        return b;
    }

private:
    static std::string joined(const std::vector<std::string>& names) {
        std::string s = "[";
        for (const auto& n : names) s += (s.size() > 1 ? ", " : "") + n;
        return s + "]";
    }

    int find(std::string_view name) const {
        for (std::size_t f = 0; f < specs_.size(); ++f)
            if (specs_[f].name == name) return int(f);
        return -1;
    }

    std::string name_;
    std::size_t size_ = 0;
    std::vector<FieldSpec> specs_;
    std::vector<std::size_t> first_;  // first column of each field
    std::vector<Column> columns_;
    Column scratch_;
};

// Typed views of a group's fields by name (free functions, so that templates need no
// `.template` to call them).
template <int D>
VectorRef<D> vector_field(ParticleGroup& g, FieldId f) {
    VectorRef<D> r;
    for (int a = 0; a < D; ++a) r.c[a] = g.column(f, a).as<float>();
    return r;
}
template <int D>
VectorRef<D> vector_field(ParticleGroup& g, std::string_view name) { return vector_field<D>(g, g.id(name)); }
// A read view of a const group's field (the reference types carry no const; do not write).
template <int D>
VectorRef<D> vector_field(const ParticleGroup& g, std::string_view name) {
    return vector_field<D>(const_cast<ParticleGroup&>(g), name);
}
template <int D>
TensorRef<D> tensor_field(ParticleGroup& g, std::string_view name) {
    const FieldId f = g.id(name);
    TensorRef<D> r;
    for (int k = 0; k < sym_size<D>; ++k) r.c[k] = g.column(f, k).as<float>();
    return r;
}
template <class T>
T* integer_field(ParticleGroup& g, std::string_view name) { return g.column(g.id(name)).as<T>(); }
template <class T>
const T* integer_field(const ParticleGroup& g, std::string_view name) { return g.column(g.id(name)).as<T>(); }

// The ghost copies' markers (field "halo", 1 on a copy of another process's particle; see
// solver/distribution.hpp), or null where the group has none (a serial run).
inline const std::uint8_t* halo_markers(const ParticleGroup& g) {
    return g.has("halo") ? integer_field<std::uint8_t>(g, "halo") : nullptr;
}

// The owned particles' markers of a distributed run (field "edge", 1 within a support of
// another process's part: they read ghosts), or null where the group has none.
inline const std::uint8_t* edge_markers(const ParticleGroup& g) {
    return g.has("edge") ? integer_field<std::uint8_t>(g, "edge") : nullptr;
}
inline std::uint8_t* edge_markers(ParticleGroup& g) {
    return g.has("edge") ? integer_field<std::uint8_t>(g, "edge") : nullptr;
}

// The particles of g that are its own, not ghost copies.
inline std::size_t owned_count(const ParticleGroup& g) {
    const std::uint8_t* halo = halo_markers(g);
    std::size_t n = g.size();
    if (halo)
        for (std::size_t i = 0; i < g.size(); ++i) n -= halo[i];
    return n;
}

// One particle's vector field, read from a const group (outputs, analysis).
template <int D>
Vec<D> vector_at(const ParticleGroup& g, std::string_view name, std::size_t i) {
    const FieldId f = g.id(name);
    Vec<D> x;
    for (int a = 0; a < D; ++a) x[a] = g.column(f, a).as<float>()[i];
    return x;
}

}  // namespace sphcast
