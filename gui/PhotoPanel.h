// PhotoPanel: the widgets of the Photo dock (photo workflow, gui/PhotoWorkspace): the photo's size
// and file, New synthetic photo; the head alignment's state with Align automatically and by hand;
// the hair mask's brush (radius, add / subtract), Estimate, Clear and Apply cut with the cut's
// report; Finish strands; the hairstyle database in use (quick or default). It shows what the
// workspace tells it and reports the user's requests by signal.
#pragma once

#include <QWidget>

class QLabel;
class QPushButton;
class QRadioButton;
class QSpinBox;

namespace hairdig {

class PhotoPanel : public QWidget {
  Q_OBJECT

 public:
  // brushRadius: the canvas's brush radius at start (photo pixels); defaultStyles: the number of
  // styles of the built-in database (its button says how many examples, mirrors included).
  PhotoPanel(double brushRadius, std::size_t defaultStyles, QWidget* parent = nullptr);

  void setPhotoInfo(const QString& text, const QString& toolTip);
  void setAlignInfo(const QString& text);
  void setDatabaseInfo(const QString& text);
  QString cutInfo() const;
  void setCutInfo(const QString& text);
  // Enabled states of the buttons that need a photo / a result / a mask.
  void setAvailable(bool align, bool estimate, bool cut, bool finish);

 signals:
  void newPhotoRequested();
  void alignRequested();
  void alignByHandRequested();
  void brushRadiusChanged(int px);
  void subtractToggled(bool on);
  void estimateMaskRequested();
  void clearMaskRequested();
  void cutRequested();
  void finishRequested();
  void quickDatabaseRequested();
  void defaultDatabaseRequested();

 private:
  QWidget* createPhotoBox();
  QWidget* createAlignBox();
  QWidget* createCutBox(double brushRadius);
  QWidget* createDatabaseBox(std::size_t defaultStyles);

  QLabel* photoInfo_ = nullptr;
  QLabel* alignInfo_ = nullptr;
  QLabel* databaseInfo_ = nullptr;
  QLabel* cutInfo_ = nullptr;
  QSpinBox* brushSize_ = nullptr;
  QRadioButton* addMode_ = nullptr;
  QRadioButton* subtractMode_ = nullptr;
  QPushButton* alignButton_ = nullptr;
  QPushButton* cutButton_ = nullptr;
  QPushButton* finishButton_ = nullptr;
  QPushButton* estimateButton_ = nullptr;
};

}  // namespace hairdig
