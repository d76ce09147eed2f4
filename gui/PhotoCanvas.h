// PhotoCanvas: the 2-D photo view of the photo workflow, beside the 3-D viewport. It paints the
// photo and its overlays (the 2-D orientation map colour-coded with confidence, the hair mask,
// the projected head wireframe with the alignment handles, the projected strands, the strokes;
// after Finish strands, the result check image instead)
// and turns mouse input into edits it reports by signal; it never edits the document itself.
// View: wheel zooms about the cursor, middle drag or space + drag pans, F (or double-click with
// the middle button) fits the photo, H frames the projected head (with room for long hair). Tools (setTool):
//   Navigate     left drag pans
//   Align        drag inside the ring = move, the knob = rotate, a corner square = scale
//   Guide pen    draw a guide stroke root -> tip (press, move, release)
//   Example pen  the same, for a user-sketched example strand (ponytail curve, thesis 3.6)
//   Edit         click selects a stroke, drag moves the nearest point (neighbours follow softly),
//                Delete removes, R reverses; right click offers both
//   Erase        strokes under the dragged eraser are removed
//   Cut brush    paints (adds to) the hair mask; Alt or the subtract mode paints it away
//   Cut lasso    a closed outline added to (or subtracted from) the mask
// All coordinates exchanged are image pixels (x right, y down), the Stroke2D convention.
#pragma once

#include "gui/AlignmentHandles.h"

#include <QColor>
#include <QImage>
#include <QLineF>
#include <QPolygonF>
#include <QVector>
#include <QWidget>

namespace hairdig {

class PhotoCanvas : public QWidget {
  Q_OBJECT

 public:
  enum class Tool { Navigate, Align, GuidePen, ExamplePen, Edit, Erase, CutBrush, CutLasso };
  enum Overlay {
    OverlayPhoto = 1,
    OverlayOrientation = 2,
    OverlayMask = 4,
    OverlayHead = 8,
    OverlayStrands = 16,
    OverlayStrokes = 32,
    OverlayResult = 64,   // the result check image (ResultOverlay) in place of the photo and its overlays
  };
  struct CanvasStroke {
    QPolygonF points;   // root -> tip
    QColor color;
    bool example = false;
    QString label;      // drawn at the root ("1", "2", ... or "P1" for examples)
  };

  explicit PhotoCanvas(QWidget* parent = nullptr);
  ~PhotoCanvas() override;

  void setPhoto(const QImage& image);   // a null image clears the view
  const QImage& photo() const { return photo_; }
  void setOrientationImage(const QImage& rgba);
  void setMaskImage(const QImage& gray);   // Format_Grayscale8 of the photo's size, or null
  const QImage& maskImage() const { return mask_; }
  void setHeadLines(const QVector<QLineF>& contours, const QVector<QLineF>& hairline);
  void setStrandPaths(const QVector<QPolygonF>& paths, const QVector<QColor>& colors);
  void setStrokes(const QVector<CanvasStroke>& strokes);
  const QVector<CanvasStroke>& strokes() const { return strokes_; }
  void setHandles(const AlignmentHandleGeometry& g, bool valid);
  void setHint(const QString& text);   // one line drawn at the top of the canvas
  // The single-view result check of the photo's size (renderResultOverlay: what `hairdig
  // single-view` writes as overlay.png), shown with OverlayResult; null clears it.
  void setResultImage(const QImage& rgb);
  const QImage& resultImage() const { return result_; }

  void setTool(Tool t);
  Tool tool() const { return tool_; }
  void setOverlays(int mask);
  int overlays() const { return overlays_; }
  void setOverlay(Overlay o, bool on);
  void setBrushRadius(double px) { brushRadius_ = px; update(); }
  double brushRadius() const { return brushRadius_; }
  void setSubtract(bool on) { subtract_ = on; update(); }
  bool subtract() const { return subtract_; }
  int selectedStroke() const { return selected_; }
  void setSelectedStroke(int i);

  double zoom() const { return zoom_; }
  void fitToView();
  // Zooms onto the projected head wireframe, enlarged for the hair around it; false without one.
  bool frameHead();
  bool isFitted() const { return fitted_; }   // showing the whole photo (not zoomed or panned by the user)
  QPointF toImage(QPointF widgetPos) const;
  QPointF toWidget(QPointF imagePos) const;
  // Index of the stroke nearest to an image point within tolerance (image px), or -1.
  int strokeAt(QPointF imagePos, double tolerance) const;

 signals:
  void strokeDrawn(const QPolygonF& points, bool example);
  void strokeChanged(int index, const QPolygonF& points);
  void strokesErased(const QVector<int>& indices);
  void strokeSelected(int index);
  void deleteRequested(int index);
  void reverseRequested(int index);
  void alignDragged(hairdig::HandleKind kind, QPointF from, QPointF to);    // while dragging
  void alignFinished(hairdig::HandleKind kind, QPointF from, QPointF to);   // on release
  void maskEdited(const QImage& mask, const QString& what);
  void toolChanged(hairdig::PhotoCanvas::Tool tool);

 protected:
  void paintEvent(QPaintEvent*) override;
  void resizeEvent(QResizeEvent*) override;
  void wheelEvent(QWheelEvent*) override;
  void mousePressEvent(QMouseEvent*) override;
  void mouseMoveEvent(QMouseEvent*) override;
  void mouseReleaseEvent(QMouseEvent*) override;
  void mouseDoubleClickEvent(QMouseEvent*) override;
  void keyPressEvent(QKeyEvent*) override;
  void keyReleaseEvent(QKeyEvent*) override;
  void contextMenuEvent(QContextMenuEvent*) override;
  void leaveEvent(QEvent*) override;

 private:
  enum class Drag { None, Pan, Draw, Align, EditPoint, Erase, Brush, Lasso };
  void paintBrush(QPointF from, QPointF to);
  void updateCursor();
  double imageTolerance(double widgetPx) const { return widgetPx / zoom_; }

  QImage photo_, orientation_, mask_, maskTint_, result_;
  QVector<QLineF> contours_, hairline_;
  QVector<QPolygonF> strandPaths_;
  QVector<QColor> strandColors_;
  QVector<CanvasStroke> strokes_;
  AlignmentHandleGeometry handles_;
  bool handlesValid_ = false;
  QString hint_;
  Tool tool_ = Tool::Navigate;
  int overlays_ = OverlayPhoto | OverlayHead | OverlayStrands | OverlayStrokes | OverlayMask;
  double brushRadius_ = 18;
  bool subtract_ = false;
  int selected_ = -1;

  double zoom_ = 1;
  QPointF offset_;           // widget position of image pixel (0, 0)
  bool fitted_ = false;      // re-fit on resize until the user zooms or pans
  bool spaceDown_ = false;
  Drag drag_ = Drag::None;
  QPointF pressWidget_, lastWidget_, pressImage_, lastImage_;
  QPolygonF drawing_;        // the stroke or lasso being drawn (image px)
  HandleKind alignKind_ = HandleKind::None;
  int editStroke_ = -1, editPoint_ = -1;
  QPolygonF editOriginal_;
  QVector<int> erased_;
  bool maskDirty_ = false;
  QPointF hover_;
  bool hoverValid_ = false;
};

}  // namespace hairdig
