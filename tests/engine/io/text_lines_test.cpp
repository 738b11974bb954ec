#include "engine/io/text_lines.hpp"

#include <gtest/gtest.h>

namespace adit::io::text {

TEST(TextLines, ParsesCommaSeparatedNumbersWithBlanksAroundThem) {
  const auto v = parseNumberList("1.5, -2,3e-1 ,\t+4");
  ASSERT_TRUE(v.has_value());
  EXPECT_EQ(*v, (std::vector<double>{1.5, -2, 0.3, 4}));
  EXPECT_EQ(parseNumberList("7"), (std::vector<double>{7}));
}

TEST(TextLines, RefusesANumberListWithAnItemThatIsNotANumber) {
  EXPECT_FALSE(parseNumberList("1,x,3").has_value());
  EXPECT_FALSE(parseNumberList("1,,3").has_value());
  EXPECT_FALSE(parseNumberList("1,2,").has_value());
  EXPECT_FALSE(parseNumberList("").has_value());
  EXPECT_FALSE(parseNumberList("1.5m").has_value());
}

}  // namespace adit::io::text
