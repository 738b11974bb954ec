#pragma once
// The undoable edits of adit-studio (Edit > Undo / Redo): a parameter changed in the
// properties panel, a log added to or removed from the project.

#include <QUndoCommand>
#include <QVariant>

namespace adit::studio {

class MainWindow;
class StepPage;

class ParamEditCommand : public QUndoCommand {
 public:
  /// The edit has happened already; the first redo() does nothing.
  ParamEditCommand(StepPage* page, QString key, QVariant before, QVariant after);
  void undo() override;
  void redo() override;

 private:
  StepPage* page_;
  QString key_;
  QVariant before_, after_;
  bool done_ = true;
};

class AddLogCommand : public QUndoCommand {
 public:
  AddLogCommand(MainWindow* window, QString path);
  void undo() override;
  void redo() override;

 private:
  MainWindow* window_;
  QString path_;
};

class RemoveLogCommand : public QUndoCommand {
 public:
  RemoveLogCommand(MainWindow* window, QString path);
  void undo() override;
  void redo() override;

 private:
  MainWindow* window_;
  QString path_;
};

}  // namespace adit::studio
