// BraidPanel: the widgets of the Braid dock (chapter 4 workflow, gui/BraidWorkspace): the example
// type and New example, the scan the lines are drawn on, the three scale-line rows (draw toggle
// coloured like its line, length, Clear), the patch types to fit with tail patches, the fitting
// size (random starts per patch, output strands), Fit braid, the result summary and the table of
// candidate patches. It only shows state and reports the user's requests by signal; the workspace
// decides what they do.
#pragma once

#include "algorithms/braid/BraidModel.h"

#include <QWidget>

#include <array>
#include <vector>

class QCheckBox;
class QComboBox;
class QLabel;
class QPushButton;
class QSpinBox;
class QToolButton;
class QTreeWidget;

namespace hairdig {

struct BraidCandidateInfo;
struct BraidFitOutput;

// The patch types the panel offers, in its order, and their labels.
constexpr int kBraidPanelTypes = 4;
BraidType braidPanelType(int index);
const char* braidPanelTypeLabel(int index);

// The fitting result as a two-column HTML form (what / how much), one short row per count.
QString braidResultHtml(const BraidFitOutput& out);

class BraidPanel : public QWidget {
  Q_OBJECT

 public:
  explicit BraidPanel(QWidget* parent = nullptr);

  int exampleTypeIndex() const;
  void setExampleTypeIndex(int index);
  QComboBox* scanCombo() const { return scanCombo_; }

  // Scale-line rows: the drawn length (nullopt-like: negative = not drawn) and the checked row.
  void setLineLength(int axis, float mm);
  void setDrawChecked(int axis);   // -1 = none

  std::vector<BraidType> patchTypes() const;
  void setPatchTypes(const std::vector<BraidType>& types);
  bool tailPatches() const;
  int starts() const;
  int strands() const;
  void setFitSize(int starts, int strands);
  void setFitAvailable(const QString& whyNot);   // empty = available
  bool fitAvailable() const;
  QString fitToolTip() const;

  void setResultText(const QString& text, bool error = false);
  // The candidate table (colour swatch = label colour); empty clears it.
  void setCandidates(const std::vector<BraidCandidateInfo>& candidates);
  int candidateRows() const;
  QTreeWidget* candidateTree() const { return candidateTree_; }

 signals:
  void newExampleRequested(int typeIndex);
  void drawToggled(int axis, bool on);
  void clearLineRequested(int axis);
  void patchTypesChanged();
  void fitRequested();
  void candidateChosen(int label);

 private:
  QWidget* createLines();
  QWidget* createTypes();
  QWidget* createFitting();
  void createCandidateTree();

  QComboBox* exampleType_ = nullptr;
  QComboBox* scanCombo_ = nullptr;
  std::array<QToolButton*, 3> drawButtons_{};
  std::array<QLabel*, 3> lengthLabels_{};
  std::array<QToolButton*, 3> clearButtons_{};
  std::array<QCheckBox*, kBraidPanelTypes> typeBoxes_{};
  QCheckBox* tails_ = nullptr;
  QSpinBox* starts_ = nullptr;
  QSpinBox* strands_ = nullptr;
  QPushButton* fitButton_ = nullptr;
  QLabel* resultLabel_ = nullptr;
  QTreeWidget* candidateTree_ = nullptr;
};

}  // namespace hairdig
