#include "gui/PhotoCanvas.h"

#include <QContextMenuEvent>
#include <QKeyEvent>
#include <QMenu>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>

namespace hairdig {

namespace {

const QColor kBackground(28, 30, 33);
const QColor kHeadLine(110, 190, 255, 120);
const QColor kHairline(255, 196, 90, 210);
const QColor kHandle(255, 255, 255, 230);
const QColor kMaskTint(70, 210, 255);

double segmentDistance(QPointF p, QPointF a, QPointF b) {
  const QPointF ab = b - a;
  const double len2 = QPointF::dotProduct(ab, ab);
  const double t = len2 > 0 ? std::clamp(QPointF::dotProduct(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  const QPointF d = p - (a + t * ab);
  return std::hypot(d.x(), d.y());
}

double polylineLength(const QPolygonF& p) {
  double l = 0;
  for (int i = 1; i < p.size(); ++i) l += std::hypot(p[i].x() - p[i - 1].x(), p[i].y() - p[i - 1].y());
  return l;
}

}  // namespace

PhotoCanvas::PhotoCanvas(QWidget* parent) : QWidget(parent) {
  setObjectName("photoCanvas");
  setMouseTracking(true);
  setFocusPolicy(Qt::StrongFocus);
  setMinimumSize(320, 240);
  setAttribute(Qt::WA_OpaquePaintEvent);
  updateCursor();
}

PhotoCanvas::~PhotoCanvas() = default;

void PhotoCanvas::setPhoto(const QImage& image) {
  const bool sizeChanged = image.size() != photo_.size();
  photo_ = image;
  if (sizeChanged) {
    fitted_ = true;
    fitToView();
  }
  update();
}

void PhotoCanvas::setOrientationImage(const QImage& rgba) {
  orientation_ = rgba;
  update();
}

void PhotoCanvas::setMaskImage(const QImage& gray) {
  mask_ = gray.isNull() ? QImage() : gray.convertToFormat(QImage::Format_Grayscale8);
  maskDirty_ = true;
  update();
}

void PhotoCanvas::setHeadLines(const QVector<QLineF>& contours, const QVector<QLineF>& hairline) {
  contours_ = contours;
  hairline_ = hairline;
  update();
}

void PhotoCanvas::setStrandPaths(const QVector<QPolygonF>& paths, const QVector<QColor>& colors) {
  strandPaths_ = paths;
  strandColors_ = colors;
  update();
}

void PhotoCanvas::setStrokes(const QVector<CanvasStroke>& strokes) {
  if (drag_ == Drag::EditPoint || drag_ == Drag::Erase) drag_ = Drag::None;
  strokes_ = strokes;
  if (selected_ >= strokes_.size()) selected_ = -1;
  update();
}

void PhotoCanvas::setHandles(const AlignmentHandleGeometry& g, bool valid) {
  handles_ = g;
  handlesValid_ = valid;
  update();
}

void PhotoCanvas::setHint(const QString& text) {
  hint_ = text;
  update();
}

void PhotoCanvas::setTool(Tool t) {
  if (t == tool_) return;
  tool_ = t;
  drag_ = Drag::None;
  drawing_.clear();
  updateCursor();
  update();
  emit toolChanged(t);
}

void PhotoCanvas::setResultImage(const QImage& rgb) {
  result_ = rgb;
  update();
}

void PhotoCanvas::setOverlays(int mask) {
  overlays_ = mask;
  update();
}

void PhotoCanvas::setOverlay(Overlay o, bool on) { setOverlays(on ? (overlays_ | o) : (overlays_ & ~o)); }

void PhotoCanvas::setSelectedStroke(int i) {
  selected_ = i >= 0 && i < strokes_.size() ? i : -1;
  update();
}

void PhotoCanvas::fitToView() {
  if (photo_.isNull() || width() < 2 || height() < 2) return;
  const double margin = 12;
  zoom_ = std::min((width() - 2 * margin) / photo_.width(), (height() - 2 * margin) / photo_.height());
  zoom_ = std::max(zoom_, 0.02);
  offset_ = QPointF((width() - zoom_ * photo_.width()) / 2, (height() - zoom_ * photo_.height()) / 2);
  update();
}

bool PhotoCanvas::frameHead() {
  if (photo_.isNull() || contours_.isEmpty() || width() < 2 || height() < 2) return false;
  QRectF box;
  for (const QLineF& l : contours_) box |= QRectF(l.p1(), l.p2()).normalized();
  // Room for hair: half a head on either side, above, and a whole head below (shoulder length).
  const double w = box.width(), h = box.height();
  if (!(w > 1 && h > 1)) return false;
  const QRectF view = QRectF(box.left() - 0.5 * w, box.top() - 0.35 * h, 2.0 * w, 2.2 * h).intersected(QRectF(QPointF(0, 0), photo_.size()));
  if (view.isEmpty()) return false;
  const double margin = 12;
  zoom_ = std::clamp(std::min((width() - 2 * margin) / view.width(), (height() - 2 * margin) / view.height()), 0.02, 32.0);
  offset_ = QPointF(width() / 2.0, height() / 2.0) - view.center() * zoom_;
  fitted_ = false;
  update();
  return true;
}

QPointF PhotoCanvas::toImage(QPointF w) const { return (w - offset_) / zoom_; }
QPointF PhotoCanvas::toWidget(QPointF i) const { return i * zoom_ + offset_; }

int PhotoCanvas::strokeAt(QPointF p, double tol) const {
  int best = -1;
  double bestD = tol;
  for (int s = 0; s < strokes_.size(); ++s) {
    const QPolygonF& pts = strokes_[s].points;
    for (int i = 0; i + 1 < pts.size(); ++i) {
      const double d = segmentDistance(p, pts[i], pts[i + 1]);
      if (d <= bestD) bestD = d, best = s;
    }
    if (pts.size() == 1 && std::hypot(p.x() - pts[0].x(), p.y() - pts[0].y()) <= bestD) best = s;
  }
  return best;
}

void PhotoCanvas::updateCursor() {
  switch (tool_) {
    case Tool::Navigate: setCursor(Qt::OpenHandCursor); break;
    case Tool::Align: setCursor(Qt::SizeAllCursor); break;
    case Tool::GuidePen:
    case Tool::ExamplePen:
    case Tool::CutLasso: setCursor(Qt::CrossCursor); break;
    case Tool::Edit: setCursor(Qt::PointingHandCursor); break;
    case Tool::Erase:
    case Tool::CutBrush: setCursor(Qt::BlankCursor); break;
  }
  if (spaceDown_) setCursor(Qt::OpenHandCursor);
}

// ---------------------------------------------------------------------------------------------
// Painting

void PhotoCanvas::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), kBackground);
  if (photo_.isNull()) {
    p.setPen(QColor(150, 154, 160));
    p.drawText(rect().adjusted(20, 20, -20, -20), Qt::AlignCenter | Qt::TextWordWrap,
               "No photo yet.\n\nPhoto > New synthetic photo renders one,\nFile > Import opens a .png or .jpg portrait.");
    return;
  }
  p.setRenderHint(QPainter::Antialiasing, true);
  p.setRenderHint(QPainter::SmoothPixmapTransform, zoom_ < 3);
  const QTransform toView = QTransform::fromTranslate(offset_.x(), offset_.y()).scale(zoom_, zoom_);
  p.setTransform(toView);
  const QRectF imageRect(0, 0, photo_.width(), photo_.height());
  // The result check replaces the photo and the overlays drawn on it (it has its own strands,
  // mask outline and strokes); stroke labels, handles and tools stay.
  const bool result = (overlays_ & OverlayResult) && result_.size() == photo_.size();
  if (result) p.drawImage(imageRect, result_);
  else if (overlays_ & OverlayPhoto) p.drawImage(imageRect, photo_);
  else p.fillRect(imageRect, QColor(40, 42, 46));
  if (!result && (overlays_ & OverlayOrientation) && !orientation_.isNull()) {
    p.setOpacity(0.9);
    p.drawImage(imageRect, orientation_);
    p.setOpacity(1);
  }
  if (!result && (overlays_ & OverlayMask) && !mask_.isNull()) {
    if (maskDirty_ || maskTint_.size() != mask_.size()) {
      maskTint_ = QImage(mask_.size(), QImage::Format_ARGB32_Premultiplied);
      const int a = 64;
      const QRgb on = qRgba(kMaskTint.red() * a / 255, kMaskTint.green() * a / 255, kMaskTint.blue() * a / 255, a);
      for (int y = 0; y < mask_.height(); ++y) {
        const uchar* src = mask_.constScanLine(y);
        auto* dst = reinterpret_cast<QRgb*>(maskTint_.scanLine(y));
        for (int x = 0; x < mask_.width(); ++x) dst[x] = src[x] > 127 ? on : 0u;
      }
      maskDirty_ = false;
    }
    p.drawImage(imageRect, maskTint_);
  }
  p.setClipRect(imageRect);   // projected strands and head lines stay on the photo

