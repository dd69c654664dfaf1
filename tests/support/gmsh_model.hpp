#pragma once
// A quiet gmsh session with one named model, for tests that build solids with gmsh. gmsh
// sets the process-wide OpenMP thread count, so the caller's is restored at the end.
#include <gmsh.h>
#include <omp.h>

#include <string>

namespace sphcast::test {

class GmshModel {
public:
    explicit GmshModel(const std::string& name) : threads_(omp_get_max_threads()) {
        gmsh::initialize(0, nullptr, false);
        gmsh::option::setNumber("General.Terminal", 0);
        gmsh::model::add(name);
    }
    ~GmshModel() {
        gmsh::finalize();
        omp_set_num_threads(threads_);
    }
    GmshModel(const GmshModel&) = delete;
    GmshModel& operator=(const GmshModel&) = delete;

private:
    int threads_;
};

}  // namespace sphcast::test
