// MainWindow: the application window (MVC: the Document is the model, the viewport and panels
// are views observing it, every edit is a Command pushed through the UndoAdapter).
//   centre   Viewport3D (head, strands, clouds; orbit / pan / zoom; presets; click to pick)
//   docks    Layers (visibility, colour mode, opacity), Properties (the picked strand / point),
//            Head (fit + nudge), Capture (databases, run, vote inspection), History (QUndoView)
//   menus    File (new, new from example, open, recent, save, save as, import, export, save
//            pipeline, quit), Edit (undo / redo), View (presets, framing, colour, panels),
//            Capture (new from example, load scan, fit head, run capture)
//   status   job stage text, progress bar and Cancel; strand / point counts; frame time
// The workflows are workspaces beside the window (CaptureWorkspace, PhotoWorkspace,
// BraidWorkspace) that see it only as a WorkspaceHost.
// Long work (generation, file I/O, fitting, capture) runs on a worker thread through JobRunner;
// results are applied on the GUI thread when the job succeeds, so Cancel leaves the document as
// it was. An Autosaver writes a recovery project; a stale one found at start-up is offered back.
#pragma once

#include "algorithms/pipeline/CaptureRunArgs.h"
#include "gui/Autosaver.h"
#include "gui/DemoScene.h"
#include "gui/ExampleScene.h"
#include "gui/WorkspaceHost.h"
#include "model/Document.h"

#include <QList>
#include <QMainWindow>
#include <QPointer>
#include <QStringList>

#include <functional>
#include <memory>

class QAction;
class QLabel;
class QMenu;
class QDockWidget;
class QProgressBar;
class QSplitter;
class QToolButton;
class QTreeWidget;
class QUndoView;

namespace hairdig {

class BraidWorkspace;
class CapturePanel;
class CaptureWorkspace;
class Command;
class DocumentScene;
class HeadPanel;
class HighlightOverlay;
class JobRunner;
class LayersPanel;
class PhotoWorkspace;
class PropertiesPanel;
class RecentFiles;
class RightDockColumn;
class StatusReadouts;
class UndoAdapter;
class UndoStack;
class Viewport3D;
struct PickHit;

struct MainWindowOptions {
  bool loadDemoScene = true;          // start with the default head and a synthetic hairstyle
  bool generateInBackground = true;   // false: generate the hairstyle in the constructor (tests)
  DemoSceneOptions demo;              // strands, preset and seed of the start-up hairstyle
  QString recoveryDir;                // autosave folder; empty = <AppLocalDataLocation>/recovery
  AutosaveOptions autosave;
  bool offerRecovery = true;          // look for a stale recovery file at start-up
  // Asked whether to restore a stale recovery file (its path); empty = a message box.
  std::function<bool(const QString&)> askRestore;
  bool confirmDiscard = true;         // ask before discarding unsaved edits (false in tests)
};

class MainWindow : public QMainWindow, public WorkspaceHost {
  Q_OBJECT

 public:
  explicit MainWindow(MainWindowOptions options = {}, QWidget* parent = nullptr);
  ~MainWindow() override;

  Document& document() override { return *doc_; }
  Viewport3D* viewport() const override { return viewport_; }
  UndoAdapter* undoAdapter() const { return undo_.get(); }
  JobRunner* jobs() const override { return jobs_; }
  LayersPanel* layersPanel() const { return layersPanel_; }
  HeadPanel* headPanel() const { return headPanel_; }
  CapturePanel* capturePanel() const { return capturePanel_; }
  QTreeWidget* propertiesTree() const;
  Autosaver* autosaver() const { return autosaver_; }
  QAction* captureAction() const { return captureAction_; }
  DocumentScene* documentScene() const override { return scene_.get(); }
  HighlightOverlay* highlightOverlay() const override { return overlay_.get(); }
  // The central area: a horizontal splitter holding the 3-D viewport; workspaces may add views
  // (the photo canvas) beside it.
  QSplitter* centralSplitter() const { return centralSplitter_; }
  PhotoWorkspace* photoWorkspace() const { return photoWorkspace_; }
  BraidWorkspace* braidWorkspace() const { return braidWorkspace_; }

