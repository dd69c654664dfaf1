#pragma once
// Closest point on a triangle, and which feature (face, edge, vertex) it lies on: the
// feature picks the pseudo-normal that makes inside/outside signs consistent at edges.
#include "sphcast/geometry/vec3.hpp"

namespace sphcast {

// Where the closest point lies: inside the face, on edge k (from vertex k to k+1), or at vertex k.
enum class TriangleFeature { face, edge, vertex };

struct TrianglePoint {
    Vec3d point;
    TriangleFeature feature = TriangleFeature::face;
    int index = 0;  // edge or vertex number, 0..2
};

// Closest point of triangle (a, b, c) to p, by the Voronoi regions of its vertices and edges.
TrianglePoint closest_on_triangle(const Vec3d& p, const Vec3d& a, const Vec3d& b, const Vec3d& c);

// Signed solid angle of triangle (a, b, c) seen from p (Van Oosterom & Strackee 1983);
// positive when the triangle's normal (right-hand rule) points away from p.
double solid_angle(const Vec3d& p, const Vec3d& a, const Vec3d& b, const Vec3d& c);

}  // namespace sphcast
