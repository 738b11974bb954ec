#pragma once
// A pipeline recipe: the commissioning day as a YAML file that `adit pipeline` runs into a
// project. It names the logs (a simulator scenario, a bag, or a run folder with ground truth)
// and lists tasks in order; each task is a registered engine step with its inputs and
// parameters, or one of the project's map workflows (review, zones, bundle):
//
//   name: demo
//   logs:
//     loop: {scenario: ../rp_loop_60s.yaml}     # simulated (cached by content)
//     site: {bag: /data/lhd.bag}                # or a bag, or {folder: DIR} with log.bag
//   tasks:
//     - id: loop-slam
//       step: slam
//       inputs: {log: $loop}
//       params: {loop_closure: {enabled: true}}    # changes to the step's defaults
//     - id: loop-grid
//       step: grid
//       map_id: loop                                # the map version it makes
//       inputs: {log: $loop, trajectory: $loop-slam/optimised.tum, align-to: $loop}
//     - id: loop-review
//       review: {map: $loop-grid, sign: {name: A. Engineer, role: surveyor, statement: ...}}
//     - id: loop-zones
//       zones: {map: loop, file: zones.json}
//     - id: loop-bundle
//       bundle: {map: $loop-grid, key: demo, demo_key: true}
//
// An input is `$LOG` (the log's bag, or its folder where the step wants a folder), `$LOG/FILE`
// (a file of the log's folder), `$TASK` / `$TASK/FILE` (an earlier task's output folder or a
// file in it; a bundle task's is its bundle file), `$project/FILE` (a file of the project), a
// path relative to the recipe, or a value (a start pose). A map reference is `$TASK` (the
// version that task made), a map id (its current version) or `ID@VERSION`. Unknown keys, a
// duplicate id, an unknown step or input, and references to later tasks are refused with the
// recipe's file name and line, before anything runs.

#include <string>
#include <utility>
#include <vector>

namespace adit::pipeline {

struct RecipeLog {
  enum class Kind { Scenario, Bag, Folder };
  std::string name;
  Kind kind = Kind::Scenario;
  std::string path;  ///< absolute
  int line = 0;
};

struct Signoff {
  std::string name, role, statement;
};

struct RecipeTask {
  enum class Kind { Step, Review, Zones, Bundle };
  std::string id;
  Kind kind = Kind::Step;
  int line = 0;
  // Step
  std::string step;
  std::vector<std::pair<std::string, std::string>> inputs;  ///< input name -> reference, as written
  std::string params_file;                                  ///< absolute, "" for none
  std::string params_yaml;                                  ///< the `params` mapping as YAML, "" for none
  int params_line = 0;
  std::string map_id;  ///< the map id its map output becomes a version of ("" for none)
  // Review, Zones, Bundle
  std::string map;  ///< a map reference (Review, Bundle) or a map id (Zones)
  bool sign = false;
  Signoff signoff;
  std::string zones_file;   ///< absolute
  std::string key;          ///< signing key name (or path)
  bool demo_key = false;    ///< the key is made and kept in the project (keys/NAME.key), marked a demo key
  bool force = false;       ///< export without a signed review (recorded in the manifest)
  std::string cloud;        ///< a drone bundle's global map: a reference, "" for none
  std::string amcl_params;  ///< absolute, "" for Adit's defaults
};

struct Recipe {
  std::string file;  ///< absolute
  std::string dir;   ///< the folder relative paths start from
  std::string name;
  std::string description;
  std::vector<RecipeLog> logs;
  std::vector<RecipeTask> tasks;
  const RecipeLog* log(const std::string& name) const;
  const RecipeTask* task(const std::string& id) const;
};

/// What a task runs: its step's name, or "review", "zones", "bundle".
std::string taskWhat(const RecipeTask& t);

/// Reads and checks a recipe (see above). Throws core::Error naming the file, the line and the
/// problem.
Recipe loadRecipe(const std::string& path);

/// "loop-slam" for `$loop-slam/optimised.tum`: the log or task a reference names and the rest
/// ("optimised.tum"); {"", ""} for text that is not a reference.
std::pair<std::string, std::string> splitReference(const std::string& text);

}  // namespace adit::pipeline
