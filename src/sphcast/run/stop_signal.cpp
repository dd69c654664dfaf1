#include "sphcast/run/stop_signal.hpp"

#include <atomic>
#include <csignal>

namespace sphcast {

namespace {

// The one piece of global state: written by the handler, read by the run loop.
std::atomic<int> requested_stop{0};
static_assert(std::atomic<int>::is_always_lock_free, "a signal handler may only touch lock-free atomics");

extern "C" void record_stop(int signal) { requested_stop.store(signal); }

}  // namespace

void install_stop_handlers() {
    std::signal(SIGINT, record_stop);
    std::signal(SIGTERM, record_stop);
}

int stop_signal() { return requested_stop.load(); }

void clear_stop_signal() { requested_stop.store(0); }

}  // namespace sphcast
