// PhotoWorkspace: the photo workflow of chapters 5 and 3.6 (issue 6): photo canvas with overlays, head alignment, strokes, ponytail (example) curves, cutting; its panels, menu and tools.
// It lives beside the window (created by it, parented to it) and sees it only as a WorkspaceHost:
// it talks to the document through WorkspaceHost::pushCommand, so every edit is undoable. Its
// widgets are a PhotoView (tool bar + canvas), a PhotoPanel and a StrokePanel; this class is the
// workflow's controller:
//   - the photo view (PhotoCanvas + its tool bar) sits left of the 3-D viewport in the central
//     splitter and is shown while the document has a photo;
//   - the photo is the first Photo layer with 3 or 4 channels; its CameraPhoto::camera is the head
//     alignment (absent = not aligned: a centred frontal guess is shown). Alignment edits replace
//     the camera (SetLayerDataCommand), one command per drag or per automatic alignment;
//   - the hair mask is a 1-channel Photo layer named "hair mask"; brush, lasso and "estimate"
//     edits replace it (one command per drag); with guide strokes, the preview is computed again
//     with the new mask (retrieval weighs it, as `hairdig single-view --mask` does) and merged
//     into the mask edit's undo step;
//   - strokes are the document's Stroke2D list (photoIndex = index among the non-mask photo
//     layers); every draw / move / reverse / delete / erase is a StrokeEditCommand, and the
//     combined hairstyle computed in the background for those strokes (JobRunner) is merged into
//     the same undo step (LayerUpdateCommand with the stroke edit's token) when it arrives;
//   - results: layers "combined hairstyle" (H_c, label colours) and "sketched examples"
//     (re-projected ponytail curves); Apply cut replaces the combined hairstyle's strands.
// The hairstyle database: setDatabase(), Photo > Database > quick (built in seconds), or the
// default database (loaded from ~/.cache/hairdig/hairstyles, built with progress on first use).
#pragma once

#include "gui/PhotoCanvas.h"
#include "gui/PhotoModeling.h"
#include "model/Layer.h"

#include <QElapsedTimer>
#include <QHash>
#include <QObject>
#include <QPointer>

#include <functional>
#include <map>
#include <memory>
#include <optional>

class QAction;
class QDockWidget;
class QToolBar;

namespace hairdig {

class WorkspaceHost;
class DatabaseLoader;
struct HeadAlignment;
struct LoadedDatabase;
class PhotoPanel;
class PhotoPresenter;
class PhotoView;
class StrokePanel;
struct HeadDepthMap;

class PhotoWorkspace : public QObject {
  Q_OBJECT

  friend class PhotoPresenter;   // the view side reads the controller's state

 public:
  explicit PhotoWorkspace(WorkspaceHost& window);
  ~PhotoWorkspace() override;

  WorkspaceHost& window() const { return host_; }   // the host (the main window)
  PhotoCanvas* canvas() const { return canvas_; }
  QWidget* view() const;
  StrokePanel* strokePanel() const { return strokePanel_; }
  QToolBar* toolBar() const;

  // The database the strokes retrieve from (null: the default one is loaded on the first stroke).
  // builtIn: it is the built-in default database, which `hairdig single-view` loads by itself;
  // any other one is written beside a saved pipeline (database.hdb) and passed with --db.
  void setDatabase(std::shared_ptr<const HairstyleDatabase> db, const QString& name, bool builtIn = false);
  std::shared_ptr<const HairstyleDatabase> database() const { return database_; }
  // The options of the single-view pipeline the preview and Finish strands run (tests use fewer
  // strands); a saved pipeline passes them to `hairdig single-view`. Resets the pipeline's stages.
  void setPipelineOptions(const SingleViewOptions& o);
  const SingleViewOptions& pipelineOptions() const { return pipelineOptions_; }
  void setSyntheticDefaults(const SyntheticPhotoOptions& o) { synthDefaults_ = o; }

  // Menu actions, callable directly (tests). Each returns false when it cannot start.
  bool newSyntheticPhoto(const SyntheticPhotoOptions& options);
  bool alignAutomatically();
  bool useQuickDatabase();
  bool useDefaultDatabase();
  // A database built with `hairdig database --from DIR` (.hdb), checked against the standard
  // head; a saved pipeline refers to the file.
  bool openDatabase(const QString& path);
  bool estimateMask();
  bool applyCut();
  // The whole of chapter 5 on the current photo, strokes, camera and mask (runSingleView: the
  // combination at full strand count, cut, Eq. 5.6 deformation, strand shapes) as the
  // "single-view strands" layer and a `single-view` pipeline step, one undo step.
  bool finishStrands();
  // Writes the files the recorded `single-view` steps read (strokes.json, camera.json, mask.png,
  // photo.png when the photo is not a file on disk, database.hdb when Finish strands used a
  // database other than the built-in one) into dir, from the current document. Returns the
  // names of the files written.
  std::vector<std::string> writePipelineInputs(const std::string& dir) const;
  // The result check of the last Finish strands while the document still shows its strokes,
  // camera and mask (else null): the image `hairdig single-view` writes as overlay.png
  // (ResultOverlay: visible strands over the dimmed photo, the mask's outline, the strokes green
  // when followed and red when not), shown by the photo view's "Result check" toggle.
  QImage resultOverlay() const;
  bool updateResult();
  void clearMask();
  void setTool(PhotoCanvas::Tool tool);

