#include "stiff_cache.hpp"

#include <map>
#include <mutex>
#include <utility>

namespace stiff {

template <class T>
const numerics::ReferencedFamily<T>* referenced(const numerics::FamilyInfo& info, numerics::Mode mode,
                                                std::string& error) {
    static std::mutex lock;
    static std::map<std::pair<std::string, numerics::Mode>, numerics::ReferencedFamily<T>> cache;
    const std::lock_guard<std::mutex> guard(lock);
    const auto key = std::make_pair(std::string(info.name), mode);
    if (auto it = cache.find(key); it != cache.end()) return &it->second;
    auto made = numerics::reference<T>(info, mode, numerics::default_seed(info.name, mode));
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
