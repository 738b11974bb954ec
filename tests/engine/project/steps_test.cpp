#include "engine/project/steps.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <thread>

#include "engine/core/atomic_file.hpp"
#include "engine/core/error.hpp"
#include "engine/project/run_step.hpp"
#include "engine/project/simulate_step.hpp"
#include "tests/support/temp_dir.hpp"

using namespace adit;
using project::RunStatus;
namespace fs = std::filesystem;

namespace {

const std::string kTiny = std::string(ADIT_TEST_DATA_DIR) + "/scenarios/tiny_lhd.yaml";

std::unique_ptr<project::StepParams> tinyParams() {
  auto p = project::stepNamed("simulate").makeParams();
  p->loadYaml(core::readFile(kTiny), kTiny);
  return p;
}

// Counts the fields a visitor sees, by type.
struct FieldCounter : core::ParamVisitor {
  int doubles = 0, ints = 0, bools = 0, strings = 0, groups = 0;
  void field(const char*, double&, const core::FieldInfo&) override { ++doubles; }
  void field(const char*, int&, const core::FieldInfo&) override { ++ints; }
  void field(const char*, bool&, const core::FieldInfo&) override { ++bools; }
  void field(const char*, std::string&, const core::FieldInfo&) override { ++strings; }
  void field(const char*, std::vector<double>&, const core::FieldInfo&) override {}
  void field(const char*, std::vector<std::vector<double>>&, const core::FieldInfo&) override {}
  void beginGroup(const char*, const char*) override { ++groups; }
  void endGroup() override {}
};

}  // namespace

TEST(Steps, SimulateIsRegisteredWithTitleAndNoInputs) {
  const project::Step* s = project::findStep("simulate");
  ASSERT_NE(s, nullptr);
  EXPECT_EQ(s->title, "Simulate");
  EXPECT_TRUE(s->inputs.empty());
  EXPECT_EQ(project::findStep("nope"), nullptr);
  try {
    project::stepNamed("nope");
    FAIL();
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find("unknown step (known: simulate, slam"), std::string::npos) << e.what();
  }
}

TEST(Steps, SimulateParametersAreVisitableForEditors) {
  auto p = project::stepNamed("simulate").makeParams();
  FieldCounter c;
  p->visit(c);
  EXPECT_GT(c.doubles, 20);
  EXPECT_GT(c.groups, 10);
  EXPECT_GE(c.strings, 4);
}

TEST(Steps, SimulateParametersRoundTripThroughYamlIncludingLists) {
  auto p = tinyParams();
  const std::string yaml = p->toYaml();
  EXPECT_NE(yaml.find("waypoints: [[38, 5.5]]"), std::string::npos) << yaml;
  auto q = project::stepNamed("simulate").makeParams();
  q->loadYaml(yaml, "round trip");
  EXPECT_EQ(q->toYaml(), yaml);
  auto& sim = dynamic_cast<project::SimulateParams&>(*q);
  EXPECT_EQ(sim.scenario.sensors.lidar.columns, 128);
  EXPECT_EQ(sim.scenario.name, "tiny_lhd");
}

TEST(Steps, AnUnchangedScenarioRunsWithItsOwnTextAndAnEditedOneWithTheEdits) {
  auto p = tinyParams();
  auto& sim = dynamic_cast<project::SimulateParams&>(*p);
  EXPECT_EQ(sim.resolved().text, core::readFile(kTiny));
  sim.scenario.seed = 9;
  EXPECT_EQ(sim.resolved().seed, 9);
  EXPECT_NE(sim.resolved().source.find("as edited"), std::string::npos);
}

TEST(Steps, BadParameterYamlNamesTheKeyAndLeavesTheParametersUnchanged) {
  auto p = tinyParams();
  const std::string before = p->toYaml();
  try {
    p->loadYaml("name: x\nseed: many\n", "bad.yaml");
    FAIL();
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.yaml"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("seed"), std::string::npos) << e.what();
  }
  EXPECT_EQ(p->toYaml(), before);
}

