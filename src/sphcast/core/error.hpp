#pragma once
// Errors carry their context as text; the CLI prints what() and maps the type to an exit code.
#include <stdexcept>
#include <string>

namespace sphcast {

// Bad input (case file, geometry, command line): exit code 2.
struct InputError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// A run that started but could not go on (instability, I/O failure): exit code 1.
struct RunError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

}  // namespace sphcast
