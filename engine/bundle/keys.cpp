#include "engine/bundle/keys.hpp"

#include <sodium.h>
#include <sys/stat.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "engine/core/atomic_file.hpp"
#include "engine/core/error.hpp"
#include "engine/core/sha256.hpp"

namespace adit::bundle {
namespace fs = std::filesystem;
namespace {

void initSodium() {
  if (sodium_init() < 0) throw std::runtime_error("libsodium could not be initialised");
}

std::string hex(const unsigned char* b, std::size_t n) {
  std::string out(2 * n + 1, '\0');
  sodium_bin2hex(out.data(), out.size(), b, n);
  out.pop_back();
  return out;
}

template <std::size_t N>
bool fromHex(const std::string& h, std::array<unsigned char, N>& out) {
  std::size_t len = 0;
  return h.size() == 2 * N && sodium_hex2bin(out.data(), N, h.c_str(), h.size(), nullptr, &len, nullptr) == 0 &&
         len == N;
}

bool plainName(const std::string& n) {
  return !n.empty() && n.size() < 64 && std::all_of(n.begin(), n.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.';
  }) && n[0] != '.';
}

std::string resolve(const std::string& pathOrName, const char* ext) {
  if (pathOrName.find('/') != std::string::npos || fs::exists(pathOrName)) return pathOrName;
  return keysFolder() + "/" + pathOrName + ext;
}

}  // namespace

std::string PublicKey::id() const {
  return core::sha256Hex(std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size())).substr(0, 16);
}

std::string PublicKey::text() const {
  return "adit-ed25519-public-key 1 " + hex(bytes.data(), bytes.size()) + " " + name + "\n";
}

std::string keysFolder() {
  if (const char* d = std::getenv("ADIT_CONFIG_DIR"); d && *d) return std::string(d) + "/keys";
  if (const char* x = std::getenv("XDG_CONFIG_HOME"); x && *x) return std::string(x) + "/adit/keys";
  if (const char* h = std::getenv("HOME"); h && *h) return std::string(h) + "/.config/adit/keys";
  return ".adit/keys";
}

KeyPair createKey(const std::string& folder, const std::string& name) {
  initSodium();
  if (!plainName(name)) throw core::Error("", "key name '" + name + "'", "use letters, digits, '-', '_' and '.'");
  const std::string keyFile = folder + "/" + name + ".key", pubFile = folder + "/" + name + ".pub";
  if (fs::exists(keyFile) || fs::exists(pubFile))
    throw core::Error(keyFile, "", "exists already; keys are never overwritten (choose another name)");
  core::createFolder(folder);
  ::chmod(folder.c_str(), 0700);
  KeyPair k;
  k.pub.name = name;
  crypto_sign_keypair(k.pub.bytes.data(), k.secret.data());
  // The secret key is written 0600 from the start: the temporary file is made with that mode.
  const mode_t old = ::umask(0077);
  try {
    core::writeFileAtomic(keyFile, "adit-ed25519-secret-key 1\n" + hex(k.secret.data(), k.secret.size()) + "\n");
  } catch (...) {
    ::umask(old);
    throw;
  }
  ::umask(old);
  ::chmod(keyFile.c_str(), 0600);
  core::writeFileAtomic(pubFile, k.pub.text());
  return k;
}

KeyPair loadKey(const std::string& pathOrName) {
  initSodium();
  const std::string file = resolve(pathOrName, ".key");
  std::istringstream in(core::readFile(file));
  std::string magic, version, h;
  in >> magic >> version >> h;
  KeyPair k;
  if (magic != "adit-ed25519-secret-key" || version != "1" || !fromHex(h, k.secret))
    throw core::Error(file, "", "is not an Adit secret key (adit-ed25519-secret-key 1)");
  struct stat st {};
  if (::stat(file.c_str(), &st) == 0 && (st.st_mode & 077))
    throw core::Error(
        file, "",
        "can be read by others (mode " + std::to_string(st.st_mode & 0777) + "); make it private first: chmod 600");
  crypto_sign_ed25519_sk_to_pk(k.pub.bytes.data(), k.secret.data());
  k.pub.name = fs::path(file).stem().string();
  return k;
}

PublicKey loadPublicKey(const std::string& pathOrName) {
  const std::string file = resolve(pathOrName, ".pub");
  std::istringstream in(core::readFile(file));
  std::string magic, version, h;
  PublicKey p;
  in >> magic >> version >> h >> p.name;
  if (magic != "adit-ed25519-public-key" || version != "1" || !fromHex(h, p.bytes))
    throw core::Error(file, "", "is not an Adit public key (adit-ed25519-public-key 1)");
  return p;
}

std::vector<PublicKey> listKeys(const std::string& folder) {
  std::vector<PublicKey> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(folder, ec))
    if (e.path().extension() == ".pub") try {
        out.push_back(loadPublicKey(e.path().string()));
      } catch (const core::Error&) {
        // not a key of ours: left out of the list
      }
  std::sort(out.begin(), out.end(), [](const PublicKey& a, const PublicKey& b) { return a.name < b.name; });
  return out;
}

std::string signHex(const KeyPair& key, const std::string& message) {
  initSodium();
  unsigned char sig[crypto_sign_BYTES];
  crypto_sign_detached(sig, nullptr, reinterpret_cast<const unsigned char*>(message.data()), message.size(),
                       key.secret.data());
  return hex(sig, sizeof sig);
}

bool verifyHex(const PublicKey& key, const std::string& message, const std::string& signatureHex) {
  initSodium();
  std::array<unsigned char, crypto_sign_BYTES> sig{};
  if (!fromHex(signatureHex, sig)) return false;
  return crypto_sign_verify_detached(sig.data(), reinterpret_cast<const unsigned char*>(message.data()), message.size(),
                                     key.bytes.data()) == 0;
}

}  // namespace adit::bundle
