// MyMATHS on the host: the sine table against the manual's samples and
// 100 sin truncated, reduction and sign for any angle, cos = sin(90 - a), abs.
#include "fake_database.h"

#include <gtest/gtest.h>

#include <cmath>
#include <utility>

namespace {

constexpr double kPi = 3.14159265358979323846;

// 100 sin(a) truncated towards zero; the angle is reduced exactly in
// integers first, and 1e-9 keeps exact values (sin 30 = 0.5) from falling
// just under their integer in floating point.
int truncated_sine(int degrees) {
    int a = ((degrees % 360) + 360) % 360;
    double s = 100 * std::sin(a * kPi / 180);
    double t = std::floor(std::fabs(s) + 1e-9);
    return static_cast<int>(s < 0 ? -t : t);
}

} // namespace

TEST(MyMaths, SineTableHasTheManualsSamples) {
    for (auto [angle, value] :
         {std::pair{0, 0}, {1, 1}, {2, 3}, {3, 5}, {4, 6}, {5, 8}, {81, 98}, {82, 99}, {83, 99}, {89, 99}, {90, 100}})
        EXPECT_EQ(seno(static_cast<short>(angle)), value) << angle << " deg";
}

TEST(MyMaths, SineIsOneHundredSinTruncatedOverTheFirstQuadrant) {
    for (int a = 0; a <= 90; ++a)
        EXPECT_EQ(seno(static_cast<short>(a)), truncated_sine(a)) << a << " deg";
}

TEST(MyMaths, AnyAngleIsReducedWithTheRightSign) {
    for (int a = -1080; a <= 1080; ++a)
        ASSERT_EQ(seno(static_cast<short>(a)), truncated_sine(a)) << a << " deg";
    for (int a : {-32768, -32767, -1000, 1000, 32766, 32767})
        EXPECT_EQ(seno(static_cast<short>(a)), truncated_sine(a)) << a << " deg";
    EXPECT_EQ(seno(-90), -100);
    EXPECT_EQ(seno(270), -100);
    EXPECT_EQ(seno(-30), -50);
    EXPECT_EQ(seno(150), 50);
}

TEST(MyMaths, CosineIsTheSineOfTheComplement) {
    for (int a = -1080; a <= 1080; ++a)
        ASSERT_EQ(coseno(static_cast<short>(a)), seno(static_cast<short>(90 - a))) << a << " deg";
    for (int a : {-32768, 32767})
        EXPECT_EQ(coseno(static_cast<short>(a)), truncated_sine(90 - a)) << a << " deg";
    EXPECT_EQ(coseno(0), 100);
    EXPECT_EQ(coseno(180), -100);
    EXPECT_EQ(coseno(60), 50);
}

TEST(MyMaths, AbsIsTheUnsignedMagnitude) {
    EXPECT_EQ(fake_abs(0), 0u);
    EXPECT_EQ(fake_abs(7), 7u);
    EXPECT_EQ(fake_abs(-7), 7u);
    EXPECT_EQ(fake_abs(-32768), 32768u);
    EXPECT_EQ(fake_abs(32767), 32767u);
}
