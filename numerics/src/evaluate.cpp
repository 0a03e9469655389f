#include <numerics/evaluate.hpp>

#include <string>

namespace numerics {

template <class T>
lanecast::Expected<ReferencedFamily<T>> reference(const FamilyInfo& info, Mode mode, std::uint64_t seed) {
    ReferencedFamily<T> out;
    out.family = info.make(mode, seed);
    out.refs.reserve(out.family.cases.size());
    for (std::size_t k = 0; k < out.family.cases.size(); ++k) {
        const Case& c = out.family.cases[k];
        auto scene = build_scene(c, lanecast::Quadratic::stable, lanecast::Isa::best);
        if (!scene)
            return lanecast::Expected<ReferencedFamily<T>>::failure(std::string(info.name) + " case " + std::to_string(k) +
                                                                    ": " + scene.error());
        out.refs.emplace_back(c, *scene);
    }
    return out;
}

template <class T>
lanecast::Expected<ErrorStats> evaluate(const ReferencedFamily<T>& f, lanecast::Quadratic q, lanecast::Isa isa,
                                        Path path, FamilyHits<T>* hits) {
    using Result = lanecast::Expected<ErrorStats>;
    ErrorStats stats;
    if (hits != nullptr) hits->clear();
    for (std::size_t k = 0; k < f.family.cases.size(); ++k) {
        const Case& c = f.family.cases[k];
        const std::string where = f.family.name + " case " + std::to_string(k) + ": ";
        auto scene = build_scene(c, q, isa);
        if (!scene) return Result::failure(where + scene.error());
        const QuadReference<T>& ref = f.refs[k];
        auto got = cast<T>(*scene, c, ref.rays(), path);
        if (!got) return Result::failure(where + got.error());
        for (std::size_t i = 0; i < ref.rays().size(); ++i) {
            const Verdict v = judge(ref, i, got.value()[i]);
            const bool failed = v.misclassified || v.hard != 0;
            stats.add(v, failed && stats.examples.size() < ErrorStats::kMaxExamples
                             ? where + describe(ref, i, got.value()[i], v)
                             : std::string());
        }
        if (hits != nullptr) hits->push_back(std::move(got.value()));
    }
    return stats;
}

template lanecast::Expected<ReferencedFamily<float>> reference<float>(const FamilyInfo&, Mode, std::uint64_t);
template lanecast::Expected<ReferencedFamily<double>> reference<double>(const FamilyInfo&, Mode, std::uint64_t);
template lanecast::Expected<ErrorStats> evaluate<float>(const ReferencedFamily<float>&, lanecast::Quadratic,
                                                        lanecast::Isa, Path, FamilyHits<float>*);
template lanecast::Expected<ErrorStats> evaluate<double>(const ReferencedFamily<double>&, lanecast::Quadratic,
                                                         lanecast::Isa, Path, FamilyHits<double>*);

}  // namespace numerics
