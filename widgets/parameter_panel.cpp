#include "widgets/parameter_panel.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QScrollArea>
#include <QSet>
#include <QSpinBox>
#include <QVBoxLayout>
#include <climits>
#include <cmath>

#include "widgets/parameter_editors.hpp"

namespace adit::widgets {

struct ParameterPanel::Field {
  enum Kind { Double, Int, Bool, String, Choice, Numbers, Rows };
  Kind kind = Double;
  QString key;
  void* ptr = nullptr;
  core::FieldInfo info;
  QWidget* editor = nullptr;
  QLabel* label = nullptr;
  QList<CollapsibleGroup*> groups;  // enclosing groups, outermost first

  QVariant current() const {
    switch (kind) {
      case Double: return *static_cast<double*>(ptr);
      case Int: return *static_cast<int*>(ptr);
      case Bool: return *static_cast<bool*>(ptr);
      case String:
      case Choice: return QString::fromStdString(*static_cast<std::string*>(ptr));
      case Numbers: {
        QVariantList l;
        for (double v : *static_cast<std::vector<double>*>(ptr)) l << v;
        return l;
      }
      case Rows: {
        QVariantList rows;
        for (const auto& r : *static_cast<std::vector<std::vector<double>>*>(ptr)) {
          QVariantList l;
          for (double v : r) l << v;
          rows << QVariant(l);
        }
        return rows;
      }
    }
    return {};
  }
  // Writes v into the struct; false if v does not fit the field.
  bool write(const QVariant& v) const {
    switch (kind) {
      case Double: {
        bool ok = false;
        const double d = v.toDouble(&ok);
        if (!ok || !std::isfinite(d) || d < info.min || d > info.max) return false;
        *static_cast<double*>(ptr) = d;
        return true;
      }
      case Int: {
        bool ok = false;
        const int i = v.toInt(&ok);
        if (!ok || i < info.min || i > info.max) return false;
        *static_cast<int*>(ptr) = i;
        return true;
      }
      case Bool: *static_cast<bool*>(ptr) = v.toBool(); return true;
      case Choice:
        if (!QString(info.choices).split('|').contains(v.toString())) return false;
        [[fallthrough]];
      case String: *static_cast<std::string*>(ptr) = v.toString().toStdString(); return true;
      case Numbers: {
        std::vector<double> out;
        for (const QVariant& x : v.toList()) {
          bool ok = false;
          out.push_back(x.toDouble(&ok));
          if (!ok) return false;
        }
        *static_cast<std::vector<double>*>(ptr) = out;
        return true;
      }
      case Rows: return false;  // shown read-only
    }
    return false;
  }
};

namespace {

QString labelOf(const char* key) { return QString(key).replace('_', ' '); }

QString toolTipOf(const core::FieldInfo& info) {
  QString tip = info.help;
  if (*info.unit) tip += QString(" [%1]").arg(info.unit);
  if (std::isfinite(info.min) && std::isfinite(info.max) && info.max < 1e299)
    tip += QString("\nrange %1 .. %2").arg(info.min, 0, 'g', 10).arg(info.max, 0, 'g', 10);
  if (info.choices) tip += QString("\none of: %1").arg(QString(info.choices).replace('|', ", "));
  return tip.trimmed();
}

double finiteOr(double v, double fallback) { return std::isfinite(v) && std::abs(v) < 1e12 ? v : fallback; }

QString rowsText(const std::vector<std::vector<double>>& rows) {
  QStringList parts;
  for (const auto& r : rows) parts << "[" + NumberListEdit::format(r) + "]";
  return "[" + parts.join(", ") + "]";
}

}  // namespace

// Creates one editor per field, in a form per group.
class ParameterPanel::Builder final : public core::ParamVisitor {
 public:
  Builder(ParameterPanel& panel, QVBoxLayout* top) : panel_(panel) {
    auto* w = new QWidget;
    forms_.push_back(new QFormLayout(w));
    setupForm(forms_.back());
    top->addWidget(w);
  }

