#include "stiff_cache.hpp"

#include <cstdlib>
#include <map>
#include <mutex>
#include <utility>

namespace stiff {

std::uint64_t family_seed(std::string_view name, numerics::Mode mode) noexcept {
    const std::uint64_t base = numerics::default_seed(name, mode);
    const char* s = std::getenv("LANECAST_TEST_SEED");
    if (s == nullptr || *s == '\0') return base;
    // SplitMix64's finalizer (Steele, Lea, Flood 2014) over base ^ seed.
    std::uint64_t z = base ^ std::strtoull(s, nullptr, 0);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
}

template <class T>
const numerics::ReferencedFamily<T>* referenced(const numerics::FamilyInfo& info, numerics::Mode mode,
                                                std::string& error) {
    static std::mutex lock;
    static std::map<std::pair<std::string, numerics::Mode>, numerics::ReferencedFamily<T>> cache;
    const std::lock_guard<std::mutex> guard(lock);
    const auto key = std::make_pair(std::string(info.name), mode);
    if (auto it = cache.find(key); it != cache.end()) return &it->second;
    auto made = numerics::reference<T>(info, mode, family_seed(info.name, mode));
    if (!made) {
        error = made.error();
        return nullptr;
    }
    return &cache.emplace(key, std::move(made.value())).first->second;
}

const char* to_string(lanecast::Quadratic q) noexcept { return q == lanecast::Quadratic::stable ? "stable" : "textbook"; }

template const numerics::ReferencedFamily<float>* referenced<float>(const numerics::FamilyInfo&, numerics::Mode, std::string&);
template const numerics::ReferencedFamily<double>* referenced<double>(const numerics::FamilyInfo&, numerics::Mode, std::string&);

}  // namespace stiff
