#include "app/studio/undo_commands.hpp"

#include <QFileInfo>

#include "app/studio/main_window.hpp"
#include "app/studio/step_page.hpp"
#include "engine/core/error.hpp"
#include "widgets/parameter_panel.hpp"

namespace adit::studio {

ParamEditCommand::ParamEditCommand(StepPage* page, QString key, QVariant before, QVariant after)
    : page_(page), key_(std::move(key)), before_(std::move(before)), after_(std::move(after)) {
  setText(QObject::tr("change %1").arg(key_));
}

void ParamEditCommand::undo() { page_->panel()->setValue(key_, before_); }

void ParamEditCommand::redo() {
  if (done_) {
    done_ = false;
    return;
  }
  page_->panel()->setValue(key_, after_);
}

AddLogCommand::AddLogCommand(MainWindow* window, QString path) : window_(window), path_(std::move(path)) {
  setText(QObject::tr("add log %1").arg(QFileInfo(path_).fileName()));
}

void AddLogCommand::redo() {
  if (!window_->project()) return;
  try {
    window_->project()->addLog(path_.toStdString());
  } catch (const core::Error&) {
    setObsolete(true);  // the file went away: nothing to add or undo
  }
  window_->refreshProject();
}

void AddLogCommand::undo() {
  if (window_->project()) window_->project()->removeLog(path_.toStdString());
  window_->refreshProject();
}

RemoveLogCommand::RemoveLogCommand(MainWindow* window, QString path) : window_(window), path_(std::move(path)) {
  setText(QObject::tr("remove log %1").arg(QFileInfo(path_).fileName()));
}

void RemoveLogCommand::redo() {
  if (window_->project()) window_->project()->removeLog(path_.toStdString());
  window_->refreshProject();
}

void RemoveLogCommand::undo() {
  if (!window_->project()) return;
  try {
    window_->project()->addLog(path_.toStdString());
  } catch (const core::Error&) {
    // the file is gone since: the reference cannot come back
  }
  window_->refreshProject();
}

}  // namespace adit::studio
