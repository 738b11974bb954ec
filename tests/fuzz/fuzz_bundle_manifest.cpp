// Fuzz target: a bundle's manifest.json. The harness signs the input with the trusted
// sample key and packs it with the sample bundle's files, so that the input reaches every
// check after the signature: bundle::verifyBundle (`adit bundle verify`) and
// bundle::readBundleSummary (`adit bundle show`).
#include <cstddef>
#include <cstdint>

#include "engine/bundle/bundle.hpp"
#include "tests/fuzz/bundle_sample.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const adit::bundle::PublicKey trusted = adit::fuzz::sampleKey().pub;
  const std::string path = adit::fuzz::scratchPath("input.aditbundle");
  adit::bundle::writeArchive(path, adit::fuzz::signedWith(std::string(reinterpret_cast<const char*>(data), size)));
  adit::fuzz::acceptOrRefuse(path, [&] { (void)adit::bundle::readBundleSummary(path); });
  adit::fuzz::acceptOrRefuse(path, [&] { (void)adit::bundle::verifyBundle(path, trusted); });
  return 0;
}
