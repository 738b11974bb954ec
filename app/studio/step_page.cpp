#include "app/studio/step_page.hpp"

#include <QComboBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QTabWidget>
#include <QVBoxLayout>
#include <algorithm>

#include "engine/core/atomic_file.hpp"
#include "engine/core/error.hpp"
#include "engine/project/artifacts.hpp"
#include "widgets/icons.hpp"
#include "widgets/parameter_panel.hpp"

namespace adit::studio {

StepPage::StepPage(QWidget* parent)
    : QWidget(parent),
      title_(new QLabel),
      description_(new QLabel),
      inputsBox_(new QWidget),
      tabs_(new QTabWidget),
      panel_(new widgets::ParameterPanel),
      yaml_(new QPlainTextEdit),
      yamlError_(new QLabel),
      run_(new QPushButton(widgets::icon("run"), tr("Run"))) {
  title_->setObjectName("stepTitle");
  title_->setWordWrap(true);
  description_->setWordWrap(true);
  run_->setObjectName("runButton");
  run_->setToolTip(tr("Run this step with these parameters into the project (Ctrl+R)"));
  yaml_->setObjectName("yamlEditor");
  yaml_->setLineWrapMode(QPlainTextEdit::NoWrap);
  QFont mono("monospace");
  mono.setStyleHint(QFont::Monospace);
  yaml_->setFont(mono);
  yamlError_->setWordWrap(true);
  yamlError_->setStyleSheet("color: #c62828;");
  yamlError_->setTextInteractionFlags(Qt::TextSelectableByMouse);

  auto* yamlPage = new QWidget;
  auto* yamlLayout = new QVBoxLayout(yamlPage);
  yamlLayout->setContentsMargins(0, 0, 0, 0);
  yamlLayout->addWidget(yaml_, 1);
  yamlLayout->addWidget(yamlError_);
  auto* apply = new QPushButton(tr("Apply YAML"));
  apply->setObjectName("applyYaml");
  yamlLayout->addWidget(apply, 0, Qt::AlignRight);
  tabs_->addTab(panel_, tr("Form"));
  tabs_->addTab(yamlPage, tr("YAML"));

  auto* buttons = new QHBoxLayout;
  auto* load = new QPushButton(widgets::icon("open"), tr("Load..."));
  load->setToolTip(tr("Load parameters from a YAML file (for Simulate: a scenario)"));
  load->setObjectName("loadParams");
  auto* save = new QPushButton(widgets::icon("save"), tr("Save..."));
  save->setToolTip(tr("Save these parameters as a YAML file"));
  save->setObjectName("saveParams");
  auto* defaults = new QPushButton(tr("Defaults"));
  defaults->setObjectName("defaults");
  buttons->addWidget(load);
  buttons->addWidget(save);
  buttons->addWidget(defaults);
  buttons->addStretch(1);
  buttons->addWidget(run_);

  auto* layout = new QVBoxLayout(this);
  layout->addWidget(title_);
  layout->addWidget(description_);
  layout->addWidget(inputsBox_);
  layout->addWidget(tabs_, 1);
  layout->addLayout(buttons);

  connect(run_, &QPushButton::clicked, this, &StepPage::runRequested);
  connect(load, &QPushButton::clicked, this, &StepPage::browseLoad);
  connect(save, &QPushButton::clicked, this, &StepPage::browseSave);
  connect(defaults, &QPushButton::clicked, this, &StepPage::resetToDefaults);
  connect(apply, &QPushButton::clicked, this, &StepPage::applyYaml);
  connect(tabs_, &QTabWidget::currentChanged, this, [this](int i) {
    if (i == 1) showYaml();
  });
  connect(panel_, &widgets::ParameterPanel::edited, this, &StepPage::edited);
}

StepPage::~StepPage() { delete panel_; }  // its editors point into params_

void StepPage::setStep(const project::Step* step) {
  step_ = step;
  params_ = step ? step->makeParams() : nullptr;
  source_.clear();
  rebuild();
  emit replaced();
}

void StepPage::rebuild() {
  panel_->clear();
  yamlError_->clear();
  title_->clear();
  description_->clear();
  delete inputsBox_->layout();
  qDeleteAll(inputsBox_->findChildren<QWidget*>(QString(), Qt::FindDirectChildrenOnly));
  inputCombos_.clear();
  if (!step_) return;
  title_->setText(QString::fromStdString(step_->title) +
                  (source_.isEmpty() ? QString() : QString(" — %1").arg(QFileInfo(source_).fileName())));
  description_->setText(QString::fromStdString(step_->description));
  auto* form = new QFormLayout(inputsBox_);
  form->setContentsMargins(0, 0, 0, 0);
  for (const project::StepInput& in : step_->inputs) {
    auto* combo = new QComboBox;
    combo->setEditable(true);
    // A long path must not widen the form (and the window): the box elides, its tool tip and
    // list show the whole path.
    combo->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    combo->setMinimumContentsLength(12);
    combo->setToolTip(QString::fromStdString(in.help));
    combo->setObjectName(QString("input:%1").arg(QString::fromStdString(in.name)));
    if (in.isFile()) {
      QStringList files;
      for (const QString& c : candidates_)
        if (std::find(in.kinds.begin(), in.kinds.end(), project::artifactKindOf(c.toStdString())) != in.kinds.end())
          files << c;
      // The step's preferred file names first, in its order; the rest newest first.
      const auto rank = [&](const QString& f) {
        const std::string name = QFileInfo(f).fileName().toStdString();
        const auto it = std::find(in.prefer.begin(), in.prefer.end(), name);
        return static_cast<int>(it - in.prefer.begin());
      };
      // Among files of one name, the newest run's first (the project lists runs oldest first).
      std::reverse(files.begin(), files.end());
      std::stable_sort(files.begin(), files.end(),
                       [&](const QString& a, const QString& b) { return rank(a) < rank(b); });
      // An optional input starts empty, unless the step names what it would like.
      if (!in.required) combo->addItem(QString());
      combo->addItems(files);
      if (!in.required && !files.isEmpty() && rank(files.front()) < static_cast<int>(in.prefer.size()))
        combo->setCurrentIndex(1);
    } else {
      if (!in.required) combo->addItem(QString());
      combo->lineEdit()->setPlaceholderText(QString::fromStdString(in.format));
    }
    QString label = QString::fromStdString(in.name);
    if (!in.required) label += tr(" (optional)");
    form->addRow(label, combo);
    inputCombos_ << combo;
  }
  inputsBox_->setVisible(!step_->inputs.empty());
  // A file the user picks stays; the others follow the chosen log.
  for (QComboBox* combo : inputCombos_)
    connect(combo, qOverload<int>(&QComboBox::activated), combo, [combo] { combo->setProperty("userChosen", true); });
  for (int i = 0; i < inputCombos_.size(); ++i)
    if (step_->inputs[static_cast<std::size_t>(i)].name == "log")
      connect(inputCombos_[i], &QComboBox::currentTextChanged, this, &StepPage::preferFilesOfLog);
  preferFilesOfLog();
  project::StepParams* p = params_.get();
  panel_->setParams([p](core::ParamVisitor& v) { p->visit(v); });
  if (tabs_->currentIndex() == 1) showYaml();
}

void StepPage::preferFilesOfLog() {
  if (!step_) return;
  QString log;
  for (int i = 0; i < inputCombos_.size(); ++i)
    if (step_->inputs[static_cast<std::size_t>(i)].name == "log") log = inputCombos_[i]->currentText();
  if (log.isEmpty()) return;
  for (int i = 0; i < inputCombos_.size(); ++i) {
    const project::StepInput& in = step_->inputs[static_cast<std::size_t>(i)];
    QComboBox* combo = inputCombos_[i];
    if (!in.isFile() || in.name == "log" || combo->property("userChosen").toBool()) continue;
    // Items are in the order rebuild() gave (preferred names first, newest first): the first
    // of the best name made from this log wins; none from this log keeps the current choice.
    const auto rank = [&](const QString& f) {
      const auto it = std::find(in.prefer.begin(), in.prefer.end(), QFileInfo(f).fileName().toStdString());
      return static_cast<int>(it - in.prefer.begin());
    };
    int best = -1;
    for (int k = 0; k < combo->count(); ++k) {
      const QString f = combo->itemText(k);
      if (f.isEmpty() || logOf_.value(f) != log) continue;
      if (best < 0 || rank(f) < rank(combo->itemText(best))) best = k;
    }
    if (best < 0) continue;
    const int wanted = rank(combo->itemText(best)), preferred = static_cast<int>(in.prefer.size());
    const bool take = combo->currentText().isEmpty()
                          ? wanted < preferred  // an empty optional input: only a wanted file
                          : wanted <= rank(combo->currentText());
    if (take) combo->setCurrentIndex(best);
  }
}

void StepPage::setCandidates(const QStringList& paths, const QHash<QString, QString>& logOf) {
  candidates_ = paths;
  logOf_ = logOf;
  const QStringList current = inputs();
  rebuild();
  for (int i = 0; i < inputCombos_.size() && i < current.size(); ++i)
    if (!current[i].isEmpty()) inputCombos_[i]->setCurrentText(current[i]);
}

QStringList StepPage::inputs() const {
  QStringList out;
  for (QComboBox* c : inputCombos_) out << c->currentText();
  return out;
}

project::StepInputs StepPage::stepInputs() const {
  project::StepInputs out;
  if (!step_) return out;
  for (int i = 0; i < inputCombos_.size() && i < static_cast<int>(step_->inputs.size()); ++i) {
    const project::StepInput& in = step_->inputs[static_cast<std::size_t>(i)];
    const QString text = inputCombos_[i]->currentText().trimmed();
    if (text.isEmpty()) continue;
    out.set(in.name, in.isFile() ? QFileInfo(text).absoluteFilePath().toStdString() : text.toStdString());
  }
  return out;
}

bool StepPage::setInput(const QString& name, const QString& value) {
  if (!step_) return false;
  for (int i = 0; i < inputCombos_.size() && i < static_cast<int>(step_->inputs.size()); ++i)
    if (QString::fromStdString(step_->inputs[static_cast<std::size_t>(i)].name) == name) {
      inputCombos_[i]->setProperty("userChosen", true);  // a choice made, kept when the log changes
      inputCombos_[i]->setCurrentText(value);
      return true;
    }
  return false;
}

bool StepPage::loadParamsYaml(const QString& yaml, const QString& source, QString* error) {
  if (!params_) return false;
  try {
    params_->loadYaml(yaml.toStdString(), source.toStdString());
  } catch (const core::Error& e) {
    if (error) *error = QString::fromStdString(e.what());
    return false;
  }
  source_ = source;
  rebuild();
  emit replaced();
  return true;
}

bool StepPage::loadParamsFile(const QString& path, QString* error) {
  try {
    return loadParamsYaml(QString::fromStdString(core::readFile(path.toStdString())), path, error);
  } catch (const core::Error& e) {
    if (error) *error = QString::fromStdString(e.what());
    return false;
  }
}

void StepPage::resetToDefaults() {
  if (!step_) return;
  params_ = step_->makeParams();
  source_.clear();
  rebuild();
  emit replaced();
  emit message(tr("%1: default parameters").arg(QString::fromStdString(step_->title)), false);
}

void StepPage::showYaml() {
  if (params_) yaml_->setPlainText(QString::fromStdString(params_->toYaml()));
  yamlError_->clear();
}

void StepPage::applyYaml() {
  QString error;
  if (loadParamsYaml(yaml_->toPlainText(), tr("YAML view"), &error)) {
    yamlError_->clear();
    emit message(tr("parameters taken from the YAML view"), false);
  } else {
    yamlError_->setText(error);
    emit message(error, true);
  }
}

void StepPage::browseLoad() {
  const QString path = QFileDialog::getOpenFileName(this, tr("Load parameters"), QFileInfo(source_).absolutePath(),
                                                    tr("YAML (*.yaml *.yml);;All files (*)"));
  if (path.isEmpty()) return;
  QString error;
  if (loadParamsFile(path, &error))
    emit message(tr("parameters loaded from %1").arg(path), false);
  else
    emit message(error, true);
}

void StepPage::browseSave() {
  if (!params_) return;
  const QString path =
      QFileDialog::getSaveFileName(this, tr("Save parameters"), source_, tr("YAML (*.yaml *.yml);;All files (*)"));
  if (path.isEmpty()) return;
  try {
    core::writeFileAtomic(path.toStdString(), params_->toYaml());
    emit message(tr("parameters saved to %1").arg(path), false);
  } catch (const core::Error& e) {
    emit message(QString::fromStdString(e.what()), true);
  }
}

}  // namespace adit::studio