  // Lines are cosmetic (constant width on screen whatever the zoom).
  auto pen = [](const QColor& c, double w, Qt::PenStyle s = Qt::SolidLine) {
    QPen q(c, w, s, Qt::RoundCap, Qt::RoundJoin);
    q.setCosmetic(true);
    return q;
  };
  if (!result && (overlays_ & OverlayStrands) && !strandPaths_.isEmpty()) {
    for (int i = 0; i < strandPaths_.size(); ++i) {
      QColor c = i < strandColors_.size() ? strandColors_[i] : QColor(220, 220, 220);
      c.setAlpha(120);
      p.setPen(pen(c, 1.0));
      p.drawPolyline(strandPaths_[i]);
    }
  }
  if (!result && (overlays_ & OverlayHead)) {
    p.setPen(pen(kHeadLine, 1.0));
    p.drawLines(contours_);
    p.setPen(pen(kHairline, 1.6));
    p.drawLines(hairline_);
  }
  p.setClipping(false);
  if (tool_ == Tool::Align && handlesValid_ && handles_.radius > 0) {
    const QPointF c(handles_.center.x(), handles_.center.y());
    p.setPen(pen(QColor(0, 0, 0, 140), 3.5, Qt::SolidLine));
    p.setBrush(Qt::NoBrush);
    p.drawEllipse(c, handles_.radius, handles_.radius);
    p.setPen(pen(kHandle, 1.5, Qt::DashLine));
    p.drawEllipse(c, handles_.radius, handles_.radius);
    const Eigen::Vector2d k = handles_.knob();
    const Eigen::Vector2d top = handles_.center + handles_.radius * handles_.up;
    p.setPen(pen(kHandle, 1.5));
    p.drawLine(QPointF(top.x(), top.y()), QPointF(k.x(), k.y()));
    const double r = 7 / zoom_;
    p.setPen(pen(QColor(20, 20, 20), 1.5));
    p.setBrush(QColor(232, 140, 48));
    p.drawEllipse(QPointF(k.x(), k.y()), r, r);
    p.setBrush(QColor(255, 255, 255));
    for (const auto& h : handles_.scaleHandles()) p.drawRect(QRectF(h.x() - r * 0.8, h.y() - r * 0.8, 1.6 * r, 1.6 * r));
    p.setPen(pen(kHandle, 1.5));
    p.drawLine(c - QPointF(r, 0), c + QPointF(r, 0));
    p.drawLine(c - QPointF(0, r), c + QPointF(0, r));
    p.setBrush(Qt::NoBrush);
  }
  if (!result && (overlays_ & OverlayStrokes)) {
    for (int s = 0; s < strokes_.size(); ++s) {
      const CanvasStroke& st = strokes_[s];
      if (st.points.size() < 1) continue;
      const bool erased = erased_.contains(s);
      QColor c = st.color;
      if (erased) c.setAlpha(70);
      if (s == selected_) {
        p.setPen(pen(QColor(255, 255, 255, 200), 7));
        p.drawPolyline(st.points);
      }
      p.setPen(pen(QColor(0, 0, 0, erased ? 50 : 170), 5));
      p.drawPolyline(st.points);
      p.setPen(pen(c, 2.6, st.example ? Qt::DashLine : Qt::SolidLine));
      p.drawPolyline(st.points);
      // Root: a filled dot; tip: an arrow head along the last segment.
      const double r = 4.5 / zoom_;
      p.setPen(pen(QColor(0, 0, 0, 200), 1.2));
      p.setBrush(c);
      p.drawEllipse(st.points.front(), r, r);
      if (st.points.size() >= 2) {
        const QPointF tip = st.points.back();
        QPointF dir = tip - st.points[std::max<int>(0, int(st.points.size()) - 4)];
        const double len = std::hypot(dir.x(), dir.y());
        if (len > 1e-6) {
          dir /= len;
          const QPointF side(-dir.y(), dir.x());
          const double a = 11 / zoom_;
          QPolygonF head;
          head << tip + dir * (a * 0.35) << tip - dir * a + side * (a * 0.5) << tip - dir * a - side * (a * 0.5);
          p.drawPolygon(head);
        }
      }
      if (s == selected_ && tool_ == Tool::Edit) {
        p.setBrush(QColor(255, 255, 255));
        p.setPen(pen(QColor(0, 0, 0), 1));
        const double h = 2.6 / zoom_;
        for (const QPointF& q : st.points) p.drawRect(QRectF(q.x() - h, q.y() - h, 2 * h, 2 * h));
      }
      p.setBrush(Qt::NoBrush);
    }
  }
  if (!drawing_.isEmpty()) {
    const bool lasso = drag_ == Drag::Lasso;
    p.setPen(pen(QColor(0, 0, 0, 170), 5));
    p.drawPolyline(drawing_);
    QColor c = lasso ? (subtract_ ? QColor(255, 110, 90) : kMaskTint) : QColor(255, 255, 255);
    p.setPen(pen(c, 2.4, lasso ? Qt::DashLine : Qt::SolidLine));
    if (lasso) p.drawPolygon(drawing_);
    else p.drawPolyline(drawing_);
  }

