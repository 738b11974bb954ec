#include "engine/bundle/archive.hpp"

#include <archive.h>
#include <archive_entry.h>

#include <fstream>
#include <memory>

#include "engine/core/atomic_file.hpp"
#include "engine/core/error.hpp"

namespace adit::bundle {
namespace {

struct WriteHandle {
  archive* a = archive_write_new();
  ~WriteHandle() { archive_write_free(a); }
};
struct ReadHandle {
  archive* a = archive_read_new();
  ~ReadHandle() { archive_read_free(a); }
};
struct Entry {
  archive_entry* e = archive_entry_new();
  ~Entry() { archive_entry_free(e); }
};

bool startsWithZstdMagic(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  unsigned char b[4] = {};
  in.read(reinterpret_cast<char*>(b), 4);
  return in.gcount() == 4 && b[0] == 0x28 && b[1] == 0xB5 && b[2] == 0x2F && b[3] == 0xFD;
}

bool safeName(const std::string& n) {
  if (n.empty() || n[0] == '/' || n.size() > 255) return false;
  std::size_t start = 0;
  while (start <= n.size()) {
    const std::size_t end = n.find('/', start);
    const std::string part = n.substr(start, end == std::string::npos ? std::string::npos : end - start);
    if (part.empty() || part == "." || part == "..") return false;
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return true;
}

}  // namespace

void writeArchive(const std::string& path, const std::vector<Member>& members) {
  core::writeViaTempPath(path, [&](const std::string& tmp) {
    WriteHandle w;
    const auto check = [&](int rc, const std::string& what) {
      if (rc != ARCHIVE_OK)
        throw core::Error(
            path, what,
            std::string("cannot be written: ") + (archive_error_string(w.a) ? archive_error_string(w.a) : "?"));
    };
    check(archive_write_set_format_pax_restricted(w.a), "format");
    check(archive_write_add_filter_zstd(w.a), "zstd");
    check(archive_write_open_filename(w.a, tmp.c_str()), "");
    for (const Member& m : members) {
      Entry e;
      archive_entry_set_pathname(e.e, m.name.c_str());
      archive_entry_set_size(e.e, static_cast<la_int64_t>(m.bytes.size()));
      archive_entry_set_filetype(e.e, AE_IFREG);
      archive_entry_set_perm(e.e, 0644);
      archive_entry_set_mtime(e.e, 0, 0);  // the same bundle from the same files, byte for byte
      check(archive_write_header(w.a, e.e), "member " + m.name);
      const la_ssize_t n = archive_write_data(w.a, m.bytes.data(), m.bytes.size());
      if (n < 0 || static_cast<std::size_t>(n) != m.bytes.size())
        throw core::Error(path, "member " + m.name, "cannot be written (disk full?)");
    }
    check(archive_write_close(w.a), "");
  });
}

std::vector<Member> readArchive(const std::string& path, const ArchiveLimits& limits) {
  ReadHandle r;
  archive_read_support_filter_zstd(r.a);
  archive_read_support_format_tar(r.a);
  const auto fail = [&](const std::string& where, const std::string& why) -> core::Error {
    return core::Error(path, where, why);
  };
  if (archive_read_open_filename(r.a, path.c_str(), 1 << 16) != ARCHIVE_OK) {
    const std::string why = archive_error_string(r.a) ? archive_error_string(r.a) : "cannot be read";
    // A zstd stream that libarchive cannot start: a bundle that was cut or damaged.
    if (startsWithZstdMagic(path)) throw fail("", "damaged or truncated archive: " + why);
    throw fail("", "is not a bundle archive (tar + zstd): " + why);
  }
  std::vector<Member> out;
  std::uint64_t total = 0;
  archive_entry* e = nullptr;
  for (;;) {
    const int rc = archive_read_next_header(r.a, &e);
    if (rc == ARCHIVE_EOF) break;
    if (rc != ARCHIVE_OK)
      throw fail("member " + std::to_string(out.size() + 1),
                 std::string("damaged or truncated archive: ") +
                     (archive_error_string(r.a) ? archive_error_string(r.a) : "?"));
    const std::string name = archive_entry_pathname(e) ? archive_entry_pathname(e) : "";
    if (archive_entry_filetype(e) != AE_IFREG) throw fail("member " + name, "is not a plain file (link or folder)");
    if (!safeName(name)) throw fail("member '" + name + "'", "has a name that leaves the bundle (absolute or ..)");
    if (out.size() >= limits.max_members)
      throw fail("", "holds more than " + std::to_string(limits.max_members) + " members");
    const la_int64_t size = archive_entry_size(e);
    if (size < 0 || static_cast<std::uint64_t>(size) > limits.max_member)
      throw fail("member " + name,
                 "is " + std::to_string(size) + " bytes, above the limit of " + std::to_string(limits.max_member));
    total += static_cast<std::uint64_t>(size);
    if (total > limits.max_total) throw fail("", "holds more than " + std::to_string(limits.max_total) + " bytes");
    Member m{name, std::string(static_cast<std::size_t>(size), '\0')};
    std::size_t got = 0;
    while (got < m.bytes.size()) {
      const la_ssize_t n = archive_read_data(r.a, m.bytes.data() + got, m.bytes.size() - got);
      if (n < 0)
        throw fail("member " + name, std::string("damaged or truncated: ") +
                                         (archive_error_string(r.a) ? archive_error_string(r.a) : "?"));
      if (n == 0)
        throw fail("member " + name, "truncated (" + std::to_string(got) + " of " + std::to_string(size) + " bytes)");
      got += static_cast<std::size_t>(n);
    }
    out.push_back(std::move(m));
  }
  return out;
}

}  // namespace adit::bundle
