#include "gui/BraidPanel.h"
#include "gui/Icons.h"

#include "gui/BraidWorkflow.h"
#include "gui/ScaleLines.h"

#include <QCheckBox>
#include <QComboBox>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QIcon>
#include <QLabel>
#include <QLocale>
#include <QPixmap>
#include <QPushButton>
#include <QSpinBox>
#include <QStringList>
#include <QToolButton>
#include <QTreeWidget>
#include <QVBoxLayout>

#include <algorithm>

namespace hairdig {

namespace {

const BraidType kTypes[kBraidPanelTypes] = {BraidType::ThreeStrand, BraidType::FourStrand, BraidType::DutchFiveStrand,
                                            BraidType::Fishtail};
const char* kTypeLabels[kBraidPanelTypes] = {"3-strand", "4-strand", "Dutch 5-strand", "fishtail"};

QString swatch(const Eigen::Vector3f& c) {
  return QString("rgb(%1,%2,%3)").arg(int(c.x() * 255)).arg(int(c.y() * 255)).arg(int(c.z() * 255));
}

QString counted(std::size_t k, const char* one, const char* many) {
  return QString("%1 %2").arg(QLocale().toString(qulonglong(k)), QString::fromUtf8(k == 1 ? one : many));
}

}  // namespace

BraidType braidPanelType(int index) { return kTypes[std::clamp(index, 0, kBraidPanelTypes - 1)]; }
const char* braidPanelTypeLabel(int index) { return kTypeLabels[std::clamp(index, 0, kBraidPanelTypes - 1)]; }

QString braidResultHtml(const BraidFitOutput& out) {
  const QLocale loc;
  QStringList rows;
  auto row = [&rows](const QString& what, const QString& value) {
    rows << QString("<tr><td style='padding-right:10px; color:#a0a4ab'>%1</td><td>%2</td></tr>").arg(what, value);
  };
  row("Best type", QString("<b>%1</b>").arg(QString::fromStdString(out.bestType).toHtmlEscaped()));
  row("Patches", QString("%1 selected of %2").arg(out.selectedCount).arg(counted(out.candidateCount, "candidate", "candidates")));
  row("Braids", QString("%1, %2").arg(counted(out.braidCount, "braid", "braids"),
                                      counted(out.centerlineCount, "centerline", "centerlines")));
  const double share = out.scanPoints ? 100.0 * double(out.braidedPoints) / double(out.scanPoints) : 0.0;
  row("Points", QString("%1 of %2 braided (%3 %)")
                    .arg(loc.toString(qulonglong(out.braidedPoints)), loc.toString(qulonglong(out.scanPoints)))
                    .arg(share, 0, 'f', 0));
  if (out.strandsGrown)
    row("Strands", QString("%1 (%2 through the braid)").arg(loc.toString(qulonglong(out.strandCount)),
                                                              loc.toString(qulonglong(out.strandsInBraid))));
  row("Scale used", QString("x %1 · y %2 · z %3 mm")
                      .arg(out.measuredScale.x(), 0, 'f', 1).arg(out.measuredScale.y(), 0, 'f', 1).arg(out.measuredScale.z(), 0, 'f', 1));
  QStringList errors;
  for (const auto& t : out.typeErrors)
    errors << QString("%1 %2").arg(QString::fromStdString(t.type).toHtmlEscaped()).arg(t.error, 0, 'f', 1);
  if (!errors.isEmpty()) row(out.typeErrors.size() == 1 ? "Type error" : "Type errors", errors.join(", ") + " mm²");
  return "<table cellspacing='0' cellpadding='1'>" + rows.join("") + "</table>";
}

BraidPanel::BraidPanel(QWidget* parent) : QWidget(parent) {
  setObjectName("braidPanel");
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(6, 6, 6, 6);
  layout->setSpacing(6);

  auto* exampleRow = new QHBoxLayout;
  exampleType_ = new QComboBox;
  exampleType_->setObjectName("braidExampleType");
  exampleType_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  exampleType_->setMinimumContentsLength(8);
  for (const char* t : kTypeLabels) exampleType_->addItem(t);
  auto* exampleButton = new QPushButton(appIcon("new-example"), "New example");
  exampleButton->setObjectName("braidNewExample");
  exampleButton->setToolTip("Replace the document with a synthetic braid on the default head, scanned like a depth camera");
  connect(exampleButton, &QPushButton::clicked, this, [this] { emit newExampleRequested(exampleType_->currentIndex()); });
  exampleRow->addWidget(new QLabel("Example"));
  exampleRow->addWidget(exampleType_, 1);
  exampleRow->addWidget(exampleButton);
  layout->addLayout(exampleRow);

  auto* scanRow = new QHBoxLayout;
  scanCombo_ = new QComboBox;
  scanCombo_->setObjectName("braidScan");
  scanCombo_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);   // long layer names never widen the panel
  scanCombo_->setMinimumContentsLength(12);
  scanCombo_->setToolTip("The point cloud the scale lines are drawn on and the fitting reads (needs orientations)");
  scanRow->addWidget(new QLabel("Scan"));
  scanRow->addWidget(scanCombo_, 1);
  layout->addLayout(scanRow);

