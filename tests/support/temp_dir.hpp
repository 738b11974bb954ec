#pragma once
// A temporary folder for one test, removed when the object goes out of scope.

#include <string>

namespace adit::test {

class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::string& path() const { return path_; }
  /// path() + "/" + name
  std::string file(const std::string& name) const { return path_ + "/" + name; }

 private:
  std::string path_;
};

/// Writes text to a file (not atomic: for fixtures only).
void writeText(const std::string& path, const std::string& text);

}  // namespace adit::test
