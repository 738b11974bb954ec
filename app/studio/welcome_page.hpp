#pragma once
// The welcome page: start a project, open one or a file, reopen a recent project, or
// simulate one of the sample scenarios (sample_logs/) into a project.

#include <QWidget>

class QListWidget;

namespace adit::studio {

struct SampleScenario {
  QString path;
  QString name;
  QString description;
};

/// The sample scenarios of the first folder that exists among $ADIT_SAMPLE_LOGS,
/// <program>/../share/adit/sample_logs and the source tree's sample_logs/.
QList<SampleScenario> findSampleScenarios();

class WelcomePage : public QWidget {
  Q_OBJECT
 public:
  explicit WelcomePage(QWidget* parent = nullptr);
  /// Recent project folders with their names ("" for one that cannot be opened).
  void setRecentProjects(const QStringList& paths, const QStringList& names);
  void setSamples(const QList<SampleScenario>& samples);
  QListWidget* samplesList() const { return samples_; }

 signals:
  void newProjectRequested();
  void openProjectRequested();
  void openFileRequested();
  void recentProjectRequested(const QString& path);
  void sampleRequested(const QString& scenarioPath);

 private:
  QListWidget* recent_;
  QListWidget* samples_;
};

}  // namespace adit::studio
