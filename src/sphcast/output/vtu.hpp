#pragma once
// Particle snapshots as VTK XML UnstructuredGrid (.vtu) files for ParaView/VisIt.
// Binary arrays go in one raw <AppendedData> block (UInt64 size headers, little endian):
// no base64 pass, about 58 bytes per particle.
#include <filesystem>
#include <string>

#include "sphcast/core/particles.hpp"

namespace sphcast {

// One VTK_VERTEX cell per particle, the melt first, then the inlet set, then the walls;
// points padded to 3D (z = 0 in 2D). PointData: every field a group declares for output
// (velocity, pressure, density, mass, id, and whatever a model adds; a group without the
// field writes zeros), and the particle kind (Kind). FieldData: TimeValue.
template <int D>
std::string vtu_document(const Particles<D>& p, double time);

// vtu_document written with write_file_atomic.
template <int D>
void write_vtu(const std::filesystem::path& path, const Particles<D>& p, double time);

}  // namespace sphcast