  void field(const char* key, double& v, const core::FieldInfo& info) override {
    auto* box = new NumberSpinBox;
    box->setRange(finiteOr(info.min, -1e12), finiteOr(info.max, 1e12));
    int decimals = 8;
    if (v != 0 && std::abs(v) < 1e-6)
      decimals = std::min(15, 3 + static_cast<int>(std::ceil(-std::log10(std::abs(v)))));
    box->setDecimals(decimals);
    box->setStepType(QAbstractSpinBox::AdaptiveDecimalStepType);
    box->setKeyboardTracking(false);
    if (*info.unit) box->setSuffix(QString(" ") + info.unit);
    add(key, Field::Double, &v, info, box);
    QObject::connect(box, qOverload<double>(&QDoubleSpinBox::valueChanged), &panel_,
                     [p = &panel_, f = last_](double x) { p->commit(*f, x, true); });
  }
  void field(const char* key, int& v, const core::FieldInfo& info) override {
    auto* box = new QSpinBox;
    box->setRange(static_cast<int>(std::max<double>(info.min, INT_MIN)),
                  static_cast<int>(std::min<double>(info.max, INT_MAX)));
    box->setKeyboardTracking(false);
    if (*info.unit) box->setSuffix(QString(" ") + info.unit);
    add(key, Field::Int, &v, info, box);
    QObject::connect(box, qOverload<int>(&QSpinBox::valueChanged), &panel_,
                     [p = &panel_, f = last_](int x) { p->commit(*f, x, true); });
  }
  void field(const char* key, bool& v, const core::FieldInfo& info) override {
    auto* box = new QCheckBox;
    add(key, Field::Bool, &v, info, box);
    QObject::connect(box, &QCheckBox::toggled, &panel_, [p = &panel_, f = last_](bool x) { p->commit(*f, x, true); });
  }
  void field(const char* key, std::string& v, const core::FieldInfo& info) override {
    if (info.choices) {
      auto* box = new QComboBox;
      box->addItems(QString(info.choices).split('|'));
      add(key, Field::Choice, &v, info, box);
      QObject::connect(box, qOverload<int>(&QComboBox::activated), &panel_,
                       [p = &panel_, f = last_, box](int i) { p->commit(*f, box->itemText(i), true); });
      return;
    }
    auto* edit = new QLineEdit;
    add(key, Field::String, &v, info, edit);
    QObject::connect(edit, &QLineEdit::editingFinished, &panel_,
                     [p = &panel_, f = last_, edit] { p->commit(*f, edit->text(), true); });
  }
  void field(const char* key, std::vector<double>& v, const core::FieldInfo& info) override {
    auto* edit = new NumberListEdit;
    add(key, Field::Numbers, &v, info, edit);
    QObject::connect(edit, &QLineEdit::editingFinished, &panel_, [p = &panel_, f = last_, edit] {
      std::vector<double> numbers;
      if (!edit->numbers(numbers)) {
        edit->setStyleSheet("background: #ffd6d6;");
        edit->setToolTip(QObject::tr("not a list of numbers; the value stays %1")
                             .arg(NumberListEdit::format(*static_cast<std::vector<double>*>(f->ptr))));
        return;
      }
      edit->setStyleSheet({});
      edit->setToolTip(toolTipOf(f->info));
      QVariantList l;
      for (double x : numbers) l << x;
      p->commit(*f, l, true);
    });
  }
  void field(const char* key, std::vector<std::vector<double>>& v, const core::FieldInfo& info) override {
    auto* edit = new QLineEdit;
    edit->setReadOnly(true);
    add(key, Field::Rows, &v, info, edit);
    edit->setToolTip(toolTipOf(info) + QObject::tr("\n(edit lists in the YAML view)"));
  }
  void beginGroup(const char* key, const char* help) override {
    auto* group = new CollapsibleGroup(labelOf(key));
    group->setObjectName(path(key));
    group->setToolTip(help);
    group->setExpanded(groups_.size() < 1);
    auto* form = new QFormLayout(group->content());
    setupForm(form);
    form->setContentsMargins(0, 0, 0, 0);
    forms_.back()->addRow(group);
    forms_.push_back(form);
    groups_.push_back(group);
    prefix_.push_back(key);
  }
  void endGroup() override {
    forms_.pop_back();
    groups_.pop_back();
    prefix_.pop_back();
  }