TEST(Steps, RunningSimulateInAProjectRecordsTheRunAndItsOutputs) {
  test::TempDir dir;
  auto proj = project::Project::create(dir.file("proj"), "p");
  core::Progress progress;
  const auto run = project::runStep(proj, project::stepNamed("simulate"), *tinyParams(), {}, progress);
  EXPECT_EQ(run.status, RunStatus::Succeeded) << run.error;
  EXPECT_TRUE(fs::exists(proj.outputFolder(run) + "/log.bag"));
  EXPECT_NE(run.params.find("name: tiny_lhd"), std::string::npos);
  EXPECT_EQ(proj.outputs(run).size(), 7u);  // bag, 2 tum, 2 pcd, map yaml, manifest
  ASSERT_EQ(proj.logs().size(), 1u);
  EXPECT_EQ(proj.logs()[0].path, "runs/0001-simulate/log.bag");
  EXPECT_DOUBLE_EQ(progress.snapshot().fraction, 1.0);
  const auto reopened = project::Project::open(dir.file("proj"));
  EXPECT_EQ(reopened.runs().at(0).status, RunStatus::Succeeded);
}

TEST(Steps, ACancelledRunStopsCleanlyAndLeavesNoOutputFolder) {
  test::TempDir dir;
  auto proj = project::Project::create(dir.file("proj"), "p");
  core::Progress progress;
  progress.requestCancel();
  const auto run = project::runStep(proj, project::stepNamed("simulate"), *tinyParams(), {}, progress);
  EXPECT_EQ(run.status, RunStatus::Cancelled);
  EXPECT_FALSE(fs::exists(proj.outputFolder(run)));
  EXPECT_TRUE(proj.logs().empty());
}

TEST(Steps, ACancelRequestedMidwayFromAnotherThreadStopsTheRun) {
  test::TempDir dir;
  core::Progress progress;
  std::atomic<bool> done{false};
  std::thread canceller([&] {
    while (!done.load() && progress.snapshot().fraction < 0.05)
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    progress.requestCancel();
  });
  const auto outcome =
      project::executeStep(project::stepNamed("simulate"), *tinyParams(), {}, dir.file("out"), progress);
  done.store(true);
  canceller.join();
  EXPECT_EQ(outcome.status, RunStatus::Cancelled);
  EXPECT_FALSE(fs::exists(dir.file("out")));
}

TEST(Steps, AFailingRunReportsTheEnginesMessage) {
  test::TempDir dir;
  auto p = tinyParams();
  auto& sim = dynamic_cast<project::SimulateParams&>(*p);
  sim.scenario.vehicle.mission.legs.at(0).waypoints = {{30, 200}};  // far outside the mine
  core::Progress progress;
  const auto outcome = project::executeStep(project::stepNamed("simulate"), *p, {}, dir.file("out"), progress);
  EXPECT_EQ(outcome.status, RunStatus::Failed);
  EXPECT_NE(outcome.error.find("key 'vehicle.mission.legs[0]': the route leaves free space"), std::string::npos)
      << outcome.error;
  EXPECT_FALSE(fs::exists(dir.file("out")));
}

TEST(Steps, AStepGivenTheWrongNumberOfInputsFailsWithAMessage) {
  test::TempDir dir;
  core::Progress progress;
  const auto outcome =
      project::executeStep(project::stepNamed("simulate"), *tinyParams(), {"/x.bag"}, dir.file("out"), progress);
  EXPECT_EQ(outcome.status, RunStatus::Failed);
  EXPECT_NE(outcome.error.find("needs 0 input(s), got 1"), std::string::npos) << outcome.error;
}

TEST(Steps, SlamRunsOnTheLogOfASimulateRunInTheSameProject) {
  test::TempDir dir;
  auto proj = project::Project::create(dir.file("proj"), "p");
  core::Progress progress;
  const auto sim = project::runStep(proj, project::stepNamed("simulate"), *tinyParams(), {}, progress);
  ASSERT_EQ(sim.status, RunStatus::Succeeded) << sim.error;
  const project::Step& slam = project::stepNamed("slam");
  ASSERT_EQ(slam.inputs.size(), 1u);
  EXPECT_EQ(slam.inputs[0].kind, project::ArtifactKind::Log);
  auto params = slam.makeParams();
  FieldCounter c;
  params->visit(c);
  EXPECT_GE(c.groups, 2);  // odometry, loop_closure
  const auto run = project::runStep(proj, slam, *params, {proj.outputFolder(sim) + "/log.bag"}, progress);
  EXPECT_EQ(run.status, RunStatus::Succeeded) << run.error;
  EXPECT_TRUE(fs::exists(proj.outputFolder(run) + "/optimised.tum"));
  EXPECT_TRUE(fs::exists(proj.outputFolder(run) + "/map.pcd"));
}
