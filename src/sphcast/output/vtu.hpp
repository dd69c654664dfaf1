#pragma once
// Particle snapshots as VTK XML UnstructuredGrid (.vtu) files for ParaView/VisIt.
// Binary arrays go in one raw <AppendedData> block (UInt64 size headers, little endian):
// no base64 pass, about 58 bytes per particle.
#include <filesystem>
#include <string>

#include "sphcast/particles/particle_set.hpp"

namespace sphcast {

// One VTK_VERTEX cell per particle; points padded to 3D (z = 0 in 2D).
// PointData: velocity, pressure, density, mass, kind, id. FieldData: TimeValue.
template <int D>
std::string vtu_document(const ParticleSet<D>& p, double time);

// vtu_document written with write_file_atomic.
template <int D>
void write_vtu(const std::filesystem::path& path, const ParticleSet<D>& p, double time);

}  // namespace sphcast
