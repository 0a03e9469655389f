#pragma once
/// \file status.hpp
/// Error reporting without exceptions: `Status` codes for the per-packet calls
/// (cheap, no allocation) and `Expected<T>` for build-time calls that carry a message.
#include <string>
#include <utility>
#include <variant>

namespace lanecast {

/// Outcome of a cast or render call. Only `ok` means the outputs were written.
enum class Status {
    ok,
    unsupported_precision,  ///< the scene was not built for this precision (see SceneBuilder::build)
    size_mismatch,          ///< stream input and output spans differ in length
    invalid_argument,       ///< e.g. a view plane with hres <= 0
    out_of_memory,          ///< the buffers would exceed the memory available (see check_render)
};

/// A short English description of `s`, e.g. "scene not built for float queries".
[[nodiscard]] const char* to_string(Status s) noexcept;

/// A value or a one-line error message ("object 3 (sphere): radius: must be finite and > 0").
template <class T>
class [[nodiscard]] Expected {
public:
    Expected(T value) : v_(std::move(value)) {}
    static Expected failure(std::string message) { return Expected(Err{std::move(message)}); }

    [[nodiscard]] bool has_value() const noexcept { return v_.index() == 0; }
    explicit operator bool() const noexcept { return has_value(); }
    /// Precondition: has_value().
    [[nodiscard]] const T& value() const& { return std::get<0>(v_); }
    [[nodiscard]] T& value() & { return std::get<0>(v_); }
    [[nodiscard]] T&& value() && { return std::get<0>(std::move(v_)); }
    const T& operator*() const& { return value(); }
    const T* operator->() const { return &value(); }
    /// Precondition: !has_value().
    [[nodiscard]] const std::string& error() const { return std::get<1>(v_).message; }

private:
    struct Err { std::string message; };
    explicit Expected(Err e) : v_(std::move(e)) {}
    std::variant<T, Err> v_;
};

}  // namespace lanecast