  // Widget-space decorations: the brush / eraser outline, the labels and the hint.
  p.setTransform(QTransform());
  p.setClipping(false);
  if (hoverValid_ && (tool_ == Tool::CutBrush || tool_ == Tool::Erase) && !spaceDown_) {
    const double r = brushRadius_ * zoom_;
    const QColor c = tool_ == Tool::Erase ? QColor(255, 255, 255) : (subtract_ ? QColor(255, 110, 90) : kMaskTint);
    p.setPen(pen(QColor(0, 0, 0, 180), 3));
    p.drawEllipse(hover_, r, r);
    p.setPen(pen(c, 1.5));
    p.drawEllipse(hover_, r, r);
    p.drawLine(hover_ - QPointF(4, 0), hover_ + QPointF(4, 0));
    if (tool_ == Tool::CutBrush && !subtract_) p.drawLine(hover_ - QPointF(0, 4), hover_ + QPointF(0, 4));
  }
  if (overlays_ & OverlayStrokes) {
    QFont f = font();
    f.setBold(true);
    p.setFont(f);
    // Each stroke's number beside its root; where roots crowd (strokes drawn from the crown), a
    // label moves down its stroke to the first place that does not cover an earlier label.
    QVector<QRectF> placed;
    for (const CanvasStroke& st : strokes_) {
      if (st.points.isEmpty() || st.label.isEmpty()) continue;
      const double w = 20 + 7 * std::max(0, int(st.label.size()) - 1);
      auto boxAt = [w](QPointF at) { return QRectF(at.x() - 10, at.y() - 9, w, 16); };
      QRectF box = boxAt(toWidget(st.points.front()) + QPointF(-8, -10));
      double along = 0;
      for (int i = 1; i < st.points.size(); ++i) {
        bool free = true;
        for (const QRectF& q : placed) free = free && !q.adjusted(-2, -2, 2, 2).intersects(box);
        if (free) break;
        const QPointF a = toWidget(st.points[i - 1]), b = toWidget(st.points[i]);
        along += std::hypot(b.x() - a.x(), b.y() - a.y());
        if (along < 18) continue;
        const QPointF d = (b - a) / std::max(1e-9, std::hypot(b.x() - a.x(), b.y() - a.y()));
        box = boxAt(b + QPointF(d.y(), -d.x()) * 14);
        along = 0;
      }
      placed << box;
      p.setPen(Qt::NoPen);
      p.setBrush(QColor(20, 20, 22, 200));
      p.drawRoundedRect(box, 4, 4);
      p.setPen(st.color);
      p.drawText(box, Qt::AlignCenter, st.label);
    }
    p.setBrush(Qt::NoBrush);
  }
  if (!hint_.isEmpty()) {
    const QRect box(8, 8, width() - 16, fontMetrics().height() + 10);
    const QRect text = fontMetrics().boundingRect(box.adjusted(8, 0, -8, 0), Qt::AlignLeft | Qt::AlignVCenter, hint_);
    p.setPen(Qt::NoPen);
    p.setBrush(QColor(20, 21, 24, 210));
    p.drawRoundedRect(QRect(box.left(), box.top(), std::min(box.width(), text.width() + 18), box.height()), 5, 5);
    p.setPen(QColor(222, 225, 229));
    p.drawText(box.adjusted(9, 0, -8, 0), Qt::AlignLeft | Qt::AlignVCenter, hint_);
  }
  const QString zoomText = QString("%1 %").arg(int(std::lround(zoom_ * 100)));
  p.setPen(QColor(150, 154, 160));
  p.drawText(rect().adjusted(0, 0, -10, -6), Qt::AlignRight | Qt::AlignBottom, zoomText);
}

