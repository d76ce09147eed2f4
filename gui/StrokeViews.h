// StrokeViews: how the strokes of the current photo show, on the canvas and in the Strokes panel:
// guide strokes numbered in the combination's label colours, ponytail curves "P1", "P2"... in
// pink; each panel entry names the example its stroke retrieved (Eq. 5.1-5.2: the strand and its
// mean distance, a Fig. 5.3 thumbnail) and is marked red when the result does not follow the
// stroke (StrokeCheck: Finish's check when Finish ran on these strokes, else the preview's).
#pragma once

#include "gui/PhotoCanvas.h"
#include "gui/PhotoModeling.h"
#include "gui/StrokePanel.h"
#include "model/Camera.h"
#include "model/Stroke2D.h"

#include <QImage>
#include <QVector>

#include <vector>

namespace hairdig {

struct HairstyleDatabase;

struct StrokeViewInputs {
  const std::vector<Stroke2D>* strokes = nullptr;   // the document's strokes (all photos)
  int photoIndex = 0;
  const StrokeModelResult* result = nullptr;        // the preview of these strokes, if computed
  const HairstyleDatabase* database = nullptr;
  Camera camera;
  QImage photo;                                     // the thumbnails' background
  const std::vector<StrokeCheck>* finishChecks = nullptr;   // Finish's checks of these strokes
  bool pending = false;                             // a preview is being computed
};

struct StrokeViews {
  QVector<PhotoCanvas::CanvasStroke> canvas;
  QVector<StrokePanelEntry> entries;
};

StrokeViews buildStrokeViews(const StrokeViewInputs& in);

}  // namespace hairdig
