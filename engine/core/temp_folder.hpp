#pragma once
// A private temporary folder (mkdtemp under $TMPDIR or /tmp), removed with everything in it
// when the object goes out of scope: for writers that produce files another step packs.

#include <string>

namespace adit::core {

class TempFolder {
 public:
  /// Throws core::Error when no folder can be made.
  explicit TempFolder(const std::string& prefix = "adit");
  ~TempFolder();
  TempFolder(const TempFolder&) = delete;
  TempFolder& operator=(const TempFolder&) = delete;

  const std::string& path() const { return path_; }
  std::string file(const std::string& name) const { return path_ + "/" + name; }

 private:
  std::string path_;
};

}  // namespace adit::core
