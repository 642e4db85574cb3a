#include "app/gui/start_dialog.hpp"

#include <QButtonGroup>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QEvent>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QRadioButton>
#include <QSpinBox>
#include <QStackedWidget>
#include <QVBoxLayout>
#include <algorithm>

namespace sitewalk::gui {

StartDialog::StartDialog(const AppSettings& settings, QStringList scenes, bool camera_available,
                         QWidget* parent)
    : QDialog(parent) {
    intro_ = new QLabel(this);
    kinds_ = new QButtonGroup(this);
    sim_ = new QRadioButton(this);
    go2_ = new QRadioButton(this);
    past_ = new QRadioButton(this);
    video_ = new QRadioButton(this);
    camera_ = new QRadioButton(this);
    camera_available_ = camera_available;
    int id = 0;
    for (auto* b : {sim_, go2_, past_, video_, camera_}) kinds_->addButton(b, id++);
    sim_->setChecked(true);

    pages_ = new QStackedWidget(this);
    // Simulator
    auto* sim_page = new QWidget;
    scene_ = new QComboBox(sim_page);
    if (scenes.isEmpty()) scenes << "A" << "B" << "C";
    for (const QString& id : scenes) scene_->addItem(id, id);  // titled in retranslate()
    scene_->setCurrentIndex(std::max(0, scene_->findData(settings.scene)));
    scene_label_ = new QLabel(sim_page);
    scene_label_->setBuddy(scene_);
    auto* sim_form = new QFormLayout(sim_page);
    sim_form->addRow(scene_label_, scene_);
    pages_->addWidget(sim_page);
    // Go2
    auto* go2_page = new QWidget;
    iface_ = new QLineEdit(settings.go2_interface, go2_page);
    domain_ = new QSpinBox(go2_page);
    domain_->setRange(0, 232);
    domain_->setValue(settings.go2_domain);
    topic_ = new QLineEdit(settings.go2_lidar_topic, go2_page);
    iface_label_ = new QLabel(go2_page);
    domain_label_ = new QLabel(go2_page);
    topic_label_ = new QLabel(go2_page);
    iface_label_->setBuddy(iface_);
    domain_label_->setBuddy(domain_);
    topic_label_->setBuddy(topic_);
    auto* go2_form = new QFormLayout(go2_page);
    go2_form->addRow(iface_label_, iface_);
    go2_form->addRow(domain_label_, domain_);
    go2_form->addRow(topic_label_, topic_);
    pages_->addWidget(go2_page);
    // Path (past inspection, video)
    auto* path_page = new QWidget;
    path_ = new QLineEdit(path_page);
    browse_ = new QPushButton(path_page);
    path_label_ = new QLabel(path_page);
    path_label_->setBuddy(path_);
    auto* row = new QHBoxLayout;
    row->addWidget(path_, 1);
    row->addWidget(browse_);
    auto* path_form = new QFormLayout(path_page);
    path_form->addRow(path_label_, row);
    pages_->addWidget(path_page);
    // Camera
    auto* cam_page = new QWidget;
    camera_label_ = new QLabel(cam_page);
    camera_label_->setWordWrap(true);
    (new QVBoxLayout(cam_page))->addWidget(camera_label_);
    pages_->addWidget(cam_page);

    buttons_ = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    connect(buttons_, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons_, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(kinds_, &QButtonGroup::idToggled, this, [this](int, bool on) {
        if (on) updatePage();
    });
    connect(browse_, &QPushButton::clicked, this, &StartDialog::browse);

    auto* layout = new QVBoxLayout(this);
    layout->addWidget(intro_);
    for (auto* b : {sim_, go2_, past_, video_, camera_}) layout->addWidget(b);
    layout->addWidget(pages_);
    layout->addWidget(buttons_);
    retranslate();
    updatePage();
}

QString StartDialog::sceneTitle(const QString& id) {
    // What each shipped scene holds, in the inspector's words; another scene file shows its id.
    if (id == "A") return tr("Scene A: ladder beside a forklift, bricks, no PPE, cords in water");
    if (id == "B") return tr("Scene B: ladder on a machine, no hard hat, bricks, raised load, cords in water");
    if (id == "C") return tr("Scene C: work atop a machine, person on a lift table, raised load, cords in water");
    if (id == "corridor") return tr("Corridor (University of Freiburg building 079): out and back, closing a loop");
    return id;
}

void StartDialog::retranslate() {
    setWindowTitle(tr("Start an inspection"));
    intro_->setText(tr("Where do you want to inspect?"));
    sim_->setText(tr("&Simulated site (no robot needed)"));
    go2_->setText(tr("Unitree &Go2 on the network"));
    past_->setText(tr("Open a &past inspection"));
    video_->setText(tr("Import a &video"));
    camera_->setText(camera_available_ ? tr("&Camera on this computer (walk-through on foot)")
                                       : tr("&Camera on this computer (none found)"));
    scene_label_->setText(tr("Sc&ene:"));
    for (int i = 0; i < scene_->count(); ++i) scene_->setItemText(i, sceneTitle(scene_->itemData(i).toString()));
    iface_label_->setText(tr("Network &interface:"));
    domain_label_->setText(tr("DDS &domain id:"));
    topic_label_->setText(tr("&LiDAR topic:"));
    browse_->setText(tr("&Browse…"));
    camera_label_->setText(camera_available_
                               ? tr("Frames from the default camera are stored at the analysis frame rate as you "
                                    "walk, and analysed like the robot's.")
                               : tr("No camera found: plug one in or choose another source"));
    path_label_->setText(past_->isChecked() ? tr("Inspection &folder:") : tr("Video &file:"));
}

void StartDialog::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) retranslate();
    QDialog::changeEvent(event);
}

void StartDialog::updatePage() {
    const int k = kinds_->checkedId();
    pages_->setCurrentIndex(k <= 1 ? k : k <= 3 ? 2 : 3);
    retranslate();
    // Without a camera the choice stays visible (so the user learns why) but can't be started.
    if (auto* ok = buttons_->button(QDialogButtonBox::Ok)) ok->setEnabled(!(camera_->isChecked() && !camera_available_));
}

void StartDialog::browse() {
    QString p;
    if (past_->isChecked())
        p = QFileDialog::getExistingDirectory(this, tr("Open an inspection folder"), path_->text());
    else
        p = QFileDialog::getOpenFileName(this, tr("Import a video"), path_->text(),
                                         tr("Videos (*.mp4 *.mov *.avi *.mkv);;All files (*)"));
    if (!p.isEmpty()) path_->setText(p);
}

StartChoice StartDialog::choice() const {
    StartChoice c;
    c.kind = static_cast<StartChoice::Kind>(kinds_->checkedId());
    c.scene = scene_->currentData().toString();
    c.go2_interface = iface_->text();
    c.go2_domain = domain_->value();
    c.go2_lidar_topic = topic_->text();
    c.path = path_->text();
    return c;
}

void StartDialog::setChoice(const StartChoice& c) {
    kinds_->button(static_cast<int>(c.kind))->setChecked(true);
    if (const int i = scene_->findData(c.scene); i >= 0) scene_->setCurrentIndex(i);
    iface_->setText(c.go2_interface);
    domain_->setValue(c.go2_domain);
    topic_->setText(c.go2_lidar_topic);
    path_->setText(c.path);
}

}  // namespace sitewalk::gui
