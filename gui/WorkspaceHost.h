// WorkspaceHost: what a workspace (gui/PhotoWorkspace, gui/BraidWorkspace) and its panels may ask
// of the window that holds them, and nothing more. The workspaces see the document, the 3-D view
// and the background jobs, push their edits through the undo stack and report in the status bar;
// they place their docks, menu and central views through these calls instead of reaching into
// the QMainWindow, so a workspace can be read (and tested) without the window's internals.
// MainWindow implements it.
#pragma once

#include "model/Document.h"
#include "model/Layer.h"

#include <QString>
#include <Qt>

#include <memory>
#include <string>
#include <vector>

class QDockWidget;
class QMenu;
class QWidget;

namespace hairdig {

class Command;
class DocumentScene;
class HighlightOverlay;
class JobRunner;
class Viewport3D;

class WorkspaceHost {
 public:
  virtual ~WorkspaceHost() = default;

  // The model and its views.
  virtual Document& document() = 0;
  virtual Viewport3D* viewport() const = 0;
  virtual DocumentScene* documentScene() const = 0;
  virtual HighlightOverlay* highlightOverlay() const = 0;
  // Background work: one job at a time, progress and Cancel in the status bar.
  virtual JobRunner* jobs() const = 0;
  virtual bool isBusy() const = 0;

  // Edits: one command through the undo stack; new layers (and pipeline steps) as one undoable edit.
  virtual void pushCommand(std::unique_ptr<Command> command) = 0;
  virtual void pushLayers(std::vector<Layer> layers, const std::string& text, const std::vector<PipelineStep>& newSteps = {}) = 0;
  // A new document (the workspace fills it): empty, no undo history, nothing unsaved.
  virtual void clearDocument() = 0;
  // The document as it is now counts as unmodified (after a workspace filled a new document).
  virtual void markDocumentClean() = 0;
  virtual void showMessage(const QString& text) = 0;

  // Layout: a dock panel (listed in View > Panels), a dock of the window by object name, two
  // docks sharing one tab group, a top-level menu, a view left of the 3-D viewport and its share
  // of the central area's width, and the window as a widget (parent of dialogs and workspaces).
  virtual QDockWidget* addPanel(const QString& title, const char* objectName, QWidget* widget, Qt::DockWidgetArea area) = 0;
  virtual QDockWidget* panel(const char* objectName) const = 0;
  virtual void tabifyPanels(QDockWidget* first, QDockWidget* second) = 0;
  virtual QMenu* addMenu(const QString& title) = 0;
  virtual void addCentralView(QWidget* view) = 0;
  virtual void setCentralViewShare(QWidget* view, double share) = 0;
  virtual QWidget* hostWidget() = 0;
};

}  // namespace hairdig
