#include "engine/project/step_registry.hpp"

#include <gtest/gtest.h>

#include <algorithm>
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
  // Another seed (`adit simulate --seed`) keeps the file's text.
  sim.scenario.seed = 9;
  EXPECT_EQ(sim.resolved().seed, 9);
  EXPECT_EQ(sim.resolved().text, core::readFile(kTiny));
  // Any other edit runs the edited parameters.
  sim.scenario.sensors.lidar.columns = 64;
  EXPECT_NE(sim.resolved().source.find("as edited"), std::string::npos);
  EXPECT_EQ(sim.resolved().sensors.lidar.columns, 64);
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
  EXPECT_NE(run.summary.find("simulated tiny_lhd"), std::string::npos) << run.summary;
  EXPECT_GT(run.duration_s, 0);
  EXPECT_TRUE(fs::exists(proj.outputFolder(run) + "/log.bag"));
  EXPECT_NE(run.params.find("name: tiny_lhd"), std::string::npos);
  EXPECT_EQ(proj.outputs(run).size(), 7u);  // bag, 2 tum, 2 pcd, map yaml, manifest
  ASSERT_EQ(proj.logs().size(), 1u);
  EXPECT_EQ(proj.logs()[0].path, "runs/0001-simulate/log.bag");
  EXPECT_DOUBLE_EQ(progress.snapshot().fraction, 1.0);
  const auto reopened = project::Project::open(dir.file("proj"), project::Project::Access::ReadOnly);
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
  const auto r = project::executeStep(project::stepNamed("simulate"), *tinyParams(), {}, dir.file("out"),
                                      project::OutputMode::Plain, progress);
  done.store(true);
  canceller.join();
  EXPECT_EQ(r.outcome.kind, core::OutcomeKind::Cancelled);
  EXPECT_FALSE(fs::exists(dir.file("out")));
}

TEST(Steps, AFailingRunReportsTheEnginesMessage) {
  test::TempDir dir;
  auto p = tinyParams();
  auto& sim = dynamic_cast<project::SimulateParams&>(*p);
  sim.scenario.vehicle.mission.legs.at(0).waypoints = {{30, 200}};  // far outside the mine
  core::Progress progress;
  const auto r = project::executeStep(project::stepNamed("simulate"), *p, {}, dir.file("out"),
                                      project::OutputMode::Plain, progress);
  EXPECT_EQ(r.outcome.kind, core::OutcomeKind::Failed);
  EXPECT_NE(r.outcome.message.find("key 'vehicle.mission.legs[0]': the route leaves free space"), std::string::npos)
      << r.outcome.message;
  EXPECT_FALSE(fs::exists(dir.file("out")));
}

TEST(Steps, AStepGivenAnUnknownOrMissingInputFailsWithAMessage) {
  test::TempDir dir;
  core::Progress progress;
  const auto unknown =
      project::executeStep(project::stepNamed("simulate"), *tinyParams(), project::StepInputs({{"log", "/x.bag"}}),
                           dir.file("out"), project::OutputMode::Plain, progress);
  EXPECT_EQ(unknown.outcome.kind, core::OutcomeKind::Failed);
  EXPECT_NE(unknown.outcome.message.find("input 'log': step simulate has no such input"), std::string::npos)
      << unknown.outcome.message;
  const project::Step& slam = project::stepNamed("slam");
  const auto missing =
      project::executeStep(slam, *slam.makeParams(), {}, dir.file("out"), project::OutputMode::Plain, progress);
  EXPECT_NE(missing.outcome.message.find("input 'log': step slam needs it"), std::string::npos)
      << missing.outcome.message;
  const auto absent = project::executeStep(slam, *slam.makeParams(), project::StepInputs({{"log", dir.file("no.bag")}}),
                                           dir.file("out"), project::OutputMode::Plain, progress);
  EXPECT_NE(absent.outcome.message.find("no.bag: input 'log': no such file or folder"), std::string::npos)
      << absent.outcome.message;
}

