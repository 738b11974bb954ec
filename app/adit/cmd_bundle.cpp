// `adit bundle export PROJECT --version MAP@V --out FILE.aditbundle [--key KEY] [--force]`,
// `adit bundle verify FILE --key PUB`, `adit bundle show FILE`: signed vehicle map bundles
// (engine/bundle/bundle.hpp); `adit keys create [NAME] | list | export-public NAME`: the signing
// keys in the user's config folder (engine/bundle/keys.hpp).
#include <CLI/CLI.hpp>
#include <memory>
#include <ostream>

#include "app/adit/commands.hpp"
#include "engine/core/atomic_file.hpp"
#include "engine/core/error.hpp"
#include "engine/project/map_workflow.hpp"

namespace adit::cli {

void addBundleCommand(CLI::App& app, Streams io) {
  auto* cmd = app.add_subcommand("bundle", "Vehicle map bundles: export a reviewed map version, verify, show");
  cmd->require_subcommand(1);

  struct ExportArgs {
    std::string project, version, map, out, key = "default";
    project::ExportOptions options;
  };
  auto e = std::make_shared<ExportArgs>();
  auto* ex = cmd->add_subcommand("export", "A map version as a signed bundle (refused without a signed review)");
  ex->add_option("PROJECT", e->project, "Project folder")->required();
  ex->add_option("--version", e->version, "MAP@VERSION (default: the current version of --map, or of the only map)");
  ex->add_option("--map", e->map, "The map id");
  ex->add_option("--out", e->out, "The bundle file (.aditbundle)")->required();
  ex->add_option("--key", e->key, "Signing key: a name in the keys folder or a .key file (default: default)");
  auto* force = ex->add_flag("--force", e->options.force, "Export without a signed review (the manifest records it)");
  ex->add_option("--force-reason", e->options.force_reason, "With --force: why (recorded in the manifest and project)")
      ->needs(force);
  ex->add_option("--amcl", e->options.amcl_params, "AMCL parameter file for the vehicle (default: the paper's Table 3)")
      ->check(CLI::ExistingFile);
  ex->add_option("--cloud", e->options.cloud, "Drone bundles: the global map (.pcd / .ply, or MAP@VERSION)");
  ex->add_option("--cloud-voxel", e->options.cloud_voxel, "Voxel of the bundled global map [m]")
      ->check(CLI::PositiveNumber);
  ex->add_option("--correct-params", e->options.correct_params, "Correction parameter file for a drone bundle")
      ->check(CLI::ExistingFile);
  ex->callback([e, io] {
    const bundle::KeyPair key = bundle::loadKey(e->key);
    project::Project p = project::Project::open(e->project);
    const auto [mapId, version] = project::mapVersionRef(p, e->version, e->map);
    io.out << bundle::bundleSummaryText(project::exportVersion(p, mapId, version, key, e->out, e->options));
  });

  auto file = std::make_shared<std::string>();
  auto pub = std::make_shared<std::string>("default");
  auto* verify = cmd->add_subcommand("verify", "Check a bundle as a vehicle does; names the first problem and exits 1");
  verify->add_option("FILE", *file, "The bundle")->required();
  verify->add_option("--key", *pub, "The trusted public key: a name in the keys folder or a .pub file");
  verify->callback([file, pub, io] {
    io.out << bundle::bundleSummaryText(bundle::verifyBundle(*file, bundle::loadPublicKey(*pub)))
           << "verified: signature, every file's SHA-256, nothing outside the manifest, the map and masks load\n";
  });

  auto* show = cmd->add_subcommand("show", "The bundle's manifest summary (without verifying it)");
  show->add_option("FILE", *file, "The bundle")->required();
  show->callback([file, io] { io.out << bundle::bundleSummaryText(bundle::readBundleSummary(*file)); });
}

void addKeysCommand(CLI::App& app, Streams io) {
  auto* cmd = app.add_subcommand("keys", "Ed25519 signing keys for bundles, in " + bundle::keysFolder());
  cmd->require_subcommand(1);
  auto name = std::make_shared<std::string>("default");
  auto out = std::make_shared<std::string>();
  auto* create = cmd->add_subcommand("create", "A new key pair (the secret key file is private, mode 0600)");
  create->add_option("NAME", *name, "Key name (default: default)");
  create->callback([name, io] {
    const bundle::KeyPair k = bundle::createKey(bundle::keysFolder(), *name);
    io.out << "key " << k.pub.name << " (id " << k.pub.id() << ") in " << bundle::keysFolder() << "\n";
  });
  auto* list = cmd->add_subcommand("list", "The key pairs in the keys folder");
  list->callback([io] {
    for (const bundle::PublicKey& k : bundle::listKeys(bundle::keysFolder()))
      io.out << k.name << "  id " << k.id() << "\n";
  });
  auto* pub = cmd->add_subcommand("export-public", "A public key, for the vehicles to trust");
  pub->add_option("NAME", *name, "Key name")->required();
  pub->add_option("--out", *out, "Write it to this file (default: print it)");
  pub->callback([name, out, io] {
    const bundle::PublicKey k = bundle::loadPublicKey(*name);
    if (out->empty())
      io.out << k.text();
    else
      core::writeFileAtomic(*out, k.text());
  });
}

}  // namespace adit::cli
