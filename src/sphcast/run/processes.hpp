#pragma once
// The processes of a run: one, or those mpirun started (an MPI build, SPHCAST_MPI). A run on
// more than one process is decomposed (distributed/decomposition.hpp); its outputs are those of
// a serial run, written by process 0 from the particles gathered there.
#include <memory>

#include "sphcast/case/case.hpp"
#include "sphcast/setup/case_setup.hpp"
#include "sphcast/solver/distribution.hpp"

namespace sphcast {

// Starts MPI where the build has it and mpirun (or another launcher) started the program, and
// ends it when the program ends; a program run without a launcher is one process, without MPI.
class Processes {
public:
    Processes(int& argc, char**& argv);
    ~Processes();
    Processes(const Processes&) = delete;
    Processes& operator=(const Processes&) = delete;
};

int process_count();
int process_rank();
bool is_root_process();
// After an error on several processes: ends them all with this exit code (the others may be
// waiting for this one); on one process it returns.
void abort_processes(int code);

// A decomposition over the processes, or null on one.
template <int D>
std::unique_ptr<Distribution<D>> make_distribution(const Case& c);

// The case's set-up. Distributed (collective): process 0 alone makes the particles, which its
// decomposition's start sends to the processes that own their places, so that no other process
// holds the whole case; every process reads the geometry (cavity, gate) and places the inlet
// set, with the ids process 0 gives it.
// particles false: no process makes any (a resumed run: its checkpoint brings them).
template <int D>
CaseSetup<D> set_up_case(const Case& c, const Distribution<D>* dist, bool particles = true);

}  // namespace sphcast
