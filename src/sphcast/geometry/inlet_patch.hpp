#pragma once
// The inlet of a 3D die: a flat rectangle or disc on the cavity surface through which the
// melt enters, with its checks against the die surface and its particle lattice.
#include <string>
#include <vector>

#include "sphcast/geometry/surface_mesh.hpp"

namespace sphcast {

struct InletPatch3D {
    enum class Shape { rectangle, circle };
    Vec3d centre;                    // metres, on the cavity surface
    Vec3d normal;                    // the inflow direction, into the cavity
    Shape shape = Shape::rectangle;
    double width = 0, height = 0;    // rectangle: along `axis` and along normal x axis
    Vec3d axis{};                    // rectangle's width direction in its plane; zero: picked automatically
    double radius = 0;               // circle
};

// Orthonormal frame of the patch: e1 along the width, e2 along the height, n into the cavity.
struct PatchFrame {
    Vec3d e1, e2, n;
};

PatchFrame patch_frame(const InletPatch3D& patch);

double inlet_area(const InletPatch3D& patch);

// Whether in-plane offset (s, t) along (e1, e2) from the centre lies within the patch
// shrunk by `inset` on every side.
bool within_patch(const InletPatch3D& patch, double s, double t, double inset = 0);

// Centred square lattice of spacing dp on the patch plane, each point at least dp/2 inside
// the rim, for spawning inlet particles.
std::vector<Vec3d> inlet_lattice(const InletPatch3D& patch, double dp);

// Throws InputError (message in mm, naming `file`, with the fix) when the patch is
// narrower than 3 dp, its centre or rim lies farther than dp from the cavity surface, or
// its normal points out of the cavity.
void check_inlet_patch(const SurfaceMesh& mesh, const InletPatch3D& patch, double dp, const std::string& file);

}  // namespace sphcast
