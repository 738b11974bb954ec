#include "widgets/log_panel.hpp"

#include <QContextMenuEvent>
#include <QDateTime>
#include <QMenu>
#include <QPointer>
#include <QThread>
#include <cstdio>

namespace adit::widgets {
namespace {

QPointer<LogPanel> g_panel;
QtMessageHandler g_previous = nullptr;
bool g_installed = false;

void handler(QtMsgType type, const QMessageLogContext& ctx, const QString& msg) {
  if (g_previous)
    g_previous(type, ctx, msg);
  else
    std::fprintf(stderr, "%s\n", qPrintable(qFormatLogMessage(type, ctx, msg)));
  if (!g_panel) return;
  const LogPanel::Level level = type == QtDebugMsg || type == QtInfoMsg ? LogPanel::Level::Info
                                : type == QtWarningMsg                  ? LogPanel::Level::Warning
                                                                        : LogPanel::Level::Error;
  g_panel->append(level, msg);
}

}  // namespace

LogPanel::LogPanel(QWidget* parent) : QPlainTextEdit(parent) {
  setReadOnly(true);
  setMaximumBlockCount(5000);
  setObjectName("logPanel");
  setLineWrapMode(QPlainTextEdit::WidgetWidth);
}

void LogPanel::append(Level level, const QString& message) {
  if (QThread::currentThread() != thread()) {
    QMetaObject::invokeMethod(
        this, [this, level, message] { append(level, message); }, Qt::QueuedConnection);
    return;
  }
  messages_ << message;
  if (messages_.size() > 5000) messages_.removeFirst();
  const char* colour = level == Level::Error ? "#c62828" : level == Level::Warning ? "#b26a00" : "";
  const QString time = QDateTime::currentDateTime().toString("HH:mm:ss");
  QString html = QString("<span style='color:gray'>%1</span> ").arg(time);
  const QString text = message.toHtmlEscaped().replace('\n', "<br>");
  html += *colour ? QString("<span style='color:%1'>%2</span>").arg(colour, text) : text;
  appendHtml(html);
}

void LogPanel::captureQtMessages(LogPanel* panel) {
  g_panel = panel;
  if (panel && !g_installed) {
    g_previous = qInstallMessageHandler(handler);
    g_installed = true;
  } else if (!panel && g_installed) {
    qInstallMessageHandler(g_previous);
    g_installed = false;
  }
}

void LogPanel::contextMenuEvent(QContextMenuEvent* e) {
  QMenu* menu = createStandardContextMenu();
  menu->addSeparator();
  menu->addAction(tr("Clear"), this, [this] {
    clear();
    messages_.clear();
  });
  menu->exec(e->globalPos());
  delete menu;
}

}  // namespace adit::widgets
