#include "app/studio/user_guide.hpp"

#include <QDialog>
#include <QTextBrowser>
#include <QUrl>
#include <QVBoxLayout>

// The guide's resources live in this static library: they must be registered by hand.
static void initGuideResources() { Q_INIT_RESOURCE(guide); }

namespace adit::studio {

QDialog* showUserGuide(QWidget* parent) {
  initGuideResources();
  auto* dialog = new QDialog(parent);
  dialog->setObjectName("userGuide");
  dialog->setWindowTitle(QObject::tr("Adit Studio: user guide"));
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  auto* browser = new QTextBrowser;
  browser->setObjectName("userGuideBrowser");
  browser->setOpenExternalLinks(true);
  browser->setSource(QUrl("qrc:/guide/user-guide.md"), QTextDocument::MarkdownResource);
  auto* layout = new QVBoxLayout(dialog);
  layout->addWidget(browser);
  dialog->resize(900, 700);
  dialog->show();
  return dialog;
}

}  // namespace adit::studio
