#pragma once
// Turns a hang into a replayable failure: when one fuzz case runs past its time limit the
// watchdog prints what it was told about the case and ends the process (in-process code
// cannot be interrupted safely).
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>

namespace sphcast::fuzz {

class Watchdog {
public:
    explicit Watchdog(std::chrono::seconds limit);
    ~Watchdog();
    Watchdog(const Watchdog&) = delete;
    Watchdog& operator=(const Watchdog&) = delete;

    void arm(const std::string& what);  // a case starts
    void disarm();                      // it ended in time

private:
    void watch();

    std::chrono::seconds limit_;
    std::mutex mutex_;
    std::condition_variable wake_;
    std::string what_;
    bool armed_ = false;
    bool stop_ = false;
    std::chrono::steady_clock::time_point deadline_;
    std::thread thread_;
};

}  // namespace sphcast::fuzz
