#include "app/studio/welcome_page.hpp"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QGridLayout>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QVBoxLayout>

#include "engine/core/error.hpp"
#include "engine/sim/scenario.hpp"
#include "widgets/icons.hpp"

namespace adit::studio {

QList<SampleScenario> findSampleScenarios() {
  QStringList dirs;
  if (qEnvironmentVariableIsSet("ADIT_SAMPLE_LOGS")) dirs << qEnvironmentVariable("ADIT_SAMPLE_LOGS");
  dirs << QCoreApplication::applicationDirPath() + "/../share/adit/sample_logs";
#ifdef ADIT_SOURCE_DIR
  dirs << QString(ADIT_SOURCE_DIR) + "/sample_logs";
#endif
  QList<SampleScenario> out;
  for (const QString& d : dirs) {
    const QDir dir(d);
    if (!dir.exists()) continue;
    for (const QFileInfo& f : dir.entryInfoList({"*.yaml", "*.yml"}, QDir::Files, QDir::Name)) {
      try {
        const sim::Scenario s = sim::loadScenario(f.absoluteFilePath().toStdString());
        out.push_back({f.absoluteFilePath(), QString::fromStdString(s.name), QString::fromStdString(s.description)});
      } catch (const core::Error&) {
        // not a scenario: not offered
      }
    }
    if (!out.empty()) break;
  }
  return out;
}

WelcomePage::WelcomePage(QWidget* parent) : QWidget(parent), recent_(new QListWidget), samples_(new QListWidget) {
  auto* title = new QLabel(tr("Adit Studio"));
  title->setObjectName("welcomeTitle");
  auto* subtitle =
      new QLabel(tr("Commissioning and mapping for autonomous vehicles in underground mines: load logs, run the "
                    "engine steps, review grid maps and clouds."));
  subtitle->setObjectName("welcomeSubtitle");
  subtitle->setWordWrap(true);
  auto* logo = new QLabel;
  logo->setPixmap(widgets::icon("adit-studio").pixmap(96, 96));

  const auto button = [this](const char* iconName, const QString& text, void (WelcomePage::*signal)()) {
    auto* b = new QPushButton(widgets::icon(iconName), text);
    b->setMinimumHeight(34);
    connect(b, &QPushButton::clicked, this, signal);
    return b;
  };
  auto* actions = new QVBoxLayout;
  actions->addWidget(button("project-new", tr("New project..."), &WelcomePage::newProjectRequested));
  actions->addWidget(button("project-open", tr("Open project..."), &WelcomePage::openProjectRequested));
  actions->addWidget(button("open", tr("Open log, map or cloud..."), &WelcomePage::openFileRequested));
  actions->addStretch(1);

  recent_->setObjectName("recentProjects");
  samples_->setObjectName("sampleScenarios");
  samples_->setWordWrap(true);
  auto* simulate = new QPushButton(widgets::icon("simulate"), tr("Simulate into the project"));
  simulate->setObjectName("simulateSample");
  simulate->setToolTip(tr("Simulate the selected sample scenario as a run of the current project"));
  connect(recent_, &QListWidget::itemActivated, this,
          [this](QListWidgetItem* i) { emit recentProjectRequested(i->data(Qt::UserRole).toString()); });
  const auto sample = [this] {
    if (QListWidgetItem* i = samples_->currentItem()) emit sampleRequested(i->data(Qt::UserRole).toString());
  };
  connect(samples_, &QListWidget::itemActivated, this, sample);
  connect(simulate, &QPushButton::clicked, this, sample);

  auto* grid = new QGridLayout;
  grid->addWidget(new QLabel(tr("<b>Start</b>")), 0, 0);
  grid->addWidget(new QLabel(tr("<b>Recent projects</b>")), 0, 1);
  grid->addWidget(new QLabel(tr("<b>Sample logs</b> (simulated scenarios)")), 0, 2);
  grid->addLayout(actions, 1, 0);
  grid->addWidget(recent_, 1, 1);
  auto* sampleBox = new QVBoxLayout;
  sampleBox->addWidget(samples_, 1);
  sampleBox->addWidget(simulate, 0, Qt::AlignRight);
  grid->addLayout(sampleBox, 1, 2);
  grid->setColumnStretch(1, 1);
  grid->setColumnStretch(2, 2);

  auto* head = new QHBoxLayout;
  head->addWidget(logo);
  auto* text = new QVBoxLayout;
  text->addWidget(title);
  text->addWidget(subtitle);
  head->addLayout(text, 1);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(32, 24, 32, 24);
  layout->addLayout(head);
  layout->addSpacing(16);
  layout->addLayout(grid, 1);
}

void WelcomePage::setRecentProjects(const QStringList& paths, const QStringList& names) {
  recent_->clear();
  for (int k = 0; k < paths.size(); ++k) {
    const QString& p = paths[k];
    // The project's own name, the folder beneath it; a project that is gone is said so.
    const QString name =
        k < names.size() && !names[k].isEmpty() ? names[k] : QFileInfo(p).fileName() + tr(" (cannot be opened)");
    auto* i = new QListWidgetItem(widgets::icon("project-open"), name + "\n" + p, recent_);
    i->setData(Qt::UserRole, p);
    i->setToolTip(p);
  }
}

void WelcomePage::setSamples(const QList<SampleScenario>& samples) {
  samples_->clear();
  for (const SampleScenario& s : samples) {
    auto* i = new QListWidgetItem(widgets::icon("simulate"), s.name + " — " + s.description, samples_);
    i->setData(Qt::UserRole, s.path);
    i->setToolTip(s.path);
  }
  if (samples_->count() > 0) samples_->setCurrentRow(0);
}

}  // namespace adit::studio
