#include "gui/PhotoResultEdits.h"

#include "algorithms/singleview/SingleViewPipeline.h"
#include "gui/PhotoLayers.h"
#include "model/commands/AddLayerCommand.h"
#include "model/commands/MacroCommand.h"
#include "model/commands/SetLayerDataCommand.h"
#include "model/commands/SetLayerDisplayCommand.h"
#include "model/commands/SetPipelineCommand.h"

#include <algorithm>
#include <cmath>

namespace hairdig {

namespace {

// Adds or replaces a result layer; a null hairstyle empties an existing one and adds nothing.
void addLayerUpdate(std::vector<LayerUpdate>& ups, const Document& doc, LayerId id, const char* name,
                    std::shared_ptr<const Hairstyle> data, bool example) {
  if (!data) {
    if (!id) return;
    data = std::make_shared<const Hairstyle>();
  }
  LayerUpdate u;
  if (id) {
    const Layer* l = doc.find(id);
    if (l && l->data == LayerData(data)) return;
    u.layer.id = id;
  } else {
    u.add = true;
    u.layer.name = name;
    u.layer.role = LayerRole::Result;
    u.layer.display.colorMode = example ? "solid" : "file";
    if (example) u.layer.display.solidColor = Eigen::Vector3f(1.f, 0.45f, 0.85f);
  }
  u.layer.data = std::move(data);
  ups.push_back(std::move(u));
}

bool sameMatches(const std::vector<RetrievalMatch>& a, const std::vector<RetrievalMatch>& b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](const RetrievalMatch& x, const RetrievalMatch& y) {
           return x.example == y.example && x.strand == y.strand;
         });
}

}  // namespace

std::vector<LayerUpdate> previewLayerUpdates(const Document& doc, const std::shared_ptr<const HeadModel>& standardHead,
                                             const StrokeModelResult& result) {
  std::vector<LayerUpdate> ups;
  if (!doc.firstOfKind(LayerKind::Head)) {
    LayerUpdate u;
    u.layer.name = standardHead->name;
    u.layer.data = standardHead;
    u.add = true;
    ups.push_back(std::move(u));
  }
  addLayerUpdate(ups, doc, hairstyleLayerNamed(doc, kCombinedLayerName), kCombinedLayerName, result.combined, false);
  addLayerUpdate(ups, doc, hairstyleLayerNamed(doc, kSketchedExamplesLayerName), kSketchedExamplesLayerName, result.examples, true);
  return ups;
}

QString previewMessage(const StrokeModelResult& result, double latency) {
  if (result.combined)
    return QString("combined hairstyle: %1 strands from %2 retrieved examples (%3 s after the edit: retrieval %4 ms, combination %5 s, growth %6 s)")
        .arg(result.combined->strandCount()).arg(result.matches.size()).arg(latency, 0, 'f', 2)
        .arg(int(std::lround(result.retrievalSeconds * 1000))).arg(result.combinationSeconds, 0, 'f', 2)
        .arg(result.growthSeconds, 0, 'f', 2);
  return result.examples ? QString("%1 ponytail curves re-projected into 3-D").arg(result.examples->strandCount())
                         : QString("no strokes: the result is empty");
}

std::unique_ptr<Command> finishStrandsCommand(const Document& doc, std::shared_ptr<const Hairstyle> strands,
                                              const SingleViewResult& result, const StrokeModelResult* shown, bool keepPreview,
                                              const PipelineStep& step) {
  auto macro = std::make_unique<MacroCommand>("Finish strands");
  if (const LayerId id = hairstyleLayerNamed(doc, kSingleViewLayerName)) {
    macro->add(std::make_unique<SetLayerDataCommand>(id, strands, "Finish strands"));
  } else {
    Layer l;
    l.name = kSingleViewLayerName;
    l.role = LayerRole::Result;
    l.data = strands;
    macro->add(std::make_unique<AddLayerCommand>(std::move(l)));
  }
  // The preview shows what Finish combined: when it is stale (the camera moved without Update),
  // it takes the pipeline's H_c, so the two never disagree about the chosen examples.
  const LayerId preview = hairstyleLayerNamed(doc, kCombinedLayerName);
  const bool stale = !shown || !sameMatches(shown->matches, result.matches);
  if (preview && stale && !keepPreview)
    macro->add(std::make_unique<SetLayerDataCommand>(
        preview, std::make_shared<const Hairstyle>(colourByLabel(result.combined, result.combination.labels)),
        "Update combined hairstyle"));
  if (const Layer* c = doc.find(preview); c && c->display.visible) {
    LayerDisplay d = c->display;
    d.visible = false;   // the finished strands replace the combination in view; tick it to compare
    macro->add(std::make_unique<SetLayerDisplayCommand>(c->id, d));
  }
  std::vector<PipelineStep> steps = doc.pipeline();
  steps.push_back(step);
  macro->add(std::make_unique<SetPipelineCommand>(std::move(steps)));
  return macro;
}

}  // namespace hairdig
