#pragma once
// Particle snapshots as VTK XML UnstructuredGrid (.vtu) files for ParaView/VisIt.
// Binary arrays go in one raw <AppendedData> block (UInt64 size headers, little endian):
// no base64 pass, about 58 bytes per particle.
#include <filesystem>
#include <string>
#include <vector>

#include "sphcast/core/particles.hpp"

namespace sphcast {

// One VTK_VERTEX cell per particle, the melt first, then the inlet set, then the walls;
// points padded to 3D (z = 0 in 2D). PointData: every field a group declares for output
// (velocity, pressure, density, mass, id, and whatever a model adds; a group without the
// field writes zeros), and the particle kind (Kind). FieldData: TimeValue. Ghost copies of
// another process's particles are left out, and the inlet set unless with_inlet (a process
// other than 0 writing its piece: process 0's piece holds it).
template <int D>
std::string vtu_document(const Particles<D>& p, double time, bool with_inlet = true);

// vtu_document written with write_file_atomic.
template <int D>
void write_vtu(const std::filesystem::path& path, const Particles<D>& p, double time, bool with_inlet = true);

// The index (.pvtu) of a snapshot written in pieces, one .vtu per process as vtu_document
// writes them: the arrays of p's groups (any piece's: every process declares the same
// fields) and the pieces' file names, relative to the .pvtu's folder. The time is in each
// piece and in the .pvd.
template <int D>
std::string pvtu_document(const Particles<D>& p, const std::vector<std::string>& pieces);

}  // namespace sphcast
