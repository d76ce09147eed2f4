// CapturePanel: the chapter 3 controls and the vote inspector. Top: the example databases to use
// (the 18 Super-Helix databases of Sec. 3.3, by natural curvature kappa1^0 and stiffness k) and
// "Run capture". Bottom: an example-strand chooser and the VotePlot of that example's votes
// (PCA of the 7-D transforms, mean-shift modes); choosing a mode emits modeSelected so the window
// highlights the mode's cover strands and the transformed example in 3-D. The inspection data is a
// view-side copy of the last capture run (it is not part of the Document).
#pragma once

#include "gui/VotePlot.h"
#include "model/Hairstyle.h"

#include <QWidget>

#include <vector>

class QComboBox;
class QLabel;
class QListWidget;
class QPushButton;

namespace hairdig {

struct ExampleVotes {
  QString name;                                // "example 12 (kappa 0.02, k 1.5, L 300 mm)"
  VotePlotData plot;
  std::vector<Hairstyle> modeCoverStrands;     // per mode: the cover strands whose votes formed it
  std::vector<Hairstyle> modeExample;          // per mode: the example strand under the mode's transform
};

class CapturePanel : public QWidget {
  Q_OBJECT

 public:
  explicit CapturePanel(QWidget* parent = nullptr);

  QPushButton* runButton() const { return run_; }
  QListWidget* databaseList() const { return databases_; }
  QComboBox* exampleChooser() const { return examples_; }
  VotePlot* plot() const { return plot_; }
  // Indices (into thesisDatabaseParameters()) of the checked databases.
  std::vector<int> selectedDatabases() const;
  void setInspection(std::vector<ExampleVotes> examples, const QString& summary);
  const std::vector<ExampleVotes>& inspection() const { return examples_data_; }
  void setRunAvailable(bool available, const QString& whyNot);
  void selectExample(int index);

 signals:
  void runRequested();
  // mode = -1 when the selection was cleared (another example chosen).
  void modeSelected(int example, int mode);

 private:
  QListWidget* databases_ = nullptr;
  QPushButton* run_ = nullptr;
  QLabel* summary_ = nullptr;
  QComboBox* examples_ = nullptr;
  VotePlot* plot_ = nullptr;
  std::vector<ExampleVotes> examples_data_;
};

}  // namespace hairdig
