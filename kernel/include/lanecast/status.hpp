#pragma once
/// \file status.hpp
/// Error reporting without exceptions (docs/design.md §15): `Status` codes for the per-packet
/// and render calls (cheap, no allocation) and `Expected<T>` for build-time calls, whose
/// failures carry an `ErrorCode` a host can branch on next to a one-line message.
#include <lanecast/export.hpp>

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
    out_of_memory,          ///< the buffers would exceed the memory available (see check_render), an allocation failed, or the threads asked for cannot be started; outputs untouched or cleared
};

/// A short English description of `s`, e.g. "scene not built for float queries".
[[nodiscard]] LANECAST_API const char* to_string(Status s) noexcept;

/// Why an `Expected` failed. Every failure the library returns sets one of these; the message
/// says which object or field. Values may be appended in later versions, never renumbered.
enum class ErrorCode {
    none,                   ///< not a failure: the code of an Expected that holds a value
    invalid_object,         ///< an object's field is invalid (non-finite, radius <= 0, zero normal, colour < 0)
    beyond_float_range,     ///< values overflow float (objects squared, view origins): retry in double
    too_many_objects,       ///< more objects than the requested precision can number
    invalid_argument,       ///< a builder setting or option: epsilon, background, threads
    invalid_view,           ///< a view plane field: size, pixel size, gamma, zw
    invalid_camera,         ///< a camera the view cannot use (docs/design.md §13)
    unsupported_isa,        ///< the forced ISA (or LANECAST_ISA) is unknown or not on this CPU
    unsupported_precision,  ///< the scene was not built for the precision asked for
    out_of_memory,          ///< an allocation failed (std::bad_alloc caught at the library boundary), or a render's threads cannot be started
    other,                  ///< a failure made without a code (host-side uses of Expected)
};

/// The enumerator's name, e.g. "invalid_object".
[[nodiscard]] LANECAST_API const char* to_string(ErrorCode c) noexcept;

/// What Expected::value() does on a failure: prints "lanecast: Expected::value() called on a
/// failure (<code>): <message>" to stderr and aborts. Never returns, never throws.
[[noreturn]] LANECAST_API void abort_on_failed_value(ErrorCode code, const std::string& message) noexcept;

/// A value or a failure: an ErrorCode and a one-line message
/// ("object 3 (sphere): radius: must be finite and > 0"). Nothing in it throws at a host except
/// std::bad_alloc from copying a T or a message.
template <class T>
class [[nodiscard]] Expected {
public:
    Expected(T value) : v_(std::move(value)) {}
    /// A failure with its code and message.
    static Expected failure(ErrorCode code, std::string message) { return Expected(Err{code, std::move(message)}); }
    /// A failure with code ErrorCode::other (for hosts and tools that reuse Expected).
    static Expected failure(std::string message) { return failure(ErrorCode::other, std::move(message)); }

    [[nodiscard]] bool has_value() const noexcept { return v_.index() == 0; }
    explicit operator bool() const noexcept { return has_value(); }
    /// Precondition: has_value(). A violation is a bug in the caller: it does not throw
    /// std::bad_variant_access but prints the failure's code and message to stderr and aborts.
    [[nodiscard]] const T& value() const& { return *get(); }
    [[nodiscard]] T& value() & { return *get(); }
    [[nodiscard]] T&& value() && { return std::move(*get()); }
    const T& operator*() const& { return value(); }
    const T* operator->() const { return &value(); }
    /// The failure's message; an empty string when has_value().
    [[nodiscard]] const std::string& error() const noexcept {
        static const std::string none;
        const Err* e = std::get_if<1>(&v_);
        return e != nullptr ? e->message : none;
    }
    /// The failure's code; ErrorCode::none when has_value().
    [[nodiscard]] ErrorCode code() const noexcept {
        const Err* e = std::get_if<1>(&v_);
        return e != nullptr ? e->code : ErrorCode::none;
    }

private:
    struct Err {
        ErrorCode code;
        std::string message;
    };
    explicit Expected(Err e) : v_(std::move(e)) {}
    T* get() noexcept {
        if (T* p = std::get_if<0>(&v_)) return p;
        abort_on_failed_value(code(), error());
    }
    const T* get() const noexcept {
        if (const T* p = std::get_if<0>(&v_)) return p;
        abort_on_failed_value(code(), error());
    }
    std::variant<T, Err> v_;
};

}  // namespace lanecast