void PhotoCanvas::resizeEvent(QResizeEvent*) {
  if (fitted_) fitToView();
}

// ---------------------------------------------------------------------------------------------
// Input

void PhotoCanvas::wheelEvent(QWheelEvent* e) {
  if (photo_.isNull()) return;
  const double steps = e->angleDelta().y() / 120.0;
  const double factor = std::pow(1.2, steps);
  const double z = std::clamp(zoom_ * factor, 0.02, 40.0);
  const QPointF at = e->position();
  const QPointF img = toImage(at);
  zoom_ = z;
  offset_ = at - img * zoom_;
  fitted_ = false;
  update();
  e->accept();
}

void PhotoCanvas::mousePressEvent(QMouseEvent* e) {
  setFocus();
  pressWidget_ = lastWidget_ = e->position();
  pressImage_ = lastImage_ = toImage(e->position());
  if (photo_.isNull()) return;
  if (e->button() == Qt::MiddleButton || (e->button() == Qt::LeftButton && (spaceDown_ || tool_ == Tool::Navigate))) {
    drag_ = Drag::Pan;
    setCursor(Qt::ClosedHandCursor);
    return;
  }
  if (e->button() != Qt::LeftButton) return;
  const QPointF img = pressImage_;
  switch (tool_) {
    case Tool::Navigate: break;
    case Tool::Align: {
      alignKind_ = handlesValid_ ? hitAlignmentHandle(handles_, {img.x(), img.y()}, imageTolerance(10)) : HandleKind::None;
      if (alignKind_ != HandleKind::None) drag_ = Drag::Align;
      break;
    }
    case Tool::GuidePen:
    case Tool::ExamplePen:
      drag_ = Drag::Draw;
      drawing_ = QPolygonF() << img;
      break;
    case Tool::Edit: {
      editStroke_ = -1;
      editPoint_ = -1;
      double best = imageTolerance(9);
      for (int s = 0; s < strokes_.size(); ++s)
        for (int i = 0; i < strokes_[s].points.size(); ++i) {
          const QPointF d = strokes_[s].points[i] - img;
          const double dist = std::hypot(d.x(), d.y());
          if (dist <= best) best = dist, editStroke_ = s, editPoint_ = i;
        }
      if (editStroke_ < 0) editStroke_ = strokeAt(img, imageTolerance(8));
      setSelectedStroke(editStroke_);
      emit strokeSelected(editStroke_);
      if (editStroke_ >= 0 && editPoint_ >= 0) {
        drag_ = Drag::EditPoint;
        editOriginal_ = strokes_[editStroke_].points;
      }
      break;
    }
    case Tool::Erase: {
      drag_ = Drag::Erase;
      erased_.clear();
      const int s = strokeAt(img, brushRadius_);
      if (s >= 0) erased_.push_back(s);
      update();
      break;
    }
    case Tool::CutBrush:
      drag_ = Drag::Brush;
      paintBrush(img, img);
      break;
    case Tool::CutLasso:
      drag_ = Drag::Lasso;
      drawing_ = QPolygonF() << img;
      break;
  }
}

