#include "widgets/job_panel.hpp"

#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QStyle>
#include <QToolButton>
#include <QVBoxLayout>
#include <cmath>

namespace adit::widgets {

JobRow::JobRow(Job* job, QWidget* parent)
    : QWidget(parent),
      job_(job),
      title_(new QLabel),
      message_(new QLabel),
      bar_(new QProgressBar),
      time_(new QLabel),
      cancel_(new QToolButton) {
  title_->setObjectName("title");
  message_->setObjectName("message");
  bar_->setObjectName("progress");
  time_->setObjectName("time");
  cancel_->setObjectName("cancel");
  title_->setText("<b>" + job->title().toHtmlEscaped() + "</b>");
  message_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  message_->setWordWrap(true);
  bar_->setRange(0, 1000);
  bar_->setTextVisible(true);
  bar_->setMinimumWidth(160);
  time_->setMinimumWidth(150);
  cancel_->setIcon(style()->standardIcon(QStyle::SP_DialogCancelButton));
  cancel_->setText(tr("Cancel"));
  cancel_->setToolTip(tr("Cancel this job; it stops at its next check and leaves no partial results"));
  cancel_->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  auto* grid = new QGridLayout(this);
  grid->setContentsMargins(4, 2, 4, 2);
  grid->addWidget(title_, 0, 0);
  grid->addWidget(bar_, 0, 1);
  grid->addWidget(time_, 0, 2);
  grid->addWidget(cancel_, 0, 3);
  grid->addWidget(message_, 1, 0, 1, 4);
  grid->setColumnStretch(1, 1);
  connect(cancel_, &QToolButton::clicked, job, &Job::cancel);
  connect(job, &Job::progressed, this, &JobRow::update);
  update();
}

void JobRow::update() {
  const core::Progress::Snapshot s = job_->snapshot();
  bar_->setValue(static_cast<int>(std::lround(s.fraction * 1000)));
  bar_->setFormat(QString("%1%").arg(s.fraction * 100, 0, 'f', 1));
  QString time = tr("elapsed %1").arg(Job::formatDuration(job_->elapsed()));
  QString message = QString::fromStdString(s.message);
  if (s.total > 0)
    message += " (" + QString("%1/%2 %3").arg(s.done).arg(s.total).arg(QString::fromStdString(s.unit)).trimmed() + ")";
  switch (job_->state()) {
    case Job::State::Queued: message = tr("queued"); break;
    case Job::State::Running:
      if (job_->eta() >= 0) time += tr(", ETA %1").arg(Job::formatDuration(job_->eta()));
      if (s.cancel_requested) message = tr("cancelling... ") + message;
      break;
    case Job::State::Succeeded: message = tr("done in %1").arg(Job::formatDuration(job_->elapsed())); break;
    case Job::State::Cancelled: message = tr("cancelled"); break;
    case Job::State::Failed: message = tr("failed: %1").arg(job_->error()); break;
  }
  message_->setText(message);
  message_->setStyleSheet(job_->state() == Job::State::Failed ? "color: #c62828;" : "");
  time_->setText(time);
  cancel_->setEnabled(job_->state() == Job::State::Running && !s.cancel_requested);
  cancel_->setVisible(!job_->isFinished());
}

JobPanel::JobPanel(QWidget* parent)
    : QWidget(parent), rows_(new QVBoxLayout), clear_(new QPushButton(tr("Clear finished"))) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  auto* bar = new QHBoxLayout;
  bar->addStretch(1);
  clear_->setObjectName("clearFinished");
  bar->addWidget(clear_);
  auto* body = new QWidget;
  auto* bodyLayout = new QVBoxLayout(body);
  bodyLayout->addLayout(rows_);
  bodyLayout->addStretch(1);
  auto* scroll = new QScrollArea;
  scroll->setWidgetResizable(true);
  scroll->setWidget(body);
  scroll->setFrameShape(QFrame::NoFrame);
  layout->addWidget(scroll, 1);
  layout->addLayout(bar);
  connect(clear_, &QPushButton::clicked, this, &JobPanel::clearFinished);
}

Job* JobPanel::run(const QString& title, Job::Work work) {
  auto* job = new Job(title, std::move(work), this);
  addJob(job);
  job->start();
  return job;
}

Job* JobPanel::runOutcome(const QString& title, Job::OutcomeWork work) {
  auto* job = new Job(title, std::move(work), this);
  addJob(job);
  job->start();
  return job;
}

void JobPanel::addJob(Job* job) {
  job->setParent(this);
  auto* row = new JobRow(job);
  rowList_.push_back(row);
  rows_->addWidget(row);
  connect(job, &Job::finished, this, [this, job] {
    emit jobFinished(job);
    emit runningCountChanged(runningCount());
  });
  emit runningCountChanged(runningCount());
}

QList<Job*> JobPanel::jobs() const {
  QList<Job*> out;
  for (JobRow* r : rowList_) out << r->job();
  return out;
}

int JobPanel::runningCount() const {
  int n = 0;
  for (JobRow* r : rowList_) n += r->job()->isFinished() ? 0 : 1;
  return n;
}

JobRow* JobPanel::rowOf(const Job* job) const {
  for (JobRow* r : rowList_)
    if (r->job() == job) return r;
  return nullptr;
}

void JobPanel::cancelAll() {
  for (JobRow* r : rowList_) r->job()->cancel();
}

void JobPanel::clearFinished() {
  for (auto it = rowList_.begin(); it != rowList_.end();) {
    if ((*it)->job()->isFinished()) {
      (*it)->job()->deleteLater();
      delete *it;
      it = rowList_.erase(it);
    } else {
      ++it;
    }
  }
}

}  // namespace adit::widgets
