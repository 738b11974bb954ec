#include "engine/core/error.hpp"

#include <gtest/gtest.h>

using adit::core::Error;

TEST(Error, MessageNamesFileRecordAndReason) {
  const Error e("maps/a.yaml", "line 3", "unknown mode 'fancy'");
  EXPECT_STREQ(e.what(), "maps/a.yaml: line 3: unknown mode 'fancy'");
  EXPECT_EQ(e.file(), "maps/a.yaml");
  EXPECT_EQ(e.record(), "line 3");
  EXPECT_EQ(e.reason(), "unknown mode 'fancy'");
}

TEST(Error, EmptyPartsAreLeftOut) {
  EXPECT_STREQ(Error("f.bag", "", "truncated").what(), "f.bag: truncated");
  EXPECT_STREQ(Error("", "", "no input").what(), "no input");
}
