#include "watchdog.hpp"

#include <cstdio>
#include <cstdlib>

namespace sphcast::fuzz {

Watchdog::Watchdog(std::chrono::seconds limit) : limit_(limit), thread_([this] { watch(); }) {}

Watchdog::~Watchdog() {
    {
        std::lock_guard lock(mutex_);
        stop_ = true;
    }
    wake_.notify_all();
    thread_.join();
}

void Watchdog::arm(const std::string& what) {
    {
        std::lock_guard lock(mutex_);
        what_ = what;
        armed_ = true;
        deadline_ = std::chrono::steady_clock::now() + limit_;
    }
    wake_.notify_all();
}

void Watchdog::disarm() {
    std::lock_guard lock(mutex_);
    armed_ = false;
}

void Watchdog::watch() {
    std::unique_lock lock(mutex_);
    while (!stop_) {
        if (!armed_) {
            wake_.wait(lock);
            continue;
        }
        const auto deadline = deadline_;
        if (wake_.wait_until(lock, deadline) == std::cv_status::timeout && armed_ && deadline_ == deadline) {
            std::fprintf(stderr, "\nfuzz: HANG: %s ran for more than %lld s\n", what_.c_str(),
                         static_cast<long long>(limit_.count()));
            std::fflush(stderr);
            std::_Exit(3);
        }
    }
}

}  // namespace sphcast::fuzz
