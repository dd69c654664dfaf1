#include "sphcast/run/processes.hpp"

#ifdef SPHCAST_MPI
#include <mpi.h>

#include <cstdlib>

#include "sphcast/distributed/decomposition.hpp"
#endif

namespace sphcast {

#ifdef SPHCAST_MPI
namespace {
// Whether a launcher (Open MPI's mpirun, or a PMI/PMIx one such as srun or MPICH's) started this
// process: only then is MPI started, so a plain run neither pays for MPI's start-up nor depends
// on it.
bool launched_by_mpirun() {
    for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
        if (std::getenv(v)) return true;
    return false;
}
}  // namespace

Processes::Processes(int& argc, char**& argv) {
    int started = 0;
    MPI_Initialized(&started);
    if (!started && launched_by_mpirun()) MPI_Init(&argc, &argv);
}
Processes::~Processes() {
    int started = 0, ended = 0;
    MPI_Initialized(&started);
    MPI_Finalized(&ended);
    if (started && !ended) MPI_Finalize();
}
int process_count() {
    int started = 0, n = 1;
    MPI_Initialized(&started);
    if (started) MPI_Comm_size(MPI_COMM_WORLD, &n);
    return n;
}
int process_rank() {
    int started = 0, r = 0;
    MPI_Initialized(&started);
    if (started) MPI_Comm_rank(MPI_COMM_WORLD, &r);
    return r;
}
template <int D>
std::unique_ptr<Distribution<D>> make_distribution(const Case& c) {
    if (process_count() < 2) return nullptr;
    DecompositionOptions o;
    o.imbalance = c.rebalance_imbalance;
    o.overlap = c.overlap_communication;
    return std::make_unique<Decomposition<D>>(MPI_COMM_WORLD, o);
}
#else
Processes::Processes(int&, char**&) {}
Processes::~Processes() = default;
int process_count() { return 1; }
int process_rank() { return 0; }
template <int D>
std::unique_ptr<Distribution<D>> make_distribution(const Case&) {
    return nullptr;
}
#endif

bool is_root_process() { return process_rank() == 0; }

void abort_processes([[maybe_unused]] int code) {
#ifdef SPHCAST_MPI
    if (process_count() > 1) MPI_Abort(MPI_COMM_WORLD, code);
#endif
}

template <int D>
CaseSetup<D> set_up_case(const Case& c, const Distribution<D>* dist, bool particles) {
    if (!dist || !particles) return build_case_setup<D>(c, particles);
    const bool root = is_root_process();
    CaseSetup<D> s = build_case_setup<D>(c, root);
    const Particles<D>& p = s.particles;
    const double first = dist->max(root ? double(s.inlet ? s.inlet->first_id() : p.next_id) : 0.0);  // ids < 2^32: exact
    if (!root) {
        s.particles.next_id = std::uint32_t(first);
        if (s.inlet) s.inlet->place(s.particles);
    }
    return s;
}

template CaseSetup<2> set_up_case<2>(const Case&, const Distribution<2>*, bool);
template CaseSetup<3> set_up_case<3>(const Case&, const Distribution<3>*, bool);
template std::unique_ptr<Distribution<2>> make_distribution<2>(const Case&);
template std::unique_ptr<Distribution<3>> make_distribution<3>(const Case&);

}  // namespace sphcast
