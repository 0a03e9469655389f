#include <lanecast/status.hpp>

#include <cstdio>
#include <cstdlib>

namespace lanecast {

const char* to_string(Status s) noexcept {
    switch (s) {
        case Status::ok: return "ok";
        case Status::unsupported_precision: return "the scene was not built for this precision";
        case Status::size_mismatch: return "rays and hits differ in length";
        case Status::invalid_argument: return "invalid argument";
        case Status::out_of_memory: return "not enough memory";
    }
    return "unknown status";
}

const char* to_string(ErrorCode c) noexcept {
    switch (c) {
        case ErrorCode::none: return "none";
        case ErrorCode::invalid_object: return "invalid_object";
        case ErrorCode::beyond_float_range: return "beyond_float_range";
        case ErrorCode::too_many_objects: return "too_many_objects";
        case ErrorCode::invalid_argument: return "invalid_argument";
        case ErrorCode::invalid_view: return "invalid_view";
        case ErrorCode::invalid_camera: return "invalid_camera";
        case ErrorCode::unsupported_isa: return "unsupported_isa";
        case ErrorCode::unsupported_precision: return "unsupported_precision";
        case ErrorCode::out_of_memory: return "out_of_memory";
        case ErrorCode::other: return "other";
    }
    return "unknown";
}

void abort_on_failed_value(ErrorCode code, const std::string& message) noexcept {
    std::fprintf(stderr, "lanecast: Expected::value() called on a failure (%s): %s\n", to_string(code), message.c_str());
    std::fflush(stderr);
    std::abort();
}

}  // namespace lanecast
