#pragma once
// Help > User Guide: docs/user-guide.md (built into the program with its pictures) rendered
// in a window of its own.

class QDialog;
class QWidget;

namespace adit::studio {

/// A non-modal window with the guide (deleted when closed).
QDialog* showUserGuide(QWidget* parent);

}  // namespace adit::studio
