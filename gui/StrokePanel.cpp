#include "gui/StrokePanel.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QPainter>
#include <QPen>
#include <QPushButton>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <limits>

namespace hairdig {

QImage retrievalThumbnail(const Hairstyle& example, int bestStrand, const Camera& camera, const Stroke2D& stroke,
                          const QColor& color, int size, const QImage& photo) {
  std::vector<QPolygonF> paths(example.strandCount());
  double x0 = std::numeric_limits<double>::max(), y0 = x0, x1 = -x0, y1 = -x0;
  auto grow = [&](const QPointF& q) {
    x0 = std::min(x0, q.x()), y0 = std::min(y0, q.y()), x1 = std::max(x1, q.x()), y1 = std::max(y1, q.y());
  };
  for (std::size_t s = 0; s < example.strandCount(); ++s)
    for (const Vec3f& p : example.strand(s)) {
      Eigen::Vector2d px;
      if (!camera.project(p.cast<double>(), px)) continue;
      paths[s] << QPointF(px.x(), px.y());
      grow(paths[s].back());
    }
  QPolygonF user;
  for (const auto& q : stroke.points) {
    user << QPointF(q.x(), q.y());
    grow(user.back());
  }
  QImage img(size, size, QImage::Format_ARGB32_Premultiplied);
  img.fill(QColor(24, 25, 28));
  if (x0 > x1) return img;
  const double side = std::max(x1 - x0, y1 - y0) * 1.08 + 4;
  const double cx = (x0 + x1) / 2, cy = (y0 + y1) / 2;
  const double scale = size / side;
  QPainter p(&img);
  p.setRenderHint(QPainter::Antialiasing);
  p.setRenderHint(QPainter::SmoothPixmapTransform);
  const QTransform t = QTransform::fromTranslate(size / 2.0, size / 2.0).scale(scale, scale).translate(-cx, -cy);
  p.setTransform(t);
  if (!photo.isNull()) {
    p.setOpacity(0.28);
    p.drawImage(QPointF(0, 0), photo);
    p.setOpacity(1);
  }
  QPen grey(QColor(200, 204, 210, 70), 1);
  grey.setCosmetic(true);
  p.setPen(grey);
  for (std::size_t s = 0; s < paths.size(); ++s)
    if (int(s) != bestStrand) p.drawPolyline(paths[s]);
  if (bestStrand >= 0 && std::size_t(bestStrand) < paths.size()) {
    QPen halo(QColor(0, 0, 0, 200), 5, Qt::SolidLine, Qt::RoundCap);
    halo.setCosmetic(true);
    p.setPen(halo);
    p.drawPolyline(paths[std::size_t(bestStrand)]);
    QPen best(color, 3, Qt::SolidLine, Qt::RoundCap);
    best.setCosmetic(true);
    p.setPen(best);
    p.drawPolyline(paths[std::size_t(bestStrand)]);
  }
  QPen dash(QColor(255, 255, 255, 230), 1.5, Qt::DashLine, Qt::RoundCap);
  dash.setCosmetic(true);
  p.setPen(dash);
  p.drawPolyline(user);
  p.resetTransform();
  p.setPen(QColor(70, 73, 79));
  p.setBrush(Qt::NoBrush);
  p.drawRect(QRectF(0.5, 0.5, size - 1, size - 1));
  return img;
}

StrokePanel::StrokePanel(QWidget* parent) : QWidget(parent) {
  setObjectName("strokePanel");
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(6, 6, 6, 6);
  layout->setSpacing(6);
  list_ = new QListWidget(this);
  list_->setObjectName("strokeList");
  list_->setIconSize(QSize(96, 96));
  list_->setSpacing(2);
  list_->setUniformItemSizes(true);
  list_->setWordWrap(true);
  // The list takes the height the panel has (at least one whole thumbnail) and scrolls itself, so
  // a short dock keeps the buttons and the status line in view instead of scrolling them away.
  list_->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Ignored);
  list_->setMinimumHeight(list_->iconSize().height() + 4 * list_->spacing() + 2 * list_->frameWidth());
  layout->addWidget(list_, 1);
  auto* row = new QHBoxLayout;
  reverse_ = new QPushButton("Reverse", this);
  reverse_->setToolTip("Reverse the selected stroke's direction (root <-> tip); R on the canvas");
  delete_ = new QPushButton("Delete", this);
  delete_->setToolTip("Delete the selected stroke; Del on the canvas");
  clear_ = new QPushButton("Clear all", this);
  clear_->setToolTip("Delete every stroke (one undo step)");
  for (QPushButton* b : {reverse_, delete_, clear_}) row->addWidget(b);
  layout->addLayout(row);
  auto* statusRow = new QHBoxLayout;
  status_ = new QLabel("Draw strokes on the photo with the guide pen (P).", this);
  status_->setObjectName("strokeStatus");
  status_->setWordWrap(true);
  update_ = new QPushButton("Update", this);
  update_->setObjectName("updateResult");
  update_->setToolTip("Recompute the combined hairstyle for the current strokes and camera");
  update_->hide();
  statusRow->addWidget(status_, 1);
  statusRow->addWidget(update_);
  layout->addLayout(statusRow);
  connect(list_, &QListWidget::currentRowChanged, this, [this](int r) {
    if (!filling_) emit strokeSelected(r);
    reverse_->setEnabled(r >= 0);
    delete_->setEnabled(r >= 0);
  });
  connect(reverse_, &QPushButton::clicked, this, [this] { if (list_->currentRow() >= 0) emit reverseRequested(list_->currentRow()); });
  connect(delete_, &QPushButton::clicked, this, [this] { if (list_->currentRow() >= 0) emit deleteRequested(list_->currentRow()); });
  connect(clear_, &QPushButton::clicked, this, &StrokePanel::clearRequested);
  connect(update_, &QPushButton::clicked, this, &StrokePanel::updateRequested);
  reverse_->setEnabled(false);
  delete_->setEnabled(false);
  clear_->setEnabled(false);
}

