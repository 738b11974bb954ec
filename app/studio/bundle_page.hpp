#pragma once
// The Bundle tab: exporting a reviewed map version as a signed vehicle bundle, and checking a
// bundle file as a vehicle does. Export shows what goes in (the map's files and size, the
// review and its sign-off, the zone set and the masks it makes, the target poses, the AMCL
// parameters, the provenance), the signing key (one can be made here), and refuses a version
// without a signed review unless forced with a reason typed in (recorded in the manifest and
// the project). Verify lists each check with passed / failed, shows the bundle's map with its
// keepout mask, and replays a localization against the bundle through the localize step's
// bundle input (the engine's bundle loader: verified first).

#include <QWidget>
#include <memory>

class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QTreeWidget;

namespace adit::widgets {
class GridMapView;
class Job;
}  // namespace adit::widgets
namespace adit::core {
class TempFolder;
}

namespace adit::studio {

class MapVersionBox;
class PageHost;

class BundlePage : public QWidget {
  Q_OBJECT
 public:
  explicit BundlePage(PageHost* host, QWidget* parent = nullptr);
  ~BundlePage() override;

  void refresh();
  bool showVersion(const QString& mapId, const QString& version);
  /// What goes in, one line per item ("review: signed by ...").
  QStringList contents() const;

  void setKey(const QString& name);
  /// A new key pair in the keys folder, chosen. False (reported) when it cannot be made.
  bool createKey(const QString& name);
  void setForce(bool force, const QString& reason);
  void setOutput(const QString& file);
  QString output() const;
  /// Exports the chosen version; the bundle file, or "" when refused (reported).
  QString exportBundle();

  /// Checks a bundle file against a public key (a name in the keys folder or a .pub file):
  /// true when every check passed. The checks are listed either way.
  bool verify(const QString& file, const QString& publicKey);
  /// "name: passed|failed|not checked" per check of the last verify.
  QStringList checks() const;
  widgets::GridMapView* bundleMap() const { return map_; }
  /// Runs localize on `log` against the last verified bundle (as a project run) from `initialPose`
  /// (x,y,yaw_deg, or a simulator folder: its truth's start); nullptr when it cannot start.
  widgets::Job* replayAgainstBundle(const QString& log, const QString& initialPose);

 protected:
  void showEvent(QShowEvent* e) override;

 private:
  void listContents();
  void listKeys();

  PageHost* host_;
  MapVersionBox* versions_;
  QTreeWidget *contents_, *checks_;
  QComboBox *key_, *trusted_;
  QLineEdit *newKey_, *reason_, *out_, *amcl_, *file_, *log_, *pose_;
  QCheckBox* force_;
  QPushButton *export_, *verify_, *replay_;
  QLabel *exportNote_, *verifyNote_;
  widgets::GridMapView* map_;
  QString verified_file_, verified_key_;
  std::unique_ptr<core::TempFolder> extracted_;
};

}  // namespace adit::studio
