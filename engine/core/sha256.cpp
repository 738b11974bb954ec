#include "engine/core/sha256.hpp"

#include <sodium.h>

#include <stdexcept>
#include <fstream>
#include <memory>

#include "engine/core/error.hpp"

namespace adit::core {
namespace {

static_assert(sizeof(crypto_hash_sha256_state) <= 256, "Sha256::state_ too small");

crypto_hash_sha256_state* stateOf(unsigned char* raw) { return reinterpret_cast<crypto_hash_sha256_state*>(raw); }

}  // namespace

Sha256::Sha256() {
  // sodium_init is idempotent and thread-safe; SHA-256 itself needs no other set-up.
  if (sodium_init() < 0) throw std::runtime_error("libsodium could not be initialised");
  crypto_hash_sha256_init(stateOf(state_));
}

Sha256::~Sha256() { sodium_memzero(state_, sizeof state_); }

void Sha256::update(std::string_view bytes) {
  crypto_hash_sha256_update(stateOf(state_), reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size());
}

std::uint64_t Sha256::updateFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path, "", "cannot be read (no such file, or no permission)");
  constexpr std::size_t kBlock = 1 << 20;
  const std::unique_ptr<char[]> buf(new char[kBlock]);
  std::uint64_t size = 0;
  while (in) {
    in.read(buf.get(), kBlock);
    const std::streamsize n = in.gcount();
    if (n <= 0) break;
    update(std::string_view(buf.get(), static_cast<std::size_t>(n)));
    size += static_cast<std::uint64_t>(n);
  }
  if (in.bad()) throw Error(path, "byte " + std::to_string(size), "read error");
  return size;
}

std::string Sha256::hex() {
  unsigned char digest[crypto_hash_sha256_BYTES];
  crypto_hash_sha256_final(stateOf(state_), digest);
  char out[2 * crypto_hash_sha256_BYTES + 1];
  sodium_bin2hex(out, sizeof out, digest, sizeof digest);
  return out;
}

std::string sha256Hex(std::string_view bytes) {
  Sha256 h;
  h.update(bytes);
  return h.hex();
}

std::string sha256OfFile(const std::string& path) {
  Sha256 h;
  h.updateFile(path);
  return h.hex();
}

std::string sha256OfFiles(const std::vector<std::string>& paths) {
  Sha256 h;
  for (const std::string& p : paths) h.updateFile(p);
  return h.hex();
}

}  // namespace adit::core
