// VotePlot: the 2-D scatter of one example strand's votes (thesis Fig. 3.6): every vote is a 7-D
// similarity transform, shown by its projection on the first two principal components, coloured
// by the mean-shift mode it converged to (grey = none); modes are drawn as numbered rings sized by
// their support, numbered where the number has room. Clicking near a mode selects it (modeClicked); the selected mode is outlined.
#pragma once

#include <Eigen/Core>

#include <QWidget>

#include <vector>

namespace hairdig {

struct VotePlotData {
  QString title;                          // e.g. "example 12: 340 votes, 3 modes"
  std::vector<Eigen::Vector2f> votes;     // PCA coordinates of the votes
  std::vector<int> voteMode;              // per vote: mode index or -1 (empty = all -1)
  std::vector<Eigen::Vector2f> modes;     // PCA coordinates of the modes
  std::vector<float> modeSupport;         // per mode: votes (or weight) that converged to it
};

class VotePlot : public QWidget {
  Q_OBJECT

 public:
  explicit VotePlot(QWidget* parent = nullptr);
  void setData(VotePlotData data);
  const VotePlotData& data() const { return data_; }
  void setSelectedMode(int mode);
  int selectedMode() const { return selected_; }
  // Widget position of a mode (tests click there); (-1, -1) when out of range.
  QPointF modePosition(int mode) const;
  // The mode numbers drawn and where (widget coordinates): the selected mode first, then the others
  // by falling support, each above, below, right or left of its ring, wherever it overlaps no label
  // placed before it, inside the plot frame; modes without room (or beyond the strongest kLabelledModes when crowded)
  // stay unnumbered but clickable.
  struct ModeLabel {
    int mode = -1;
    QRectF rect;
  };
  std::vector<ModeLabel> modeLabels() const;
  static constexpr std::size_t kLabelledModes = 10;
  QSize sizeHint() const override { return {320, 260}; }
  QSize minimumSizeHint() const override { return {200, 160}; }

 signals:
  void modeClicked(int mode);

 protected:
  void paintEvent(QPaintEvent*) override;
  void mousePressEvent(QMouseEvent* e) override;

 private:
  QRectF plotRect() const;
  QPointF toWidget(const Eigen::Vector2f& p) const;
  double ringRadius(std::size_t mode) const;

  VotePlotData data_;
  Eigen::Vector2f lo_ = Eigen::Vector2f(-1, -1), hi_ = Eigen::Vector2f(1, 1);
  int selected_ = -1;
};

// The colour of mode i in the plot and in 3-D highlights.
Eigen::Vector3f modeColor(int mode);

}  // namespace hairdig
