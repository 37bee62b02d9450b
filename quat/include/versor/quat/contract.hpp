#pragma once
// A broken contract inside a program (a non-unit quaternion where a unit one is
// required, a zero axis) throws ContractViolation with the offending values in
// its message. Bad user input is never reported this way: the scene loader
// checks its input and reports file, line and column before calling the core.
#include <sstream>
#include <stdexcept>
#include <string>

namespace versor {

class ContractViolation : public std::logic_error {
public:
    using std::logic_error::logic_error;
};

namespace detail {
template <class... Parts>
[[noreturn]] void contractViolation(const Parts&... parts) {
    std::ostringstream message;
    (message << ... << parts);
    throw ContractViolation(message.str());
}
}  // namespace detail

}  // namespace versor
