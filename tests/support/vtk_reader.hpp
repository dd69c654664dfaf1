#pragma once
// Reading VTK files back with VTK itself (tests/tools/read_vtu.py under Debian's
// /usr/bin/python3 with python3-vtk9), so tests check what a real reader sees.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#ifndef SPHCAST_SOURCE_DIR
#error "SPHCAST_SOURCE_DIR must name the source tree (the project's CMake defines it for tests)"
#endif

namespace sphcast::test {

namespace fs = std::filesystem;

// Runs a shell command and returns its stdout; fails the test if it exits non-zero.
inline std::string command_output(const std::string& command) {
    std::FILE* pipe = ::popen(command.c_str(), "r");
    if (!pipe) ADD_FAILURE() << "cannot run " << command;
    if (!pipe) return {};
    std::string out;
    char buf[4096];
    for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, pipe)) > 0;) out.append(buf, n);
    EXPECT_EQ(::pclose(pipe), 0) << command << "\n" << out;
    return out;
}

inline std::string vtk_tool(const fs::path& file) {
    return command_output("/usr/bin/python3 " SPHCAST_SOURCE_DIR "/tests/tools/read_vtu.py '" + file.string() + "'");
}

// What VTK read from a .vtu file, as printed by read_vtu.py.
struct VtkView {
    long points = -1;
    long cells = -1;
    std::vector<double> cell_types;
    std::map<std::string, int> components;
    std::map<std::string, std::vector<double>> arrays;  // point data and "Points"
    std::map<std::string, std::vector<double>> fields;  // field data
};

inline std::vector<double> rest_as_numbers(std::istringstream& in) {
    std::vector<double> v;
    for (double x; in >> x;) v.push_back(x);
    return v;
}

inline VtkView read_with_vtk(const fs::path& file) {
    VtkView view;
    std::istringstream lines(vtk_tool(file));
    for (std::string line; std::getline(lines, line);) {
        std::istringstream in(line);
        std::string tag, name;
        in >> tag;
        if (tag == "points") in >> view.points;
        else if (tag == "cells") in >> view.cells;
        else if (tag == "celltypes") view.cell_types = rest_as_numbers(in);
        else if (tag == "array" || tag == "field") {
            in >> name >> view.components[name];
            (tag == "array" ? view.arrays : view.fields)[name] = rest_as_numbers(in);
        }
    }
    return view;
}

}  // namespace sphcast::test
