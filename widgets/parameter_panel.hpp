#pragma once
// ParameterPanel: editors for a parameter struct, built from its visit() list (the
// ParamVisitor convention of engine/core/params.hpp): a spin box with unit suffix and
// range for numbers, a check box for flags, a combo box for strings with choices, a line
// edit for other strings and number lists, a read-only field for lists of points, and a
// collapsible group for each nested struct. Editors write straight into the struct, which
// must outlive the panel's use of it (until clear() or the next setParams()). Each editor's
// objectName is its key path ("output.survey_noise"); help, unit and range are its tool tip.

#include <QHash>
#include <QVariant>
#include <QWidget>
#include <functional>

#include "engine/core/params.hpp"

class QLineEdit;
class QVBoxLayout;
class QScrollArea;

namespace adit::widgets {

class ParameterPanel : public QWidget {
  Q_OBJECT
 public:
  using Visit = std::function<void(core::ParamVisitor&)>;

  explicit ParameterPanel(QWidget* parent = nullptr);
  ~ParameterPanel() override;

  /// Builds the editors; `visit` visits the live struct (now and on refresh()).
  void setParams(Visit visit);
  template <class P>
  void edit(P& params) {
    setParams([&params](core::ParamVisitor& v) { params.visit(v); });
  }
  void clear();
  /// Shows the struct's current values again (after it changed outside the panel).
  void refresh();

  QStringList keys() const;
  QWidget* editor(const QString& key) const;
  QVariant value(const QString& key) const;
  /// Sets a field (struct and editor) without emitting edited(); false if unknown or rejected.
  bool setValue(const QString& key, const QVariant& v);
  /// Shows only fields whose key or help contains `text` (case-insensitive).
  void setFilter(const QString& text);

 signals:
  /// A user edit, with the value before and after (for undo).
  void edited(const QString& key, const QVariant& before, const QVariant& after);
  /// Any change of a value, by the user or setValue().
  void changed();

 private:
  struct Field;
  class Builder;
  class Refresher;
  void commit(Field& f, const QVariant& v, bool byUser);
  void showValue(Field& f);

  Visit visit_;
  QHash<QString, Field*> fields_;
  QList<Field*> order_;
  QLineEdit* filter_;
  QScrollArea* scroll_;
  QWidget* body_ = nullptr;
};

}  // namespace adit::widgets