 private:
  static void setupForm(QFormLayout* f) {
    f->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    f->setLabelAlignment(Qt::AlignLeft);
  }
  QString path(const char* key) const {
    QStringList parts = prefix_;
    parts << key;
    return parts.join('.');
  }
  void add(const char* key, Field::Kind kind, void* ptr, const core::FieldInfo& info, QWidget* editor) {
    auto* f = new Field;
    f->kind = kind;
    f->key = path(key);
    f->ptr = ptr;
    f->info = info;
    f->editor = editor;
    f->label = new QLabel(labelOf(key));
    f->groups = groups_;
    const QString tip = toolTipOf(info);
    editor->setObjectName(f->key);
    editor->setToolTip(tip);
    f->label->setToolTip(tip);
    forms_.back()->addRow(f->label, editor);
    panel_.fields_.insert(f->key, f);
    panel_.order_.push_back(f);
    panel_.showValue(*f);
    last_ = f;
  }

  ParameterPanel& panel_;
  QList<QFormLayout*> forms_;
  QList<CollapsibleGroup*> groups_;
  QStringList prefix_;
  Field* last_ = nullptr;
};

// Walks the struct again: re-binds each field to its member and shows its value.
class ParameterPanel::Refresher final : public core::ParamVisitor {
 public:
  explicit Refresher(ParameterPanel& p) : panel_(p) {}
  void field(const char* key, double& v, const core::FieldInfo&) override { rebind(key, &v); }
  void field(const char* key, int& v, const core::FieldInfo&) override { rebind(key, &v); }
  void field(const char* key, bool& v, const core::FieldInfo&) override { rebind(key, &v); }
  void field(const char* key, std::string& v, const core::FieldInfo&) override { rebind(key, &v); }
  void field(const char* key, std::vector<double>& v, const core::FieldInfo&) override { rebind(key, &v); }
  void field(const char* key, std::vector<std::vector<double>>& v, const core::FieldInfo&) override { rebind(key, &v); }
  void beginGroup(const char* key, const char*) override { prefix_ << key; }
  void endGroup() override { prefix_.removeLast(); }

 private:
  void rebind(const char* key, void* ptr) {
    QStringList parts = prefix_;
    parts << key;
    if (Field* f = panel_.fields_.value(parts.join('.'))) {
      f->ptr = ptr;
      panel_.showValue(*f);
    }
  }
  ParameterPanel& panel_;
  QStringList prefix_;
};

ParameterPanel::ParameterPanel(QWidget* parent) : QWidget(parent), filter_(new QLineEdit), scroll_(new QScrollArea) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  filter_->setPlaceholderText(tr("Filter parameters"));
  filter_->setClearButtonEnabled(true);
  filter_->setObjectName("parameterFilter");
  layout->addWidget(filter_);
  scroll_->setWidgetResizable(true);
  scroll_->setFrameShape(QFrame::NoFrame);
  layout->addWidget(scroll_, 1);
  connect(filter_, &QLineEdit::textChanged, this, &ParameterPanel::setFilter);
  clear();
}

ParameterPanel::~ParameterPanel() {
  delete scroll_->takeWidget();  // the editors go before the fields they point to
  qDeleteAll(order_);
}

void ParameterPanel::clear() {
  visit_ = nullptr;
  body_ = new QWidget;
  auto* layout = new QVBoxLayout(body_);
  layout->addStretch(1);
  scroll_->setWidget(body_);  // deletes the previous body and its editors first
  qDeleteAll(order_);
  order_.clear();
  fields_.clear();
}