  QWidget* lines = createLines();
  QWidget* types = createTypes();
  QWidget* fit = createFitting();
  layout->addWidget(lines);
  layout->addWidget(types);
  layout->addWidget(fit);

  resultLabel_ = new QLabel("No fitting yet.");
  resultLabel_->setObjectName("braidResult");
  resultLabel_->setWordWrap(true);
  resultLabel_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  layout->addWidget(resultLabel_);

  createCandidateTree();
  layout->addWidget(candidateTree_, 1);
  // Every row keeps its natural height (the panel scrolls when the dock is shorter); only the
  // candidate table grows and shrinks.
  for (QWidget* w : {lines, types, fit, static_cast<QWidget*>(resultLabel_)}) w->setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Fixed);
}

QWidget* BraidPanel::createLines() {
  auto* lines = new QGroupBox("Scale lines (drag on the scan)");
  auto* grid = new QGridLayout(lines);
  grid->setContentsMargins(6, 6, 6, 6);
  grid->setHorizontalSpacing(6);
  const char* tips[3] = {"x: across the braid, from one side to the other (its full width)",
                         "y: along the braid over one full pattern period (a strand returns to the same side)",
                         "z: through the braid, front to back (its thickness); easiest in the side view (key 3)"};
  for (int k = 0; k < 3; ++k) {
    auto* b = new QToolButton;
    b->setObjectName(QString("braidDraw%1").arg(scaleAxisName(k)));
    b->setCheckable(true);
    b->setIcon(appIcon("scale-line"));
    b->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    b->setText(QString("%1  %2").arg(scaleAxisName(k), scaleAxisMeaning(k)));
    b->setToolTip(QString("Draw line %1").arg(tips[k]));
    b->setMinimumWidth(110);
    b->setStyleSheet(QString("QToolButton { border-left: 4px solid %1; padding: 3px 6px; text-align: left; }"
                             "QToolButton:checked { background: #3d4f66; }").arg(swatch(scaleAxisColor(k))));
    connect(b, &QToolButton::clicked, this, [this, k](bool on) { emit drawToggled(k, on); });
    auto* len = new QLabel("not drawn");
    len->setObjectName(QString("braidLength%1").arg(scaleAxisName(k)));
    len->setMinimumWidth(80);
    auto* clear = new QToolButton;
    clear->setText("Clear");
    clear->setToolTip(QString("Remove line %1 (undoable)").arg(scaleAxisName(k)));
    connect(clear, &QToolButton::clicked, this, [this, k] { emit clearLineRequested(k); });
    grid->addWidget(b, k, 0);
    grid->addWidget(len, k, 1);
    grid->addWidget(clear, k, 2);
    drawButtons_[std::size_t(k)] = b;
    lengthLabels_[std::size_t(k)] = len;
    clearButtons_[std::size_t(k)] = clear;
  }
  auto* hint = new QLabel("Drag on the braid to draw, or an endpoint to move it; Alt, middle and right drags (and "
                          "drags off the scan) move the camera.");
  hint->setObjectName("braidLinesHint");
  hint->setWordWrap(true);
  hint->setStyleSheet("color: #9aa3ad;");
  grid->addWidget(hint, 3, 0, 1, 3);
  return lines;
}

