#pragma once
// The properties panel's page for an engine step: its title and description, a chooser
// for each input it reads (files offered from the project by kind, values such as a
// start pose typed in with their format shown; optional inputs may stay empty), its
// parameters as a form (ParameterPanel) and as YAML (for
// lists, and to paste a whole file), loading and saving parameter files, defaults, and the
// Run button. Works for any step in project::steps(); nothing here knows "simulate".

#include <QHash>
#include <QWidget>
#include <memory>

#include "engine/project/step.hpp"

class QComboBox;
class QLabel;
class QPlainTextEdit;
class QPushButton;
class QTabWidget;

namespace adit::widgets {
class ParameterPanel;
}

namespace adit::studio {

class StepPage : public QWidget {
  Q_OBJECT
 public:
  explicit StepPage(QWidget* parent = nullptr);
  ~StepPage() override;

  /// Shows the step with its default parameters.
  void setStep(const project::Step* step);
  const project::Step* step() const { return step_; }
  project::StepParams* params() const { return params_.get(); }
  /// Loads a YAML parameter file (a scenario for simulate); false and *error on failure,
  /// the parameters then unchanged.
  bool loadParamsFile(const QString& path, QString* error);
  bool loadParamsYaml(const QString& yaml, const QString& source, QString* error);
  void resetToDefaults();
  /// Files offered for each file input, by artifact kind; `logOf`: the log each file's run
  /// read (a file of the chosen log's runs is offered first, e.g. the grid's trajectory).
  void setCandidates(const QStringList& paths, const QHash<QString, QString>& logOf = {});
  /// The text of each input, in the step's order ("" for an empty one).
  QStringList inputs() const;
  /// The inputs to run with: files as absolute paths, empty ones left out.
  project::StepInputs stepInputs() const;
  /// Sets an input's text (a path or a value), as the user choosing it would (it stays when the
  /// log changes); false for a name the step lacks.
  bool setInput(const QString& name, const QString& value);
  widgets::ParameterPanel* panel() const { return panel_; }
  QPushButton* runButton() const { return run_; }
  QString sourceName() const { return source_; }

 signals:
  void runRequested();
  void edited(const QString& key, const QVariant& before, const QVariant& after);
  /// The parameters were replaced as a whole (loaded, defaults, YAML applied).
  void replaced();
  void message(const QString& text, bool error);

 private:
  void rebuild();
  void showYaml();
  void applyYaml();
  void browseLoad();
  void browseSave();

  const project::Step* step_ = nullptr;
  std::unique_ptr<project::StepParams> params_;
  QString source_;
  QLabel* title_;
  QLabel* description_;
  QWidget* inputsBox_;
  QList<QComboBox*> inputCombos_;  // one per input, in the step's order (values: editable, no list)
  QTabWidget* tabs_;
  widgets::ParameterPanel* panel_;
  QPlainTextEdit* yaml_;
  QLabel* yamlError_;
  QPushButton* run_;
  QStringList candidates_;
  QHash<QString, QString> logOf_;
  /// Selects, in every file input the user has not chosen himself, the best file for the log
  /// chosen (preferred name first, then a file made from that log, then the newest).
  void preferFilesOfLog();
};

}  // namespace adit::studio
