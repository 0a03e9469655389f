// lanecast::version(): the project version compiled into the library (generated version.hpp).
#include <lanecast/scene.hpp>
#include <lanecast/version.hpp>

namespace lanecast {

const char* version() noexcept { return LANECAST_VERSION_STRING; }

std::string version_text() {
    std::string text = std::string("lanecast ") + version() + "\nISAs on this CPU:";
    for (const Isa isa : supported_isas()) text += std::string(" ") + to_string(isa);
    return text;
}

}  // namespace lanecast