void PhotoCanvas::mouseMoveEvent(QMouseEvent* e) {
  const QPointF w = e->position();
  const QPointF img = toImage(w);
  hover_ = w;
  hoverValid_ = true;
  switch (drag_) {
    case Drag::None: break;
    case Drag::Pan:
      offset_ += w - lastWidget_;
      fitted_ = false;
      break;
    case Drag::Draw:
    case Drag::Lasso: {
      const QPointF d = img - drawing_.back();
      if (std::hypot(d.x(), d.y()) >= imageTolerance(2.0)) drawing_ << img;
      break;
    }
    case Drag::Align: emit alignDragged(alignKind_, pressImage_, img); break;
    case Drag::EditPoint: {
      // The grabbed point follows the mouse; neighbours follow with a Gaussian falloff.
      const QPointF delta = img - pressImage_;
      QPolygonF pts = editOriginal_;
      const double sigma = std::max(1.5, pts.size() / 8.0);
      for (int i = 0; i < pts.size(); ++i) {
        const double k = std::exp(-0.5 * std::pow((i - editPoint_) / sigma, 2));
        if (k > 0.01) pts[i] += k * delta;
      }
      strokes_[editStroke_].points = pts;
      break;
    }
    case Drag::Erase: {
      const int s = strokeAt(img, brushRadius_);
      if (s >= 0 && !erased_.contains(s)) erased_.push_back(s);
      break;
    }
    case Drag::Brush: paintBrush(lastImage_, img); break;
  }
  lastWidget_ = w;
  lastImage_ = img;
  update();
}

