#include "gui/PhotoPanel.h"
#include "gui/Icons.h"

#include <QGroupBox>
#include <QHBoxLayout>
#include <QIcon>
#include <QLabel>
#include <QPushButton>
#include <QRadioButton>
#include <QSpinBox>
#include <QVBoxLayout>

namespace hairdig {

PhotoPanel::PhotoPanel(double brushRadius, std::size_t defaultStyles, QWidget* parent) : QWidget(parent) {
  setObjectName("photoPanel");
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(6, 6, 6, 6);
  layout->setSpacing(8);
  layout->addWidget(createPhotoBox());
  layout->addWidget(createAlignBox());
  layout->addWidget(createCutBox(brushRadius));
  finishButton_ = new QPushButton(appIcon("finish"), "Finish strands (Ctrl+Return)");
  finishButton_->setObjectName("finishStrands");
  finishButton_->setToolTip("Run the whole single-view pipeline on this photo, its strokes, camera and mask: combination at "
                            "10 000 strands, cut, deformation to the photo's orientation map (Eq. 5.6) and strand shapes (5.4)");
  connect(finishButton_, &QPushButton::clicked, this, &PhotoPanel::finishRequested);
  layout->addWidget(finishButton_);
  layout->addWidget(createDatabaseBox(defaultStyles));
  layout->addStretch(1);
}

QWidget* PhotoPanel::createPhotoBox() {
  auto* photoBox = new QGroupBox("Photo");
  auto* pl = new QVBoxLayout(photoBox);
  photoInfo_ = new QLabel;
  photoInfo_->setWordWrap(true);
  photoInfo_->setObjectName("photoInfo");
  auto* newPhoto = new QPushButton(appIcon("new-example"), "New synthetic photo…");
  newPhoto->setToolTip("Render a synthetic portrait of a preset hairstyle on the default head");
  connect(newPhoto, &QPushButton::clicked, this, &PhotoPanel::newPhotoRequested);
  pl->addWidget(photoInfo_);
  pl->addWidget(newPhoto);
  return photoBox;
}

QWidget* PhotoPanel::createAlignBox() {
  auto* alignBox = new QGroupBox("Head alignment");
  auto* al = new QVBoxLayout(alignBox);
  alignInfo_ = new QLabel;
  alignInfo_->setWordWrap(true);
  alignInfo_->setObjectName("alignInfo");
  alignButton_ = new QPushButton(appIcon("head-align"), "Align automatically");
  alignButton_->setObjectName("alignAutomatically");
  alignButton_->setToolTip("Detect a frontal face and its eyes (OpenCV) and place the standard head; other views: Align tool (A)");
  connect(alignButton_, &QPushButton::clicked, this, &PhotoPanel::alignRequested);
  auto* handles = new QPushButton("Align by hand (A)");
  handles->setToolTip("Handles on the photo: drag inside the ring to move, the orange knob to rotate, a square to scale");
  connect(handles, &QPushButton::clicked, this, &PhotoPanel::alignByHandRequested);
  al->addWidget(alignInfo_);
  auto* ar = new QHBoxLayout;
  ar->addWidget(alignButton_);
  ar->addWidget(handles);
  al->addLayout(ar);
  return alignBox;
}

QWidget* PhotoPanel::createCutBox(double brushRadius) {
  auto* cutBox = new QGroupBox("Hair mask and cut");
  auto* cl = new QVBoxLayout(cutBox);
  cutInfo_ = new QLabel;
  cutInfo_->setWordWrap(true);
  cutInfo_->setObjectName("cutInfo");
  auto* brushRow = new QHBoxLayout;
  brushRow->addWidget(new QLabel("Brush"));
  brushSize_ = new QSpinBox;
  brushSize_->setRange(2, 200);
  brushSize_->setValue(int(brushRadius));
  brushSize_->setSuffix(" px");
  brushSize_->setToolTip("Brush and eraser radius in photo pixels");
  connect(brushSize_, qOverload<int>(&QSpinBox::valueChanged), this, &PhotoPanel::brushRadiusChanged);
  addMode_ = new QRadioButton("Add");
  subtractMode_ = new QRadioButton("Subtract");
  addMode_->setChecked(true);
  addMode_->setToolTip("Brush and lasso add to the mask");
  subtractMode_->setToolTip("Brush and lasso remove from the mask (where the hair will be cut)");
  connect(subtractMode_, &QRadioButton::toggled, this, &PhotoPanel::subtractToggled);
  brushRow->addWidget(brushSize_);
  brushRow->addWidget(addMode_);
  brushRow->addWidget(subtractMode_);
  brushRow->addStretch(1);
  estimateButton_ = new QPushButton(appIcon("mask-brush"), "Estimate mask");
  estimateButton_->setObjectName("estimateMask");
  estimateButton_->setToolTip("GrabCut on the photo, started from the projection of the combined hairstyle");
  connect(estimateButton_, &QPushButton::clicked, this, &PhotoPanel::estimateMaskRequested);
  auto* clear = new QPushButton("Clear mask");
  connect(clear, &QPushButton::clicked, this, &PhotoPanel::clearMaskRequested);
  cutButton_ = new QPushButton(appIcon("cut"), "Apply cut");
  cutButton_->setObjectName("applyCut");
  cutButton_->setToolTip("Trim the combined hairstyle where it leaves the mask in this view (thesis 5.3.3)");
  connect(cutButton_, &QPushButton::clicked, this, &PhotoPanel::cutRequested);
  auto* cr = new QHBoxLayout;
  cr->addWidget(estimateButton_);
  cr->addWidget(clear);
  cr->addWidget(cutButton_);
  cl->addLayout(brushRow);
  cl->addLayout(cr);
  cl->addWidget(cutInfo_);
  return cutBox;
}

QWidget* PhotoPanel::createDatabaseBox(std::size_t defaultStyles) {
  auto* dbBox = new QGroupBox("Hairstyle database");
  auto* dl = new QVBoxLayout(dbBox);
  databaseInfo_ = new QLabel;
  databaseInfo_->setWordWrap(true);
  databaseInfo_->setObjectName("databaseInfo");
  auto* quick = new QPushButton("Quick (10 examples)");
  quick->setToolTip("A small database built in seconds from five presets and their mirrors: for trying the workflow");
  connect(quick, &QPushButton::clicked, this, &PhotoPanel::quickDatabaseRequested);
  auto* full = new QPushButton(QString("Default (%1 examples)").arg(2 * defaultStyles));
  full->setToolTip(QString("The built-in database (%1 styles + mirrors): loaded from ~/.cache/hairdig/hairstyles, built on "
                           "first use (minutes)").arg(defaultStyles));
  connect(full, &QPushButton::clicked, this, &PhotoPanel::defaultDatabaseRequested);
  auto* dr = new QHBoxLayout;
  dr->addWidget(quick);
  dr->addWidget(full);
  dl->addWidget(databaseInfo_);
  dl->addLayout(dr);
  return dbBox;
}

void PhotoPanel::setPhotoInfo(const QString& text, const QString& toolTip) {
  photoInfo_->setText(text);
  photoInfo_->setToolTip(toolTip);
}

void PhotoPanel::setAlignInfo(const QString& text) { alignInfo_->setText(text); }
void PhotoPanel::setDatabaseInfo(const QString& text) { databaseInfo_->setText(text); }
QString PhotoPanel::cutInfo() const { return cutInfo_->text(); }
void PhotoPanel::setCutInfo(const QString& text) { cutInfo_->setText(text); }

void PhotoPanel::setAvailable(bool align, bool estimate, bool cut, bool finish) {
  alignButton_->setEnabled(align);
  estimateButton_->setEnabled(estimate);
  cutButton_->setEnabled(cut);
  finishButton_->setEnabled(finish);
}

}  // namespace hairdig
