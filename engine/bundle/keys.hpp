#pragma once
// Ed25519 signing keys (libsodium) for vehicle map bundles. A key pair lives in the user's
// config folder (keysFolder()): NAME.key holds the secret key (file mode 0600), NAME.pub
// the public key that vehicles (and `adit bundle verify --key`) trust. A key's id is the
// first 16 hex digits of the SHA-256 of its public key.
//
//   NAME.key: "adit-ed25519-secret-key 1\n<128 hex digits>\n"
//   NAME.pub: "adit-ed25519-public-key 1 <64 hex digits> NAME\n"

#include <array>
#include <string>
#include <vector>

namespace adit::bundle {

struct PublicKey {
  std::array<unsigned char, 32> bytes{};
  std::string name;
  std::string id() const;
  std::string text() const;  ///< the NAME.pub line
};

struct KeyPair {
  PublicKey pub;
  std::array<unsigned char, 64> secret{};
};

/// $ADIT_CONFIG_DIR/keys, else $XDG_CONFIG_HOME/adit/keys, else ~/.config/adit/keys.
std::string keysFolder();

/// A new key pair saved as NAME.key / NAME.pub in `folder` (created 0700). Throws core::Error
/// when NAME exists (keys are never overwritten) or is not a plain name.
KeyPair createKey(const std::string& folder, const std::string& name);
/// Reads NAME.key (a path, or a name in keysFolder()). Throws core::Error naming the file.
KeyPair loadKey(const std::string& pathOrName);
/// Reads a NAME.pub (a path, or a name in keysFolder()). Throws core::Error naming the file.
PublicKey loadPublicKey(const std::string& pathOrName);
/// The key pairs in a folder, by name.
std::vector<PublicKey> listKeys(const std::string& folder);

/// Detached signature of `message` (64 bytes, hex).
std::string signHex(const KeyPair& key, const std::string& message);
bool verifyHex(const PublicKey& key, const std::string& message, const std::string& signatureHex);

}  // namespace adit::bundle
