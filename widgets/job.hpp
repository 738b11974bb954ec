#pragma once
// Job: one long piece of engine work (a pipeline step, loading a large cloud) run on a
// worker thread with a core::Progress. The GUI thread polls Progress::snapshot() with a
// QTimer (as CloudCompare's progress dialog does) and never blocks on the worker; cancel()
// only sets the progress's cancel flag, and the work stops at its next check by throwing
// core::Cancelled. How it ends is core::outcomeOf's: a core::Error fails the job with the
// engine's message, any other exception with "internal error: ...". Destroying a running job cancels it and
// waits for the worker.

#include <QElapsedTimer>
#include <QObject>
#include <QString>
#include <QTimer>
#include <atomic>
#include <functional>
#include <mutex>
#include <thread>

#include "engine/core/outcome.hpp"
#include "engine/core/progress.hpp"

namespace adit::widgets {

class Job : public QObject {
  Q_OBJECT
 public:
  enum class State { Queued, Running, Succeeded, Failed, Cancelled };
  Q_ENUM(State)
  using Work = std::function<void(core::Progress&)>;
  /// Work that says how it ended itself (an engine step run by project::executeStep).
  using OutcomeWork = std::function<core::Outcome(core::Progress&)>;

  Job(QString title, Work work, QObject* parent = nullptr);
  Job(QString title, OutcomeWork work, QObject* parent = nullptr);
  ~Job() override;

  void start();
  /// Asks the work to stop; the job ends as Cancelled once it has (or Succeeded if it was
  /// already past its last check).
  void cancel();

  State state() const { return state_; }
  bool isFinished() const { return state_ != State::Queued && state_ != State::Running; }
  const QString& title() const { return title_; }
  const QString& error() const { return error_; }  ///< the engine's message when failed
  core::Progress::Snapshot snapshot() const { return progress_.snapshot(); }
  /// Since start() (frozen at the end) [s].
  double elapsed() const;
  /// Remaining time of the whole job (core::Progress's ETA), or -1 when unknown [s].
  double eta() const;
  /// Poll period of the GUI timer [ms].
  void setPollInterval(int ms) { timer_.setInterval(ms); }

  static QString stateName(State s);
  /// "0:07", "1:02:03", "--:--" for negative values.
  static QString formatDuration(double seconds);

 signals:
  void progressed();
  void finished(adit::widgets::Job::State state);

 private:
  void poll();

  QString title_;
  OutcomeWork work_;
  core::Progress progress_;
  std::thread thread_;
  std::atomic<bool> done_{false};
  std::mutex mutex_;  // guards result_ and message_
  State result_ = State::Succeeded;
  QString message_;
  State state_ = State::Queued;
  QString error_;
  QTimer timer_;
  QElapsedTimer clock_;
  double final_elapsed_ = -1;
};

}  // namespace adit::widgets
