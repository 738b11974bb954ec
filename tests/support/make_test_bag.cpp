// adit_make_test_bag OUT.bag [--compression lz4|bz2|none]: writes the deterministic sample
// log (tests/support/sample_bag.hpp) for the demo and the CLI tests.
#include <cstring>
#include <exception>
#include <iostream>
#include <string>

#include "tests/support/sample_bag.hpp"

int main(int argc, char** argv) {
  using adit::io::BagCompression;
  const char* usage = "usage: adit_make_test_bag OUT.bag [--compression lz4|bz2|none]\n";
  std::string out, compression = "lz4";
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--compression") == 0 && i + 1 < argc) {
      compression = argv[++i];
    } else if (argv[i][0] != '-' && out.empty()) {
      out = argv[i];
    } else {
      std::cerr << usage;
      return 2;
    }
  }
  if (out.empty() || (compression != "lz4" && compression != "bz2" && compression != "none")) {
    std::cerr << usage;
    return 2;
  }
  const BagCompression c = compression == "bz2"    ? BagCompression::BZ2
                           : compression == "none" ? BagCompression::None
                                                   : BagCompression::LZ4;
  try {
    adit::test::writeSampleBag(out, c);
  } catch (const std::exception& e) {
    std::cerr << "adit_make_test_bag: " << e.what() << "\n";
    return 1;
  }
  std::cout << out << "\n";
  return 0;
}
