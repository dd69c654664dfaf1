#include "sphcast/pictures/particle_pictures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace sphcast {

PictureField picture_field_of(const std::string& name) {
    if (name == "pressure") return PictureField::pressure;
    if (name == "speed") return PictureField::speed;
    if (name == "temperature") return PictureField::temperature;
    throw std::invalid_argument("picture field '" + name + "' is not pressure, speed or temperature");
}

namespace {

// The value each melt particle is coloured by.
template <int D>
std::vector<double> field_values(const ParticleGroup& fluid, PictureField field) {
    std::vector<double> v(fluid.size());
    if (field == PictureField::temperature) {
        const float* t = fluid.scalar_data("temperature");
        for (std::size_t i = 0; i < v.size(); ++i) v[i] = t[i];
        return v;
    }
    if (field == PictureField::pressure) {
        const float* pressure = fluid.scalar_data("pressure");
        for (std::size_t i = 0; i < v.size(); ++i) v[i] = 1e-3 * pressure[i];
        return v;
    }
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = double(norm(vector_at<D>(fluid, "velocity", i)));
    return v;
}

// A group's particles in id order: discs painted over each other come out the same whatever
// order the run holds them in (a distributed run gathers them by process).
std::vector<std::size_t> by_id(const ParticleGroup& g) {
    std::vector<std::size_t> order(g.size());
    for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
    if (!g.has("id")) return order;
    const std::uint32_t* id = integer_field<std::uint32_t>(g, "id");
    std::sort(order.begin(), order.end(), [id](std::size_t a, std::size_t b) { return id[a] < id[b]; });
    return order;
}

const char* field_label(PictureField field) {
    switch (field) {
        case PictureField::pressure: return "pressure [kPa]";
        case PictureField::speed: return "speed [m/s]";
        case PictureField::temperature: return "temperature [degC]";
    }
    return "";
}

template <int D>
Vec<D, double> as_double(const Vec<D>& x) {
    Vec<D, double> out;
    for (int a = 0; a < D; ++a) out[a] = x[a];
    return out;
}

}  // namespace

template <int D>
PlotFrame particle_frame(const Particles<D>& p, PictureField field, double dp,
                         const std::vector<std::vector<Vec<D, double>>>& outlines, const std::string& title,
                         const OrthoView& view) {
    PlotFrame f;
    const std::vector<double> v = field_values<D>(p.fluid, field);
    const std::vector<std::size_t> fluid = by_id(p.fluid);
    if constexpr (D == 2) {
        for (std::size_t i : fluid) {
            const Vec<2> x = vector_at<2>(p.fluid, "position", i);
            f.discs.push_back({x[0], x[1], v[i]});
        }
        for (std::size_t i : by_id(p.wall)) {
            const Vec<2> x = vector_at<2>(p.wall, "position", i);
            f.walls.push_back({{x[0], x[1]}});
        }
        f.outlines = outlines;
    } else {
        std::vector<Vec<3, double>> x(fluid.size());
        std::vector<double> values(fluid.size());
        for (std::size_t k = 0; k < fluid.size(); ++k) {
            x[k] = as_double(vector_at<3>(p.fluid, "position", fluid[k]));
            values[k] = v[fluid[k]];
        }
        f = projected_frame(view, x, values);
        f.outlines = project_polylines(view, outlines);
    }
    f.disc_radius = 0.5 * dp;
    f.wall_radius = 0.3 * dp;
    f.value_label = field_label(field);
    f.title = title;
    return f;
}

std::string snapshot_title(double time, double fill_fraction) {
    char text[96];
    if (fill_fraction >= 0) std::snprintf(text, sizeof text, "t = %.2f ms   fill %.1f %%", 1e3 * time, 100 * fill_fraction);
    else std::snprintf(text, sizeof text, "t = %.2f ms", 1e3 * time);
    return text;
}

GridImage cell_value_image(const OccupancyGrid<2>& grid, const std::vector<double>& values,
                           const std::vector<std::vector<Vec<2, double>>>& outlines, const std::string& label,
                           const std::string& title) {
    const GridLayout<2>& g = grid.layout();
    GridImage img;
    img.nx = g.counts[0];
    img.ny = g.counts[1];
    img.origin = g.origin;
    img.cell = g.size;
    img.values.resize(grid.cell_count());
    for (std::size_t k = 0; k < grid.cell_count(); ++k)
        img.values[k] = !grid.cavity(k) ? std::nan("") : std::isnan(values[k]) ? GridImage::never_filled : values[k];
    img.outlines = outlines;
    img.value_label = label;
    img.title = title;
    return img;
}

template PlotFrame particle_frame<2>(const Particles<2>&, PictureField, double, const std::vector<std::vector<Vec<2, double>>>&,
                                     const std::string&, const OrthoView&);
template PlotFrame particle_frame<3>(const Particles<3>&, PictureField, double, const std::vector<std::vector<Vec<3, double>>>&,
                                     const std::string&, const OrthoView&);

}  // namespace sphcast
