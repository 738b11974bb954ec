#pragma once
// LogPanel: the session's messages (jobs started and finished, files opened, the engine's
// error messages, Qt warnings), time-stamped and coloured by level, newest last.

#include <QPlainTextEdit>

namespace adit::widgets {

class LogPanel : public QPlainTextEdit {
  Q_OBJECT
 public:
  enum class Level { Info, Warning, Error };

  explicit LogPanel(QWidget* parent = nullptr);

  /// Thread-safe: from another thread the message is queued to the GUI thread.
  void append(Level level, const QString& message);
  void info(const QString& m) { append(Level::Info, m); }
  void warning(const QString& m) { append(Level::Warning, m); }
  void error(const QString& m) { append(Level::Error, m); }
  /// Lines shown (without time stamps), for tests.
  QStringList messages() const { return messages_; }

  /// Routes qDebug / qWarning / qCritical of the whole process into `panel` (and still to
  /// stderr). Pass nullptr to restore the previous handler.
  static void captureQtMessages(LogPanel* panel);

 private:
  void contextMenuEvent(QContextMenuEvent* e) override;
  QStringList messages_;
};

}  // namespace adit::widgets
