#include "engine/core/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "engine/core/error.hpp"

namespace adit::core {
namespace fs = std::filesystem;
namespace {

void syncFile(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd >= 0) {
    ::fsync(fd);
    ::close(fd);
  }
}

}  // namespace

std::string tempPathFor(const std::string& path) {
  static std::atomic<unsigned> counter{0};
  const fs::path p(path);
  const std::string tag = ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
  // Keep the extension last: libraries such as PCL pick the format from it.
  return (p.parent_path() / (p.stem().string() + tag + p.extension().string())).string();
}

void commitTempFile(const std::string& tmp, const std::string& path) {
  syncFile(tmp);
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw Error(path, "", "cannot replace the file: " + ec.message());
  }
}

void writeViaTempPath(const std::string& path, const std::function<void(const std::string& tmp)>& write) {
  const fs::path parent = fs::path(path).parent_path();
  if (!parent.empty() && !fs::is_directory(parent)) throw Error(path, "", "the folder does not exist");
  const std::string tmp = tempPathFor(path);
  try {
    write(tmp);
  } catch (...) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw;
  }
  if (!fs::exists(tmp)) throw Error(path, "", "the writer produced no file");
  commitTempFile(tmp, path);
}

void writeFileAtomic(const std::string& path, const std::function<void(std::ostream&)>& write) {
  writeViaTempPath(path, [&](const std::string& tmp) {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw Error(path, "", std::string("cannot open for writing: ") + std::strerror(errno));
    write(out);
    out.flush();
    if (!out) {
      const int e = errno;  // ENOSPC, EFBIG, EDQUOT, EIO: the system's word for it
      throw Error(path, "",
                  std::string("write failed: ") + (e ? std::strerror(e) : "unknown error") +
                      " (is the disk full?); the previous file is kept");
    }
  });
}

void writeFileAtomic(const std::string& path, std::string_view bytes) {
  writeFileAtomic(path,
                  [&](std::ostream& out) { out.write(bytes.data(), static_cast<std::streamsize>(bytes.size())); });
}

void createFolder(const std::string& path) {
  std::error_code ec;
  fs::create_directories(path, ec);
  if (ec) throw Error(path, "", "cannot create the folder: " + ec.message());
}

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path, "", fs::exists(path) ? "cannot be read" : "no such file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace adit::core