void PhotoCanvas::mouseReleaseEvent(QMouseEvent* e) {
  const QPointF img = toImage(e->position());
  const Drag d = drag_;
  drag_ = Drag::None;
  updateCursor();
  switch (d) {
    case Drag::None:
    case Drag::Pan: break;
    case Drag::Draw: {
      const QPolygonF pts = drawing_;
      drawing_.clear();
      if (pts.size() >= 2 && polylineLength(pts) >= 5.0) emit strokeDrawn(pts, tool_ == Tool::ExamplePen);
      break;
    }
    case Drag::Align: emit alignFinished(alignKind_, pressImage_, img); break;
    case Drag::EditPoint: {
      const QPolygonF moved = strokes_[editStroke_].points;
      if (moved != editOriginal_) emit strokeChanged(editStroke_, moved);
      break;
    }
    case Drag::Erase: {
      const QVector<int> gone = erased_;
      erased_.clear();
      if (!gone.isEmpty()) emit strokesErased(gone);
      break;
    }
    case Drag::Brush:
      emit maskEdited(mask_, subtract_ ? "Erase from mask" : "Paint mask");
      break;
    case Drag::Lasso: {
      QPolygonF poly = drawing_;
      drawing_.clear();
      if (poly.size() >= 3) {
        if (mask_.isNull() || mask_.size() != photo_.size()) {
          mask_ = QImage(photo_.size(), QImage::Format_Grayscale8);
          mask_.fill(0);
        }
        const QRect box = poly.boundingRect().toAlignedRect().intersected(mask_.rect());
        if (!box.isEmpty()) {
          QImage stamp(box.size(), QImage::Format_ARGB32_Premultiplied);
          stamp.fill(0);
          QPainter sp(&stamp);
          sp.setRenderHint(QPainter::Antialiasing, false);
          sp.translate(-box.topLeft());
          sp.setPen(Qt::NoPen);
          sp.setBrush(Qt::white);
          sp.drawPolygon(poly);
          sp.end();
          const uchar value = subtract_ ? 0 : 255;
          for (int y = 0; y < box.height(); ++y) {
            const auto* s = reinterpret_cast<const QRgb*>(stamp.constScanLine(y));
            uchar* m = mask_.scanLine(box.top() + y) + box.left();
            for (int x = 0; x < box.width(); ++x)
              if (qAlpha(s[x]) > 127) m[x] = value;
          }
          maskDirty_ = true;
          emit maskEdited(mask_, subtract_ ? "Lasso out of mask" : "Lasso into mask");
        }
      }
      break;
    }
  }
  update();
}