  // State.
  LayerId photoLayer() const;   // 0 = none
  LayerId maskLayer() const;
  LayerId resultLayer() const;  // "combined hairstyle"
  LayerId examplesLayer() const;
  LayerId finalLayer() const;   // "single-view strands"
  Camera currentCamera() const;   // the photo's camera, or the unaligned guess
  bool isAligned() const;
  bool isModelPending() const { return modelWanted_ || modelRunning_; }
  double lastStrokeToResultSeconds() const { return lastLatency_; }
  const StrokeModelResult* currentResult() const;   // for the current strokes and camera, if computed

 signals:
  void resultApplied();
  void photoReady();

 private:
  void createView();
  void createPanels();
  void createMenu();
  void scheduleRefresh();
  void refresh();
  void refreshHead();
  void refreshStrands();
  void refreshStrokes();
  void refreshOrientation();
  void updateActions();
  std::shared_ptr<const CameraPhoto> photoData() const;
  std::shared_ptr<const CameraPhoto> maskData() const;
  int currentPhotoIndex() const;
  void pushStrokes(std::vector<Stroke2D> strokes, const std::string& text);
  void pushCamera(const Camera& camera, const std::string& text);
  void pushMask(const Photo& mask, const std::string& text);
  void requestModel(std::uint64_t token);
  void startModelIfIdle();
  void onDatabaseLoaded(const LoadedDatabase& loaded);
  std::uint64_t resultKey(const std::vector<Stroke2D>& strokes, const Camera& camera) const;
  bool resultIsCut() const;
  void rememberCut(std::shared_ptr<const Hairstyle> cut);
  std::vector<Stroke2D> guideStrokesOfCurrentPhoto() const;
  void onNewSyntheticPhoto();
  void showResultCheck();

  WorkspaceHost& host_;
  std::unique_ptr<PhotoPresenter> presenter_;
  PhotoView* view_ = nullptr;
  PhotoCanvas* canvas_ = nullptr;
  PhotoPanel* panel_ = nullptr;
  QDockWidget* photoDock_ = nullptr;
  QDockWidget* strokesDock_ = nullptr;
  StrokePanel* strokePanel_ = nullptr;
  QAction* showViewAction_ = nullptr;
  int observer_ = 0;
  bool refreshQueued_ = false;
  QString afterJobMessage_;   // replaces the window's generic failure text when a job of ours ends

  std::unique_ptr<DatabaseLoader> databaseLoader_;
  std::shared_ptr<const HairstyleDatabase> database_;
  QString databaseName_;
  bool databaseBuiltIn_ = false;
  std::string databaseFile_;   // the .hdb the database was opened from, when it was
  // The database of the last Finish strands when it is not the built-in one (Save pipeline writes it).
  std::shared_ptr<const HairstyleDatabase> pipelineDatabase_;
  bool preferQuickDatabase_ = false;
  SingleViewOptions pipelineOptions_;
  // The single-view pipeline of the current photo: its stages stay valid while their inputs do, so
  // Finish strands continues from the preview's growth (touched only by the job running it).
  std::shared_ptr<SingleViewRun> pipeline_;
  SyntheticPhotoOptions synthDefaults_;
  std::shared_ptr<const HeadModel> standardHead_;
  // The last automatic alignment and the pixels it was found on: its eyes and face box tell
  // Estimate mask where the face is while the camera is still the detected one.
  std::shared_ptr<const HeadAlignment> detectedFace_;
  std::shared_ptr<const Photo> detectedFaceImage_;

  std::uint64_t nextToken_ = 1;
  std::uint64_t pendingToken_ = 0;
  bool modelWanted_ = false;
  bool modelRunning_ = false;
  QElapsedTimer strokeClock_;
  double lastLatency_ = 0;
  std::map<std::uint64_t, std::shared_ptr<const StrokeModelResult>> results_;
  // The last Finish strands: for which strokes / camera / mask (resultKey), its stroke checks and
  // its silhouette IoU against the hair mask.
  std::uint64_t finishKey_ = 0;
  std::vector<StrokeCheck> finishChecks_;
  double finishMaskIoU_ = 0;
  QImage resultOverlay_;
  // Hairstyles this workspace cut to the mask: while the result layer shows one of them (the cut
  // was applied and not undone), later stroke edits cut their new combination too.
  std::vector<std::weak_ptr<const Hairstyle>> cutResults_;

  std::optional<Camera> previewCamera_;   // while an alignment handle is dragged
  Camera dragStart_;
  std::pair<std::function<void(int)>, std::function<void(int)>> strokePanelHooks_;   // delete, reverse
};

}  // namespace hairdig
