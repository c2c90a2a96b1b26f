// How phonglab reports a failure the user can cause (a bad file, value, flag or path): the
// function returns Result<T>, the value or an Error; Status (Result<void>) where there is no value.
// The message is one line that names the file, the position and the field ("a.json:3:14:
// /material/shininess: 2000 is out of range [0, 1000]"), what it quotes made printable
// (core/support/utf8.hpp). Exceptions are for what no caller can mend where it stands (a GL
// failure: GlError, ShaderError; std::bad_alloc): main() catches them and exits 1.
// README "Layout" says the same.
#pragma once

#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>

namespace phonglab {

struct Error {
    std::string message;  // one line: "<file>[:<line>[:<column>]]: [<field>: ]<what is wrong>"
    friend bool operator==(const Error&, const Error&) = default;
};

// The value, or why there is none. E is Error unless a caller needs more than the message
// (SaveError says whether the target existed).
template <class T, class E = Error>
class [[nodiscard]] Result {
public:
    static_assert(!std::is_same_v<std::remove_cvref_t<T>, E>, "a Result's value and error types differ");

    Result(T value) : state_(std::in_place_index<0>, std::move(value)) {}  // NOLINT: implicit by design
    Result(E error) : state_(std::in_place_index<1>, std::move(error)) {}  // NOLINT: implicit by design

    bool ok() const { return state_.index() == 0; }
    explicit operator bool() const { return ok(); }

    // value() and error() require ok() and !ok() respectively (std::get checks: a wrong access
    // throws std::bad_variant_access rather than reading the other alternative).
    T& value() & { return std::get<0>(state_); }
    const T& value() const& { return std::get<0>(state_); }
    T&& value() && { return std::get<0>(std::move(state_)); }
    const E& error() const { return std::get<1>(state_); }
    E& error() { return std::get<1>(state_); }

    T* operator->() { return &value(); }
    const T* operator->() const { return &value(); }
    T& operator*() & { return value(); }
    const T& operator*() const& { return value(); }

private:
    std::variant<T, E> state_;
};

// Success, or why not.
template <class E>
class [[nodiscard]] Result<void, E> {
public:
    Result() = default;
    Result(E error) : error_(std::move(error)) {}  // NOLINT: implicit by design

    bool ok() const { return !error_.has_value(); }
    explicit operator bool() const { return ok(); }
    const E& error() const { return error_.value(); }  // requires !ok() (else bad_optional_access)

private:
    std::optional<E> error_;
};

using Status = Result<void>;

}  // namespace phonglab
