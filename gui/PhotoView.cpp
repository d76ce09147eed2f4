#include "gui/PhotoView.h"
#include "gui/Icons.h"

#include <QAction>
#include <QActionGroup>
#include <QIcon>
#include <QMenu>
#include <QToolBar>
#include <QToolButton>
#include <QVBoxLayout>

namespace hairdig {

PhotoView::PhotoView(QWidget* parent) : QWidget(parent) {
  setObjectName("photoView");
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(0);
  toolBar_ = new QToolBar("Photo tools", this);
  toolBar_->setObjectName("photoToolBar");
  // Icons only (name and key in each tooltip): the whole tool bar fits the photo view's width.
  toolBar_->setToolButtonStyle(Qt::ToolButtonIconOnly);
  toolBar_->setIconSize(QSize(18, 18));
  toolBar_->setStyleSheet(
      "QToolBar { background: #2f3135; border-bottom: 1px solid #44474d; spacing: 2px; padding: 2px; }"
      "QToolButton { padding: 3px; border-radius: 3px; color: #dee1e5; }"
      "QToolButton:hover { background: #44474d; }"
      "QToolButton:checked { background: #e88c30; color: #141414; }");
  canvas_ = new PhotoCanvas(this);
  layout->addWidget(toolBar_);
  layout->addWidget(canvas_, 1);
  createTools();
  toolBar_->addSeparator();
  createOverlayMenu();
  QAction* fit = toolBar_->addAction(appIcon("fit-view"), "Fit");
  fit->setToolTip("<b>Fit</b> (F)<br>Show the whole photo");
  connect(fit, &QAction::triggered, canvas_, &PhotoCanvas::fitToView);
}

void PhotoView::createTools() {
  tools_ = new QActionGroup(this);
  tools_->setExclusive(true);
  struct ToolDef {
    PhotoCanvas::Tool tool;
    const char* text;
    const char* key;
    const char* icon;
    const char* tip;
  };
  const ToolDef defs[] = {
      {PhotoCanvas::Tool::Navigate, "Pan", "V", "pan", "Pan and zoom the photo (wheel zooms; middle drag or Space + drag pans in every tool)"},
      {PhotoCanvas::Tool::Align, "Align", "A", "head-align", "Place the standard head: drag inside the ring to move, the orange knob to rotate, a white square to scale"},
      {PhotoCanvas::Tool::GuidePen, "Pen", "P", "stroke-pen", "Draw a guide stroke from root to tip; the best matching database example is retrieved"},
      {PhotoCanvas::Tool::ExamplePen, "Ponytail pen", "Shift+P", "ponytail", "Draw a user-sketched example strand (ponytail curve, thesis 3.6), root to tip"},
      {PhotoCanvas::Tool::Edit, "Edit", "E", "edit-points", "Select a stroke; drag its points; Del deletes, R reverses (right click for both)"},
      {PhotoCanvas::Tool::Erase, "Erase", "X", "erase", "Drag over strokes to delete them"},
      {PhotoCanvas::Tool::CutBrush, "Mask brush", "B", "mask-brush", "Paint the hair mask (Subtract in the Photo panel paints it away); Apply cut trims the hair to it"},
      {PhotoCanvas::Tool::CutLasso, "Mask lasso", "L", "mask-lasso", "Draw a closed outline added to (or, in Subtract mode, removed from) the hair mask"},
  };
  for (const ToolDef& d : defs) {
    QAction* a = toolBar_->addAction(appIcon(d.icon), d.text);
    a->setCheckable(true);
    a->setShortcut(QKeySequence(d.key));
    a->setShortcutContext(Qt::WidgetWithChildrenShortcut);
    a->setToolTip(QString("<b>%1</b> (%2)<br>%3").arg(QString(d.text), QString(d.key), QString(d.tip)));
    a->setObjectName(QString("photoTool%1").arg(int(d.tool)));
    addAction(a);
    tools_->addAction(a);
    toolActions_[d.tool] = a;
    connect(a, &QAction::triggered, this, [this, t = d.tool] { emit toolChosen(t); });
    if (d.tool == PhotoCanvas::Tool::Align || d.tool == PhotoCanvas::Tool::Erase) toolBar_->addSeparator();
  }
  toolActions_[PhotoCanvas::Tool::Navigate]->setChecked(true);
}

void PhotoView::createOverlayMenu() {
  struct OverlayDef {
    PhotoCanvas::Overlay overlay;
    const char* text;
    const char* tip;
  };
  const OverlayDef overlays[] = {
      {PhotoCanvas::OverlayPhoto, "Photo", "Show the photo"},
      {PhotoCanvas::OverlayOrientation, "Orientation", "2-D orientation map inside the hair mask: hue = direction, opacity = confidence"},
      {PhotoCanvas::OverlayMask, "Mask", "The hair mask (cyan)"},
      {PhotoCanvas::OverlayHead, "Head", "The standard head projected with the current alignment (sections blue, hairline amber)"},
      {PhotoCanvas::OverlayStrands, "Strands", "The combined hairstyle projected into the photo, in label colours"},
      {PhotoCanvas::OverlayStrokes, "Strokes", "The strokes (guides solid, ponytail curves dashed; dot = root, arrow = tip)"},
      {PhotoCanvas::OverlayResult, "Result check (after Finish)",
       "The finished strands as `hairdig single-view` draws them in overlay.png: visible strands over the dimmed photo, "
       "the hair mask's outline, the strokes (green followed, red not)"},
  };
  auto* show = new QToolButton(toolBar_);
  show->setText("Show");
  show->setIcon(appIcon("overlays"));
  show->setPopupMode(QToolButton::InstantPopup);
  show->setToolTip("<b>Show</b><br>Overlays of the photo view: photo, orientation map, mask, head, strands, strokes, result check");
  auto* menu = new QMenu(show);
  for (const OverlayDef& o : overlays) {
    if (o.overlay == PhotoCanvas::OverlayResult) menu->addSeparator();
    QAction* a = menu->addAction(o.text);
    a->setCheckable(true);
    a->setChecked(canvas_->overlays() & o.overlay);
    a->setToolTip(o.tip);
    a->setObjectName(QString("photoOverlay%1").arg(int(o.overlay)));
    overlayActions_[o.overlay] = a;
    connect(a, &QAction::toggled, this, [this, ov = o.overlay](bool on) {
      canvas_->setOverlay(ov, on);
      emit overlayToggled(ov, on);
    });
  }
  show->setMenu(menu);
  toolBar_->addWidget(show);
  // The result check also has a button of its own: it is what a TD looks at after Finish strands.
  QAction* check = overlayActions_[PhotoCanvas::OverlayResult];
  check->setIcon(appIcon("result-check"));
  check->setIconText("Result check");
  check->setToolTip(QString("<b>Result check</b> (after Finish strands)<br>%1").arg(check->toolTip()));
  check->setEnabled(false);
  toolBar_->addAction(check);
}

void PhotoView::setToolChecked(PhotoCanvas::Tool tool) {
  if (auto it = toolActions_.find(tool); it != toolActions_.end()) it->second->setChecked(true);
}

QAction* PhotoView::overlayAction(PhotoCanvas::Overlay overlay) const {
  auto it = overlayActions_.find(overlay);
  return it == overlayActions_.end() ? nullptr : it->second;
}

}  // namespace hairdig
