#include "app/studio/bundle_page.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QShowEvent>
#include <QSplitter>
#include <QTreeWidget>
#include <QVBoxLayout>
#include <filesystem>

#include "app/studio/map_version_box.hpp"
#include "app/studio/page_host.hpp"
#include "engine/bundle/bundle.hpp"
#include "engine/bundle/masks.hpp"
#include "engine/core/error.hpp"
#include "engine/core/temp_folder.hpp"
#include "engine/io/grid_map_file.hpp"
#include "engine/project/map_workflow.hpp"
#include "engine/project/provenance.hpp"
#include "engine/project/step_registry.hpp"
#include "widgets/grid_map_view.hpp"
#include "widgets/layer_list.hpp"

namespace adit::studio {
namespace {

QString q(const std::string& s) { return QString::fromStdString(s); }

QString sizeText(std::uintmax_t bytes) {
  return bytes >= 1 << 20 ? QString("%1 MiB").arg(bytes / 1048576.0, 0, 'f', 1)
                          : QString("%1 kB").arg(bytes / 1000.0, 0, 'f', 1);
}

}  // namespace

BundlePage::BundlePage(PageHost* host, QWidget* parent)
    : QWidget(parent),
      host_(host),
      versions_(new MapVersionBox),
      contents_(new QTreeWidget),
      checks_(new QTreeWidget),
      key_(new QComboBox),
      trusted_(new QComboBox),
      newKey_(new QLineEdit),
      reason_(new QLineEdit),
      out_(new QLineEdit),
      amcl_(new QLineEdit),
      file_(new QLineEdit),
      log_(new QLineEdit),
      pose_(new QLineEdit),
      force_(new QCheckBox(tr("Export without a signed review"))),
      export_(new QPushButton(tr("Export bundle"))),
      verify_(new QPushButton(tr("Verify"))),
      replay_(new QPushButton(tr("Replay"))),
      exportNote_(new QLabel),
      verifyNote_(new QLabel),
      map_(new widgets::GridMapView) {
  setObjectName("bundlePage");
  contents_->setObjectName("bundleContents");
  checks_->setObjectName("bundleChecks");
  export_->setObjectName("exportBundle");
  verify_->setObjectName("verifyBundle");
  force_->setObjectName("forceExport");
  reason_->setObjectName("forceReason");
  out_->setObjectName("bundleFile");
  contents_->setHeaderLabels({tr("Goes in"), tr("What")});
  contents_->setRootIsDecorated(false);
  contents_->setWordWrap(true);
  contents_->setUniformRowHeights(false);
  contents_->header()->setStretchLastSection(true);
  newKey_->setMinimumWidth(60);
  checks_->setHeaderLabels({tr("Check"), tr("Result"), tr("Detail")});
  checks_->setRootIsDecorated(false);
  for (QLabel* l : {exportNote_, verifyNote_}) {
    l->setWordWrap(true);
    l->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
    l->setTextInteractionFlags(Qt::TextSelectableByMouse);
  }
  reason_->setPlaceholderText(tr("why (recorded in the bundle and the project)"));
  newKey_->setPlaceholderText(tr("new key name"));
  amcl_->setPlaceholderText(tr("AMCL parameters file (default: the paper's Table 3)"));
  file_->setPlaceholderText(tr("bundle file (.aditbundle)"));
  log_->setPlaceholderText(tr("log (.bag) of a drive on this map"));
  pose_->setPlaceholderText(tr("start pose x,y,yaw_deg"));
  pose_->setToolTip(tr("The start pose x,y,yaw_deg in the map, or a simulator folder whose truth gives it"));
  map_->layerList()->hide();
  map_->setObjectName("bundleMap");

  // Export
  auto* exportBox = new QGroupBox(tr("Export a map version"));
  auto* ex = new QVBoxLayout(exportBox);
  ex->addWidget(versions_);
  ex->addWidget(contents_, 1);
  auto* form = new QFormLayout;
  auto* keyRow = new QHBoxLayout;
  keyRow->addWidget(key_, 1);
  keyRow->addWidget(newKey_);
  auto* makeKey = new QPushButton(tr("New key"));
  makeKey->setObjectName("newKey");
  keyRow->addWidget(makeKey);
  form->addRow(tr("Signing key"), keyRow);
  form->addRow(tr("AMCL"), amcl_);
  auto* outRow = new QHBoxLayout;
  outRow->addWidget(out_, 1);
  auto* browseOut = new QPushButton(tr("…"));
  outRow->addWidget(browseOut);
  form->addRow(tr("Bundle file"), outRow);
  ex->addLayout(form);
  ex->addWidget(force_);
  ex->addWidget(reason_);
  ex->addWidget(export_);
  ex->addWidget(exportNote_);

  // Verify
  auto* verifyBox = new QGroupBox(tr("Verify a bundle as a vehicle does"));
  auto* ve = new QVBoxLayout(verifyBox);
  auto* fileRow = new QHBoxLayout;
  fileRow->addWidget(file_, 1);
  auto* browseIn = new QPushButton(tr("…"));
  fileRow->addWidget(browseIn);
  ve->addLayout(fileRow);
  auto* trustRow = new QHBoxLayout;
  trustRow->addWidget(new QLabel(tr("trusted key")));
  trustRow->addWidget(trusted_, 1);
  trustRow->addWidget(verify_);
  ve->addLayout(trustRow);
  ve->addWidget(checks_, 1);
  ve->addWidget(verifyNote_);
  ve->addWidget(map_, 2);
  auto* replayRow = new QHBoxLayout;
  replayRow->addWidget(log_, 2);
  replayRow->addWidget(pose_, 1);
  replayRow->addWidget(replay_);
  ve->addLayout(replayRow);

  auto* split = new QSplitter;
  split->addWidget(exportBox);
  split->addWidget(verifyBox);
  split->setStretchFactor(0, 3);
  split->setStretchFactor(1, 2);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->addWidget(split);

  connect(versions_, &MapVersionBox::versionChosen, this, &BundlePage::showVersion);
  connect(makeKey, &QPushButton::clicked, this, [this] { createKey(newKey_->text()); });
  connect(force_, &QCheckBox::toggled, reason_, &QLineEdit::setEnabled);
  connect(export_, &QPushButton::clicked, this, &BundlePage::exportBundle);
  connect(verify_, &QPushButton::clicked, this, [this] { verify(file_->text(), trusted_->currentText()); });
  connect(replay_, &QPushButton::clicked, this, [this] { replayAgainstBundle(log_->text(), pose_->text()); });
  connect(browseOut, &QPushButton::clicked, this, [this] {
    const QString f = QFileDialog::getSaveFileName(this, tr("Bundle file"), out_->text(), tr("Bundles (*.aditbundle)"));
    if (!f.isEmpty()) out_->setText(f);
  });
  connect(browseIn, &QPushButton::clicked, this, [this] {
    const QString f =
        QFileDialog::getOpenFileName(this, tr("Bundle file"), file_->text(), tr("Bundles (*.aditbundle)"));
    if (!f.isEmpty()) file_->setText(f);
  });
  reason_->setEnabled(false);
  replay_->setEnabled(false);
  refresh();
}

BundlePage::~BundlePage() = default;

void BundlePage::listKeys() {
  const QString keep = key_->currentText(), keepTrusted = trusted_->currentText();
  key_->clear();
  trusted_->clear();
  for (const bundle::PublicKey& k : bundle::listKeys(bundle::keysFolder())) {
    key_->addItem(q(k.name));
    trusted_->addItem(q(k.name));
  }
  if (key_->findText(keep) >= 0) key_->setCurrentText(keep);
  if (trusted_->findText(keepTrusted) >= 0) trusted_->setCurrentText(keepTrusted);
  if (key_->count() == 0) key_->setPlaceholderText(tr("no key yet: make one"));
}

void BundlePage::refresh() {
  versions_->setProject(host_->currentProject());
  listKeys();
  if (isVisible()) listContents();  // it reads the map; shown again when the tab is
}

void BundlePage::showEvent(QShowEvent* e) {
  QWidget::showEvent(e);
  listKeys();
  listContents();
}

bool BundlePage::showVersion(const QString& mapId, const QString& version) {
  if (versions_->mapId() != mapId || versions_->version() != version) {
    QSignalBlocker block(versions_);
    if (!versions_->choose(mapId, version)) return false;
  }
  const project::Project* p = host_->currentProject();
  if (p) out_->setText(q(p->folder()) + "/bundles/" + mapId + "-" + version + ".aditbundle");
  listContents();
  return true;
}

void BundlePage::listContents() {
  contents_->clear();
  const project::Project* p = host_->currentProject();
  const std::string mapId = versions_->mapId().toStdString(), version = versions_->version().toStdString();
  const project::MapRecord* m = p ? p->map(mapId) : nullptr;
  const project::MapVersion* v = m ? m->version(version) : nullptr;
  export_->setEnabled(v);
  if (!v) return;
  const auto row = [this](const QString& what, const QString& text) {
    auto* item = new QTreeWidgetItem(contents_, {what, text});
    item->setToolTip(1, text);
    return item;
  };
  const std::string path = p->absolutePath(v->path);
  std::uintmax_t bytes = 0;
  std::error_code ec;
  for (const std::string& f : project::artifactFiles(path)) bytes += std::filesystem::file_size(f, ec);
  core::GridMap map;
  try {
    map = io::readGridMap(path).map;
    row(tr("map.yaml, map.pgm"), tr("%1@%2 (%3): %4 x %5 cells at %6 m, %7")
                                     .arg(q(mapId), q(version), q(v->operation))
                                     .arg(map.width)
                                     .arg(map.height)
                                     .arg(map.resolution)
                                     .arg(sizeText(bytes)));
  } catch (const core::Error& e) {
    row(tr("map"), q(e.what()))->setForeground(1, Qt::red);
  }
  const review::Review* r = p->reviewOf(mapId, version);
  const bool signedOk = r && r->signoff && r->signoff->map_sha256 == v->sha256;
  auto* rev = row(tr("review"), signedOk ? tr("signed by %1 (%2) on %3: %4")
                                               .arg(q(r->signoff->name), q(r->signoff->role), q(r->signoff->time),
                                                    q(r->signoff->statement))
                                : r ? tr("%1 findings, NOT signed (%2): the export is refused unless forced")
                                          .arg(r->findings.size())
                                          .arg(q(r->state()))
                                    : tr("none: the export is refused unless forced"));
  if (!signedOk) rev->setForeground(1, QColor(200, 60, 0));
  const project::ZoneSetRecord* z = p->zoneSets(mapId);
  if (z && !z->versions.empty()) {
    try {
      const bundle::ZoneSet set = bundle::readZoneSet(z->versions.back().json, p->file());
      int keepout = 0, speed = 0;
      for (const bundle::Zone& zone : set.zones) (zone.type == "keepout" ? keepout : speed)++;
      QStringList files;
      if (map.width > 0) {
        const bundle::Masks masks = bundle::rasterise(set, map);
        if (masks.has_keepout) files << "keepout_mask.yaml/.pgm";
        if (masks.has_speed) files << "speed_mask.yaml/.png";
        if (!files.isEmpty()) files << "filter_info.yaml";
      }
      row(tr("zones"), tr("zone set %1: %2 keepout, %3 speed zones → %4")
                           .arg(q(z->versions.back().id))
                           .arg(keepout)
                           .arg(speed)
                           .arg(files.isEmpty() ? tr("no masks") : files.join(", ")));
      row(tr("targets.yaml"), tr("%1 target poses").arg(set.targets.size()));
    } catch (const core::Error& e) {
      row(tr("zones"), q(e.what()))->setForeground(1, Qt::red);
    }
  } else {
    row(tr("zones"), tr("none drawn (no masks, no targets)"));
  }
  row(tr("amcl.yaml"),
      amcl_->text().isEmpty() ? tr("Adit's defaults (the room-and-pillar paper's Table 3)") : amcl_->text());
  try {
    const project::ProvenanceNode prov = project::provenanceOf(*p, mapId + "@" + version);
    row(tr("provenance"),
        tr("%1 source log(s); the runs behind the map with their parameters").arg(project::logHashesOf(prov).size()));
  } catch (const core::Error& e) {
    row(tr("provenance"), q(e.what()));
  }
  row(tr("manifest.json, .sig"), tr("every file's size and SHA-256, signed (Ed25519)"));
  contents_->resizeColumnToContents(0);
}

QStringList BundlePage::contents() const {
  QStringList out;
  for (int i = 0; i < contents_->topLevelItemCount(); ++i)
    out << contents_->topLevelItem(i)->text(0) + ": " + contents_->topLevelItem(i)->text(1);
  return out;
}

void BundlePage::setKey(const QString& name) { key_->setCurrentText(name); }
void BundlePage::setForce(bool force, const QString& reason) {
  force_->setChecked(force);
  reason_->setText(reason);
}
void BundlePage::setOutput(const QString& file) { out_->setText(file); }
QString BundlePage::output() const { return out_->text(); }

bool BundlePage::createKey(const QString& name) {
  try {
    const bundle::KeyPair k = bundle::createKey(bundle::keysFolder(), name.toStdString());
    host_->say(tr("key %1 (id %2) made in %3").arg(name, q(k.pub.id()), q(bundle::keysFolder())));
  } catch (const core::Error& e) {
    host_->fail(tr("New key"), q(e.what()));
    return false;
  }
  listKeys();
  key_->setCurrentText(name);
  trusted_->setCurrentText(name);
  newKey_->clear();
  return true;
}

QString BundlePage::exportBundle() {
  project::Project* p = host_->currentProject();
  const std::string mapId = versions_->mapId().toStdString(), version = versions_->version().toStdString();
  if (!p || mapId.empty()) {
    host_->fail(tr("Export bundle"), tr("open a project and choose a map version"));
    return QString();
  }
  if (force_->isChecked() && reason_->text().trimmed().isEmpty()) {
    host_->fail(tr("Export bundle"), tr("a forced export needs the reason typed in (it is recorded)"));
    return QString();
  }
  if (key_->currentText().isEmpty()) {
    host_->fail(tr("Export bundle"), tr("no signing key: make one first"));
    return QString();
  }
  project::ExportOptions o;
  o.force = force_->isChecked();
  o.force_reason = reason_->text().trimmed().toStdString();
  o.amcl_params = amcl_->text().toStdString();
  bundle::BundleSummary s;
  try {
    const bundle::KeyPair key = bundle::loadKey(key_->currentText().toStdString());
    QDir().mkpath(QFileInfo(out_->text()).absolutePath());
    s = project::exportVersion(*p, mapId, version, key, out_->text().toStdString(), o);
  } catch (const core::Error& e) {
    host_->fail(tr("Export bundle"), q(e.what()));
    exportNote_->setText(tr("<b>Refused:</b> %1").arg(q(e.what()).toHtmlEscaped()));
    return QString();
  }
  QString files;
  for (const bundle::BundleFile& f : s.files)
    files += QString("<br>&nbsp;&nbsp;%1 — %2 B").arg(q(f.name).toHtmlEscaped()).arg(f.size);
  exportNote_->setText(tr("<b>Exported</b> %1 (%2, signed with key %3):%4")
                           .arg(out_->text().toHtmlEscaped(), sizeText(s.bytes), q(s.key_id), files));
  host_->say(tr("bundle %1 exported from %2@%3").arg(out_->text(), q(mapId), q(version)));
  host_->projectChanged();
  file_->setText(out_->text());
  trusted_->setCurrentText(key_->currentText());
  return out_->text();
}

bool BundlePage::verify(const QString& file, const QString& publicKey) {
  checks_->clear();
  map_->clear();
  replay_->setEnabled(false);
  verified_file_.clear();
  file_->setText(file);
  bundle::PublicKey key;
  try {
    key = bundle::loadPublicKey(publicKey.toStdString());
  } catch (const core::Error& e) {
    verifyNote_->setText(q(e.what()));
    host_->fail(tr("Verify bundle"), q(e.what()));
    return false;
  }
  bundle::BundleSummary s;
  bool all = true;
  for (const bundle::BundleCheck& c : bundle::checkBundle(file.toStdString(), key, &s)) {
    auto* item = new QTreeWidgetItem(checks_, {q(c.name), q(c.status), q(c.detail)});
    item->setToolTip(2, q(c.detail));
    item->setForeground(1, c.status == "passed"   ? QColor(20, 140, 40)
                           : c.status == "failed" ? QColor(210, 30, 30)
                                                  : QColor(120, 120, 120));
    all = all && c.status == "passed";
  }
  for (int c = 0; c < 2; ++c) checks_->resizeColumnToContents(c);
  if (!all) {
    verifyNote_->setText(tr("<b>Not to be loaded:</b> a check failed."));
    return false;
  }
  verifyNote_->setText(q(bundle::bundleSummaryText(s)).toHtmlEscaped().replace("\n", "<br>"));
  // The map and its keepout mask, as the vehicle will load them.
  try {
    extracted_ = std::make_unique<core::TempFolder>("adit-bundle-view");
    bundle::extractBundle(file.toStdString(), key, extracted_->file("b"));
    map_->setMap(io::readGridMap(extracted_->file("b/map.yaml")).map, q(s.map_id + "@" + s.map_version));
    if (QFileInfo::exists(q(extracted_->file("b/keepout_mask.yaml"))))
      map_->setOverlay(io::readGridMap(extracted_->file("b/keepout_mask.yaml")).map, tr("keepout mask"),
                       QColor(220, 30, 30));
  } catch (const core::Error& e) {
    verifyNote_->setText(q(e.what()));
    return false;
  }
  verified_file_ = file, verified_key_ = publicKey;
  replay_->setEnabled(true);
  return true;
}

QStringList BundlePage::checks() const {
  QStringList out;
  for (int i = 0; i < checks_->topLevelItemCount(); ++i)
    out << checks_->topLevelItem(i)->text(0) + ": " + checks_->topLevelItem(i)->text(1);
  return out;
}

widgets::Job* BundlePage::replayAgainstBundle(const QString& log, const QString& initialPose) {
  if (verified_file_.isEmpty()) {
    host_->fail(tr("Replay"), tr("verify a bundle first"));
    return nullptr;
  }
  const project::Step& step = project::stepNamed("localize");
  project::StepInputs in;
  in.set("log", log.toStdString());
  in.set("bundle", verified_file_.toStdString());
  in.set("bundle-key", verified_key_.toStdString());
  // A start pose typed as x,y,yaw_deg, or a simulator folder whose truth gives it.
  if (QFileInfo(initialPose).isDir())
    in.set("initial-pose-from", initialPose.toStdString());
  else if (!initialPose.isEmpty())
    in.set("initial-pose", initialPose.toStdString());
  return host_->runStepJob(
      step, std::shared_ptr<project::StepParams>(step.makeParams()), in,
      [this](const project::RunRecord& r) {
        if (r.status == project::RunStatus::Succeeded) host_->showRun(QString::fromStdString(r.id));
      },
      QString());
}

}  // namespace adit::studio
