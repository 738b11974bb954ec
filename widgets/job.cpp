#include "widgets/job.hpp"

#include <cmath>

#include "engine/core/outcome.hpp"

namespace adit::widgets {

Job::Job(QString title, Work work, QObject* parent)
    : Job(std::move(title),
          // core::outcomeOf says how work ends, as it does for the CLI and the project.
          OutcomeWork([w = std::move(work)](core::Progress& p) { return core::runCatching([&] { w(p); }); }), parent) {}

Job::Job(QString title, OutcomeWork work, QObject* parent)
    : QObject(parent), title_(std::move(title)), work_(std::move(work)) {
  timer_.setInterval(100);
  connect(&timer_, &QTimer::timeout, this, &Job::poll);
}

Job::~Job() {
  if (thread_.joinable()) {
    progress_.requestCancel();
    thread_.join();
  }
}

void Job::start() {
  if (state_ != State::Queued) return;
  state_ = State::Running;
  clock_.start();
  thread_ = std::thread([this] {
    const core::Outcome o = work_(progress_);
    if (o.ok()) progress_.finish();
    const State result = o.kind == core::OutcomeKind::Succeeded   ? State::Succeeded
                         : o.kind == core::OutcomeKind::Cancelled ? State::Cancelled
                                                                  : State::Failed;
    const QString message = result == State::Failed ? QString::fromStdString(o.message) : QString();
    {
      std::lock_guard<std::mutex> lock(mutex_);
      result_ = result;
      message_ = message;
    }
    done_.store(true);
  });
  timer_.start();
  emit progressed();
}

void Job::cancel() {
  if (!isFinished()) progress_.requestCancel();
  emit progressed();
}

void Job::poll() {
  if (!done_.load()) {
    emit progressed();
    return;
  }
  timer_.stop();
  thread_.join();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    state_ = result_;
    error_ = message_;
  }
  final_elapsed_ = clock_.elapsed() / 1000.0;
  emit progressed();
  emit finished(state_);
}

double Job::elapsed() const {
  if (final_elapsed_ >= 0) return final_elapsed_;
  return clock_.isValid() ? clock_.elapsed() / 1000.0 : 0.0;
}

double Job::eta() const {
  if (state_ != State::Running) return -1;
  const core::Progress::Snapshot s = progress_.snapshot();
  return s.finished ? -1 : s.eta_s;
}

QString Job::stateName(State s) {
  switch (s) {
    case State::Queued: return tr("queued");
    case State::Running: return tr("running");
    case State::Succeeded: return tr("done");
    case State::Failed: return tr("failed");
    case State::Cancelled: return tr("cancelled");
  }
  return {};
}

QString Job::formatDuration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return QStringLiteral("--:--");
  const long s = std::lround(seconds);
  if (s >= 3600)
    return QString("%1:%2:%3").arg(s / 3600).arg((s / 60) % 60, 2, 10, QChar('0')).arg(s % 60, 2, 10, QChar('0'));
  return QString("%1:%2").arg(s / 60).arg(s % 60, 2, 10, QChar('0'));
}

}  // namespace adit::widgets
