// JobPanel and Job: a job's row follows its Progress, cancel stops the work cleanly, and a
// failed job shows the engine's message.
#include "widgets/job_panel.hpp"

#include <QLabel>
#include <QProgressBar>
#include <QSignalSpy>
#include <QToolButton>
#include <QtTest>
#include <atomic>
#include <thread>

#include "engine/core/error.hpp"

using adit::widgets::Job;
using adit::widgets::JobPanel;

namespace {

template <class W>
W* child(JobPanel& panel, Job* job, const char* name) {
  return panel.rowOf(job)->findChild<W*>(name);
}

}  // namespace

class JobPanelTest : public QObject {
  Q_OBJECT
 private slots:
  void theRowFollowsTheJobsProgress() {
    JobPanel panel;
    std::atomic<bool> release{false};
    std::atomic<bool> halfway{false};
    Job* job = panel.run("Simulate (run 0001)", [&](adit::core::Progress& p) {
      p.begin("casting rays", 200, "scans");
      p.setDone(100);
      halfway = true;
      while (!release && !p.isCancelRequested()) std::this_thread::sleep_for(std::chrono::milliseconds(2));
    });
    QTRY_VERIFY(halfway.load());
    QTRY_COMPARE(child<QProgressBar>(panel, job, "progress")->value(), 500);
    QVERIFY(child<QLabel>(panel, job, "message")->text().contains("casting rays (100/200 scans)"));
    QVERIFY(child<QLabel>(panel, job, "time")->text().startsWith("elapsed 0:0"));
    QVERIFY(child<QToolButton>(panel, job, "cancel")->isEnabled());
    QCOMPARE(panel.runningCount(), 1);
    QSignalSpy finished(&panel, &JobPanel::jobFinished);
    release = true;
    QTRY_COMPARE(finished.count(), 1);
    QCOMPARE(job->state(), Job::State::Succeeded);
    QCOMPARE(child<QProgressBar>(panel, job, "progress")->value(), 1000);
    QVERIFY(child<QLabel>(panel, job, "message")->text().startsWith("done in"));
    QVERIFY(child<QToolButton>(panel, job, "cancel")->isHidden());
    QCOMPARE(panel.runningCount(), 0);
  }

  void theCancelButtonStopsTheWorkAtItsNextCheck() {
    JobPanel panel;
    std::atomic<int> checks{0};
    Job* job = panel.run("Load big.pcd", [&](adit::core::Progress& p) {
      p.begin("reading", 1000000);
      for (int i = 0; i < 1000000; ++i) {
        p.advance();
        ++checks;
        p.throwIfCancelled();
        std::this_thread::sleep_for(std::chrono::microseconds(200));
      }
    });
    QTRY_VERIFY(checks.load() > 10);
    QSignalSpy finished(job, &Job::finished);
    QTest::mouseClick(child<QToolButton>(panel, job, "cancel"), Qt::LeftButton);
    QVERIFY(job->snapshot().cancel_requested);
    QTRY_COMPARE(finished.count(), 1);
    QCOMPARE(job->state(), Job::State::Cancelled);
    QCOMPARE(child<QLabel>(panel, job, "message")->text(), QString("cancelled"));
    QVERIFY(checks.load() < 1000000);
    QVERIFY(job->error().isEmpty());
  }

  void aFailedJobShowsTheEnginesMessage() {
    JobPanel panel;
    Job* job = panel.run("Open x.bag", [](adit::core::Progress&) {
      throw adit::core::Error("/logs/x.bag", "", "not a ROS1 bag (bad magic)");
    });
    QSignalSpy finished(job, &Job::finished);
    QTRY_COMPARE(finished.count(), 1);
    QCOMPARE(job->state(), Job::State::Failed);
    QCOMPARE(job->error(), QString("/logs/x.bag: not a ROS1 bag (bad magic)"));
    QCOMPARE(child<QLabel>(panel, job, "message")->text(), QString("failed: /logs/x.bag: not a ROS1 bag (bad magic)"));
  }

  void anUnexpectedExceptionIsAnInternalErrorNotACrash() {
    JobPanel panel;
    Job* job = panel.run("Broken", [](adit::core::Progress&) { throw std::out_of_range("vector::at"); });
    QTRY_VERIFY(job->isFinished());
    QCOMPARE(job->state(), Job::State::Failed);
    QCOMPARE(job->error(), QString("internal error: vector::at"));
  }

  void etaComesFromTheStageRate() {
    JobPanel panel;
    std::atomic<bool> release{false};
    Job* job = panel.run("Slow", [&](adit::core::Progress& p) {
      p.begin("working", 100);
      p.setDone(25);
      while (!release && !p.isCancelRequested()) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    });
    QTRY_VERIFY_WITH_TIMEOUT(job->eta() > 0, 3000);
    // 25 % done after t seconds: 3 t remain.
    const double elapsed = job->snapshot().elapsed_s;
    QVERIFY(std::abs(job->eta() - 3 * elapsed) < 0.5);
    QTRY_VERIFY(child<QLabel>(panel, job, "time")->text().contains("ETA"));
    release = true;
    QTRY_VERIFY(job->isFinished());
  }

  void clearFinishedRemovesOnlyFinishedJobs() {
    JobPanel panel;
    std::atomic<bool> release{false};
    Job* done = panel.run("Quick", [](adit::core::Progress&) {});
    Job* running = panel.run("Waits", [&](adit::core::Progress& p) {
      while (!release && !p.isCancelRequested()) std::this_thread::sleep_for(std::chrono::milliseconds(2));
    });
    QTRY_VERIFY(done->isFinished());
    panel.clearFinished();
    QCOMPARE(panel.jobs(), QList<Job*>{running});
    release = true;
    QTRY_VERIFY(running->isFinished());
  }

  void destroyingARunningJobCancelsAndWaitsForIt() {
    std::atomic<bool> stopped{false};
    {
      JobPanel panel;
      Job* job = panel.run("Endless", [&](adit::core::Progress& p) {
        while (true) {
          if (p.isCancelRequested()) {
            stopped = true;
            throw adit::core::Cancelled();
          }
          std::this_thread::sleep_for(std::chrono::milliseconds(1));
        }
      });
      QTRY_COMPARE(job->state(), Job::State::Running);
    }
    QVERIFY(stopped.load());
  }

  void durationsPrintAsMinutesAndSeconds() {
    QCOMPARE(Job::formatDuration(7), QString("0:07"));
    QCOMPARE(Job::formatDuration(3723), QString("1:02:03"));
    QCOMPARE(Job::formatDuration(-1), QString("--:--"));
  }
};

QTEST_MAIN(JobPanelTest)
#include "job_panel_test.moc"