void PhotoCanvas::mouseDoubleClickEvent(QMouseEvent* e) {
  if (e->button() == Qt::MiddleButton) {
    fitted_ = true;
    fitToView();
  }
}

void PhotoCanvas::paintBrush(QPointF from, QPointF to) {
  if (photo_.isNull()) return;
  if (mask_.isNull() || mask_.size() != photo_.size()) {
    mask_ = QImage(photo_.size(), QImage::Format_Grayscale8);
    mask_.fill(0);
  }
  const double r = brushRadius_;
  const QRectF bounds = QRectF(from, to).normalized().adjusted(-r - 1, -r - 1, r + 1, r + 1);
  const QRect box = bounds.toAlignedRect().intersected(mask_.rect());
  const uchar value = subtract_ ? 0 : 255;
  for (int y = box.top(); y <= box.bottom(); ++y) {
    uchar* row = mask_.scanLine(y);
    for (int x = box.left(); x <= box.right(); ++x)
      if (segmentDistance(QPointF(x + 0.5, y + 0.5), from, to) <= r) row[x] = value;
  }
  maskDirty_ = true;
}

void PhotoCanvas::keyPressEvent(QKeyEvent* e) {
  switch (e->key()) {
    case Qt::Key_Space:
      if (!e->isAutoRepeat()) {
        spaceDown_ = true;
        updateCursor();
      }
      return;
    case Qt::Key_Delete:
    case Qt::Key_Backspace:
      if (selected_ >= 0) emit deleteRequested(selected_);
      return;
    case Qt::Key_R:
      if (selected_ >= 0) emit reverseRequested(selected_);
      return;
    case Qt::Key_F:
      fitted_ = true;
      fitToView();
      return;
    case Qt::Key_H:
      frameHead();
      return;
    case Qt::Key_Escape:
      drawing_.clear();
      drag_ = Drag::None;
      update();
      return;
    default: QWidget::keyPressEvent(e);
  }
}

void PhotoCanvas::keyReleaseEvent(QKeyEvent* e) {
  if (e->key() == Qt::Key_Space && !e->isAutoRepeat()) {
    spaceDown_ = false;
    updateCursor();
    return;
  }
  QWidget::keyReleaseEvent(e);
}

void PhotoCanvas::contextMenuEvent(QContextMenuEvent* e) {
  const int s = strokeAt(toImage(e->pos()), imageTolerance(9));
  if (s < 0) return;
  setSelectedStroke(s);
  emit strokeSelected(s);
  QMenu menu(this);
  menu.addAction("Reverse direction (R)", this, [this, s] { emit reverseRequested(s); });
  menu.addAction("Delete stroke (Del)", this, [this, s] { emit deleteRequested(s); });
  menu.exec(e->globalPos());
}

void PhotoCanvas::leaveEvent(QEvent*) {
  hoverValid_ = false;
  update();
}

}  // namespace hairdig
