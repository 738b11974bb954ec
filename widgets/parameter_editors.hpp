#pragma once
// Editors the parameter panel builds: a spin box that shows numbers without trailing
// zeros and with a unit suffix, a line edit for lists of numbers ("0.6, 0, 2.8"), and a
// collapsible group box for nested parameter groups.

#include <QDoubleSpinBox>
#include <QGroupBox>
#include <QLineEdit>
#include <vector>

namespace adit::widgets {

/// QDoubleSpinBox that prints 0.05 as "0.05", not "0.050000".
class NumberSpinBox : public QDoubleSpinBox {
  Q_OBJECT
 public:
  using QDoubleSpinBox::QDoubleSpinBox;
  QString textFromValue(double value) const override;
};

/// Comma-separated numbers; invalid text is marked and not accepted.
class NumberListEdit : public QLineEdit {
  Q_OBJECT
 public:
  explicit NumberListEdit(QWidget* parent = nullptr);
  void setNumbers(const std::vector<double>& v);
  /// False (and the field marked) if the text is not a list of numbers.
  bool numbers(std::vector<double>& out) const;
  static QString format(const std::vector<double>& v);
};

/// A group box whose title check box folds its content away.
class CollapsibleGroup : public QGroupBox {
  Q_OBJECT
 public:
  CollapsibleGroup(const QString& title, QWidget* parent = nullptr);
  QWidget* content() const { return content_; }
  void setExpanded(bool on) { setChecked(on); }
  bool expanded() const { return isChecked(); }

 private:
  QWidget* content_;
};

}  // namespace adit::widgets
