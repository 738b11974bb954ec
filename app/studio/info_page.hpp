#pragma once
// The properties panel's page for a selected item: a log's topics (type, count, rate,
// frame, what Adit recognises), a run's record (step, status, times, error, parameters),
// or a file's size and kind, as a key / value tree.

#include <QWidget>

#include "engine/project/project.hpp"

class QLabel;
class QVector3D;
class QPushButton;
class QTreeWidget;

namespace adit::studio {

struct LogContents;

class InfoPage : public QWidget {
  Q_OBJECT
 public:
  explicit InfoPage(QWidget* parent = nullptr);
  void showLog(const LogContents& log);
  /// `warnings` of its results (results_page.hpp), `failures` of them failures of the result.
  void showRun(const project::RunRecord& run, const QString& outputFolder, int warnings = 0, int failures = 0);
  void showFile(const QString& path, const QString& kind);
  /// A point picked in the 3D view: its coordinates, layer and intensity (NaN: none).
  void showPoint(const QVector3D& p, const QString& layer, double intensity);
  /// Nothing selected.
  void clear() { begin(QString()); }
  QTreeWidget* tree() const { return tree_; }

 signals:
  void rerunRequested(const QString& runId);

 private:
  void begin(const QString& title);
  QLabel* title_;
  QTreeWidget* tree_;
  QPushButton* rerun_;
  QString run_id_;
};

}  // namespace adit::studio
