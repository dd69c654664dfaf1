#pragma once
// What a neighbour search needs of a domain decomposition (distributed/decomposition.hpp):
// the global lattice of cells, so every process lays the same cells a serial run would, and
// the refresh of ghost copies (halo particles) between the passes of a step. A serial run has
// neither: Neighbours::halo is null and the grid is laid over the group's own particles.
#include <algorithm>
#include <cstddef>
#include <vector>

#include "sphcast/core/particle_group.hpp"
#include "sphcast/core/vec.hpp"

namespace sphcast {

// The box and count of a group's particles over all processes: cells start at lo and have the
// size a serial run of count particles would choose, so a neighbour's place in the order of
// the gather (cell, then id) is the same on every process.
template <int D>
struct CellLattice {
    Vec<D> lo{}, hi{};
    std::size_t count = 0;
};

// The lattice of the first n points alone: their lowest and highest coordinate on each axis
// (both zero when n = 0: an empty group still gets a one-cell grid).
template <int D>
CellLattice<D> lattice_of(const VectorRef<D>& x, std::size_t n) {
    CellLattice<D> l;
    l.count = n;
    if (n == 0) return l;
    for (int a = 0; a < D; ++a) {
        l.lo[a] = l.hi[a] = x.c[a][0];
        for (std::size_t i = 1; i < n; ++i) {
            l.lo[a] = std::min(l.lo[a], x.c[a][i]);
            l.hi[a] = std::max(l.hi[a], x.c[a][i]);
        }
    }
    return l;
}

// Names of the fields a refresh carries.
using FieldNames = std::vector<const char*>;

class Halo {
public:
    virtual ~Halo() = default;
    // The ghost copies in group g take their owners' current values of these fields; a pass
    // calls it after writing a field that a later pass reads of its neighbours.
    virtual void refresh(ParticleGroup& g, const FieldNames& fields) const = 0;
    // The same in two halves, so that a pass computes its particles that read no ghost while
    // the values travel (exec/parallel_for.hpp's Targets): post_refresh sends this process's
    // values and posts the receives; arrive() waits for every refresh posted and writes the
    // ghosts' values. A decomposition told not to overlap refreshes in post_refresh.
    virtual void post_refresh(ParticleGroup& g, const FieldNames& fields) const = 0;
    virtual void progress() const = 0;  // moves the posted messages on (call it now and then)
    virtual void arrive() const = 0;
    virtual bool in_flight() const = 0;
    // Collective: values[k] becomes what the process owning point k (dim coordinates each in
    // points) computed there; a model sampling points (pressure probes) is right only there,
    // where every particle within a support is present.
    virtual void from_owners(int dim, const std::vector<double>& points, std::vector<double>& values) const = 0;
};

// Refreshes where there is a halo (a distributed run); nothing in a serial one.
inline void refresh_halo(const Halo* halo, ParticleGroup& g, const FieldNames& fields) {
    if (halo) halo->refresh(g, fields);
}
// Posts a refresh where there is a halo, to arrive while the next pass runs its interior.
inline void post_halo(const Halo* halo, ParticleGroup& g, const FieldNames& fields) {
    if (halo) halo->post_refresh(g, fields);
}

}  // namespace sphcast
