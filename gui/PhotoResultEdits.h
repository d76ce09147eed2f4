// PhotoResultEdits: how the photo workflow's results enter the document as edits. The live
// preview (stages 1-4 of the single-view pipeline after each stroke) replaces the "combined
// hairstyle" (H_c, label colours) and "sketched examples" layers, adding them (and the standard
// head) the first time, merged into the stroke edit's undo step; Finish strands adds or replaces
// the "single-view strands" layer, brings the preview in line with what Finish combined (so the
// two never disagree about the chosen examples), hides H_c and records the `single-view` step.
#pragma once

#include "gui/PhotoModeling.h"
#include "model/Document.h"
#include "model/HeadModel.h"
#include "model/commands/LayerUpdateCommand.h"

#include <QString>

#include <memory>
#include <vector>

namespace hairdig {

class Command;
struct SingleViewResult;

// The layer updates that show a preview result (empty when the document shows it already).
std::vector<LayerUpdate> previewLayerUpdates(const Document& doc, const std::shared_ptr<const HeadModel>& standardHead,
                                             const StrokeModelResult& result);
// The status-bar report of a preview that took latencySeconds after the edit.
QString previewMessage(const StrokeModelResult& result, double latencySeconds);

// One undoable "Finish strands" edit. shown: the preview result the document shows (null = none);
// keepPreview: the preview layer holds a cut the user applied, which Finish leaves alone.
std::unique_ptr<Command> finishStrandsCommand(const Document& doc, std::shared_ptr<const Hairstyle> strands,
                                              const SingleViewResult& result, const StrokeModelResult* shown, bool keepPreview,
                                              const PipelineStep& step);

}  // namespace hairdig