void ParameterPanel::setParams(Visit visit) {
  clear();
  // A new form starts unfiltered: a filter typed for another step would hide this one's fields.
  filter_->clear();
  visit_ = std::move(visit);
  auto* layout = static_cast<QVBoxLayout*>(body_->layout());
  auto* top = new QVBoxLayout;
  layout->insertLayout(0, top);
  Builder b(*this, top);
  visit_(b);
}

void ParameterPanel::refresh() {
  if (!visit_) return;
  Refresher r(*this);
  visit_(r);
}

QStringList ParameterPanel::keys() const {
  QStringList k;
  for (const Field* f : order_) k << f->key;
  return k;
}

QWidget* ParameterPanel::editor(const QString& key) const {
  const Field* f = fields_.value(key);
  return f ? f->editor : nullptr;
}

QVariant ParameterPanel::value(const QString& key) const {
  const Field* f = fields_.value(key);
  return f ? f->current() : QVariant();
}

bool ParameterPanel::setValue(const QString& key, const QVariant& v) {
  Field* f = fields_.value(key);
  if (!f || !f->write(v)) return false;
  showValue(*f);
  emit changed();
  return true;
}

void ParameterPanel::commit(Field& f, const QVariant& v, bool byUser) {
  const QVariant before = f.current();
  if (before == v) return;
  if (!f.write(v)) {
    showValue(f);  // rejected: show what the struct holds
    return;
  }
  if (byUser) emit edited(f.key, before, f.current());
  emit changed();
}

void ParameterPanel::showValue(Field& f) {
  const QSignalBlocker block(f.editor);
  switch (f.kind) {
    case Field::Double: static_cast<QDoubleSpinBox*>(f.editor)->setValue(*static_cast<double*>(f.ptr)); break;
    case Field::Int: static_cast<QSpinBox*>(f.editor)->setValue(*static_cast<int*>(f.ptr)); break;
    case Field::Bool: static_cast<QCheckBox*>(f.editor)->setChecked(*static_cast<bool*>(f.ptr)); break;
    case Field::Choice: {
      auto* box = static_cast<QComboBox*>(f.editor);
      const QString v = QString::fromStdString(*static_cast<std::string*>(f.ptr));
      if (box->findText(v) < 0) box->addItem(v);  // a value the choices do not list: show it as it is
      box->setCurrentText(v);
      break;
    }
    case Field::String:
      static_cast<QLineEdit*>(f.editor)->setText(QString::fromStdString(*static_cast<std::string*>(f.ptr)));
      break;
    case Field::Numbers:
      static_cast<NumberListEdit*>(f.editor)->setNumbers(*static_cast<std::vector<double>*>(f.ptr));
      break;
    case Field::Rows:
      static_cast<QLineEdit*>(f.editor)->setText(rowsText(*static_cast<std::vector<std::vector<double>>*>(f.ptr)));
      break;
  }
}

void ParameterPanel::setFilter(const QString& text) {
  if (filter_->text() != text) filter_->setText(text);
  QSet<CollapsibleGroup*> visibleGroups;
  QSet<CollapsibleGroup*> allGroups;
  for (Field* f : order_) {
    const bool show = text.isEmpty() || f->key.contains(text, Qt::CaseInsensitive) ||
                      QString(f->info.help).contains(text, Qt::CaseInsensitive);
    f->label->setVisible(show);
    f->editor->setVisible(show);
    for (CollapsibleGroup* g : f->groups) {
      allGroups.insert(g);
      if (show) visibleGroups.insert(g);
    }
  }
  for (CollapsibleGroup* g : allGroups) {
    g->setVisible(text.isEmpty() || visibleGroups.contains(g));
    if (!text.isEmpty() && visibleGroups.contains(g)) g->setExpanded(true);
  }
}

}  // namespace adit::widgets
