#pragma once
// Small fixed-size vector used for positions, velocities and forces.
// Dimension D (2 or 3) is a template parameter so one source serves 2D and 3D; the number
// type T is a float, a double, or a SIMD pack of floats (core/simd.hpp) in the pair loops.
#include <array>
#include <cmath>
#include <cstddef>

namespace sphcast {

// Particle fields are stored in single precision (memory per particle, SIMD width);
// time, time step and global sums are double.
using real = float;

template <int D, typename T = real>
struct Vec {
    std::array<T, D> c{};

    constexpr T& operator[](int a) { return c[a]; }
    constexpr const T& operator[](int a) const { return c[a]; }

    constexpr Vec& operator+=(const Vec& o) { for (int a = 0; a < D; ++a) c[a] += o.c[a]; return *this; }
    constexpr Vec& operator-=(const Vec& o) { for (int a = 0; a < D; ++a) c[a] -= o.c[a]; return *this; }
    constexpr Vec& operator*=(T s) { for (int a = 0; a < D; ++a) c[a] *= s; return *this; }

    friend constexpr Vec operator+(Vec a, const Vec& b) { return a += b; }
    friend constexpr Vec operator-(Vec a, const Vec& b) { return a -= b; }
    friend constexpr Vec operator*(Vec a, T s) { return a *= s; }
    friend constexpr Vec operator*(T s, Vec a) { return a *= s; }
    friend constexpr Vec operator-(Vec a) { for (int k = 0; k < D; ++k) a.c[k] = -a.c[k]; return a; }
    friend constexpr bool operator==(const Vec&, const Vec&) = default;

    static constexpr Vec zero() { return Vec{}; }
    static constexpr Vec unit(int axis) { Vec v{}; v.c[axis] = T(1); return v; }
};

// Double-precision vectors for geometry and pictures: CAD coordinates and meshes need more
// digits than the single-precision particle fields.
using Vec2d = Vec<2, double>;
using Vec3d = Vec<3, double>;

template <int D, typename T>
constexpr T dot(const Vec<D, T>& a, const Vec<D, T>& b) {
    T s = 0;
    for (int k = 0; k < D; ++k) s += a[k] * b[k];
    return s;
}

template <int D, typename T>
constexpr T norm2(const Vec<D, T>& a) { return dot(a, a); }

template <int D, typename T>
T norm(const Vec<D, T>& a) {
    using std::sqrt;  // and, found by argument-dependent lookup, the SIMD pack's sqrt
    return sqrt(norm2(a));
}

// Number of independent components of a symmetric D x D tensor (3 in 2D, 6 in 3D).
template <int D>
inline constexpr int sym_size = D * (D + 1) / 2;

// Index of component (a, b) in the packed symmetric tensor: xx, yy, (zz), xy, (xz, yz).
template <int D>
constexpr int sym_index(int a, int b) {
    if (a == b) return a;
    if (a > b) { int t = a; a = b; b = t; }
    if constexpr (D == 2) return 2;
    else return a == 0 ? (b == 1 ? 3 : 4) : 5;
}

template <int D, typename T = real>
struct SymTensor {
    std::array<T, sym_size<D>> c{};
    constexpr const T& operator()(int a, int b) const { return c[sym_index<D>(a, b)]; }
};

}  // namespace sphcast
