// Built instead of embree_engine.cpp when CMake finds no Embree 3: the Embree rows are skipped.
#include "embree_engine.hpp"

namespace lanecast::bench {

bool embree_available() noexcept { return false; }

std::unique_ptr<EmbreeEngine> make_embree(const Scene&) { return nullptr; }

FlushDenormals::FlushDenormals() noexcept : ftz_(0), daz_(0) {}
FlushDenormals::~FlushDenormals() = default;

}  // namespace lanecast::bench
