#include "gui/VotePlot.h"

#include <QFontMetricsF>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <functional>
#include <cmath>

namespace hairdig {

Eigen::Vector3f modeColor(int mode) {
  static const Eigen::Vector3f palette[8] = {{0.98f, 0.62f, 0.15f}, {0.30f, 0.75f, 0.98f}, {0.55f, 0.90f, 0.35f},
                                             {0.95f, 0.40f, 0.60f}, {0.75f, 0.60f, 0.98f}, {0.98f, 0.88f, 0.30f},
                                             {0.35f, 0.90f, 0.80f}, {0.98f, 0.50f, 0.40f}};
  if (mode < 0) return {0.55f, 0.57f, 0.60f};
  return palette[mode % 8];
}

namespace {
QColor qcolor(const Eigen::Vector3f& c, int alpha = 255) {
  return QColor::fromRgbF(c.x(), c.y(), c.z(), alpha / 255.f);
}
}  // namespace

VotePlot::VotePlot(QWidget* parent) : QWidget(parent) {
  setObjectName("votePlot");
  setMouseTracking(false);
  setToolTip("Votes of the chosen example strand in the first two principal components of the 7-D "
             "transformation space; rings are mean-shift modes. Click a ring to show its cover strands.");
}

void VotePlot::setData(VotePlotData data) {
  data_ = std::move(data);
  selected_ = -1;
  lo_ = Eigen::Vector2f::Constant(1e30f);
  hi_ = -lo_;
  for (const auto& p : data_.votes) lo_ = lo_.cwiseMin(p), hi_ = hi_.cwiseMax(p);
  for (const auto& p : data_.modes) lo_ = lo_.cwiseMin(p), hi_ = hi_.cwiseMax(p);
  if (!(lo_.x() <= hi_.x())) lo_ = Eigen::Vector2f(-1, -1), hi_ = Eigen::Vector2f(1, 1);
  const Eigen::Vector2f pad = ((hi_ - lo_) * 0.08f).cwiseMax(Eigen::Vector2f::Constant(1e-3f));
  lo_ -= pad;
  hi_ += pad;
  update();
}

void VotePlot::setSelectedMode(int mode) {
  selected_ = mode;
  update();
}

QRectF VotePlot::plotRect() const { return QRectF(44, 28, std::max(10, width() - 56), std::max(10, height() - 60)); }

QPointF VotePlot::toWidget(const Eigen::Vector2f& p) const {
  const QRectF r = plotRect();
  const float sx = (p.x() - lo_.x()) / std::max(1e-9f, hi_.x() - lo_.x());
  const float sy = (p.y() - lo_.y()) / std::max(1e-9f, hi_.y() - lo_.y());
  return {r.left() + sx * r.width(), r.bottom() - sy * r.height()};
}

QPointF VotePlot::modePosition(int mode) const {
  if (mode < 0 || std::size_t(mode) >= data_.modes.size()) return {-1, -1};
  return toWidget(data_.modes[std::size_t(mode)]);
}

void VotePlot::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  p.fillRect(rect(), QColor(30, 32, 36));
  const QRectF r = plotRect();
  p.setPen(QColor(70, 74, 82));
  p.setBrush(QColor(22, 24, 27));
  p.drawRect(r);
  // Grid and axis labels.
  p.setPen(QPen(QColor(52, 56, 62), 1, Qt::DotLine));
  for (int i = 1; i < 4; ++i) {
    p.drawLine(QPointF(r.left() + r.width() * i / 4, r.top()), QPointF(r.left() + r.width() * i / 4, r.bottom()));
    p.drawLine(QPointF(r.left(), r.top() + r.height() * i / 4), QPointF(r.right(), r.top() + r.height() * i / 4));
  }
  p.setPen(QColor(200, 204, 210));
  QFont f = font();
  f.setBold(true);
  p.setFont(f);
  p.drawText(QRectF(0, 4, width(), 20), Qt::AlignHCenter | Qt::AlignVCenter,
             data_.title.isEmpty() ? QString("no votes yet: run capture") : data_.title);
  f.setBold(false);
  p.setFont(f);
  p.setPen(QColor(150, 155, 162));
  p.drawText(QRectF(r.left(), r.bottom() + 4, r.width(), 18), Qt::AlignHCenter, "principal component 1");
  p.save();
  p.translate(14, r.center().y());
  p.rotate(-90);
  p.drawText(QRectF(-r.height() / 2, -9, r.height(), 18), Qt::AlignHCenter, "principal component 2");
  p.restore();
  if (data_.votes.empty() && data_.modes.empty()) return;

