#include <lanecast/status.hpp>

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

}  // namespace lanecast
