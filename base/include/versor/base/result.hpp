#pragma once
// The one way a function says it failed on input or on the system.
//
// Result<T> holds either the value or a base::Error: what kind of failure it
// is (the user's input, or the system) and a message that says it in full.
// The kind decides the exit status once the command line reaches it: 2 for
// BadInput, 3 for System. A broken contract inside versor is neither: it
// stays an exception (versor::ContractViolation, exit 4), and so is reading
// the value of a Result that holds an error, or the error of one that holds
// a value.
//
// Nothing converts a Result silently: a caller tests it (ok(), or an
// explicit bool) and then takes value() or error(). [[nodiscard]] makes
// dropping one a compile error under -Werror. Result<void> (Status) is for
// operations without a value.
//
// Many errors at once, each with file:line:col (a scene file), go to
// base::Diagnostics instead; a Result carries one failure.
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>

namespace versor::base {

struct Error {
    enum class Kind {
        BadInput,  ///< the user's to fix: exit status 2
        System,    ///< the disk, the image library, the GL: exit status 3
    };
    Kind kind = Kind::System;
    std::string message;

    static Error badInput(std::string message) { return {Kind::BadInput, std::move(message)}; }
    static Error system(std::string message) { return {Kind::System, std::move(message)}; }
    bool isBadInput() const { return kind == Kind::BadInput; }
};

/// The exit status of the command line for a failure of this kind.
constexpr int exitStatusOf(Error::Kind kind) { return kind == Error::Kind::BadInput ? 2 : 3; }

/// Thrown when code reads the value of a failed Result, or the error of a
/// successful one: a bug in versor (a std::logic_error, hence exit 4).
class BadResultAccess : public std::logic_error {
public:
    using std::logic_error::logic_error;
};

namespace detail {
[[noreturn]] inline void badResultAccess(const char* what, const std::string& message) {
    throw BadResultAccess(std::string(what) + (message.empty() ? std::string() : ": " + message));
}
}  // namespace detail

template <class T>
class [[nodiscard]] Result {
    static_assert(!std::is_reference_v<T>, "Result holds values");
    static_assert(!std::is_same_v<std::remove_cv_t<T>, Error>, "a Result of an Error says nothing");

public:
    using value_type = T;

    /// A success. Implicit, so that `return value;` reads as it does without Result.
    Result(T value) : state_(std::in_place_index<0>, std::move(value)) {}
    /// A failure. Implicit, so that `return Error::badInput("...");` is all a failure takes.
    Result(Error error) : state_(std::in_place_index<1>, std::move(error)) {}

    bool ok() const { return state_.index() == 0; }
    explicit operator bool() const { return ok(); }

    T& value() & { check(); return std::get<0>(state_); }
    const T& value() const& { check(); return std::get<0>(state_); }
    T&& value() && { check(); return std::get<0>(std::move(state_)); }

    T& operator*() & { return value(); }
    const T& operator*() const& { return value(); }
    T&& operator*() && { return std::move(*this).value(); }
    T* operator->() { return &value(); }
    const T* operator->() const { return &value(); }

    const Error& error() const& {
        if (ok()) detail::badResultAccess("Result::error() on a success", {});
        return std::get<1>(state_);
    }
    Error&& error() && {
        if (ok()) detail::badResultAccess("Result::error() on a success", {});
        return std::get<1>(std::move(state_));
    }

private:
    void check() const {
        if (!ok()) detail::badResultAccess("Result::value() on a failure", std::get<1>(state_).message);
    }
    std::variant<T, Error> state_;
};

template <>
class [[nodiscard]] Result<void> {
public:
    using value_type = void;

    /// A success.
    Result() = default;
    /// A failure.
    Result(Error error) : error_(std::move(error)), failed_(true) {}

    bool ok() const { return !failed_; }
    explicit operator bool() const { return ok(); }
    /// Nothing to read; throws BadResultAccess on a failure, like Result<T>::value().
    void value() const {
        if (failed_) detail::badResultAccess("Result::value() on a failure", error_.message);
    }

    const Error& error() const& {
        if (!failed_) detail::badResultAccess("Result::error() on a success", {});
        return error_;
    }
    Error&& error() && {
        if (!failed_) detail::badResultAccess("Result::error() on a success", {});
        return std::move(error_);
    }

private:
    Error error_;
    bool failed_ = false;
};

/// An operation without a value.
using Status = Result<void>;

/// The message of a failure, or nothing on success: for code above base/
/// whose own interface still carries a failure as an optional message (a
/// render::FrameSink's consume and finish). The kind is dropped, so use it
/// only where the caller decides the kind itself.
template <class T>
std::optional<std::string> failureMessage(const Result<T>& result) {
    if (result) return std::nullopt;
    return result.error().message;
}

}  // namespace versor::base
