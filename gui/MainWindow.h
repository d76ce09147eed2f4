// MainWindow: the application window. The 3D viewport is the central widget; a File menu, a
// View menu with camera presets (also on a toolbar), and a status bar with the message of the
// running job (with a progress bar) and the strand / point counts of the visible layers.
// It owns the Document shown; at start-up it fills it with the demo scene (default head and a
// synthetic hairstyle), generated off the GUI thread so the window shows at once.
#pragma once

#include "gui/DemoScene.h"
#include "model/Document.h"

#include <QMainWindow>

#include <memory>

class QLabel;
class QProgressBar;

namespace hairdig {

class DocumentScene;
class UndoStack;
class Viewport3D;

struct MainWindowOptions {
  bool loadDemoScene = true;          // start with the default head and a synthetic hairstyle
  bool generateInBackground = true;   // false: generate the hairstyle in the constructor (tests)
  DemoSceneOptions demo;              // strands, preset and seed of the start-up hairstyle
};

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit MainWindow(MainWindowOptions options = {}, QWidget* parent = nullptr);
  ~MainWindow() override;

  Document& document() { return *doc_; }
  Viewport3D* viewport() const { return viewport_; }
  // True while a background job (the start-up hairstyle) is running.
  bool isBusy() const;
  // The status-bar texts (message of the running job; layer counts).
  QString statusMessage() const;
  QString countsText() const;

 signals:
  // The start-up hairstyle was added to the document (or failed; then the message says why).
  void demoSceneReady();

 private:
  void createActions();
  void loadDemoScene();
  void startDemoScene();   // head, then hairstyle, on a worker thread
  void addDemoHead(std::shared_ptr<const HeadModel> head);
  void addDemoHairstyle(std::shared_ptr<const Hairstyle> style);
  void updateCounts();
  void updateFocus();   // camera framing aims at hair, clouds and the head above the shoulders
  void setJobStatus(const QString& text, int percent);   // percent < 0 hides the bar

  MainWindowOptions options_;
  std::unique_ptr<Document> doc_;
  std::unique_ptr<UndoStack> undo_;
  Viewport3D* viewport_ = nullptr;
  std::unique_ptr<DocumentScene> scene_;
  int docObserver_ = 0;
  QLabel* messageLabel_ = nullptr;
  QLabel* countsLabel_ = nullptr;
  QLabel* frameLabel_ = nullptr;
  QProgressBar* progressBar_ = nullptr;
  struct Job;
  std::unique_ptr<Job> job_;
};

}  // namespace hairdig