QWidget* BraidPanel::createTypes() {
  auto* types = new QGroupBox("Patch types to fit");
  auto* tl = new QGridLayout(types);
  tl->setContentsMargins(6, 6, 6, 6);
  for (int k = 0; k < kBraidPanelTypes; ++k) {
    auto* c = new QCheckBox(kTypeLabels[k]);
    c->setObjectName(QString("braidType%1").arg(k));
    c->setChecked(true);
    connect(c, &QCheckBox::toggled, this, [this] { emit patchTypesChanged(); });
    tl->addWidget(c, k / 2, k % 2);
    typeBoxes_[std::size_t(k)] = c;
  }
  tails_ = new QCheckBox("tail patches (tapered ends)");
  tails_->setChecked(true);
  tl->addWidget(tails_, 2, 0, 1, 2);
  return types;
}

QWidget* BraidPanel::createFitting() {
  auto* fit = new QGroupBox("Fitting");
  auto* fl = new QGridLayout(fit);
  fl->setContentsMargins(6, 6, 6, 6);
  starts_ = new QSpinBox;
  starts_->setRange(4, 1000);
  starts_->setValue(100);
  starts_->setToolTip("Random starts per patch (thesis: 100); fewer is faster but may miss parts of the braid");
  strands_ = new QSpinBox;
  strands_->setRange(0, 100000);
  strands_->setSingleStep(500);
  strands_->setValue(3000);
  strands_->setToolTip("Output strands grown through the tubes (section 4.6); 0 = stop after the structure analysis");
  strands_->setSpecialValueText("none");
  auto* startsLabel = new QLabel("Starts");
  startsLabel->setToolTip(starts_->toolTip());
  auto* strandsLabel = new QLabel("Strands");
  strandsLabel->setToolTip(strands_->toolTip());
  fl->addWidget(startsLabel, 0, 0);
  fl->addWidget(starts_, 0, 1);
  fl->addWidget(strandsLabel, 0, 2);
  fl->addWidget(strands_, 0, 3);
  fl->setColumnStretch(1, 1);
  fl->setColumnStretch(3, 1);
  fitButton_ = new QPushButton(appIcon("run"), "Fit braid");
  fitButton_->setObjectName("braidFit");
  connect(fitButton_, &QPushButton::clicked, this, [this] { emit fitRequested(); });
  fl->addWidget(fitButton_, 1, 0, 1, 4);
  return fit;
}

void BraidPanel::createCandidateTree() {
  candidateTree_ = new QTreeWidget;
  candidateTree_->setObjectName("braidCandidates");
  candidateTree_->setColumnCount(5);
  candidateTree_->setHeaderLabels({"Label", "Patch", "Error mm²", "Points", "Used"});
  candidateTree_->headerItem()->setToolTip(2, "Fitting error: mean squared distance of the patch's points to its strands (mm²)");
  candidateTree_->headerItem()->setToolTip(4, "Selected for the braid (which connected braid it belongs to)");
  candidateTree_->setRootIsDecorated(false);
  candidateTree_->setAlternatingRowColors(true);
  // As wide as the panel: the patch name gives way (elided, full name in its tooltip) rather than
  // a horizontal scroll bar hiding the last columns.
  candidateTree_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  candidateTree_->setTextElideMode(Qt::ElideRight);
  candidateTree_->header()->setStretchLastSection(false);
  candidateTree_->header()->setSectionResizeMode(QHeaderView::ResizeToContents);
  candidateTree_->header()->setSectionResizeMode(1, QHeaderView::Stretch);
  candidateTree_->setMinimumHeight(candidateTree_->fontMetrics().height() * 8);
  candidateTree_->setToolTip("Every candidate patch of the fitting; the colour is its label colour in the labels layer. "
                             "Click one to highlight its centerlines.");
  connect(candidateTree_, &QTreeWidget::currentItemChanged, this, [this](QTreeWidgetItem* item) {
    if (item) emit candidateChosen(item->data(0, Qt::UserRole).toInt());
  });
}

