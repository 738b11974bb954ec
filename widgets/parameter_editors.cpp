#include "widgets/parameter_editors.hpp"

#include <QVBoxLayout>
#include <cmath>

namespace adit::widgets {

QString NumberSpinBox::textFromValue(double value) const {
  QString s = locale().toString(value, 'f', decimals());
  const QChar point = locale().decimalPoint();
  if (s.contains(point)) {
    while (s.endsWith('0')) s.chop(1);
    if (s.endsWith(point)) s.chop(1);
  }
  s.remove(locale().groupSeparator());
  return s;
}

NumberListEdit::NumberListEdit(QWidget* parent) : QLineEdit(parent) {
  setPlaceholderText(tr("numbers separated by commas"));
}

QString NumberListEdit::format(const std::vector<double>& v) {
  QStringList parts;
  for (double x : v) parts << QString::number(x, 'g', 12);
  return parts.join(", ");
}

void NumberListEdit::setNumbers(const std::vector<double>& v) {
  setText(format(v));
  setStyleSheet({});
}

bool NumberListEdit::numbers(std::vector<double>& out) const {
  out.clear();
  const QString t = text().trimmed();
  if (t.isEmpty()) return true;
  for (const QString& part : t.split(',')) {
    bool ok = false;
    const double v = part.trimmed().toDouble(&ok);
    if (!ok || !std::isfinite(v)) return false;
    out.push_back(v);
  }
  return true;
}

CollapsibleGroup::CollapsibleGroup(const QString& title, QWidget* parent)
    : QGroupBox(title, parent), content_(new QWidget(this)) {
  setCheckable(true);
  setChecked(true);
  setObjectName("collapsibleGroup");
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(6, 4, 2, 4);
  layout->addWidget(content_);
  connect(this, &QGroupBox::toggled, this, [this](bool on) {
    content_->setVisible(on);
    setFlat(!on);  // a folded group is just its title line
  });
}

}  // namespace adit::widgets
