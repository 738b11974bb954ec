// review::reviewFromJson on damaged text: a core::Error naming the file, never an exception of
// nlohmann's. The inputs are what the fuzz target adit_fuzz_review found (tests/fuzz).
#include <gtest/gtest.h>

#include "engine/review/edits.hpp"
#include "engine/review/review.hpp"
#include "tests/support/error_text.hpp"

using adit::test::errorOf;

TEST(ReviewJson, ANumberBeyondADoubleIsRefusedNamingTheFile) {
  // The fuzzer's input began "7777.7774E444444444": nlohmann's out_of_range escaped the reader.
  EXPECT_EQ(errorOf([] { adit::review::reviewFromJson("7777.7774E444444444{\"mar", "findings.json"); }),
            "findings.json: not valid JSON (number overflow parsing '7777.7774E444444444')");
}

TEST(ReviewJson, AnEditsFileWithANumberBeyondADoubleIsRefusedNamingTheFile) {
  EXPECT_EQ(errorOf([] { adit::review::readEdits(R"({"edits": [{"op": "paint", "value": 1e400}]})", "edits.json"); }),
            "edits.json: not valid JSON (number overflow parsing '1e400')");
}