int BraidPanel::exampleTypeIndex() const { return std::clamp(exampleType_->currentIndex(), 0, kBraidPanelTypes - 1); }
void BraidPanel::setExampleTypeIndex(int index) { exampleType_->setCurrentIndex(index); }

void BraidPanel::setLineLength(int axis, float mm) {
  const std::size_t k = std::size_t(axis);
  lengthLabels_[k]->setText(mm >= 0 ? QString("%1 mm").arg(mm, 0, 'f', 1) : QString("not drawn"));
  clearButtons_[k]->setEnabled(mm >= 0);
}

void BraidPanel::setDrawChecked(int axis) {
  for (int k = 0; k < 3; ++k) {
    QSignalBlocker b(drawButtons_[std::size_t(k)]);
    drawButtons_[std::size_t(k)]->setChecked(k == axis);
  }
}

std::vector<BraidType> BraidPanel::patchTypes() const {
  std::vector<BraidType> out;
  for (int k = 0; k < kBraidPanelTypes; ++k)
    if (typeBoxes_[std::size_t(k)]->isChecked()) out.push_back(kTypes[k]);
  return out;
}

void BraidPanel::setPatchTypes(const std::vector<BraidType>& types) {
  for (int k = 0; k < kBraidPanelTypes; ++k)
    typeBoxes_[std::size_t(k)]->setChecked(std::find(types.begin(), types.end(), kTypes[k]) != types.end());
}

bool BraidPanel::tailPatches() const { return tails_->isChecked(); }
int BraidPanel::starts() const { return starts_->value(); }
int BraidPanel::strands() const { return strands_->value(); }

void BraidPanel::setFitSize(int starts, int strands) {
  starts_->setValue(starts);
  strands_->setValue(strands);
}

void BraidPanel::setFitAvailable(const QString& whyNot) {
  fitButton_->setEnabled(whyNot.isEmpty());
  fitButton_->setToolTip(whyNot.isEmpty() ? "Fit the ticked patch types to the scan (background job; Cancel in the status bar)" : whyNot);
}

bool BraidPanel::fitAvailable() const { return fitButton_->isEnabled(); }
QString BraidPanel::fitToolTip() const { return fitButton_->toolTip(); }

void BraidPanel::setResultText(const QString& text, bool error) {
  resultLabel_->setText(text);
  resultLabel_->setStyleSheet(error ? "color: #ff8a80;" : "");
}

void BraidPanel::setCandidates(const std::vector<BraidCandidateInfo>& candidates) {
  QSignalBlocker block(candidateTree_);
  candidateTree_->clear();
  for (const BraidCandidateInfo& c : candidates) {
    auto* item = new QTreeWidgetItem(candidateTree_);
    item->setData(0, Qt::UserRole, c.label);
    item->setText(0, QString::number(c.label));
    QPixmap swatchPixmap(12, 12);
    swatchPixmap.fill(QColor::fromRgbF(c.color.x(), c.color.y(), c.color.z()));
    item->setIcon(0, QIcon(swatchPixmap));
    item->setText(1, QString::fromStdString(c.name));
    item->setToolTip(1, QString::fromStdString(c.name));
    item->setText(2, QString::number(c.error, 'f', 1));
    item->setText(3, QString::number(c.points));
    item->setText(4, c.selected ? (c.braid >= 0 ? QString("braid %1").arg(c.braid + 1) : QString("yes")) : QString());
  }
}

int BraidPanel::candidateRows() const { return candidateTree_->topLevelItemCount(); }

}  // namespace hairdig
