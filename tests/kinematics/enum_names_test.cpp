#include "talus/kinematics/enum_names.hpp"

#include <gtest/gtest.h>

namespace {

enum class Colour { kRed, kGreen, kBlue };

constexpr talus::EnumNames<Colour, 2> kColourNames{{{
    {Colour::kRed, "red"},
    {Colour::kGreen, "green"},
}}};

TEST(EnumNames, ReadsBothWays) {
    EXPECT_EQ(kColourNames.name(Colour::kGreen), "green");
    EXPECT_EQ(kColourNames.from_name("red"), Colour::kRed);
}

TEST(EnumNames, AValueOrNameTheTableDoesNotListIsUnknown) {
    EXPECT_EQ(kColourNames.name(Colour::kBlue), "unknown");
    EXPECT_EQ(kColourNames.from_name("blue"), std::nullopt);
    EXPECT_EQ(kColourNames.from_name("Red"), std::nullopt);
}

static_assert(kColourNames.name(Colour::kRed) == "red", "the table is usable at compile time");

}  // namespace
