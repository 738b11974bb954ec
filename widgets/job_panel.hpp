#pragma once
// JobPanel: the jobs of the session, newest last, each a row with its title, what it is
// doing, a progress bar, elapsed time and ETA, and a cancel button; finished rows say how
// the job ended (the engine's error message when it failed) until "Clear finished".
// The panel owns the jobs it runs.

#include <QWidget>

#include "widgets/job.hpp"

class QLabel;
class QProgressBar;
class QPushButton;
class QToolButton;
class QVBoxLayout;

namespace adit::widgets {

class JobRow;

class JobPanel : public QWidget {
  Q_OBJECT
 public:
  explicit JobPanel(QWidget* parent = nullptr);

  /// Creates the job, adds its row and starts it.
  Job* run(const QString& title, Job::Work work);
  /// For work that says how it ended (a step run by project::executeStep).
  Job* runOutcome(const QString& title, Job::OutcomeWork work);
  /// Adds an existing job (the panel takes ownership) and shows it from now on.
  void addJob(Job* job);

  QList<Job*> jobs() const;
  int runningCount() const;
  JobRow* rowOf(const Job* job) const;
  void cancelAll();
  void clearFinished();

 signals:
  void jobFinished(adit::widgets::Job* job);
  void runningCountChanged(int running);

 private:
  QVBoxLayout* rows_;
  QPushButton* clear_;
  QList<JobRow*> rowList_;
};

/// One job's row (public for tests: its children are named "title", "message", "progress",
/// "time", "cancel").
class JobRow : public QWidget {
  Q_OBJECT
 public:
  JobRow(Job* job, QWidget* parent = nullptr);
  Job* job() const { return job_; }
  void update();

 private:
  Job* job_;
  QLabel* title_;
  QLabel* message_;
  QProgressBar* bar_;
  QLabel* time_;
  QToolButton* cancel_;
};

}  // namespace adit::widgets
