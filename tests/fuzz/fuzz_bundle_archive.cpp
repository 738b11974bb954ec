// Fuzz target: a whole bundle file (tar + zstd) through bundle::readBundleSummary (`adit
// bundle show`) and bundle::verifyBundle against the sample key (`adit bundle verify`).
#include <cstddef>
#include <cstdint>

#include "engine/bundle/bundle.hpp"
#include "tests/fuzz/bundle_sample.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const adit::bundle::PublicKey trusted = adit::fuzz::sampleKey().pub;
  const std::string path = adit::fuzz::writeScratch("input.aditbundle", data, size);
  adit::fuzz::acceptOrRefuse(path, [&] { (void)adit::bundle::readBundleSummary(path); });
  adit::fuzz::acceptOrRefuse(path, [&] { (void)adit::bundle::verifyBundle(path, trusted); });
  return 0;
}