TEST(Steps, TheRegistryListsEveryEngineStepWithItsInputsAndOutputs) {
  std::vector<std::string> names;
  for (const project::Step& s : project::steps()) {
    names.push_back(s.name);
    EXPECT_FALSE(s.title.empty()) << s.name;
    EXPECT_FALSE(s.outputs.empty()) << s.name;
    EXPECT_TRUE(s.makeParams && s.run) << s.name;
    for (const project::ParamOption& o : s.options) EXPECT_EQ(o.flag.rfind("--", 0), 0u) << s.name << " " << o.flag;
  }
  EXPECT_EQ(names, (std::vector<std::string>{"simulate", "slam", "correct", "grid", "mapcheck", "localize", "merge",
                                             "eval", "review", "edit"}));
  const project::Step& correct = project::stepNamed("correct");
  ASSERT_NE(correct.input("initial-pose"), nullptr);
  EXPECT_FALSE(correct.input("initial-pose")->isFile());
  EXPECT_EQ(correct.input("initial-pose")->format, "x,y,z,yaw_deg");
  EXPECT_TRUE(correct.input("map")->required);
}

TEST(Steps, OneParameterIsSetFromTextAndABadValueNamesTheKey) {
  const project::Step& slam = project::stepNamed("slam");
  auto p = slam.makeParams();
  project::setParam(*p, "odometry.use_imu", "false", "--set");
  project::setParam(*p, "loop_closure.keyframe_distance", "2.5", "--set");
  EXPECT_NE(p->toYaml().find("use_imu: false"), std::string::npos);
  EXPECT_NE(p->toYaml().find("keyframe_distance: 2.5"), std::string::npos);
  const std::string before = p->toYaml();
  try {
    project::setParam(*p, "odometry.nope", "1", "--set odometry.nope");
    FAIL();
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find("nope"), std::string::npos) << e.what();
  }
  EXPECT_EQ(p->toYaml(), before);
  // A CLI option: --rate scan is rate_hz 0, a rate below 0 is refused with a sentence.
  const project::Step& correct = project::stepNamed("correct");
  auto c = correct.makeParams();
  const auto rate = std::find_if(correct.options.begin(), correct.options.end(),
                                 [](const project::ParamOption& o) { return o.flag == "--rate"; });
  ASSERT_NE(rate, correct.options.end());
  project::applyOption(*c, *rate, "scan");
  EXPECT_NE(c->toYaml().find("rate_hz: 0"), std::string::npos);
  EXPECT_THROW(project::applyOption(*c, *rate, "-1"), std::invalid_argument);
}

TEST(Steps, SlamRunsOnTheLogOfASimulateRunInTheSameProject) {
  test::TempDir dir;
  auto proj = project::Project::create(dir.file("proj"), "p");
  core::Progress progress;
  const auto sim = project::runStep(proj, project::stepNamed("simulate"), *tinyParams(), {}, progress);
  ASSERT_EQ(sim.status, RunStatus::Succeeded) << sim.error;
  const project::Step& slam = project::stepNamed("slam");
  ASSERT_EQ(slam.inputs.size(), 1u);
  EXPECT_EQ(slam.inputs[0].kinds, std::vector<project::ArtifactKind>{project::ArtifactKind::Log});
  auto params = slam.makeParams();
  FieldCounter c;
  params->visit(c);
  EXPECT_GE(c.groups, 2);  // odometry, loop_closure
  const auto run = project::runStep(proj, slam, *params,
                                    project::StepInputs({{"log", proj.outputFolder(sim) + "/log.bag"}}), progress);
  EXPECT_EQ(run.status, RunStatus::Succeeded) << run.error;
  EXPECT_TRUE(fs::exists(proj.outputFolder(run) + "/optimised.tum"));
  EXPECT_TRUE(fs::exists(proj.outputFolder(run) + "/map.pcd"));
  // The 3D map is the first version of a map of its own.
  ASSERT_NE(proj.map("slam-0002"), nullptr);
  EXPECT_EQ(proj.map("slam-0002")->kind, project::ArtifactKind::Cloud);
  EXPECT_EQ(run.inputs.at(0).sha256, proj.logs().at(0).sha256);
}