void StrokePanel::setEntries(const QVector<StrokePanelEntry>& entries) {
  filling_ = true;
  const int current = list_->currentRow();
  list_->clear();
  for (const StrokePanelEntry& e : entries) {
    QPixmap icon = QPixmap::fromImage(e.thumbnail);
    if (!icon.isNull()) {
      // The label colour as a bar on the thumbnail's left edge.
      QPainter p(&icon);
      p.fillRect(QRect(0, 0, 5, icon.height()), e.color);
    }
    if (!icon.isNull() && e.notFollowed) {
      // A red frame and corner mark: the result does not follow this stroke.
      QPainter p(&icon);
      p.setPen(QPen(QColor(235, 64, 52), 3));
      p.drawRect(QRect(1, 1, icon.width() - 3, icon.height() - 3));
      p.setBrush(QColor(235, 64, 52));
      p.drawEllipse(QRect(icon.width() - 20, 4, 15, 15));
    }
    const QString text = e.title + "\n" + e.detail + (e.notFollowed ? "\n" + e.checkText : QString());
    auto* item = new QListWidgetItem(QIcon(icon), text, list_);
    item->setToolTip(text);
    item->setForeground(e.notFollowed ? QColor(255, 128, 118) : QColor(222, 225, 229));
    item->setData(Qt::UserRole, e.notFollowed);
  }
  list_->setCurrentRow(std::min(current, int(entries.size()) - 1));
  clear_->setEnabled(!entries.isEmpty());
  filling_ = false;
}

int StrokePanel::count() const { return list_->count(); }

void StrokePanel::setSelected(int index) {
  filling_ = true;
  list_->setCurrentRow(index);
  filling_ = false;
}

int StrokePanel::selected() const { return list_->currentRow(); }

void StrokePanel::setStatus(const QString& text, bool stale) {
  status_->setText(text);
  update_->setVisible(stale);
}

QString StrokePanel::statusText() const { return status_->text(); }

bool StrokePanel::isMarkedNotFollowed(int index) const {
  const QListWidgetItem* item = list_->item(index);
  return item && item->data(Qt::UserRole).toBool();
}

}  // namespace hairdig
