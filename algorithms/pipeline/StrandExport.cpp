#include "algorithms/pipeline/StrandExport.h"

#include "algorithms/common/GroomRootUV.h"
#include "io/FileExtension.h"
#include "io/StrandIO.h"

namespace hairdig {

GroomAttributes groomAttributesFor(const Hairstyle& all, std::size_t guideCount, const HeadModel* head) {
  GroomAttributes g;
  if (guideCount > 0) {
    g.guide.assign(all.strandCount(), 0);
    for (std::size_t i = all.strandCount() - guideCount; i < all.strandCount(); ++i) g.guide[i] = 1;
  }
  if (head) g.rootUV = groomRootUVs(all, *head);
  return g;
}

void writeStrandsOut(const std::string& path, const Hairstyle& strands, const ExportArgs& args, const HeadModel* head,
                     const Hairstyle* guides) {
  ExportOptions o = resolveExport(args);
  if (lowercaseExtension(path) != ".abc" || (!head && (!guides || guides->empty())))
    return saveHairstyle(path, strands, o);
  Hairstyle all = strands;
  const std::size_t guideCount = guides ? guides->strandCount() : 0;
  if (guideCount > 0) {
    // Guides carry no thickness or colour of their own: the writer's default width, grey.
    std::vector<float> width;
    std::vector<Vec3f> grey;
    for (std::size_t i = 0; i < guideCount; ++i) {
      const auto pts = guides->strand(i);
      width.assign(all.hasThickness() ? pts.size() : 0, 0.07f);
      grey.assign(all.hasColors() ? pts.size() : 0, Vec3f(0.5f, 0.5f, 0.5f));
      all.addStrand(pts, width, grey);
    }
  }
  o.groom = groomAttributesFor(all, guideCount, head);
  saveHairstyle(path, all, o);
}

}  // namespace hairdig
