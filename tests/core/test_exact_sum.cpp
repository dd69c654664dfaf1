// ExactSum: the correctly rounded sum of its terms, whatever their order or however they are
// split into pieces (what lets a distributed run's series rows be one process's bit for bit).
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "sphcast/core/exact_sum.hpp"

namespace sphcast {
namespace {

double sum_of(const std::vector<double>& v) {
    ExactSum s;
    for (double x : v) s.add(x);
    return s.value();
}

TEST(ExactSum, CancellationLeavesTheSmallTerm) {
    EXPECT_EQ(sum_of({1e300, 1.0, -1e300}), 1.0);
    EXPECT_EQ(sum_of({1e16, 1.0, -1e16}), 1.0);  // a plain sum in this order gives 0
    const double tiny = std::numeric_limits<double>::denorm_min();
    EXPECT_EQ(sum_of({0x1p1023, tiny, -0x1p1023}), tiny);
    EXPECT_EQ(sum_of({0.1, -0.1}), 0.0);
    EXPECT_EQ(sum_of({-2.5, -0.5}), -3.0);
    EXPECT_EQ(sum_of({}), 0.0);
    EXPECT_EQ(sum_of({0x1p1023, 0x1p1023}), std::numeric_limits<double>::infinity());
}

TEST(ExactSum, InfinitiesAndNaNPropagate) {
    const double inf = std::numeric_limits<double>::infinity();
    EXPECT_EQ(sum_of({1.0, inf}), inf);
    EXPECT_EQ(sum_of({-inf, 1.0}), -inf);
    EXPECT_TRUE(std::isnan(sum_of({inf, -inf})));
    EXPECT_TRUE(std::isnan(sum_of({std::nan(""), 1.0})));
    // Across pieces as well: +inf in one, -inf in the other.
    ExactSum a, b;
    a.add(inf);
    b.add(-inf);
    std::vector<std::int64_t> ia(ExactSum::integers), ib(ExactSum::integers);
    a.write(ia);
    b.write(ib);
    for (std::size_t k = 0; k < ia.size(); ++k) ia[k] += ib[k];
    EXPECT_TRUE(std::isnan(ExactSum::read(ia).value()));
}

// Terms that are integers times 2^-40: their exact sum fits a 128-bit integer, whose conversion
// to double rounds correctly. Terms span 2^-40 to 2^40, both signs, so a plain sum rounds often.
TEST(ExactSum, IsTheCorrectlyRoundedSumInAnyOrderAndAnySplit) {
    std::mt19937_64 rng(7);
    std::uniform_int_distribution<std::int64_t> mantissa(-(std::int64_t(1) << 52), std::int64_t(1) << 52);
    std::uniform_int_distribution<int> scale(0, 28);
    std::vector<double> terms;
    __int128 exact = 0;
    for (int i = 0; i < 20000; ++i) {
        const std::int64_t m = mantissa(rng);
        const int s = scale(rng);  // term = m 2^(s - 40)
        terms.push_back(std::ldexp(double(m), s - 40));
        exact += static_cast<__int128>(m) << s;
    }
    const double expected = std::ldexp(double(exact), -40);
    EXPECT_EQ(std::bit_cast<std::uint64_t>(sum_of(terms)), std::bit_cast<std::uint64_t>(expected));

    double plain = 0;
    for (double x : terms) plain += x;
    EXPECT_NE(plain, expected) << "the terms should be hard for a plain sum";

    for (int round = 0; round < 5; ++round) {
        std::shuffle(terms.begin(), terms.end(), rng);
        // Four pieces of random sizes, added as integers as the processes' reduction does.
        std::vector<std::int64_t> total(ExactSum::integers, 0), piece(ExactSum::integers);
        std::size_t begin = 0;
        for (int p = 0; p < 4; ++p) {
            const std::size_t end = p == 3 ? terms.size() : begin + rng() % (terms.size() - begin);
            ExactSum s;
            for (std::size_t i = begin; i < end; ++i) s.add(terms[i]);
            s.write(piece);
            for (std::size_t k = 0; k < total.size(); ++k) total[k] += piece[k];
            begin = end;
        }
        EXPECT_EQ(std::bit_cast<std::uint64_t>(ExactSum::read(total).value()), std::bit_cast<std::uint64_t>(expected));
        ExactSum merged;
        merged += ExactSum::read(total);
        EXPECT_EQ(merged.value(), expected);
    }
}

// A tie between two doubles rounds to the even one, as IEEE does, also when terms far below
// decide it (the sticky bit).
TEST(ExactSum, RoundsTiesToEvenAndHonoursTheBitsBelow) {
    const double ulp = 0x1p-52;  // of 1.0
    EXPECT_EQ(sum_of({1.0, ulp / 2}), 1.0);                       // tie: to the even 1.0
    EXPECT_EQ(sum_of({1.0 + ulp, ulp / 2}), 1.0 + 2 * ulp);       // tie: to the even 1 + 2 ulp
    EXPECT_EQ(sum_of({1.0, ulp / 2, 0x1p-200}), 1.0 + ulp);       // just above the tie
    EXPECT_EQ(sum_of({1.0, ulp / 2, -0x1p-200}), 1.0);            // just below it
}

}  // namespace
}  // namespace sphcast
