#include "gui/CapturePanel.h"

#include "algorithms/capture/ExampleDatabase.h"

#include <QComboBox>
#include <QGroupBox>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QVBoxLayout>

namespace hairdig {

CapturePanel::CapturePanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(6, 6, 6, 6);

  auto* dbBox = new QGroupBox("Example databases (Sec. 3.3)", this);
  auto* dbLayout = new QVBoxLayout(dbBox);
  databases_ = new QListWidget(dbBox);
  databases_->setObjectName("databaseList");
  databases_->setToolTip("Super-Helix example databases by natural curvature kappa1^0 (1/mm) and stiffness k; "
                         "tick the ones the capture may draw examples from");
  int i = 0;
  for (const ExampleDatabaseParams& p : thesisDatabaseParameters()) {
    auto* item = new QListWidgetItem(QString("curvature %1 /mm, stiffness %2").arg(p.kappa1Rest, 0, 'f', 2).arg(p.stiffness, 0, 'f', 1),
                                     databases_);
    item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
    item->setCheckState(Qt::Checked);
    item->setData(Qt::UserRole, i++);
  }
  databases_->setMaximumHeight(130);
  dbLayout->addWidget(databases_);
  run_ = new QPushButton("Run capture", dbBox);
  run_->setObjectName("runCaptureButton");
  dbLayout->addWidget(run_);
  connect(run_, &QPushButton::clicked, this, &CapturePanel::runRequested);
  layout->addWidget(dbBox);

  auto* voteBox = new QGroupBox("Votes of an example strand (Fig. 3.6)", this);
  auto* voteLayout = new QVBoxLayout(voteBox);
  summary_ = new QLabel("No capture run yet.", voteBox);
  summary_->setObjectName("captureSummary");
  summary_->setWordWrap(true);
  voteLayout->addWidget(summary_);
  examples_ = new QComboBox(voteBox);
  examples_->setObjectName("exampleChooser");
  examples_->setEnabled(false);
  examples_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);   // never widens the dock
  examples_->setMinimumContentsLength(24);
  examples_->setToolTip("The examples with the most votes; in brackets their example database (c = curvature /mm, k = stiffness)");
  voteLayout->addWidget(examples_);
  plot_ = new VotePlot(voteBox);
  voteLayout->addWidget(plot_, 1);
  layout->addWidget(voteBox, 1);

  connect(examples_, &QComboBox::currentIndexChanged, this, [this](int idx) {
    if (idx < 0 || std::size_t(idx) >= examples_data_.size()) {
      plot_->setData({});
      return;
    }
    plot_->setData(examples_data_[std::size_t(idx)].plot);
    emit modeSelected(idx, -1);
  });
  connect(plot_, &VotePlot::modeClicked, this, [this](int mode) { emit modeSelected(examples_->currentIndex(), mode); });
}

std::vector<int> CapturePanel::selectedDatabases() const {
  std::vector<int> out;
  for (int i = 0; i < databases_->count(); ++i)
    if (databases_->item(i)->checkState() == Qt::Checked) out.push_back(databases_->item(i)->data(Qt::UserRole).toInt());
  return out;
}

void CapturePanel::setInspection(std::vector<ExampleVotes> examples, const QString& summary) {
  examples_data_ = std::move(examples);
  summary_->setText(summary);
  const QSignalBlocker block(examples_);
  examples_->clear();
  for (const ExampleVotes& e : examples_data_) {
    examples_->addItem(e.name);
    examples_->setItemData(examples_->count() - 1, e.name, Qt::ToolTipRole);
  }
  examples_->setEnabled(!examples_data_.empty());
  examples_->setCurrentIndex(examples_data_.empty() ? -1 : 0);
  plot_->setData(examples_data_.empty() ? VotePlotData{} : examples_data_.front().plot);
}

void CapturePanel::selectExample(int index) { examples_->setCurrentIndex(index); }

void CapturePanel::setRunAvailable(bool available, const QString& whyNot) {
  run_->setEnabled(available);
  run_->setToolTip(available ? "Run the chapter 3 capture on the visible scan (background job, Cancel in the status bar)" : whyNot);
}

}  // namespace hairdig
