// core::parseJsonText: every way nlohmann refuses a document is one core::Error naming the file.
#include <gtest/gtest.h>

#include "engine/core/json_text.hpp"
#include "tests/support/error_text.hpp"

using adit::core::parseJsonText;
using adit::test::errorOf;

TEST(JsonText, BadSyntaxIsRefusedNamingTheFileAndTheByte) {
  EXPECT_EQ(errorOf([] { parseJsonText("{\"a\": [1, 2", "zones.json"); }), "zones.json: byte 12: not valid JSON");
}

TEST(JsonText, ANumberNoDoubleHoldsIsRefusedNamingTheFile) {
  // What adit_fuzz_review found: nlohmann throws out_of_range, not parse_error, for it.
  EXPECT_EQ(errorOf([] { parseJsonText("{\"x\": 7777.7774E444444444}", "review.json"); }),
            "review.json: not valid JSON (number overflow parsing '7777.7774E444444444')");
}

TEST(JsonText, AValidDocumentIsParsed) {
  EXPECT_EQ(parseJsonText("{\"x\": [1, 2.5]}", "f.json")["x"][1].get<double>(), 2.5);
}
