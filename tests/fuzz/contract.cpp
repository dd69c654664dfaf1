#include "contract.hpp"

#include <algorithm>
#include <exception>
#include <typeinfo>

#include "sphcast/core/error.hpp"

namespace sphcast::fuzz {

std::string contract_violation(const std::function<void()>& read, const std::vector<std::string>& names) {
    try {
        read();
        return "";
    } catch (const InputError& e) {
        const std::string message = e.what();
        const bool named = std::any_of(names.begin(), names.end(),
                                       [&](const std::string& n) { return message.find(n) != std::string::npos; });
        return named ? "" : "InputError that does not name the input: " + message;
    } catch (const std::exception& e) {
        return std::string("exception other than InputError (") + typeid(e).name() + "): " + e.what();
    } catch (...) {
        return "non-standard exception";
    }
}

}  // namespace sphcast::fuzz