  p.setClipRect(r);
  p.setPen(Qt::NoPen);
  for (std::size_t i = 0; i < data_.votes.size(); ++i) {
    const int m = i < data_.voteMode.size() ? data_.voteMode[i] : -1;
    const bool dim = selected_ >= 0 && m != selected_;
    p.setBrush(qcolor(modeColor(m), dim ? 70 : 190));
    p.drawEllipse(toWidget(data_.votes[i]), 2.4, 2.4);
  }
  for (std::size_t m = 0; m < data_.modes.size(); ++m) {
    const QPointF c = toWidget(data_.modes[m]);
    const bool sel = int(m) == selected_;
    const double radius = ringRadius(m);
    p.setBrush(Qt::NoBrush);
    p.setPen(QPen(sel ? QColor(255, 255, 255) : qcolor(modeColor(int(m))), sel ? 3.0 : 2.0));
    p.drawEllipse(c, radius, radius);
  }
  p.setClipping(false);
  for (const ModeLabel& l : modeLabels()) {
    p.setPen(Qt::NoPen);
    p.setBrush(QColor(22, 24, 27, 200));
    p.drawRoundedRect(l.rect, 3, 3);
    p.setPen(l.mode == selected_ ? QColor(255, 255, 255) : QColor(235, 238, 242));
    p.drawText(l.rect, Qt::AlignCenter, QString::number(l.mode + 1));
  }
}

double VotePlot::ringRadius(std::size_t mode) const {
  float maxSupport = 1.f;
  for (float s : data_.modeSupport) maxSupport = std::max(maxSupport, s);
  const bool crowded = data_.modes.size() > kLabelledModes;
  const float s = mode < data_.modeSupport.size() ? data_.modeSupport[mode] : 1.f;
  // Many modes: weak rings shrink so the plot stays readable.
  return (crowded ? 3.0 : 7.0) + (crowded ? 11.0 : 9.0) * std::sqrt(s / maxSupport);
}

std::vector<VotePlot::ModeLabel> VotePlot::modeLabels() const {
  std::vector<int> order(data_.modes.size());
  for (std::size_t m = 0; m < order.size(); ++m) order[m] = int(m);
  auto support = [this](int m) { return std::size_t(m) < data_.modeSupport.size() ? data_.modeSupport[std::size_t(m)] : 1.f; };
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    if ((a == selected_) != (b == selected_)) return a == selected_;
    return support(a) > support(b);
  });
  const QFontMetricsF fm(font());
  const QRectF bounds = plotRect().adjusted(-2, -2, 2, 2);   // inside the frame: clear of the title and axes
  std::vector<ModeLabel> out;
  std::size_t unselected = 0;
  for (int m : order) {
    if (m != selected_ && unselected >= kLabelledModes) continue;
    const QPointF c = toWidget(data_.modes[std::size_t(m)]);
    const double radius = ringRadius(std::size_t(m));
    const QString text = QString::number(m + 1);
    const double w = fm.horizontalAdvance(text) + 6.0, h = fm.height() + 1.0;
    const QRectF candidates[4] = {QRectF(c.x() - w / 2, c.y() - radius - h - 1, w, h),
                                  QRectF(c.x() - w / 2, c.y() + radius + 1, w, h),
                                  QRectF(c.x() + radius + 2, c.y() - h / 2, w, h),
                                  QRectF(c.x() - radius - 2 - w, c.y() - h / 2, w, h)};
    for (const QRectF& r : candidates) {
      if (!bounds.contains(r)) continue;
      const bool free = std::none_of(out.begin(), out.end(), [&r](const ModeLabel& l) { return l.rect.intersects(r); });
      if (!free) continue;
      out.push_back({m, r});
      if (m != selected_) ++unselected;
      break;
    }
  }
  return out;
}

void VotePlot::mousePressEvent(QMouseEvent* e) {
  int best = -1;
  double bestD = 24.0;
  for (std::size_t m = 0; m < data_.modes.size(); ++m) {
    const QPointF d = toWidget(data_.modes[m]) - e->position();
    const double dist = std::hypot(d.x(), d.y());
    if (dist < bestD) bestD = dist, best = int(m);
  }
  if (best >= 0) {
    setSelectedMode(best);
    emit modeClicked(best);
  }
  e->accept();
}

}  // namespace hairdig
