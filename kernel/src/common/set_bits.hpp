#pragma once
// The set bits of a lane or child mask, lowest first, as a range: `for (int l : set_bits(m))`.
// The loop the kernels use wherever a mask selects lanes, rays or children (the compiled loop is
// the usual `m &= m - 1` with a count of trailing zeros).
#include <bit>

namespace lanecast::detail {

class SetBits {
public:
    class iterator {
    public:
        explicit iterator(unsigned bits) noexcept : bits_(bits) {}
        int operator*() const noexcept { return std::countr_zero(bits_); }
        iterator& operator++() noexcept {
            bits_ &= bits_ - 1;
            return *this;
        }
        bool operator!=(const iterator& other) const noexcept { return bits_ != other.bits_; }

    private:
        unsigned bits_;
    };
    explicit SetBits(unsigned bits) noexcept : bits_(bits) {}
    [[nodiscard]] iterator begin() const noexcept { return iterator(bits_); }
    [[nodiscard]] iterator end() const noexcept { return iterator(0); }

private:
    unsigned bits_;
};

[[nodiscard]] inline SetBits set_bits(unsigned bits) noexcept { return SetBits(bits); }

}  // namespace lanecast::detail
