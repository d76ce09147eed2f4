#include "gui/StrokeViews.h"

#include "algorithms/singleview/HairstyleDatabase.h"
#include "gui/PhotoImages.h"

namespace hairdig {

namespace {

// The panel entry of guide stroke `index` (document index) with combination label `label`.
void describeGuide(const StrokeViewInputs& in, std::size_t index, const Stroke2D& s, PhotoCanvas::CanvasStroke& c,
                   StrokePanelEntry& e) {
  const StrokeModelResult* result = in.result;
  const RetrievalMatch* m = nullptr;
  if (result)
    for (std::size_t g = 0; g < result->guideStrokes.size(); ++g)
      if (result->guideStrokes[g] == int(index) && g < result->matches.size()) m = &result->matches[g];
  const HairstyleDatabase* db = in.database;
  if (!m || !db || m->example < 0 || std::size_t(m->example) >= db->size()) {
    e.detail = in.pending ? "retrieving…" : "not retrieved for this camera (Update)";
    e.thumbnail = retrievalThumbnail(Hairstyle{}, -1, in.camera, s, c.color, 96, in.photo);
    return;
  }
  const DatabaseExample& ex = db->examples[std::size_t(m->example)];
  e.title = QString("%1  %2%3").arg(c.label, QString::fromStdString(ex.name), ex.mirrored ? " (mirrored)" : "");
  e.detail = QString("strand %1 · %2 px mean distance").arg(m->strand).arg(m->samples ? m->cost / m->samples : m->cost, 0, 'f', 1);
  e.thumbnail = retrievalThumbnail(ex.strands, m->strand, in.camera, s, c.color, 96, in.photo);
  std::size_t g = 0;
  while (g < result->guideStrokes.size() && result->guideStrokes[g] != int(index)) ++g;
  const std::vector<StrokeCheck>& checks = in.finishChecks && !in.finishChecks->empty() ? *in.finishChecks : result->strokeChecks;
  if (g < checks.size() && !checks[g].followed) {
    e.notFollowed = true;
    e.checkText = QString::fromStdString(describeStrokeCheck(g, checks[g]));
  }
}

}  // namespace

StrokeViews buildStrokeViews(const StrokeViewInputs& in) {
  StrokeViews out;
  const std::vector<Stroke2D>& all = *in.strokes;
  int guide = 0, example = 0;
  for (std::size_t i = 0; i < all.size(); ++i) {
    const Stroke2D& s = all[i];
    if (s.photoIndex != in.photoIndex || s.kind == StrokeKind::Cut) continue;
    PhotoCanvas::CanvasStroke c;
    for (const auto& q : s.points) c.points << QPointF(q.x(), q.y());
    c.example = s.kind == StrokeKind::Example;
    StrokePanelEntry e;
    if (c.example) {
      c.color = QColor(255, 115, 215);
      c.label = QString("P%1").arg(++example);
      e.title = QString("%1  ponytail curve").arg(c.label);
      e.detail = in.result && in.result->examples ? "re-projected into 3-D (sketched examples layer)" : "waiting for the re-projection";
      e.thumbnail = retrievalThumbnail(Hairstyle{}, -1, in.camera, s, c.color, 96, in.photo);
    } else {
      const int label = guide++;
      c.color = toQColor(labelColor(label));
      c.label = QString::number(label + 1);
      e.title = QString("%1  guide stroke").arg(c.label);
      describeGuide(in, i, s, c, e);
    }
    e.color = c.color;
    out.canvas.push_back(c);
    out.entries.push_back(e);
  }
  return out;
}

}  // namespace hairdig
