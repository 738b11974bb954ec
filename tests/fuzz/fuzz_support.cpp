#include "tests/fuzz/fuzz_support.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>

#include "engine/core/temp_folder.hpp"

namespace adit::fuzz {
namespace {

const core::TempFolder& scratch() {
  static const auto folder = std::make_unique<core::TempFolder>("adit-fuzz");
  return *folder;
}

}  // namespace

std::string scratchPath(const std::string& name) { return scratch().file(name); }

std::string writeScratch(const std::string& name, const std::uint8_t* data, std::size_t size) {
  const std::string path = scratchPath(name);
  std::filesystem::create_directories(std::filesystem::path(path).parent_path());
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  if (!out) {
    std::fprintf(stderr, "fuzz harness: cannot write %s\n", path.c_str());
    std::abort();
  }
  return path;
}

std::string writeScratch(const std::string& name, const std::string& bytes) {
  return writeScratch(name, reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
}

void checkNamesSource(const core::Error& e, const std::string& source) {
  if (std::string(e.what()).find(source) != std::string::npos) return;
  std::fprintf(stderr, "fuzz harness: an error that does not name %s: %s\n", source.c_str(), e.what());
  std::abort();
}

}  // namespace adit::fuzz
