#pragma once
// A sum of doubles that does not depend on the order of its terms: each term is added exactly
// into a fixed-point accumulator that spans the whole range of doubles (Kulisch's long
// accumulator; as in ExBLAS, Collange et al. 2015), so sums made in pieces on different
// processes add up, as integers, to the same bits as one sum over all the terms in any order.
// value() is the exact sum rounded once to the nearest double (a result below the least normal
// double, 2^-1022, may be rounded twice).
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <span>

namespace sphcast {

class ExactSum {
public:
    // 32-bit limbs from 2^-1074, the least subnormal, up past 2^1024: a term touches three.
    static constexpr int limb_bits = 32;
    static constexpr int lowest_exponent = -1074;
    static constexpr int limbs = 68;

    void add(double x) {
        if (x == 0) return;
        if (!std::isfinite(x)) {
            special_ += x;  // an infinity or NaN propagates as in a plain sum
            return;
        }
        int e = 0;
        const double f = std::frexp(x, &e);  // x = f 2^e, 1/2 <= |f| < 1
        std::uint64_t m = std::uint64_t(std::ldexp(std::abs(f), 53));
        int shift = e - 53 - lowest_exponent;
        if (shift < 0) {  // a subnormal: its low bits are zero
            m >>= -shift;
            shift = 0;
        }
        const unsigned __int128 w = static_cast<unsigned __int128>(m) << (shift % limb_bits);
        const int k = shift / limb_bits;
        const std::int64_t sign = x < 0 ? -1 : 1;
        for (int j = 0; j < 3; ++j) limb_[k + j] += sign * std::int64_t((w >> (limb_bits * j)) & mask);
        // Each limb moves by less than 2^32 a term: carry before 2^31 terms could overflow one.
        if (++unnormalised_ == 1u << 30) normalise();
    }

    ExactSum& operator+=(const ExactSum& o) {
        normalise();
        ExactSum b = o;
        b.normalise();
        for (int k = 0; k < limbs; ++k) limb_[k] += b.limb_[k];
        special_ += b.special_;
        unnormalised_ = 1;
        return *this;
    }

    // The sum as integers, which add element by element (e.g. in an MPI reduction) to the sum
    // of the pieces: the limbs, then how many pieces hold +infinity, -infinity and NaN.
    static constexpr int integers = limbs + 3;
    void write(std::span<std::int64_t> out) const {
        ExactSum n = *this;
        n.normalise();
        for (int k = 0; k < limbs; ++k) out[k] = n.limb_[k];
        const bool nan = std::isnan(special_);
        out[limbs] = !nan && special_ > 0;
        out[limbs + 1] = !nan && special_ < 0;
        out[limbs + 2] = nan;
    }
    static ExactSum read(std::span<const std::int64_t> in) {
        ExactSum s;
        for (int k = 0; k < limbs; ++k) s.limb_[k] = in[k];
        const double inf = std::numeric_limits<double>::infinity();
        if (in[limbs + 2] > 0 || (in[limbs] > 0 && in[limbs + 1] > 0)) s.special_ = std::nan("");
        else if (in[limbs] > 0) s.special_ = inf;
        else if (in[limbs + 1] > 0) s.special_ = -inf;
        s.unnormalised_ = 1;
        return s;
    }

    double value() const {
        if (special_ != 0) return special_;
        ExactSum n = *this;
        n.normalise();
        const bool negative = n.limb_[limbs - 1] < 0;
        if (negative) {
            for (auto& l : n.limb_) l = -l;
            n.normalise();
        }
        int top = limbs - 1;
        while (top >= 0 && n.limb_[top] == 0) --top;
        if (top < 0) return 0.0;
        // The top three limbs hold at least 65 significant bits; any bit below them, folded into
        // the lowest as a sticky bit, rounds the conversion as the whole would.
        unsigned __int128 w = 0;
        bool sticky = false;
        for (int k = 0; k <= top; ++k) {
            if (k > top - 3) w |= static_cast<unsigned __int128>(n.limb_[k]) << (limb_bits * (k - (top - 2)));
            else sticky = sticky || n.limb_[k] != 0;
        }
        if (sticky) w |= 1;
        const double v = std::ldexp(double(w), limb_bits * (top - 2) + lowest_exponent);
        return negative ? -v : v;
    }

private:
    static constexpr std::int64_t mask = (std::int64_t(1) << limb_bits) - 1;

    // Carries up: every limb but the top one in [0, 2^32), the top one signed.
    void normalise() {
        for (int k = 0; k + 1 < limbs; ++k) {
            const std::int64_t carry = limb_[k] >> limb_bits;  // floor division: arithmetic shift
            limb_[k] &= mask;
            limb_[k + 1] += carry;
        }
        unnormalised_ = 0;
    }

    std::array<std::int64_t, limbs> limb_{};
    double special_ = 0;
    std::uint32_t unnormalised_ = 0;
};

}  // namespace sphcast
