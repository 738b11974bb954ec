#pragma once
// The properties panel's page for an engine step: its title and description, a chooser
// for each input it reads, its parameters as a form (ParameterPanel) and as YAML (for
// lists, and to paste a whole file), loading and saving parameter files, defaults, and the
// Run button. Works for any step in project::steps(); nothing here knows "simulate".

#include <QWidget>
#include <memory>

#include "engine/project/steps.hpp"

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
  /// Files offered for each input slot, by artifact kind.
  void setCandidates(const QStringList& paths);
  QStringList inputs() const;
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
  QList<QComboBox*> inputCombos_;
  QTabWidget* tabs_;
  widgets::ParameterPanel* panel_;
  QPlainTextEdit* yaml_;
  QLabel* yamlError_;
  QPushButton* run_;
  QStringList candidates_;
};

}  // namespace adit::studio