  // WorkspaceHost: what the workspaces (gui/PhotoWorkspace, gui/BraidWorkspace) may use.
  void pushCommand(std::unique_ptr<Command> command) override;
  void pushLayers(std::vector<Layer> layers, const std::string& text, const std::vector<PipelineStep>& newSteps = {}) override;
  void showMessage(const QString& text) override { setMessage(text); }
  void markDocumentClean() override;
  QDockWidget* addPanel(const QString& title, const char* objectName, QWidget* widget, Qt::DockWidgetArea area) override;
  QDockWidget* panel(const char* objectName) const override;
  void tabifyPanels(QDockWidget* first, QDockWidget* second) override { tabifyDockWidget(first, second); }
  QMenu* addMenu(const QString& title) override;
  void addCentralView(QWidget* view) override;
  void setCentralViewShare(QWidget* view, double share) override;
  QWidget* hostWidget() override { return this; }
  QAction* fitHeadAction() const { return fitAction_; }
  // True while a background job runs.
  bool isBusy() const override;
  // The status-bar texts (message of the running job; layer counts).
  QString statusMessage() const;
  QString countsText() const;
  QString projectPath() const { return projectPath_; }

  // The actions of the menus, callable directly (tests, scripts). Each returns false when it
  // could not start (another job runs); the result arrives with jobFinished().
  bool newFromExample(const ExampleSceneOptions& options);
  bool openProject(const QString& path);
  bool saveProjectTo(const QString& path);
  bool importFiles(const QStringList& paths);
  bool exportLayerTo(LayerId id, const QString& path);
  bool fitHead();
  // Runs the capture on the visible scan with the Capture panel's databases and the head layer's
  // placement; `args` are the other `hairdig capture` arguments (defaults: the command's).
  bool runCapture(const CaptureRunArgs& args = {});
  // Writes the document's pipeline steps as a `hairdig run` script; false (status message) on error.
  bool savePipelineTo(const QString& path);
  // Selects what pickNearest finds at a viewport position (logical pixels); false when nothing.
  bool pickAt(QPointF position);
  void clearDocument() override;

 signals:
  // The start-up hairstyle was added to the document (or failed; then the message says why).
  void demoSceneReady();
  // A background job ended (ok = false on failure or cancel).
  void jobFinished(bool ok, const QString& message);

 protected:
  void closeEvent(QCloseEvent* e) override;
  void dragEnterEvent(QDragEnterEvent* e) override;
  void dropEvent(QDropEvent* e) override;
  void showEvent(QShowEvent* e) override;

 private:
  void createDocks();
  void createActions();
  void createStatusBar();
  void loadDemoScene();
  void addDemoHead(std::shared_ptr<const HeadModel> head);
  void addDemoHairstyle(std::shared_ptr<const Hairstyle> style);
  void updateCounts();
  void updateFocus();   // camera framing aims at hair, clouds and the head above the shoulders
  void updateTitle();
  void updateActions();
  void setMessage(const QString& text);
  void showPick(const PickHit& hit);
  void clearPick();
  bool maybeDiscard();
  void offerRecovery();
  void replaceDocument(Document& loaded, const QString& path);

  // File menu handlers with dialogs.
  void onOpen();
  void onSave();
  void onSaveAs();
  void onImport();
  void onExport(LayerId id);
  void onSavePipeline();
  void onNewFromExample();
  void onLoadScan();

  MainWindowOptions options_;
  std::unique_ptr<Document> doc_;
  std::unique_ptr<UndoStack> undoModel_;
  std::unique_ptr<UndoAdapter> undo_;
  Viewport3D* viewport_ = nullptr;
  std::unique_ptr<DocumentScene> scene_;
  std::unique_ptr<HighlightOverlay> overlay_;
  JobRunner* jobs_ = nullptr;
  Autosaver* autosaver_ = nullptr;
  int docObserver_ = 0;
  LayersPanel* layersPanel_ = nullptr;
  HeadPanel* headPanel_ = nullptr;
  CapturePanel* capturePanel_ = nullptr;
  CaptureWorkspace* capture_ = nullptr;
  RightDockColumn* rightColumn_ = nullptr;
  PropertiesPanel* properties_ = nullptr;
  QUndoView* undoView_ = nullptr;
  RecentFiles* recent_ = nullptr;
  QMenu* panelsMenu_ = nullptr;
  QAction* captureAction_ = nullptr;
  QAction* fitAction_ = nullptr;
  QAction* saveAction_ = nullptr;
  StatusReadouts* status_ = nullptr;
  QString projectPath_;
  QSplitter* centralSplitter_ = nullptr;
  PhotoWorkspace* photoWorkspace_ = nullptr;
  BraidWorkspace* braidWorkspace_ = nullptr;
  bool shownOnce_ = false;
};

}  // namespace hairdig
