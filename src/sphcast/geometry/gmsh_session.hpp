#pragma once
// gmsh keeps one global model: a session lives exactly as long as one read (or, in the tests,
// one solid built), quiet and single-threaded (the machine is shared), and is finalised on
// every path out. gmsh sets the process-wide OpenMP thread count, so the caller's is
// restored afterwards.
#include <gmsh.h>
#include <omp.h>

namespace sphcast {

class GmshSession {
public:
    GmshSession() : threads_(omp_get_max_threads()) {
        gmsh::initialize(0, nullptr, false);
        gmsh::option::setNumber("General.Terminal", 0);
        gmsh::option::setNumber("General.NumThreads", 1);
    }
    ~GmshSession() {
        gmsh::finalize();
        omp_set_num_threads(threads_);
    }
    GmshSession(const GmshSession&) = delete;
    GmshSession& operator=(const GmshSession&) = delete;

private:
    int threads_;
};

}  // namespace sphcast
